/*
 * lit_diffuse_sweep.c - the diffuse reflection coefficient kd swept over
 * 0.0, 0.2, 0.4, 0.6, 0.8, 1.0 (lecture "Diffuse Reflection":
 * D = Ip kd max(N.L, 0)), six spheres in two rows of three.
 *
 * One white directional light from the upper right, no specular, and a
 * small global ambient so that the kd = 0 sphere still shows as a dim disc.
 * The unlit side of every sphere shows the max(N.L, 0) clamp.
 * OpenGL 1.5 section 2.14.1 (d_cm * d_cli * max(n.VP, 0)).
 */
#include "common.h"

int main(int argc, char **argv)
{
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
    glEnable(GL_DEPTH_TEST);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.12f, 0.12f, 0.12f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);

    for (i = 0; i < 6; i++) {
        GLfloat kd = 0.2f * (GLfloat)i;
        mat4(GL_FRONT, GL_DIFFUSE, kd * 0.4f, kd * 0.7f, kd * 1.0f, 1.0f);
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)(i % 3), i < 3 ? 1.1f : -1.1f, 0.0f);
        draw_sphere(0.9f, 48, 24);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
