/*
 * lit_light_ambient.c - a light's own GL_AMBIENT term, which (unlike the
 * global ambient) is scaled by the light's attenuation and spot factors:
 *   light 0: ambient red only (no diffuse, no specular), positional, with
 *            linear attenuation 0.5 - the red ambient fades with distance;
 *   light 1: ambient blue plus a dim diffuse, a spotlight with cutoff 25 -
 *            its ambient exists only inside the cone.
 * Global ambient 0, so everything outside both is black.  A floor and three
 * spheres in perspective.  OpenGL 1.5 section 2.14.1 (att_i spot_i a_cm a_cli).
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
    glTranslatef(0.0f, -1.0f, -8.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -2.5f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 1.0f, 0.15f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
    glEnable(GL_LIGHT0);

    light4(GL_LIGHT1, GL_POSITION, 1.5f, 3.5f, 0.0f, 1.0f);
    light4(GL_LIGHT1, GL_AMBIENT, 0.1f, 0.3f, 0.9f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_SPOT_DIRECTION, 0.0f, -1.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 25.0f);
    glEnable(GL_LIGHT1);

    mat4(GL_FRONT, GL_AMBIENT, 0.9f, 0.9f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    draw_floor(128, 12.0f);
    draw_sphere_at(-1.5f, 0.6f, 0.5f, 0.6f);
    draw_sphere_at(1.5f, 0.6f, 0.0f, 0.6f);
    draw_sphere_at(0.0f, 0.6f, -2.5f, 0.6f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
