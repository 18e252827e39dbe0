/*
 * lit_light_model_coords.c - a light position given in model coordinates:
 * each of four tori is placed and rotated differently under
 * glPushMatrix/glPopMatrix, and light 0's position (1.2, 1.2, 1.5) is set
 * inside that push/pop after the model transform, so the light turns with
 * each object and all four show the same lighting relative to themselves.
 * A second, world-fixed dim light (light 1) makes the rotations visible.
 * Lecture "Controlling a Light's Position" (push and pop matrices to
 * control a light's position); OpenGL 1.5 section 2.14.2.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat rot[4][4] = {
        { 0.0f, 1.0f, 0.0f, 0.0f }, { 60.0f, 1.0f, 0.0f, 0.0f },
        { 120.0f, 0.0f, 1.0f, 0.0f }, { 210.0f, 1.0f, 1.0f, 0.0f } };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_perspective(40.0, 1.0, 1.0, 40.0);
    glTranslatef(0.0f, 0.0f, -9.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.05f, 0.05f, 0.05f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.15f, 0.15f, 0.3f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(i % 2 ? 1.5f : -1.5f, i < 2 ? 1.4f : -1.4f, 0.0f);
        glRotatef(rot[i][0], rot[i][1], rot[i][2], rot[i][3]);
        light4(GL_LIGHT0, GL_POSITION, 1.2f, 1.2f, 1.5f, 1.0f); /* model coordinates */
        draw_torus(0.3f, 0.75f, 24, 48);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
