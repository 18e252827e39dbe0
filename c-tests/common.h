/*
 * common.h - helpers shared by the gl_lite C conformance programs.
 *
 * Header-only: every function is static, so each program is a single
 * translation unit built with
 *     cc -O1 -Wall prog.c -lOSMesa -lm            (Mesa's headers)
 *     cc -Iinclude prog.c -Ltarget/release -lgl_lite -lm   (gl_lite's)
 *
 * Conventions (see notes/common.md):
 *   - every program is `prog OUTPUT.png`, renders a 256x256 RGBA image
 *     into an OSMesa client buffer and writes it with write_png();
 *   - the background is the key colour glClearColor(0.2, 0.0, 0.3, 1.0),
 *     unless the program says `// BACKGROUND r g b`.  Mesa 22.3 stores it
 *     as 8-bit (51,0,76): 0.3 * 255 = 76.5 rounds to even;
 *   - a program prints nothing on success and returns non-zero on failure
 *     (including any GL error still pending at common_end()).
 *
 * Only OpenGL 1.1 (plus the 1.2 enums GL_BGRA, GL_RESCALE_NORMAL and
 * GL_LIGHT_MODEL_COLOR_CONTROL) and the OSMesa API are used: no GLU, no GLUT.
 * Geometry is drawn with glBegin/glEnd, glNormal3f and glVertex3f only.
 */
#ifndef GL_LITE_CTESTS_COMMON_H
#define GL_LITE_CTESTS_COMMON_H

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#if defined(__GNUC__)
#define CT_UNUSED __attribute__((unused))
#else
#define CT_UNUSED
#endif

#define CT_PI 3.14159265358979323846
#define CT_W 256
#define CT_H 256

/* ------------------------------------------------------------------ */
/* PNG writer: 8-bit RGBA (colour type 6), stored deflate blocks.      */
/* ------------------------------------------------------------------ */

static unsigned long ct_crc_table[256];
static int ct_crc_ready = 0;

static CT_UNUSED void ct_crc_init(void)
{
    unsigned long c;
    int n, k;
    for (n = 0; n < 256; n++) {
        c = (unsigned long)n;
        for (k = 0; k < 8; k++) {
            if (c & 1UL)
                c = 0xEDB88320UL ^ (c >> 1);
            else
                c = c >> 1;
        }
        ct_crc_table[n] = c;
    }
    ct_crc_ready = 1;
}

/* CRC-32 (ISO 3309, as PNG uses it) of len bytes, continuing from crc. */
static CT_UNUSED unsigned long ct_crc32(unsigned long crc, const unsigned char *p, size_t len)
{
    size_t i;
    if (!ct_crc_ready)
        ct_crc_init();
    crc = crc ^ 0xFFFFFFFFUL;
    for (i = 0; i < len; i++)
        crc = ct_crc_table[(crc ^ p[i]) & 0xFFUL] ^ (crc >> 8);
    return (crc ^ 0xFFFFFFFFUL) & 0xFFFFFFFFUL;
}

/* Adler-32 (RFC 1950) of len bytes. */
static CT_UNUSED unsigned long ct_adler32(const unsigned char *p, size_t len)
{
    unsigned long a = 1, b = 0;
    size_t i;
    for (i = 0; i < len; i++) {
        a = (a + p[i]) % 65521UL;
        b = (b + a) % 65521UL;
    }
    return ((b << 16) | a) & 0xFFFFFFFFUL;
}

static CT_UNUSED void ct_put32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)((v >> 24) & 0xFF);
    p[1] = (unsigned char)((v >> 16) & 0xFF);
    p[2] = (unsigned char)((v >> 8) & 0xFF);
    p[3] = (unsigned char)(v & 0xFF);
}

/* Writes one chunk: length, type, data, CRC over type and data. */
static CT_UNUSED int ct_png_chunk(FILE *f, const char *type, const unsigned char *data, size_t len)
{
    unsigned char hdr[8], crcb[4];
    unsigned long crc;
    ct_put32(hdr, (unsigned long)len);
    memcpy(hdr + 4, type, 4);
    crc = ct_crc32(0, hdr + 4, 4);
    if (len > 0)
        crc = ct_crc32(crc, data, len);
    ct_put32(crcb, crc);
    if (fwrite(hdr, 1, 8, f) != 8)
        return 1;
    if (len > 0 && fwrite(data, 1, len, f) != len)
        return 1;
    if (fwrite(crcb, 1, 4, f) != 4)
        return 1;
    return 0;
}

/*
 * Writes w x h 8-bit RGBA pixels to path as a PNG.  Rows are written top
 * row first; if bottom_up is non-zero the first row in memory is the
 * image's bottom row (OSMesa's and glReadPixels' order).
 * Returns 0 on success, non-zero on failure.
 */
static CT_UNUSED int write_png(const char *path, int w, int h, const unsigned char *rgba, int bottom_up)
{
    static const unsigned char sig[8] = { 137, 80, 78, 71, 13, 10, 26, 10 };
    unsigned char ihdr[13];
    size_t row = (size_t)w * 4 + 1;
    size_t rawlen = row * (size_t)h;
    size_t nblocks, zlen, pos, done;
    unsigned char *raw, *z;
    FILE *f;
    int y, err = 0;

    if (w <= 0 || h <= 0 || !rgba || !path)
        return 1;
    raw = (unsigned char *)malloc(rawlen);
    if (!raw)
        return 1;
    for (y = 0; y < h; y++) {
        int src = bottom_up ? (h - 1 - y) : y;
        raw[row * (size_t)y] = 0; /* filter type 0: none */
        memcpy(raw + row * (size_t)y + 1, rgba + (size_t)src * (size_t)w * 4, (size_t)w * 4);
    }

    /* zlib stream: 2-byte header, stored blocks of <= 65535 bytes, adler32 */
    nblocks = (rawlen + 65534) / 65535;
    if (nblocks == 0)
        nblocks = 1;
    zlen = 2 + nblocks * 5 + rawlen + 4;
    z = (unsigned char *)malloc(zlen);
    if (!z) {
        free(raw);
        return 1;
    }
    z[0] = 0x78; /* CM = 8 (deflate), CINFO = 7 (32K window) */
    z[1] = 0x01; /* FLEVEL 0, FCHECK so that 0x7801 % 31 == 0 */
    pos = 2;
    done = 0;
    while (done < rawlen || (done == 0 && rawlen == 0)) {
        size_t n = rawlen - done;
        if (n > 65535)
            n = 65535;
        z[pos++] = (unsigned char)((done + n >= rawlen) ? 1 : 0); /* BFINAL, BTYPE 00 */
        z[pos++] = (unsigned char)(n & 0xFF);
        z[pos++] = (unsigned char)((n >> 8) & 0xFF);
        z[pos++] = (unsigned char)(~n & 0xFF);
        z[pos++] = (unsigned char)((~n >> 8) & 0xFF);
        memcpy(z + pos, raw + done, n);
        pos += n;
        done += n;
        if (rawlen == 0)
            break;
    }
    ct_put32(z + pos, ct_adler32(raw, rawlen));
    pos += 4;

    ct_put32(ihdr, (unsigned long)w);
    ct_put32(ihdr + 4, (unsigned long)h);
    ihdr[8] = 8;  /* bit depth */
    ihdr[9] = 6;  /* colour type: RGBA */
    ihdr[10] = 0; /* compression: deflate */
    ihdr[11] = 0; /* filter method 0 */
    ihdr[12] = 0; /* no interlace */

    f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "write_png: cannot open %s\n", path);
        free(raw);
        free(z);
        return 1;
    }
    if (fwrite(sig, 1, 8, f) != 8)
        err = 1;
    if (!err)
        err = ct_png_chunk(f, "IHDR", ihdr, 13);
    if (!err)
        err = ct_png_chunk(f, "IDAT", z, pos);
    if (!err)
        err = ct_png_chunk(f, "IEND", NULL, 0);
    if (fclose(f) != 0)
        err = 1;
    free(raw);
    free(z);
    if (err)
        fprintf(stderr, "write_png: error writing %s\n", path);
    return err;
}

/* ------------------------------------------------------------------ */
/* Context set-up and tear-down.                                       */
/* ------------------------------------------------------------------ */

/* Returns argv[1], or prints usage and returns NULL. */
static CT_UNUSED const char *common_output(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT.png\n", argc > 0 ? argv[0] : "prog");
        return NULL;
    }
    return argv[1];
}

/*
 * Creates an OSMESA_RGBA context with depth_bits of depth, mallocs a w x h
 * RGBA buffer (returned in *buf), makes it current as GL_UNSIGNED_BYTE,
 * sets the viewport to the whole buffer and the standard background
 * clear colour (0.2, 0.0, 0.3, 1.0).  Returns NULL on failure.
 */
static CT_UNUSED OSMesaContext common_begin(int w, int h, GLint depth_bits, unsigned char **buf)
{
    OSMesaContext ctx;
    *buf = NULL;
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return NULL;
    }
    *buf = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
    if (!*buf) {
        fprintf(stderr, "out of memory\n");
        OSMesaDestroyContext(ctx);
        return NULL;
    }
    memset(*buf, 0, (size_t)w * (size_t)h * 4);
    if (!OSMesaMakeCurrent(ctx, *buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        free(*buf);
        *buf = NULL;
        OSMesaDestroyContext(ctx);
        return NULL;
    }
    glViewport(0, 0, w, h);
    glClearColor(0.2f, 0.0f, 0.3f, 1.0f);
    return ctx;
}

/* Prints and counts the pending GL errors; returns the count. */
static CT_UNUSED int common_gl_errors(const char *where)
{
    GLenum e;
    int n = 0;
    while ((e = glGetError()) != GL_NO_ERROR) {
        fprintf(stderr, "%s: GL error 0x%04X\n", where, (unsigned int)e);
        if (++n > 16)
            break;
    }
    return n;
}

/*
 * glFinish, checks glGetError, writes img (w x h RGBA, bottom row first if
 * bottom_up) as a PNG, destroys the context and frees buf (the OSMesa
 * buffer; img may be buf or an image the program assembled itself and
 * still owns).  Returns 0 on success, non-zero on failure.
 */
static CT_UNUSED int common_end_image(OSMesaContext ctx, unsigned char *buf, int w, int h, const char *path,
                                      const unsigned char *img, int bottom_up)
{
    int rc = 0;
    glFinish();
    if (common_gl_errors(path))
        rc = 3;
    if (write_png(path, w, h, img, bottom_up))
        rc = 1;
    OSMesaDestroyContext(ctx);
    free(buf);
    return rc;
}

/*
 * Like common_end, with the row order of buf given: bottom_up = 1 for
 * OSMesa's default, 0 after OSMesaPixelStore(OSMESA_Y_UP, 0).
 */
static CT_UNUSED int common_end_rows(OSMesaContext ctx, unsigned char *buf, int w, int h, const char *path,
                                     int bottom_up)
{
    return common_end_image(ctx, buf, w, h, path, buf, bottom_up);
}

/*
 * glFinish, checks glGetError, writes buf (bottom row first) as a PNG,
 * destroys the context and frees buf.  Returns 0 on success.
 */
static CT_UNUSED int common_end(OSMesaContext ctx, unsigned char *buf, int w, int h, const char *path)
{
    return common_end_rows(ctx, buf, w, h, path, 1);
}

/* ------------------------------------------------------------------ */
/* State helpers.                                                      */
/* ------------------------------------------------------------------ */

static CT_UNUSED void light4(GLenum light, GLenum pname, GLfloat a, GLfloat b, GLfloat c, GLfloat d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glLightfv(light, pname, v);
}

static CT_UNUSED void mat4(GLenum face, GLenum pname, GLfloat a, GLfloat b, GLfloat c, GLfloat d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glMaterialfv(face, pname, v);
}

static CT_UNUSED void model4(GLenum pname, GLfloat a, GLfloat b, GLfloat c, GLfloat d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glLightModelfv(pname, v);
}

/* Symmetric perspective projection (like gluPerspective) via glFrustum;
 * loads it into the projection matrix and returns to GL_MODELVIEW. */
static CT_UNUSED void common_perspective(double fovy_deg, double aspect, double znear, double zfar)
{
    double t = znear * tan(fovy_deg * CT_PI / 360.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-t * aspect, t * aspect, -t, t, znear, zfar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Orthographic projection; returns to GL_MODELVIEW with identity. */
static CT_UNUSED void common_ortho(double l, double r, double b, double t, double n, double f)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(l, r, b, t, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* ------------------------------------------------------------------ */
/* Geometry (glBegin/glEnd, glNormal3f, glVertex3f only).              */
/* ------------------------------------------------------------------ */

/*
 * Shared sphere builder: part of a sphere centred at the origin between
 * latitudes lat0 and lat1 (degrees; -90 is the bottom pole on -y, 90 the
 * top pole), one GL_TRIANGLE_STRIP per stack, counter-clockwise seen from
 * outside, longitude 0 facing +z.  Normals are the outward unit normals
 * times nscale.  If colored, each vertex also gets a glColor3f derived
 * from its normal (see ct_normal_color).
 */
static CT_UNUSED void ct_normal_color(double nx, double ny, double nz)
{
    glColor3f((GLfloat)(0.55 + 0.45 * nx), (GLfloat)(0.55 + 0.45 * ny), (GLfloat)(0.55 - 0.3 * nx + 0.15 * nz));
}

static CT_UNUSED void ct_sphere(GLfloat radius, int slices, int stacks, GLfloat lat0, GLfloat lat1, GLfloat nscale,
                                int colored)
{
    int i, j, k;
    for (i = 0; i < stacks; i++) {
        double p[2];
        p[0] = (lat0 + (lat1 - lat0) * (double)(i + 1) / stacks) * CT_PI / 180.0;
        p[1] = (lat0 + (lat1 - lat0) * (double)i / stacks) * CT_PI / 180.0;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            double t = 2.0 * CT_PI * (double)(j % slices) / slices;
            double st = sin(t), ct = cos(t);
            for (k = 0; k < 2; k++) {
                double cp = cos(p[k]), sp = sin(p[k]);
                double nx = cp * st, ny = sp, nz = cp * ct;
                if (colored)
                    ct_normal_color(nx, ny, nz);
                glNormal3f((GLfloat)(nscale * nx), (GLfloat)(nscale * ny), (GLfloat)(nscale * nz));
                glVertex3f((GLfloat)(radius * nx), (GLfloat)(radius * ny), (GLfloat)(radius * nz));
            }
        }
        glEnd();
    }
}

/* Part of a sphere between latitudes lat0 and lat1 (degrees): a sphere
 * cut open, whose inside shows back faces. */
static CT_UNUSED void draw_sphere_band(GLfloat radius, int slices, int stacks, GLfloat lat0, GLfloat lat1)
{
    ct_sphere(radius, slices, stacks, lat0, lat1, 1.0f, 0);
}

/* A whole sphere of the given radius, slices around y and stacks pole to pole. */
static CT_UNUSED void draw_sphere(GLfloat radius, int slices, int stacks)
{
    ct_sphere(radius, slices, stacks, -90.0f, 90.0f, 1.0f, 0);
}

/* A whole sphere with a per-vertex colour that varies with the normal. */
static CT_UNUSED void draw_sphere_colored(GLfloat radius, int slices, int stacks)
{
    ct_sphere(radius, slices, stacks, -90.0f, 90.0f, 1.0f, 1);
}

/* A sphere at (x, y, z), 48 slices and 24 stacks. */
static CT_UNUSED void draw_sphere_at(GLfloat x, GLfloat y, GLfloat z, GLfloat radius)
{
    glPushMatrix();
    glTranslatef(x, y, z);
    draw_sphere(radius, 48, 24);
    glPopMatrix();
}

/*
 * A size x size square in the z = 0 plane centred at the origin, split
 * into n x n cells (one GL_TRIANGLE_STRIP per row), normal +z,
 * counter-clockwise seen from +z.
 */
static CT_UNUSED void draw_grid(int n, GLfloat size)
{
    int i, j;
    GLfloat h = size * 0.5f, step = size / (GLfloat)n;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (i = 0; i < n; i++) {
        GLfloat y0 = -h + step * (GLfloat)i, y1 = -h + step * (GLfloat)(i + 1);
        if (i + 1 == n)
            y1 = h;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= n; j++) {
            GLfloat x = (j == n) ? h : -h + step * (GLfloat)j;
            glVertex3f(x, y1, 0.0f);
            glVertex3f(x, y0, 0.0f);
        }
        glEnd();
    }
}

/* A floor: draw_grid rotated into the y = 0 plane, normal +y. */
static CT_UNUSED void draw_floor(int n, GLfloat size)
{
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    draw_grid(n, size);
    glPopMatrix();
}

/* An axis-aligned cube of edge size centred at the origin, GL_QUADS with
 * outward face normals, counter-clockwise seen from outside. */
static CT_UNUSED void draw_cube(GLfloat size)
{
    GLfloat s = size * 0.5f;
    glBegin(GL_QUADS);
    /* +z */
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-s, -s, s);
    glVertex3f(s, -s, s);
    glVertex3f(s, s, s);
    glVertex3f(-s, s, s);
    /* -z */
    glNormal3f(0.0f, 0.0f, -1.0f);
    glVertex3f(s, -s, -s);
    glVertex3f(-s, -s, -s);
    glVertex3f(-s, s, -s);
    glVertex3f(s, s, -s);
    /* +x */
    glNormal3f(1.0f, 0.0f, 0.0f);
    glVertex3f(s, -s, s);
    glVertex3f(s, -s, -s);
    glVertex3f(s, s, -s);
    glVertex3f(s, s, s);
    /* -x */
    glNormal3f(-1.0f, 0.0f, 0.0f);
    glVertex3f(-s, -s, -s);
    glVertex3f(-s, -s, s);
    glVertex3f(-s, s, s);
    glVertex3f(-s, s, -s);
    /* +y */
    glNormal3f(0.0f, 1.0f, 0.0f);
    glVertex3f(-s, s, s);
    glVertex3f(s, s, s);
    glVertex3f(s, s, -s);
    glVertex3f(-s, s, -s);
    /* -y */
    glNormal3f(0.0f, -1.0f, 0.0f);
    glVertex3f(-s, -s, -s);
    glVertex3f(s, -s, -s);
    glVertex3f(s, -s, s);
    glVertex3f(-s, -s, s);
    glEnd();
}

/*
 * A torus around the z axis: tube radius r, ring radius R, `sides`
 * segments around the tube and `rings` around the axis, one GL_QUAD_STRIP
 * per ring segment, outward unit normals, counter-clockwise from outside.
 */
static CT_UNUSED void draw_torus(GLfloat r, GLfloat R, int sides, int rings)
{
    int i, j, k;
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            double v = 2.0 * CT_PI * (double)(j % sides) / sides;
            double cv = cos(v), sv = sin(v);
            for (k = 0; k < 2; k++) {
                double u = 2.0 * CT_PI * (double)((i + k) % rings) / rings;
                double cu = cos(u), su = sin(u);
                glNormal3f((GLfloat)(cv * cu), (GLfloat)(cv * su), (GLfloat)sv);
                glVertex3f((GLfloat)((R + r * cv) * cu), (GLfloat)((R + r * cv) * su), (GLfloat)(r * sv));
            }
        }
        glEnd();
    }
}

/*
 * An open cylinder (no caps) around the y axis from y = -height/2 to
 * height/2, one GL_QUAD_STRIP per stack, outward unit normals,
 * counter-clockwise seen from outside.  Its inside shows back faces.
 */
static CT_UNUSED void draw_cylinder(GLfloat radius, GLfloat height, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        GLfloat y0 = -height * 0.5f + height * (GLfloat)i / (GLfloat)stacks;
        GLfloat y1 = -height * 0.5f + height * (GLfloat)(i + 1) / (GLfloat)stacks;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double t = 2.0 * CT_PI * (double)(j % slices) / slices;
            GLfloat st = (GLfloat)sin(t), ct = (GLfloat)cos(t);
            glNormal3f(st, 0.0f, ct);
            glVertex3f(radius * st, y1, radius * ct);
            glNormal3f(st, 0.0f, ct);
            glVertex3f(radius * st, y0, radius * ct);
        }
        glEnd();
    }
}

/* ------------------------------------------------------------------ */
/* Shading helpers.                                                    */
/* ------------------------------------------------------------------ */

/* glColor3f of the i-th of eight distinct saturated colours. */
static CT_UNUSED void color_index(int i)
{
    static const GLfloat pal[8][3] = {
        { 1.0f, 0.15f, 0.1f }, { 0.1f, 0.9f, 0.2f }, { 0.2f, 0.3f, 1.0f }, { 1.0f, 0.9f, 0.1f },
        { 0.1f, 0.9f, 0.9f }, { 0.9f, 0.2f, 0.9f }, { 0.95f, 0.95f, 0.95f }, { 1.0f, 0.55f, 0.1f } };
    i = ((i % 8) + 8) % 8;
    glColor3f(pal[i][0], pal[i][1], pal[i][2]);
}

/*
 * Draws fn twice side by side: left half of a 256 x 256 buffer with
 * glShadeModel(GL_FLAT), right half with GL_SMOOTH; both halves use
 * glOrtho(-1, 1, -2, 2, -1, 1) with an identity modelview.
 */
static CT_UNUSED void draw_flat_vs_smooth(void (*fn)(void))
{
    int half;
    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        common_ortho(-1.0, 1.0, -2.0, 2.0, -1.0, 1.0);
        glShadeModel(half == 0 ? GL_FLAT : GL_SMOOTH);
        fn();
    }
    glViewport(0, 0, 256, 256);
    glShadeModel(GL_SMOOTH);
}

/*
 * A standard lit, deliberately asymmetric scene for the programs that test
 * the context and read-back paths rather than lighting: clears colour and
 * depth, sets a perspective projection, two lights, and draws a floor, a
 * sphere (left), a torus (right, tilted) and a cube (front).  Leaves
 * GL_LIGHTING and GL_DEPTH_TEST enabled.
 */
static CT_UNUSED void draw_demo_scene(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_perspective(45.0, 1.0, 1.0, 30.0);
    glTranslatef(0.0f, -0.7f, -7.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-15.0f, 0.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.15f, 0.15f, 0.15f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -2.0f, 4.0f, 3.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.9f, 0.8f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, 1.0f, 0.5f, 1.0f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.25f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.3f, 0.3f, 0.6f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.55f, 0.6f, 0.55f, 1.0f);
    draw_floor(48, 8.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.35f, 0.2f, 1.0f);
    draw_sphere_at(-1.3f, 0.9f, -0.5f, 0.9f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.5f, 0.95f, 1.0f);
    glPushMatrix();
    glTranslatef(1.4f, 0.8f, -0.8f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    draw_torus(0.25f, 0.6f, 24, 48);
    glPopMatrix();
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.8f, 0.2f, 1.0f);
    glPushMatrix();
    glTranslatef(0.3f, 0.45f, 1.5f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    draw_cube(0.9f);
    glPopMatrix();
}

#endif /* GL_LITE_CTESTS_COMMON_H */
