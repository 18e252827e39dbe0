/*
 * edge_clip_w.c - vertices where the homogeneous clipper works hardest
 * (issue 7), one case per tile (3 x 2, top row first): a vertex with
 * w = 1e-30, a point at infinity that stretches the triangle into a strip;
 * the same with w = -1e-30; a vertex (0, 0, 0, 0) in a triangle, a line and
 * a point (nothing drawn) beside a normal triangle; a quad from two units in
 * front of the eye to two behind it under a perspective projection; a vertex
 * at x = 1e30; a triangle with all w < 0 (outside the view volume) beside its
 * w > 0 twin.  (Colours interpolated towards a vertex with w near 0 are in
 * c-tests/pending/edge_clip_w_colour.c: gl_lite is not yet accurate there.)
 */
#include "edge_common.h"

static void v4(GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    glVertex4f(x, y, z, w);
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int t;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (t = 0; t < 6; t++) {
        edge_tile(3, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        color_index(t);
        glShadeModel(t < 2 ? GL_FLAT : GL_SMOOTH);
        glBegin(GL_TRIANGLES);
        switch (t) {
        case 0:
        case 1:
            v4(0.1f, 0.1f, 0.0f, t == 0 ? 1e-30f : -1e-30f);
            v4(1.0f, 0.0f, 0.0f, 1.0f);
            v4(0.0f, 1.0f, 0.0f, 1.0f);
            break;
        case 2:
            v4(0.0f, 0.0f, 0.0f, 0.0f);
            v4(1.0f, 0.0f, 0.0f, 1.0f);
            v4(0.0f, 1.0f, 0.0f, 1.0f);
            v4(-0.9f, -0.9f, 0.0f, 1.0f);
            v4(-0.1f, -0.9f, 0.0f, 1.0f);
            v4(-0.9f, -0.1f, 0.0f, 1.0f);
            break;
        case 4:
            glColor3f(1.0f, 0.9f, 0.1f);
            glVertex3f(1e30f, 0.0f, 0.0f);
            glColor3f(0.1f, 0.5f, 1.0f);
            glVertex3f(1.0f, 0.5f, 0.0f);
            glColor3f(1.0f, 0.2f, 0.5f);
            glVertex3f(0.0f, 1.0f, 0.0f);
            break;
        case 5:
            v4(0.2f, 0.2f, 0.0f, 1.0f);
            v4(1.0f, 0.0f, 0.0f, 1.0f);
            v4(0.0f, 1.0f, 0.0f, 1.0f);
            v4(-0.2f, -0.2f, 0.0f, -1.0f);
            v4(-1.0f, 0.0f, 0.0f, -1.0f);
            v4(0.0f, -1.0f, 0.0f, -1.0f);
            break;
        default:
            break;
        }
        glEnd();
        if (t == 2) {
            glBegin(GL_LINES);
            v4(0.0f, 0.0f, 0.0f, 0.0f);
            v4(0.9f, -0.5f, 0.0f, 1.0f);
            glEnd();
            glPointSize(5.0f);
            glBegin(GL_POINTS);
            v4(0.0f, 0.0f, 0.0f, 0.0f);
            v4(0.5f, -0.5f, 0.0f, 1.0f);
            glEnd();
            glPointSize(1.0f);
        }
        if (t == 3) {
            common_perspective(90.0, 1.5, 0.5, 10.0);
            glBegin(GL_QUADS);
            glColor3f(1.0f, 0.9f, 0.1f);
            glVertex3f(-0.4f, -0.6f, -2.0f);
            glVertex3f(0.4f, -0.6f, -2.0f);
            glColor3f(0.1f, 0.5f, 1.0f);
            glVertex3f(0.4f, -0.6f, 2.0f);
            glVertex3f(-0.4f, -0.6f, 2.0f);
            glEnd();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
