/*
 * edge_nan_inf.c - NaN and infinity in vertex data (issue 7).  A primitive
 * with a NaN or infinite vertex coordinate is dropped; everything else in the
 * same glBegin/glEnd is drawn as usual.  Tiles (3 x 2, top row first): NaN x
 * in a GL_TRIANGLES batch; +inf and -inf; NaN in the middle of a triangle
 * strip (the three triangles using it vanish); NaN z and NaN w, with lines and
 * points; NaN and infinity in quads and a quad strip; a lit triangle strip
 * with one NaN vertex.  (NaN colours and normals are in tests/stability.rs
 * only: Mesa turns a NaN colour into 0 or 1 depending on where it is set,
 * and a NaN normal into ambient-only or white depending on the component.)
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
            glVertex2f(-0.9f, 0.1f);
            glVertex2f(-0.1f, 0.1f);
            glVertex2f(-0.1f, nan);
            glVertex2f(-0.9f, 0.9f);
            glVertex2f(0.1f, 0.1f);
            glVertex2f(0.9f, 0.1f);
            glVertex2f(0.9f, 0.9f);
            glVertex2f(0.1f, 0.9f);
            glEnd();
            glBegin(GL_QUAD_STRIP);
            for (i = 0; i < 8; i++) {
                color_index(i);
                glVertex2f(-0.9f + 0.25f * (GLfloat)(i / 2), (i % 2) ? -0.1f : -0.8f);
                if (i == 4)
                    glVertex2f(inf, -0.5f);
            }
            glEnd();
            break;
        default:
            /* A lit sphere band whose one vertex is NaN: only its triangles go. */
            edge_lighting();
            light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.3f, 1.0f, 1.0f);
            glBegin(GL_TRIANGLE_STRIP);
            for (i = 0; i <= 24; i++) {
                double a = CT_PI * (double)i / 24.0;
                glNormal3f((GLfloat)cos(a), 0.0f, (GLfloat)sin(a));
                glVertex3f((GLfloat)(0.9 * cos(a)), -0.5f, (GLfloat)(0.9 * sin(a)));
                glVertex3f((GLfloat)(0.9 * cos(a)), i == 12 ? nan : 0.5f, (GLfloat)(0.9 * sin(a)));
            }
            glEnd();
            break;
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
