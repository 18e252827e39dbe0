/*
 * shade_points.c - flat versus smooth shading for GL_POINTS.  Left half
 * glShadeModel(GL_FLAT), right half GL_SMOOTH.  A point has one vertex,
 * so both halves must look the same.  Top: a sparse grid of size-1 points
 * with a different colour at every vertex; middle: a solid 48 x 48 block
 * of size-1 points one per pixel (near the pixel centres) with a colour
 * gradient; bottom: rows of points of size 2, 3, 4, 6 and 8.
 * Unlit.  OpenGL 1.5 sections 2.14.7 and 3.3.
 */
#include "common.h"

static void draw(void)
{
    int i, j;
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 9; i++) {
            color_index(i + j);
            glVertex3f(-0.8f + 0.2f * (GLfloat)i + 0.013f, 1.85f - 0.1f * (GLfloat)j + 0.021f, 0.0f);
        }
    }
    glEnd();
    /* ortho(-1,1,-2,2) on 128 x 256 pixels: 64 pixels per unit in x and y */
    glBegin(GL_POINTS);
    for (j = 0; j < 48; j++) {
        for (i = 0; i < 48; i++) {
            glColor3f((GLfloat)i / 47.0f, (GLfloat)j / 47.0f, 0.5f);
            glVertex3f(((GLfloat)(40 + i) + 0.45f) / 64.0f - 1.0f, ((GLfloat)(140 + j) + 0.55f) / 64.0f - 2.0f, 0.0f);
        }
    }
    glEnd();
    for (j = 0; j < 5; j++) {
        static const GLfloat sizes[5] = { 2.0f, 3.0f, 4.0f, 6.0f, 8.0f };
        glPointSize(sizes[j]);
        glBegin(GL_POINTS);
        for (i = 0; i < 7; i++) {
            color_index(i + 2 * j);
            glVertex3f(-0.75f + 0.25f * (GLfloat)i + 0.017f, -0.6f - 0.3f * (GLfloat)j + 0.011f, 0.0f);
        }
        glEnd();
    }
    glPointSize(1.0f);
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT);
    draw_flat_vs_smooth(draw);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
