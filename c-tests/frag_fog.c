/*
 * frag_fog.c - fog (OpenGL 1.5 section 3.10) on lit spheres receding into the
 * distance: GL_LINEAR (left column), GL_EXP (middle) and GL_EXP2 (right), with a
 * coloured fog; the fog coordinate is the eye-space distance.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLfloat fogc[4] = { 0.6f, 0.6f, 0.7f, 1.0f };
    GLint modes[3] = { GL_LINEAR, GL_EXP, GL_EXP2 };
    int m, k;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_perspective(50.0, 1.0, 1.0, 40.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.4f, 0.2f, 1.0f);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fogc);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 16.0f);
    glFogf(GL_FOG_DENSITY, 0.12f);
    for (m = 0; m < 3; m++) {
        glFogi(GL_FOG_MODE, modes[m]);
        for (k = 0; k < 5; k++) {
            glPushMatrix();
            glTranslatef(-2.2f + 2.2f * m, 1.5f - 0.9f * k, -4.0f - 3.0f * k);
            draw_sphere(0.8f, 24, 12);
            glPopMatrix();
        }
    }
    glDisable(GL_FOG);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
