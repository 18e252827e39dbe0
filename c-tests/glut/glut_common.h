/*
 * glut_common.h - test-only hooks shared by the GLUT programs in c-tests/glut/.
 *
 * The programs are ordinary classic GLUT programs. They run in three ways:
 *   - linked with gl_lite (cc -Iinclude prog.c -Ltarget/release -lgl_lite -lm),
 *   - built against Mesa + freeglut (cc prog.c -lglut -lGLU -lGL -lm) and run
 *     with LD_PRELOAD=libgl_lite.so and no DISPLAY,
 *   - the same Mesa-built binary under real freeglut on Xvfb, which makes the
 *     reference image.
 * In the first two, gl_lite's glutMainLoop writes the frames (GL_LITE_OUTPUT,
 * GL_LITE_FRAMES, GL_LITE_KEYS) and these hooks do nothing. In the reference
 * run GL_LITE_REF_OUTPUT is set, and the hooks stand in for what gl_lite does
 * headless: ref_keys() delivers GL_LITE_KEYS to the keyboard callbacks, and
 * ref_capture() reads the frame back with glReadPixels at the end of the
 * display callback, writes it as a PNG and exits.
 *
 * Animated programs pass the number of the animation step they are drawing
 * (1 for the first frame); the reference captures the first display of step
 * GL_LITE_FRAMES, so extra displays that a window system may ask for do not
 * shift the frame captured.
 */
#ifndef GL_LITE_GLUT_COMMON_H
#define GL_LITE_GLUT_COMMON_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__GNUC__)
#define GC_UNUSED __attribute__((unused))
#else
#define GC_UNUSED
#endif

/* The standard background key colour, (51, 0, 77) in 8 bits. */
#define GC_CLEAR_BACKGROUND() glClearColor(0.2f, 0.0f, 0.3f, 1.0f)

static unsigned long gc_crc_table[256];

static GC_UNUSED unsigned long gc_crc(unsigned long crc, const unsigned char *p, size_t n)
{
    size_t i;
    int k;
    if (gc_crc_table[1] == 0) {
        for (i = 0; i < 256; i++) {
            unsigned long c = (unsigned long)i;
            for (k = 0; k < 8; k++)
                c = (c & 1UL) ? 0xEDB88320UL ^ (c >> 1) : c >> 1;
            gc_crc_table[i] = c;
        }
    }
    crc ^= 0xFFFFFFFFUL;
    for (i = 0; i < n; i++)
        crc = gc_crc_table[(crc ^ p[i]) & 0xFFUL] ^ (crc >> 8);
    return (crc ^ 0xFFFFFFFFUL) & 0xFFFFFFFFUL;
}

static GC_UNUSED void gc_be32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static GC_UNUSED void gc_chunk(FILE *f, const char *type, const unsigned char *d, size_t n)
{
    unsigned char b[8];
    unsigned long crc;
    gc_be32(b, (unsigned long)n);
    memcpy(b + 4, type, 4);
    fwrite(b, 1, 8, f);
    if (n)
        fwrite(d, 1, n, f);
    crc = gc_crc(gc_crc(0, b + 4, 4), d, n); /* over type, then data */
    gc_be32(b, crc);
    fwrite(b, 1, 4, f);
}

/*
 * Writes w x h RGBA pixels, bottom row first (glReadPixels' order), as an
 * 8-bit RGB PNG, top row first, with uncompressed deflate blocks.
 */
static GC_UNUSED int gc_write_png(const char *path, int w, int h, const unsigned char *rgba)
{
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    size_t row = (size_t)w * 3 + 1, raw_n = row * (size_t)h, pos = 2, done = 0;
    unsigned char *raw = (unsigned char *)malloc(raw_n);
    unsigned char *z = (unsigned char *)malloc(raw_n + raw_n / 65535 * 5 + 16);
    unsigned char ihdr[13];
    unsigned long a = 1, b = 0;
    size_t i;
    int x, y;
    FILE *f;
    if (!raw || !z)
        return 1;
    for (y = 0; y < h; y++) {
        const unsigned char *src = rgba + (size_t)(h - 1 - y) * (size_t)w * 4;
        unsigned char *dst = raw + row * (size_t)y;
        *dst++ = 0;
        for (x = 0; x < w; x++) {
            *dst++ = src[4 * x];
            *dst++ = src[4 * x + 1];
            *dst++ = src[4 * x + 2];
        }
    }
    z[0] = 0x78;
    z[1] = 0x01;
    while (done < raw_n) {
        size_t n = raw_n - done > 65535 ? 65535 : raw_n - done;
        z[pos++] = (unsigned char)(done + n >= raw_n);
        z[pos++] = (unsigned char)(n & 0xFF);
        z[pos++] = (unsigned char)(n >> 8);
        z[pos++] = (unsigned char)(~n & 0xFF);
        z[pos++] = (unsigned char)((~n >> 8) & 0xFF);
        memcpy(z + pos, raw + done, n);
        pos += n;
        done += n;
    }
    for (i = 0; i < raw_n; i++) {
        a = (a + raw[i]) % 65521UL;
        b = (b + a) % 65521UL;
    }
    gc_be32(z + pos, (b << 16) | a);
    pos += 4;
    gc_be32(ihdr, (unsigned long)w);
    gc_be32(ihdr + 4, (unsigned long)h);
    ihdr[8] = 8;  /* bit depth */
    ihdr[9] = 2;  /* colour type RGB */
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "gc_write_png: cannot open %s\n", path);
        return 1;
    }
    fwrite(sig, 1, 8, f);
    gc_chunk(f, "IHDR", ihdr, 13);
    gc_chunk(f, "IDAT", z, pos);
    gc_chunk(f, "IEND", NULL, 0);
    fclose(f);
    free(raw);
    free(z);
    return 0;
}

/* GL_LITE_FRAMES, default 1. */
static GC_UNUSED int gc_frames(void)
{
    const char *s = getenv("GL_LITE_FRAMES");
    int n = s ? atoi(s) : 1;
    return n > 0 ? n : 1;
}

/*
 * Call at the end of the display callback, before glutSwapBuffers, with the
 * animation step being drawn (1 for the first frame). Reference runs only.
 */
static GC_UNUSED void ref_capture(int step)
{
    const char *path = getenv("GL_LITE_REF_OUTPUT");
    int w, h;
    unsigned char *px;
    if (!path || !*path || step != gc_frames())
        return;
    w = glutGet(GLUT_WINDOW_WIDTH);
    h = glutGet(GLUT_WINDOW_HEIGHT);
    px = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
    if (!px)
        exit(1);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    exit(gc_write_png(path, w, h, px));
}

/*
 * Call before glutMainLoop. Reference runs only: delivers GL_LITE_KEYS to the
 * callbacks as gl_lite does (plain characters; <UP>, <DOWN>, <LEFT>, <RIGHT>
 * and <F1>..<F12> to the special callback).
 */
static GC_UNUSED void ref_keys(void (*keyboard)(unsigned char, int, int),
                               void (*special)(int, int, int))
{
    const char *k = getenv("GL_LITE_KEYS");
    const char *path = getenv("GL_LITE_REF_OUTPUT");
    if (!path || !*path || !k)
        return;
    while (*k) {
        const char *end = *k == '<' ? strchr(k, '>') : NULL;
        int sp = -1;
        if (end) {
            char name[16];
            size_t n = (size_t)(end - k - 1);
            if (n < sizeof name) {
                memcpy(name, k + 1, n);
                name[n] = 0;
                if (!strcmp(name, "UP")) sp = GLUT_KEY_UP;
                else if (!strcmp(name, "DOWN")) sp = GLUT_KEY_DOWN;
                else if (!strcmp(name, "LEFT")) sp = GLUT_KEY_LEFT;
                else if (!strcmp(name, "RIGHT")) sp = GLUT_KEY_RIGHT;
                else if (name[0] == 'F' && atoi(name + 1) >= 1 && atoi(name + 1) <= 12)
                    sp = GLUT_KEY_F1 + atoi(name + 1) - 1;
            }
        }
        if (sp >= 0) {
            if (special)
                special(sp, 0, 0);
            k = end + 1;
        } else {
            if (keyboard)
                keyboard((unsigned char)*k, 0, 0);
            k++;
        }
    }
}

#endif /* GL_LITE_GLUT_COMMON_H */
