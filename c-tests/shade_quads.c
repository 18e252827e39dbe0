/*
 * shade_quads.c - flat versus smooth shading for GL_QUADS.  Left half
 * glShadeModel(GL_FLAT), right half GL_SMOOTH, the same primitives with a
 * different colour at every vertex.  Flat shading takes the colour of the
 * provoking vertex: vertex 4i (the last vertex of each quad).  Unlit. OpenGL
 * 1.5 section 2.14.7 (flatshading).
 */
#include "common.h"

static const GLfloat v[][2] = {
        { -0.9000f, 1.1000f },
        { 0.8000f, 1.2000f },
        { 0.7000f, 1.9000f },
        { -0.8000f, 1.8000f },
        { -0.7000f, -0.3000f },
        { 0.9000f, -0.1000f },
        { 0.6000f, 0.9000f },
        { -0.9500f, 0.8000f },
        { -0.9000f, -1.9000f },
        { 0.8500f, -1.7000f },
        { 0.2000f, -0.6000f },
        { -0.5000f, -0.7000f } };

static void draw(void)
{
    int i, n = (int)(sizeof(v) / sizeof(v[0]));
    glBegin(GL_QUADS);
    for (i = 0; i < n; i++) {
        color_index(i);
        glVertex3f(v[i][0], v[i][1], 0.0f);
    }
    glEnd();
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
