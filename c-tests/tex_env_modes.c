/*
 * tex_env_modes.c - the texture functions side by side (OpenGL 1.5 section
 * 3.8.13, tables 3.22 and 3.23).  Columns: GL_REPLACE, GL_MODULATE,
 * GL_DECAL, GL_BLEND and GL_ADD.  Rows, top to bottom: the same 8x8 RGBA
 * image (red ramp along s, green ramp along t, blue checker, alpha ramp
 * along the diagonal) stored as GL_RGBA, GL_RGB, GL_LUMINANCE,
 * GL_LUMINANCE_ALPHA, GL_INTENSITY and GL_ALPHA.  Each quad has a colour
 * per vertex, so the fragment colour Cf varies across it; the environment
 * colour is (0.9, 0.3, 0.1, 0.6).  Blending is off: the alpha the texture
 * function computes is written to the framebuffer and compared too.
 */
#include "common.h"

#ifndef GL_ADD
#define GL_ADD 0x0104
#endif

#define COLS 5
#define ROWS 6

static unsigned char image[8 * 8 * 4];

static void make_image(void)
{
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            unsigned char *p = image + (j * 8 + i) * 4;
            p[0] = (unsigned char)(i * 255 / 7);
            p[1] = (unsigned char)(j * 255 / 7);
            p[2] = (unsigned char)(((i + j) % 2) ? 220 : 40);
            p[3] = (unsigned char)((i + j) * 255 / 14);
        }
}

int main(int argc, char **argv)
{
    static const GLenum modes[COLS] = { GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD };
    static const GLenum formats[ROWS] = { GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_ALPHA };
    static const GLfloat env_color[4] = { 0.9f, 0.3f, 0.1f, 0.6f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint tex[ROWS];
    int r, c;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT);
    common_ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    make_image();
    glGenTextures(ROWS, tex);
    for (r = 0; r < ROWS; r++) {
        glBindTexture(GL_TEXTURE_2D, tex[r]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[r], 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glEnable(GL_TEXTURE_2D);
    glShadeModel(GL_SMOOTH);

    for (r = 0; r < ROWS; r++) {
        glBindTexture(GL_TEXTURE_2D, tex[r]);
        for (c = 0; c < COLS; c++) {
            GLfloat x0 = (GLfloat)(c * 51 + 2), x1 = (GLfloat)(c * 51 + 49);
            GLfloat y1 = (GLfloat)(256 - r * 42 - 2), y0 = (GLfloat)(256 - r * 42 - 40);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[c]);
            glBegin(GL_QUADS);
            glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
            glTexCoord2f(0.0f, 0.0f);
            glVertex2f(x0, y0);
            glColor4f(1.0f, 0.3f, 0.2f, 0.8f);
            glTexCoord2f(1.0f, 0.0f);
            glVertex2f(x1, y0);
            glColor4f(0.2f, 0.4f, 1.0f, 0.4f);
            glTexCoord2f(1.0f, 1.0f);
            glVertex2f(x1, y1);
            glColor4f(0.3f, 0.9f, 0.3f, 0.1f);
            glTexCoord2f(0.0f, 1.0f);
            glVertex2f(x0, y1);
            glEnd();
        }
    }
    glDeleteTextures(ROWS, tex);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
