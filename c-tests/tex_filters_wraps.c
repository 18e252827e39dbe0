/*
 * tex_filters_wraps.c - texture filters and wrap modes on a 4x4 grid of
 * 64x64 cells, GL_REPLACE.  OpenGL 1.5 sections 3.8.7 (wrap modes),
 * 3.8.8 (minification, mipmaps) and 3.8.9 (magnification).
 *
 * Top row, a 16x16 checkerboard (2x2-texel checks, a red texel at the
 * origin) magnified: GL_NEAREST, GL_LINEAR, then coordinates -0.5..1.5
 * with GL_CLAMP (the linear filter blends in the green border colour) and
 * GL_CLAMP_TO_EDGE (it does not).
 * Second row, coordinates about -1..2: GL_REPEAT linear and nearest, GL_CLAMP
 * nearest (the border never shows), and GL_REPEAT in s with GL_CLAMP in t.
 * Third and bottom rows, a 64x64 checkerboard (16-texel checks) whose
 * mipmap levels are each tinted a different colour, minified 4x (level-of-detail 2) with the six
 * minification filters; the last two cells hold a receding floor where the
 * level of detail varies across the surface (GL_LINEAR_MIPMAP_LINEAR) and
 * a quad minified by 2.5 (between levels 1 and 2) with
 * GL_NEAREST_MIPMAP_LINEAR.
 */
#include "common.h"

#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F /* OpenGL 1.2 */
#endif

static unsigned char small_tex[16 * 16 * 4];
static unsigned char level_tex[64 * 64 * 4];

static void make_small(void)
{
    int i, j;
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++) {
            unsigned char *p = small_tex + (j * 16 + i) * 4;
            int on = ((i / 2) + (j / 2)) % 2;
            p[0] = (unsigned char)(on ? 240 : 30);
            p[1] = (unsigned char)(on ? 230 : 40);
            p[2] = (unsigned char)(on ? 200 : 120);
            p[3] = 255;
            if (i == 0 && j == 0) {
                p[0] = 255;
                p[1] = 0;
                p[2] = 0;
            }
        }
}

/* Level `level` (size 64 >> level): a checkerboard of 16-texel checks at level 0,
 * scaled with the level, tinted by the level so the chosen level shows. */
static void make_level(int level)
{
    static const unsigned char tint[7][3] = {
        { 255, 255, 255 }, { 255, 120, 120 }, { 120, 255, 120 }, { 120, 120, 255 },
        { 255, 255, 120 }, { 255, 120, 255 }, { 120, 255, 255 }
    };
    int size = 64 >> level, i, j, check = 16 >> level;
    if (check < 1)
        check = 1;
    for (j = 0; j < size; j++)
        for (i = 0; i < size; i++) {
            unsigned char *p = level_tex + (j * size + i) * 4;
            int on = ((i / check) + (j / check)) % 2;
            int v = on ? 230 : 70;
            p[0] = (unsigned char)(v * tint[level][0] / 255);
            p[1] = (unsigned char)(v * tint[level][1] / 255);
            p[2] = (unsigned char)(v * tint[level][2] / 255);
            p[3] = 255;
        }
}

/* A quad filling cell (cx, cy) of the 4x4 grid (cy = 0 at the top) with
 * texture coordinates s0..s1, t0..t1. */
static void cell(int cx, int cy, GLfloat s0, GLfloat s1, GLfloat t0, GLfloat t1, GLfloat inset)
{
    GLfloat x0 = (GLfloat)(cx * 64) + inset, y0 = (GLfloat)((3 - cy) * 64) + inset;
    GLfloat x1 = (GLfloat)(cx * 64 + 64) - inset, y1 = (GLfloat)((3 - cy) * 64 + 64) - inset;
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, t0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(s0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

static void params(GLenum minf, GLenum magf, GLenum ws, GLenum wt)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)minf);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)magf);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)ws);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wt);
}

int main(int argc, char **argv)
{
    static const GLenum minf[6] = { GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                    GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR };
    static const GLfloat green[4] = { 0.1f, 0.8f, 0.2f, 1.0f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint tex[2];
    int i, level;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, tex);

    make_small();
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, small_tex);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, green);

    glBindTexture(GL_TEXTURE_2D, tex[1]);
    for (level = 0; level <= 6; level++) {
        make_level(level);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, 64 >> level, 64 >> level, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     level_tex);
    }

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    /* Row 0: magnification, and the clamp modes' borders. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    params(GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    cell(0, 0, 0.0f, 0.375f, 0.0f, 0.375f, 2.0f);
    params(GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    cell(1, 0, 0.0f, 0.375f, 0.0f, 0.375f, 2.0f);
    params(GL_LINEAR, GL_LINEAR, GL_CLAMP, GL_CLAMP);
    cell(2, 0, -0.5f, 1.5f, -0.5f, 1.5f, 2.0f);
    params(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    cell(3, 0, -0.5f, 1.5f, -0.5f, 1.5f, 2.0f);

    /* Row 1: wrap modes over about -1..2 (shifted by 0.03 so that no texel edge
     * falls on a pixel centre: 48 texels over 60 pixels would put one on every
     * fifth centre, where a nearest filter's choice hangs on rounding). */
    params(GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    cell(0, 1, -1.03f, 1.97f, -1.03f, 1.97f, 2.0f);
    params(GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    cell(1, 1, -1.03f, 1.97f, -1.03f, 1.97f, 2.0f);
    params(GL_NEAREST, GL_NEAREST, GL_CLAMP, GL_CLAMP);
    cell(2, 1, -1.03f, 1.97f, -1.03f, 1.97f, 2.0f);
    params(GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_CLAMP);
    cell(3, 1, -1.03f, 1.97f, -1.03f, 1.97f, 2.0f);

    /* Rows 2 and 3: minification by 4 (a 64x64 texture over 64 pixels, 4 repeats). */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    for (i = 0; i < 6; i++) {
        params(minf[i], GL_LINEAR, GL_REPEAT, GL_REPEAT);
        if (i < 4)
            cell(i, 2, 0.0f, 4.0f, 0.0f, 4.0f, 0.0f);
        else
            cell(i - 4, 3, 0.0f, 4.0f, 0.0f, 4.0f, 0.0f);
    }

    /* A receding floor in cell (2, 3): the level of detail grows with distance. */
    params(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glViewport(128, 0, 64, 64);
    common_perspective(60.0, 1.0, 0.5, 50.0);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-2.0f, -1.0f, -1.0f);
    glTexCoord2f(4.0f, 0.0f);
    glVertex3f(2.0f, -1.0f, -1.0f);
    glTexCoord2f(4.0f, 24.0f);
    glVertex3f(2.0f, -1.0f, -25.0f);
    glTexCoord2f(0.0f, 24.0f);
    glVertex3f(-2.0f, -1.0f, -25.0f);
    glEnd();

    /* Cell (3, 3): minified by 2.5, blending levels 1 and 2. */
    glViewport(0, 0, 256, 256);
    common_ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    params(GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    cell(3, 3, 0.0f, 2.5f, 0.0f, 2.5f, 0.0f);

    glDeleteTextures(2, tex);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
