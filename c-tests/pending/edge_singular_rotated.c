/*
 * edge_singular_rotated.c - a singular modelview built with a rotation
 * (issue 7): R * scale(1, 1, 0) * R^-1, R = 30 degrees about (1, 1, 0).  In
 * exact arithmetic it has no inverse, so normals go through the identity, as
 * Mesa does; in f32 its determinant rounds to about 1e-8.  Top row without,
 * bottom row with GL_NORMALIZE; left a lit quad, right a sphere.
 * PENDING: gl_lite inverts the rounded matrix and flips the normals (see
 * tests/stability.rs, rotated_flattening_modelview_uses_an_identity_normal_matrix);
 * move this file up to c-tests/ once src/core/matrix.rs treats such a matrix as
 * singular.  Run it with GL_LITE_CONFORMANCE_DIR=c-tests/pending.
 */
#include "../edge_common.h"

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
    edge_lighting();
    glEnable(GL_CULL_FACE);
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.2f, 1.0f, 0.0f);
        if (t >= 2)
            glEnable(GL_NORMALIZE);
        glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
        glScalef(1.0f, 1.0f, 0.0f);
        glRotatef(-30.0f, 1.0f, 1.0f, 0.0f);
        if (t % 2 == 0) {
            glNormal3f(0.6f, 0.2f, 0.3f);
            glBegin(GL_QUADS);
            glVertex3f(-0.8f, -0.8f, 0.0f);
            glVertex3f(0.8f, -0.8f, 0.0f);
            glVertex3f(0.8f, 0.8f, 0.0f);
            glVertex3f(-0.8f, 0.8f, 0.0f);
            glEnd();
        } else {
            draw_sphere(0.8f, 32, 16);
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
