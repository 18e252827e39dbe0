/*
 * edge_shininess.c - the extremes of GL_SHININESS (issue 7).  Top row: a
 * directional light along +x and a normal at 45 degrees between +x and -z,
 * so N.L = 0.707 and N.H = 0 exactly: shininess 0 gives 0^0 = 1, the full
 * specular colour (left), shininess 128 gives none (right).  Bottom row:
 * spheres with shininess 0 (left: specular over the whole lit half) and 128
 * with a local viewer (right: a pin-point highlight).
 */
#include "edge_common.h"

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
    glEnable(GL_DEPTH_TEST);
    edge_lighting();
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        glMaterialf(GL_FRONT, GL_SHININESS, (t % 2) ? 128.0f : 0.0f);
        if (t < 2) {
            light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.0f, 0.0f, 0.0f);
            glNormal3f(0.70710677f, 0.0f, -0.70710677f);
            glBegin(GL_QUADS);
            glVertex3f(-0.9f, -0.9f, 0.0f);
            glVertex3f(0.9f, -0.9f, 0.0f);
            glVertex3f(0.9f, 0.9f, 0.0f);
            glVertex3f(-0.9f, 0.9f, 0.0f);
            glEnd();
        } else {
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, t == 3);
            light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 2.0f, 0.0f);
            mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
            draw_sphere(0.85f, 64, 32);
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
