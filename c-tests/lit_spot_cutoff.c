/*
 * lit_spot_cutoff.c - GL_SPOT_CUTOFF: four spotlights (lights 0-3) at
 * height 2 above the four quadrants of a finely tessellated plane, all
 * pointing straight down (GL_SPOT_DIRECTION (0,0,-1)), exponent 0, with
 * cutoffs 8, 15, 25 and 35 degrees, giving lit discs of radius 2 tan(c).
 * Outside the cone a light contributes nothing (not even its ambient).
 * Lecture "Spotlights"; OpenGL 1.5 section 2.14.1 (spot_i).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat cutoff[4] = { 8.0f, 15.0f, 25.0f, 35.0f };
    static const GLfloat pos[4][2] = { { -2.0f, 2.0f }, { 2.0f, 2.0f }, { -2.0f, -2.0f }, { 2.0f, -2.0f } };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_ortho(-4.0, 4.0, -4.0, 4.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.15f, 0.15f, 0.15f, 1.0f);
    for (i = 0; i < 4; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        light4(l, GL_POSITION, pos[i][0], pos[i][1], 2.0f, 1.0f);
        light4(l, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
        light4(l, GL_DIFFUSE, 1.0f, 1.0f, 0.9f, 1.0f);
        light4(l, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
        light4(l, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
        glLightf(l, GL_SPOT_CUTOFF, cutoff[i]);
        glLightf(l, GL_SPOT_EXPONENT, 0.0f);
        glEnable(l);
    }
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.7f, 0.5f, 1.0f);
    draw_grid(128, 8.0f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
