/*
 * edge_light_at_vertex.c - a positional light exactly at a vertex (issue 7).
 * There VP = 0: no diffuse or specular term, the light's ambient scaled by
 * attenuation (here 1); a spotlight there contributes nothing at all.
 * (With a linear attenuation term Mesa computes the distance 0 as 0 * inf =
 * NaN and stores white; gl_lite uses d = 0.  That case is in
 * tests/stability.rs only.)
 * Tiles: pyramid fan with the light at its apex, smooth (top left) and flat
 * (top right, the apex is every triangle's provoking vertex); local viewer,
 * shininess 0 (bottom left); a 45 degree spotlight at the apex (bottom right).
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
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
        glShadeModel(t == 1 ? GL_FLAT : GL_SMOOTH);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, t == 2);
        glMaterialf(GL_FRONT, GL_SHININESS, t == 2 ? 0.0f : 20.0f);
        if (t == 3) {
            light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
            glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
        }
        edge_apex_fan();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
