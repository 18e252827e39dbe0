/*
 * lit_colored_lights.c - coloured lights on white surfaces (lecture
 * "Colored Lights and Surfaces": each of R, G, B is lit separately).
 * Three positional lights, red from the left, green from above and blue
 * from the right, each with a matching specular colour, light a white
 * sphere, a white torus and a white floor; where two lights overlap the
 * colours add (yellow, cyan, magenta), and the sum clamps per channel.
 * OpenGL 1.5 section 2.14.1.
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
    glTranslatef(0.0f, -0.6f, -7.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.05f, 0.05f, 0.05f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -3.0f, 1.5f, 1.5f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, 0.0f, 4.0f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.8f, 0.1f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.3f, 1.0f, 0.3f, 1.0f);
    light4(GL_LIGHT2, GL_POSITION, 3.0f, 1.5f, 1.5f, 1.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.1f, 0.2f, 1.0f, 1.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 0.3f, 0.3f, 1.0f, 1.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    draw_floor(80, 10.0f);
    glPushMatrix();
    glTranslatef(-0.9f, 0.9f, 0.0f);
    draw_sphere(0.9f, 64, 32);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.3f, 0.75f, 0.3f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    draw_torus(0.25f, 0.55f, 24, 48);
    glPopMatrix();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
