/*
 * edge_directional_zero.c - a directional light of zero direction, position
 * (0, 0, 0, 0) (issue 7).  VP normalizes to zero: no diffuse and no specular
 * term, the ambient term only; as a spotlight it lights nothing.  Tiles:
 * sphere (top left); local viewer and shininess 0 (top right); spot cutoff 45
 * (bottom left); two-sided, separate specular, beside a normal second light
 * (bottom right).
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
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 0.0f);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, t == 1);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, t == 1 ? 0.0f : 20.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, t == 2 ? 45.0f : 180.0f);
        if (t == 3) {
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
            glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
            glEnable(GL_LIGHT1);
            light4(GL_LIGHT1, GL_POSITION, 1.0f, 1.0f, 1.0f, 0.0f);
            light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
            light4(GL_LIGHT1, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
            draw_sphere_band(0.85f, 32, 12, -60.0f, 60.0f);
        } else {
            draw_sphere(0.85f, 32, 16);
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
