/*
 * lit_phong_scene.c - the whole lighting equation at once (lecture "Final
 * Light" and "Putting it All Together": I = sum of ambient + diffuse +
 * specular, clamped to 1).  The lecture's values: light ambient
 * (0.3,0.5,0.8), diffuse (0.25,0.25,0.25) and a second, white light;
 * medium global ambient; a torus, a sphere, a cube and a floor with
 * different materials, one with emission.  OpenGL 1.5 section 2.14.1.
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
    common_perspective(45.0, 1.0, 1.0, 30.0);
    glTranslatef(0.0f, -0.8f, -7.5f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.5f, 0.8f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.25f, 0.25f, 0.25f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -2.0f, 3.0f, 2.0f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, 2.0f, 4.0f, 3.0f, 0.0f);
    glEnable(GL_LIGHT1);

    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    draw_floor(64, 8.0f);

    mat4(GL_FRONT, GL_AMBIENT, 0.25f, 0.15f, 0.05f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.15f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 0.9f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    glPushMatrix();
    glTranslatef(-1.2f, 0.55f, 0.5f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    draw_torus(0.3f, 0.8f, 32, 64);
    glPopMatrix();

    mat4(GL_FRONT, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.3f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 90.0f);
    glPushMatrix();
    glTranslatef(1.2f, 0.8f, -0.3f);
    draw_sphere(0.8f, 64, 32);
    glPopMatrix();

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.7f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.1f, 0.2f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glPushMatrix();
    glTranslatef(0.3f, 0.4f, 1.8f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    draw_cube(0.8f);
    glPopMatrix();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
