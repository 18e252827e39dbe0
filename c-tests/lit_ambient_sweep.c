/*
 * lit_ambient_sweep.c - the ambient reflection coefficient ka swept over
 * 0.0, 0.1, 0.3, 0.5, 0.7 (lecture "Ambient Light": A = Ia ka), five
 * spheres in a row.
 *
 * Top row: ambient only.  Light 0 has ambient (1,1,1) and no diffuse or
 * specular, the global ambient is 0, so each sphere is a flat disc of
 * colour ka * Od.  Bottom row: the same ambient plus a fixed diffuse term
 * from a directional light 1.  OpenGL 1.5 section 2.14.1 (a_cm * a_cli).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat ka[5] = { 0.0f, 0.1f, 0.3f, 0.5f, 0.7f };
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
    light4(GL_LIGHT0, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.6f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);

    for (row = 0; row < 2; row++) {
        if (row == 1)
            glEnable(GL_LIGHT1);
        for (i = 0; i < 5; i++) {
            mat4(GL_FRONT, GL_AMBIENT, ka[i] * 1.0f, ka[i] * 0.6f, ka[i] * 0.2f, 1.0f);
            glPushMatrix();
            glTranslatef(-4.0f + 2.0f * (GLfloat)i, row == 0 ? 1.5f : -1.5f, 0.0f);
            draw_sphere(0.9f, 48, 24);
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
