/*
 * shade_polygon.c - flat versus smooth shading for GL_POLYGON.  Left half
 * glShadeModel(GL_FLAT), right half GL_SMOOTH, the same primitives with a
 * different colour at every vertex.  Flat shading takes the colour of the
 * provoking vertex: vertex 1 (the first vertex).  Below, the same shape
 * again with its vertices in reverse order (clockwise) and other colours.
 * Unlit. OpenGL 1.5 section 2.14.7 (flatshading).
 */
#include "common.h"

static const GLfloat v[][2] = {
        { 0.8951f, 1.1689f },
        { 0.4232f, 1.7566f },
        { -0.3576f, 1.7746f },
        { -0.8593f, 1.2093f },
        { -0.7041f, 0.4864f },
        { -0.0090f, 0.1503f },
        { 0.7027f, 0.4540f } };

static void draw(void)
{
    int i, n = (int)(sizeof(v) / sizeof(v[0]));
    glBegin(GL_POLYGON);
    for (i = 0; i < n; i++) {
        color_index(i);
        glVertex3f(v[i][0], v[i][1], 0.0f);
    }
    glEnd();
    glPushMatrix();
    glTranslatef(0.0f, -2.0f, 0.0f);
    glBegin(GL_POLYGON);
    for (i = n - 1; i >= 0; i--) {
        color_index(i + 4);
        glVertex3f(v[i][0], v[i][1], 0.0f);
    }
    glEnd();
    glPopMatrix();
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
