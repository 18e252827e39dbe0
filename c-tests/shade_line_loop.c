/*
 * shade_line_loop.c - flat versus smooth shading for GL_LINE_LOOP.  Left
 * half glShadeModel(GL_FLAT), right half GL_SMOOTH, the same primitives with
 * a different colour at every vertex.  Flat shading takes the colour of the
 * provoking vertex: vertex i+1, and vertex 1 for the closing segment.  Width
 * 1 on top and a 3-pixel-wide copy below.  Unlit. OpenGL 1.5 section 2.14.7
 * (flatshading).
 */
#include "common.h"

static const GLfloat v[][2] = {
        { 0.8517f, 1.2655f },
        { 0.3318f, 1.9012f },
        { -0.4296f, 1.8356f },
        { -0.8593f, 1.1183f },
        { -0.6336f, 0.2892f },
        { 0.0775f, -0.0271f },
        { 0.7385f, 0.4073f } };

static void draw(void)
{
    int i, n = (int)(sizeof(v) / sizeof(v[0]));
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < n; i++) {
        color_index(i);
        glVertex3f(v[i][0], v[i][1], 0.0f);
    }
    glEnd();
    glLineWidth(3.0f);
    glPushMatrix();
    glTranslatef(0.0f, -2.0f, 0.0f);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < n; i++) {
        color_index(i + 2);
        glVertex3f(v[i][0] * 0.9f, v[i][1] * 0.9f, 0.0f);
    }
    glEnd();
    glPopMatrix();
    glLineWidth(1.0f);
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
