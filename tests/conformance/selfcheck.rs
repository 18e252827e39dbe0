//! Synthetic C programs for the harness's own self-check test: one that passes and one for each
//! kind of failure the harness must catch. They carry their own tiny PNG writer so that they
//! depend on nothing in the project (not on c-tests/common.h nor on the library).

/// Shared header of the synthetic programs: an uncompressed PNG writer and an OSMesa render loop.
pub const HEADER: &str = r#"/* Self-check helper: OSMesa render into a client buffer, written as an uncompressed PNG. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/osmesa.h>

static float sc_clear[4] = { 0.2f, 0.0f, 0.3f, 1.0f };
static unsigned long sc_crc_table[256];

static void sc_crc_init(void)
{
    unsigned long c;
    int n, k;
    for (n = 0; n < 256; n++) {
        c = (unsigned long)n;
        for (k = 0; k < 8; k++)
            c = (c & 1) ? 0xedb88320UL ^ (c >> 1) : c >> 1;
        sc_crc_table[n] = c;
    }
}

static unsigned long sc_crc(unsigned long c, const unsigned char *b, size_t n)
{
    size_t i;
    c ^= 0xffffffffUL;
    for (i = 0; i < n; i++)
        c = sc_crc_table[(c ^ b[i]) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffUL;
}

static void sc_be32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static void sc_chunk(FILE *f, const char *type, const unsigned char *data, size_t n)
{
    unsigned char b[4];
    unsigned long c;
    sc_be32(b, (unsigned long)n);
    fwrite(b, 1, 4, f);
    fwrite(type, 1, 4, f);
    if (n)
        fwrite(data, 1, n, f);
    c = sc_crc(0, (const unsigned char *)type, 4);
    c = sc_crc(c, data, n);
    sc_be32(b, c);
    fwrite(b, 1, 4, f);
}

/* rgba is bottom row first (OSMesa's default); the PNG is top row first. */
static int sc_write_png(const char *path, const unsigned char *rgba, int w, int h)
{
    static const unsigned char sig[8] = { 137, 80, 78, 71, 13, 10, 26, 10 };
    size_t stride = 4 * (size_t)w, raw_len = (size_t)h * (1 + stride);
    size_t z_len = 2 + raw_len + 5 * (raw_len / 65535 + 1) + 4, pos = 0, done = 0, i;
    unsigned char *raw = malloc(raw_len + 1), *z = malloc(z_len), ihdr[13];
    unsigned long a = 1, b = 0;
    FILE *f;
    int y;
    if (!raw || !z)
        return 1;
    for (y = 0; y < h; y++) {
        raw[(size_t)y * (1 + stride)] = 0;
        memcpy(raw + (size_t)y * (1 + stride) + 1, rgba + (size_t)(h - 1 - y) * stride, stride);
    }
    for (i = 0; i < raw_len; i++) {
        a = (a + raw[i]) % 65521;
        b = (b + a) % 65521;
    }
    z[pos++] = 0x78;
    z[pos++] = 0x01;
    do {
        size_t n = raw_len - done;
        if (n > 65535)
            n = 65535;
        z[pos++] = (unsigned char)(done + n == raw_len);
        z[pos++] = (unsigned char)(n & 255);
        z[pos++] = (unsigned char)(n >> 8);
        z[pos++] = (unsigned char)(~n & 255);
        z[pos++] = (unsigned char)((~n >> 8) & 255);
        memcpy(z + pos, raw + done, n);
        pos += n;
        done += n;
    } while (done < raw_len);
    sc_be32(z + pos, (b << 16) | a);
    pos += 4;
    sc_be32(ihdr, (unsigned long)w);
    sc_be32(ihdr + 4, (unsigned long)h);
    ihdr[8] = 8;  /* bit depth */
    ihdr[9] = 6;  /* RGBA */
    ihdr[10] = 0;
    ihdr[11] = 0;
    ihdr[12] = 0;
    sc_crc_init();
    f = fopen(path, "wb");
    if (!f)
        return 1;
    fwrite(sig, 1, 8, f);
    sc_chunk(f, "IHDR", ihdr, 13);
    sc_chunk(f, "IDAT", z, pos);
    sc_chunk(f, "IEND", NULL, 0);
    free(raw);
    free(z);
    return fclose(f) != 0;
}

static int sc_is_softpipe(void)
{
    const char *d = getenv("GALLIUM_DRIVER");
    return d && strcmp(d, "softpipe") == 0;
}

static int sc_render(const char *path, int w, int h, void (*draw)(void))
{
    unsigned char *buf = calloc((size_t)w * h, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    int r;
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cannot make an OSMesa context current\n");
        return 1;
    }
    glClearColor(sc_clear[0], sc_clear[1], sc_clear[2], sc_clear[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw();
    glFinish();
    r = sc_write_png(path, buf, w, h);
    OSMesaDestroyContext(ctx);
    free(buf);
    return r;
}

static void sc_triangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(-0.8f, -0.8f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(0.8f, -0.6f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(0.1f, 0.9f);
    glEnd();
}

static void sc_diverging(void)
{
    sc_triangle();
    if (sc_is_softpipe()) {
        glColor3f(1.0f, 1.0f, 1.0f);
        glRectf(-1.0f, -1.0f, 0.0f, 1.0f);
    }
}
"#;

/// A synthetic program: file stem and source text.
pub struct Program {
    pub name: &'static str,
    pub source: &'static str,
}

/// The synthetic programs. Names say what the harness must conclude about them.
pub const PROGRAMS: &[Program] = &[
    Program {
        name: "good",
        source: "// Self-check: a smooth-shaded triangle.\n#include \"selfcheck.h\"\n\
int main(int argc, char **argv) { if (argc != 2) return 2; return sc_render(argv[1], 64, 64, sc_triangle); }\n",
    },
    Program {
        name: "background",
        source: "// Self-check: black background declared.\n// BACKGROUND 0 0 0\n#include \"selfcheck.h\"\n\
int main(int argc, char **argv) { sc_clear[0] = sc_clear[1] = sc_clear[2] = 0.0f; \
if (argc != 2) return 2; return sc_render(argv[1], 64, 64, sc_triangle); }\n",
    },
    Program {
        name: "override",
        source: "// Self-check: diverges under softpipe, with a tolerance override.\n\
// TOLERANCE mean=255 over2=100 coverage=100 : draws differently under softpipe on purpose\n\
#include \"selfcheck.h\"\n\
int main(int argc, char **argv) { if (argc != 2) return 2; return sc_render(argv[1], 64, 64, sc_diverging); }\n",
    },
    Program {
        name: "diverge",
        source: "// Self-check: diverges under softpipe (must fail the llvmpipe pairs).\n\
#include \"selfcheck.h\"\n\
int main(int argc, char **argv) { if (argc != 2) return 2; return sc_render(argv[1], 64, 64, sc_diverging); }\n",
    },
    Program {
        name: "noreason",
        source: "// Self-check: tolerance override without a reason (must fail).\n\
// TOLERANCE mean=1 over2=1 coverage=1\n#include \"selfcheck.h\"\n\
int main(int argc, char **argv) { if (argc != 2) return 2; return sc_render(argv[1], 64, 64, sc_triangle); }\n",
    },
    Program {
        name: "broken",
        source: "// Self-check: does not compile.\nint main(void) { return undeclared_symbol; }\n",
    },
    Program {
        name: "crash",
        source: "// Self-check: exits with status 3.\n#include <stdio.h>\n\
int main(void) { fprintf(stderr, \"deliberate failure\\n\"); return 3; }\n",
    },
    Program {
        name: "hang",
        source: "// Self-check: hangs in the preload run.\n#include <string.h>\n#include <unistd.h>\n\
#include \"selfcheck.h\"\n\
int main(int argc, char **argv) { if (argc != 2) return 2; \
if (strstr(argv[1], \"preload\")) for (;;) sleep(1); return sc_render(argv[1], 64, 64, sc_triangle); }\n",
    },
    Program {
        name: "size",
        source: "// Self-check: image size depends on the driver.\n#include \"selfcheck.h\"\n\
int main(int argc, char **argv) { int s = sc_is_softpipe() ? 32 : 64; \
if (argc != 2) return 2; return sc_render(argv[1], s, s, sc_triangle); }\n",
    },
    Program {
        name: "nopng",
        source: "// Self-check: exits 0 without writing an image.\nint main(void) { return 0; }\n",
    },
];
