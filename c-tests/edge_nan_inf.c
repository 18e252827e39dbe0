/*
 * edge_nan_inf.c - NaN and infinity in vertex data (issue 7).  A primitive
 * with a NaN or infinite vertex coordinate is dropped; everything else in the
 * same glBegin/glEnd is drawn as usual.  Tiles (3 x 2, top row first): NaN x
 * in a GL_TRIANGLES batch; +inf and -inf; NaN in the middle of a triangle
 * strip (the three triangles using it vanish); NaN z and NaN w, with lines and
 * points; a NaN colour component (stored as 0); NaN and infinite normals
 * under lighting (N.L is not > 0: ambient only).
 */
#include "edge_common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLfloat nan = (GLfloat)NAN, inf = (GLfloat)INFINITY;
    int t, i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (t = 0; t < 6; t++) {
        edge_tile(3, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        glDisable(GL_LIGHTING);
        glColor3f(1.0f, 0.9f, 0.1f);
        switch (t) {
        case 0:
        case 1:
            glBegin(GL_TRIANGLES);
            glVertex3f(t == 0 ? nan : inf, 0.2f, 0.0f);
            glVertex3f(1.0f, 0.0f, 0.0f);
            glVertex3f(0.0f, 1.0f, 0.0f);
            glVertex3f(-1.0f, -1.0f, 0.0f);
            glVertex3f(0.0f, -1.0f, 0.0f);
            glVertex3f(-1.0f, 0.0f, 0.0f);
            glVertex3f(0.2f, -0.9f, 0.0f);
            glVertex3f(0.9f, t == 0 ? -0.9f : -inf, 0.0f);
            glVertex3f(0.9f, -0.2f, 0.0f);
            glEnd();
            break;
        case 2:
            glBegin(GL_TRIANGLE_STRIP);
            for (i = 0; i < 8; i++) {
                color_index(i);
                glVertex3f(i == 3 ? nan : -1.0f + 0.25f * (GLfloat)i, (i % 2) ? 0.5f : -0.5f, 0.0f);
            }
            glEnd();
            break;
        case 3:
            glBegin(GL_TRIANGLES);
            glVertex3f(0.5f, 0.2f, nan);
            glVertex3f(1.0f, 0.0f, 0.0f);
            glVertex3f(0.0f, 1.0f, 0.0f);
            glVertex4f(-0.5f, -0.5f, 0.0f, nan);
            glVertex3f(-1.0f, 0.0f, 0.0f);
            glVertex3f(0.0f, -1.0f, 0.0f);
            glVertex3f(0.1f, -0.1f, 0.0f);
            glVertex3f(0.9f, -0.1f, 0.0f);
            glVertex3f(0.1f, -0.9f, 0.0f);
            glEnd();
            glBegin(GL_LINES);
            glVertex3f(nan, 0.0f, 0.0f);
            glVertex3f(-0.9f, 0.9f, 0.0f);
            glVertex3f(-0.9f, 0.8f, 0.0f);
            glVertex3f(-0.1f, 0.8f, 0.0f);
            glEnd();
            glPointSize(4.0f);
            glBegin(GL_POINTS);
            glVertex3f(inf, 0.5f, 0.0f);
            glVertex3f(-0.5f, 0.5f, 0.0f);
            glEnd();
            glPointSize(1.0f);
            break;
        case 4:
            glBegin(GL_QUADS);
            glColor3f(nan, 0.5f, 1.0f);
            glVertex2f(-0.9f, -0.9f);
            glVertex2f(0.9f, -0.9f);
            glColor3f(1.0f, nan, 0.2f);
            glVertex2f(0.9f, 0.9f);
            glVertex2f(-0.9f, 0.9f);
            glEnd();
            break;
        default:
            edge_lighting();
            light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.3f, 1.0f, 0.0f);
            glBegin(GL_QUADS);
            glNormal3f(nan, 0.0f, 1.0f);
            glVertex2f(-0.9f, -0.9f);
            glNormal3f(0.0f, 0.0f, 1.0f);
            glVertex2f(0.9f, -0.9f);
            glNormal3f(inf, 0.0f, 1.0f);
            glVertex2f(0.9f, 0.9f);
            glNormal3f(0.0f, nan, nan);
            glVertex2f(-0.9f, 0.9f);
            glEnd();
            break;
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
