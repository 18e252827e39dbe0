/*
 * edge_grazing_light.c - grazing light (issue 7): a floor lit by a
 * directional light almost in its plane (N.L = 1e-4) and a sphere, the light
 * turned by 0, 1e-6, -1e-6 and 2e-6 degrees about an oblique axis in the four
 * tiles.  The four images must not flicker: at most one level apart, and each
 * as Mesa renders it.
 */
#include "edge_common.h"

int main(int argc, char **argv)
{
    static const GLfloat angle[4] = { 0.0f, 1e-6f, -1e-6f, 2e-6f };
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
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        glPushMatrix();
        glRotatef(angle[t], 0.3f, 1.0f, 0.2f);
        light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.25f, 1e-4f, 0.0f);
        glPopMatrix();
        edge_grid(24, -0.9f);
        draw_sphere(0.7f, 40, 20);
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
