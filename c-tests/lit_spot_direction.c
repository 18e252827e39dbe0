/*
 * lit_spot_direction.c - GL_SPOT_DIRECTION and the cone extremes, in a
 * perspective scene of a floor and three spheres:
 *   light 0: spot straight down the -y axis (the lecture's example),
 *            cutoff 20, exponent 10;
 *   light 1: spot whose direction (0,0,-1) is given under a rotation of -50
 *            degrees about y, so the modelview's upper 3x3 turns it;
 *   light 2: cutoff 90 (a half-space light) pointing along +x;
 *   light 3: cutoff 180 set explicitly (an ordinary point light), dim.
 * OpenGL 1.5 sections 2.14.1 and 2.14.2 (SPOT_DIRECTION transformed by the
 * upper leftmost 3x3 of the modelview when specified).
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
    common_perspective(50.0, 1.0, 1.0, 40.0);
    glTranslatef(0.0f, -1.0f, -9.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.08f, 0.08f, 0.08f, 1.0f);

    light4(GL_LIGHT0, GL_POSITION, 0.0f, 3.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 0.8f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, -1.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 20.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.0f);
    glEnable(GL_LIGHT0);

    glPushMatrix();
    glTranslatef(-3.0f, 1.5f, 3.0f);
    glRotatef(-50.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT1, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT1, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glPopMatrix();
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.5f, 1.0f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.2f, 0.5f, 1.0f, 1.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 15.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 2.0f);
    glEnable(GL_LIGHT1);

    light4(GL_LIGHT2, GL_POSITION, 0.5f, 0.6f, 0.0f, 1.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.8f, 0.2f, 0.2f, 1.0f);
    light4(GL_LIGHT2, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 90.0f);
    glEnable(GL_LIGHT2);

    light4(GL_LIGHT3, GL_POSITION, -4.0f, 4.0f, -4.0f, 1.0f);
    light4(GL_LIGHT3, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 180.0f);
    glEnable(GL_LIGHT3);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    draw_floor(128, 12.0f);
    draw_sphere_at(0.0f, 0.6f, -1.5f, 0.6f);
    draw_sphere_at(-2.2f, 0.6f, 0.0f, 0.6f);
    draw_sphere_at(2.4f, 0.6f, 0.5f, 0.6f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
