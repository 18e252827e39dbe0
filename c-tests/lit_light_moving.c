/*
 * lit_light_moving.c - a light moving with the modelview (lecture
 * "Controlling a Light's Position": a series of transformations on the
 * light position changes it dynamically).  Four frames of an orbit in four
 * viewports: the light is placed by glRotatef(angle about y) then
 * glTranslatef(0, 1.2, 2.5) after the viewing transform, angle = 0, 90,
 * 180, 270; a small emissive sphere marks it.  The objects (a standing
 * torus, a sphere and a floor) do not move.  OpenGL 1.5 section 2.14.2.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int f;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.95f, 0.8f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.15f);
    glEnable(GL_LIGHT0);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    for (f = 0; f < 4; f++) {
        glViewport((f % 2) * 128, (f < 2) ? 128 : 0, 128, 128);
        common_perspective(45.0, 1.0, 1.0, 30.0);
        glTranslatef(0.0f, -0.6f, -7.0f);
        glRotatef(25.0f, 1.0f, 0.0f, 0.0f);

        glPushMatrix();
        glRotatef(90.0f * (GLfloat)f, 0.0f, 1.0f, 0.0f);
        glTranslatef(0.0f, 1.2f, 2.5f);
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
        mat4(GL_FRONT, GL_EMISSION, 1.0f, 1.0f, 0.6f, 1.0f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
        mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
        draw_sphere(0.12f, 16, 8);
        mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
        glPopMatrix();

        mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
        draw_floor(48, 8.0f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.3f, 0.3f, 1.0f);
        glPushMatrix();
        glTranslatef(-0.6f, 0.9f, 0.0f);
        draw_torus(0.25f, 0.6f, 20, 40);
        glPopMatrix();
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
        draw_sphere_at(1.1f, 0.5f, 0.3f, 0.5f);
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
