/*
 * edge_atten_zero.c - degenerate attenuation constants (issue 7).
 * Top left: all three constants zero (1/0), every lit term saturates.  Top
 * right: constant 0, linear 1 (1/d) with the light close.  Bottom left:
 * quadratic only (1/d^2) with the light at distance 3.  Bottom right:
 * quadratic 1e-30 only, a finite factor of ~1e30 on a material with a zero
 * red diffuse, whose red therefore stays at its emission + ambient value.
 * (With all constants zero and a zero colour term Mesa computes 0 * inf = NaN
 * and stores white; gl_lite keeps such a term black.  That case is left out
 * here and documented in tests/stability.rs.)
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
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, t == 1 ? 1.0f : 0.0f);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, t == 2 ? 1.0f : (t == 3 ? 1e-30f : 0.0f));
        if (t == 0) {
            /* Every channel of every term non-zero and N.L, N.H > 0 everywhere. */
            light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 5.0f, 1.0f);
            light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.1f, 0.05f, 1.0f);
            edge_grid(8, 0.0f);
        } else if (t == 3) {
            light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.5f, 3.0f, 1.0f);
            light4(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
            mat4(GL_FRONT, GL_DIFFUSE, 0.0f, 0.4f, 0.2f, 1.0f);
            mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
            draw_sphere(0.8f, 32, 16);
        } else {
            light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.6f, t == 1 ? 1.2f : 3.0f, 1.0f);
            light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.1f, 0.0f, 1.0f);
            draw_sphere(0.8f, 32, 16);
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
