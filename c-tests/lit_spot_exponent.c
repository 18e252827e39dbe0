/*
 * lit_spot_exponent.c - GL_SPOT_EXPONENT: four spotlights (lights 0-3)
 * above the quadrants of a finely tessellated plane, pointing down, cutoff
 * 40 degrees, with exponents 0, 4, 16 and 64: the larger the exponent the
 * more the light is concentrated at the cone's centre, (cos angle)^e.
 * Lecture "Spotlights" (spotlight focus); OpenGL 1.5 section 2.14.1.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat expo[4] = { 0.0f, 4.0f, 16.0f, 64.0f };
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
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    for (i = 0; i < 4; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        GLfloat dir[3];
        dir[0] = 0.0f;
        dir[1] = 0.0f;
        dir[2] = -1.0f;
        light4(l, GL_POSITION, pos[i][0], pos[i][1], 2.0f, 1.0f);
        light4(l, GL_DIFFUSE, 0.6f, 0.9f, 1.0f, 1.0f);
        light4(l, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
        glLightfv(l, GL_SPOT_DIRECTION, dir);
        glLightf(l, GL_SPOT_CUTOFF, 40.0f);
        glLightfv(l, GL_SPOT_EXPONENT, &expo[i]);
        glEnable(l);
    }
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    draw_grid(128, 8.0f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
