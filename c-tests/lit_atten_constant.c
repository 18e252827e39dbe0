/*
 * lit_atten_constant.c - GL_CONSTANT_ATTENUATION kc = 0.5, 1, 2, 3, 4 on
 * five spheres lit by the same positional light (set again before each
 * sphere).  The factor 1/kc is not clamped to 1 by OpenGL, so kc = 0.5
 * doubles the light (and saturates).
 *
 * Top row: light only.  Bottom row: the same with global ambient and
 * material emission added, which attenuation does not affect (lecture
 * "Attenuation"), while the light's own ambient is attenuated.
 * OpenGL 1.5 section 2.14.1 (att_i = 1 / (k0 + k1 d + k2 d^2)).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat kc[5] = { 0.5f, 1.0f, 2.0f, 3.0f, 4.0f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i, row;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-5.0, 5.0, -5.0, 5.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 1.0f, 4.0f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.15f, 0.15f, 0.15f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    for (row = 0; row < 2; row++) {
        if (row == 0) {
            model4(GL_LIGHT_MODEL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
            mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
        } else {
            model4(GL_LIGHT_MODEL_AMBIENT, 0.25f, 0.25f, 0.25f, 1.0f);
            mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.1f, 0.25f, 1.0f);
        }
        for (i = 0; i < 5; i++) {
            glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc[i]);
            glPushMatrix();
            glTranslatef(-4.0f + 2.0f * (GLfloat)i, row == 0 ? 1.5f : -1.5f, 0.0f);
            draw_sphere(0.9f, 48, 24);
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
