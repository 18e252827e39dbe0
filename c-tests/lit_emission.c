/*
 * lit_emission.c - GL_EMISSION (lecture "Types of Light": emissive light
 * originates within the object and does not affect other objects).  Top
 * row: no light enabled and global ambient 0, so each sphere shows only its
 * emission colour, flat: dim red, orange, yellow, teal, and (1.5,1.5,1.5)
 * which clamps to white.  Bottom row: the same emissions plus a diffuse
 * directional light; the emissive spheres do not light the floor plane
 * behind them.  OpenGL 1.5 section 2.14.1 (e_cm term).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat em[5][3] = {
        { 0.3f, 0.0f, 0.0f }, { 0.6f, 0.3f, 0.0f }, { 0.8f, 0.8f, 0.2f },
        { 0.0f, 0.4f, 0.4f }, { 1.5f, 1.5f, 1.5f } };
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
    model4(GL_LIGHT_MODEL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.5f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.5f, 0.5f, 0.8f, 1.0f);

    for (row = 0; row < 2; row++) {
        if (row == 1) {
            glEnable(GL_LIGHT0);
            mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
            glPushMatrix();
            glTranslatef(0.0f, -2.25f, -3.0f);
            draw_grid(32, 10.0f);
            glPopMatrix();
        }
        for (i = 0; i < 5; i++) {
            mat4(GL_FRONT, GL_EMISSION, em[i][0], em[i][1], em[i][2], 1.0f);
            glPushMatrix();
            glTranslatef(-4.0f + 2.0f * (GLfloat)i, row == 0 ? 2.5f : -2.0f, 0.0f);
            draw_sphere(0.9f, 48, 24);
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
