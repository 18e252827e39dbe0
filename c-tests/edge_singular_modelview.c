/*
 * edge_singular_modelview.c - singular modelview matrices and the normal
 * matrix (issue 7).  A modelview without an inverse transforms normals by the
 * identity (Mesa): a sphere flattened by scale(1, 1, 0) is lit exactly like
 * the round one (top left, culled so that only the front half shows);
 * scale(0, 0, 0) leaves nothing (top right); scale(1, 0, 1) with GL_NORMALIZE
 * flattens a torus (bottom left); scale(1, 1, 0) with GL_RESCALE_NORMAL
 * (bottom right).  (The same with a rotation around the scale, singular only
 * up to f32 rounding, is in c-tests/pending/edge_singular_rotated.c: gl_lite
 * treats it as singular and uses the identity; Mesa inverts the rounding noise
 * there, and its lit sphere comes out dark, so it is no reference.)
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
    edge_lighting();
    glEnable(GL_CULL_FACE);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.6f, 1.0f, 0.0f);
        glDisable(GL_NORMALIZE);
        glDisable(GL_RESCALE_NORMAL);
        if (t == 0) {
            glScalef(1.0f, 1.0f, 0.0f);
            draw_sphere(0.8f, 32, 16);
        } else if (t == 1) {
            glScalef(0.0f, 0.0f, 0.0f);
            draw_sphere(0.8f, 32, 16);
            draw_torus(0.2f, 0.6f, 16, 32);
        } else if (t == 2) {
            glEnable(GL_NORMALIZE);
            glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
            glScalef(1.0f, 0.0f, 1.0f);
            glDisable(GL_CULL_FACE);
            draw_torus(0.2f, 0.6f, 16, 32);
            glEnable(GL_CULL_FACE);
        } else {
            glEnable(GL_RESCALE_NORMAL);
            glScalef(1.0f, 1.0f, 0.0f);
            draw_sphere(0.8f, 32, 16);
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
