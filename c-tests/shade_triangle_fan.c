/*
 * shade_triangle_fan.c - flat versus smooth shading for GL_TRIANGLE_FAN.
 * Left half glShadeModel(GL_FLAT), right half GL_SMOOTH, the same primitives
 * with a different colour at every vertex.  Flat shading takes the colour of
 * the provoking vertex: vertex i+2 (the last vertex of each triangle).
 * Below, the same shape again with its vertices in reverse order (clockwise)
 * and other colours.  Unlit. OpenGL 1.5 section 2.14.7 (flatshading).
 */
#include "common.h"

static const GLfloat v[][2] = {
        { 0.0130f, 1.0000f },
        { 0.9356f, 1.1476f },
        { 0.6106f, 1.6511f },
        { 0.0000f, 1.8500f },
        { -0.6106f, 1.6511f },
        { -0.9356f, 1.1476f },
        { -0.8227f, 0.5750f },
        { -0.3249f, 0.2013f },
        { 0.3249f, 0.2013f } };

static void draw(void)
{
    int i, n = (int)(sizeof(v) / sizeof(v[0]));
    glBegin(GL_TRIANGLE_FAN);
    for (i = 0; i < n; i++) {
        color_index(i);
        glVertex3f(v[i][0], v[i][1], 0.0f);
    }
    glEnd();
    glPushMatrix();
    glTranslatef(0.0f, -2.0f, 0.0f);
    glBegin(GL_TRIANGLE_FAN);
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
