/*
 * edge_slivers.c - sliver and zero-area primitives (issue 7).  Top left: a
 * fan of 2000 slivers covering a rectangle exactly (no holes, no overlap
 * spill).  Top right: zero-area triangles, quads and polygons (collinear or
 * repeated vertices), which draw nothing, beside one normal triangle.  Bottom
 * left: slivers through a row of pixel centres, 1e-6, 1/512, 1/128 and 0.3
 * pixels high.  Bottom right: zero-length lines (nothing) and long lines at
 * shallow angles.
 */
#include "edge_common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i;
    static const GLfloat h[4] = { 1e-6f, 1.0f / 512.0f, 1.0f / 128.0f, 0.3f };

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    edge_tile(2, 2, 0);
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(-0.8f, -0.5f);
    for (i = 0; i <= 1000; i++) {
        color_index(i / 125);
        glVertex2f(-0.8f + 1.6f * (GLfloat)i / 1000.0f, 0.5f);
    }
    for (i = 1; i <= 1000; i++) {
        color_index(i / 125 + 3);
        glVertex2f(0.8f, 0.5f - 1.0f * (GLfloat)i / 1000.0f);
    }
    glEnd();

    edge_tile(2, 2, 1);
    glColor3f(1.0f, 0.9f, 0.1f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.1f, 0.1f);
    glVertex2f(0.1f, 0.1f);
    glVertex2f(0.1f, 0.1f);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.9f, 0.9f);
    glVertex2f(-0.9f, 0.3f);
    glVertex2f(0.9f, 0.3f);
    glVertex2f(-0.9f, 0.3f);
    glVertex2f(0.3f, -0.9f);
    glVertex2f(0.9f, -0.9f);
    glVertex2f(0.9f, -0.3f);
    glEnd();
    glBegin(GL_QUADS);
    glVertex2f(-0.7f, -0.2f);
    glVertex2f(0.7f, -0.2f);
    glVertex2f(0.2f, -0.2f);
    glVertex2f(-0.1f, -0.2f);
    glEnd();
    glBegin(GL_POLYGON);
    for (i = 0; i < 10; i++)
        glVertex2f(-0.6f + 0.1f * (GLfloat)i, 0.6f);
    glEnd();

    edge_tile(2, 2, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 4; i++) {
        GLfloat y = 20.5f + 25.0f * (GLfloat)i;
        color_index(i);
        glVertex2f(4.0f, y);
        glVertex2f(124.0f, y);
        glVertex2f(80.0f, y + h[i]);
    }
    glEnd();

    edge_tile(2, 2, 3);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        GLfloat y = 8.5f + 14.0f * (GLfloat)i;
        color_index(i);
        glVertex2f(20.0f + (GLfloat)i, y);
        glVertex2f(20.0f + (GLfloat)i, y);
        glVertex2f(4.0f, y + 3.0f);
        glVertex2f(124.0f, y + 3.0f + 0.1f * (GLfloat)i);
    }
    glEnd();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
