/*
 * lit_light_specular.c - a light's GL_DIFFUSE and GL_SPECULAR colours set
 * independently: light 0 from the upper left has a warm yellow diffuse and
 * a cyan specular, light 1 from the right a dim blue diffuse and a red
 * specular, light 2 from below a specular colour only (no diffuse): its
 * highlight appears with no diffuse shading around it.  White-specular
 * material on three spheres and a torus.  OpenGL 1.5 section 2.14.1
 * (d_cm d_cli and s_cm s_cli).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -2.0f, 2.0f, 3.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.7f, 0.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.2f, 0.9f, 1.0f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, 3.0f, 0.5f, 2.0f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.15f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 1.0f, 0.2f, 0.2f, 1.0f);
    light4(GL_LIGHT2, GL_POSITION, 0.0f, -3.0f, 2.0f, 0.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 0.3f, 1.0f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glTranslatef(-1.6f, 1.4f, 0.0f);
    draw_sphere(1.0f, 64, 32);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.6f, 1.4f, 0.0f);
    draw_sphere(1.0f, 64, 32);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.6f, -1.5f, 0.0f);
    draw_sphere(1.0f, 64, 32);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.5f, -1.5f, 0.0f);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    draw_torus(0.35f, 0.8f, 32, 64);
    glPopMatrix();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
