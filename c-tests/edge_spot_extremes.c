/*
 * edge_spot_extremes.c - spotlight parameters at their limits (issue 7), a
 * spotlight above a tessellated plane, one case per tile (4 x 2, top row
 * first): cutoff 0 (nothing, even on the axis); cutoff 90 (the half space);
 * cutoff 90 with the light level with the plane (every vertex exactly on the
 * cone: nothing); cutoff 180 with a sideways direction and exponent 128 (not
 * a spotlight); exponent 128 with cutoff 90; a zero spot direction with
 * cutoff 45, with cutoff 90 and with cutoff 180 (unused there).
 */
#include "edge_common.h"

int main(int argc, char **argv)
{
    static const GLfloat cutoff[8] = { 0.0f, 90.0f, 90.0f, 180.0f, 90.0f, 45.0f, 90.0f, 180.0f };
    static const GLfloat exponent[8] = { 0.0f, 0.0f, 0.0f, 128.0f, 128.0f, 0.0f, 0.0f, 0.0f };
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
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    for (t = 0; t < 8; t++) {
        edge_tile(4, 2, t);
        common_ortho(-1.0, 1.0, -2.0, 2.0, -10.0, 10.0);
        glScalef(1.0f, 2.0f, 1.0f);
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, t == 2 ? 0.0f : 0.7f, 1.0f);
        if (t == 3)
            light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
        else if (t >= 5)
            light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, 0.0f, 0.0f);
        else
            light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff[t]);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent[t]);
        edge_grid(16, 0.0f);
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
