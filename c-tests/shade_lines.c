/*
 * shade_lines.c - flat versus smooth shading for GL_LINES.  Left half
 * glShadeModel(GL_FLAT), right half GL_SMOOTH, the same primitives with a
 * different colour at every vertex.  Flat shading takes the colour of the
 * provoking vertex: vertex 2i (the second vertex of each line).  Width 1 on
 * top and a 3-pixel-wide copy below.  Unlit. OpenGL 1.5 section 2.14.7
 * (flatshading).
 */
#include "common.h"

static const GLfloat v[][2] = {
        { 0.0386f, 0.9139f },
        { 0.8815f, 1.0848f },
        { 0.0270f, 0.9407f },
        { 0.7269f, 1.4404f },
        { 0.0054f, 0.9604f },
        { 0.4408f, 1.7020f },
        { -0.0223f, 0.9696f },
        { 0.0728f, 1.8243f },
        { -0.0513f, 0.9667f },
        { -0.3130f, 1.7859f },
        { -0.0766f, 0.9522f },
        { -0.6496f, 1.5935f },
        { -0.0939f, 0.9286f },
        { -0.8786f, 1.2806f } };

static void draw(void)
{
    int i, n = (int)(sizeof(v) / sizeof(v[0]));
    glBegin(GL_LINES);
    for (i = 0; i < n; i++) {
        color_index(i);
        glVertex3f(v[i][0], v[i][1], 0.0f);
    }
    glEnd();
    glLineWidth(3.0f);
    glPushMatrix();
    glTranslatef(0.0f, -2.0f, 0.0f);
    glBegin(GL_LINES);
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
