/*
 * lit_light_world_coords.c - a light position given in world coordinates:
 * it is set after the viewing transform, so it stays fixed in the scene
 * (above and beside the objects) and the view moves around it (lecture
 * "Controlling a Light's Position": static lights are positioned after the
 * camera is specified).  Same scene as lit_light_eye_coords.c.  OpenGL 1.5 section 2.14.2
 * (POSITION transformed by the modelview current when it is specified).
 */
#include "common.h"

static void scene(void)
{
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.6f, 0.6f, 0.65f, 1.0f);
    draw_floor(96, 10.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.5f, 0.2f, 1.0f);
    draw_sphere_at(-1.5f, 0.8f, 0.0f, 0.8f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
    draw_sphere_at(1.2f, 0.6f, 1.2f, 0.6f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.8f, 0.4f, 1.0f);
    glPushMatrix();
    glTranslatef(1.0f, 0.8f, -1.5f);
    draw_torus(0.25f, 0.55f, 24, 48);
    glPopMatrix();
}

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
    common_perspective(45.0, 1.0, 1.0, 40.0);

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    glTranslatef(0.0f, -0.5f, -9.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, -3.0f, 4.0f, 2.0f, 1.0f); /* world coordinates */
    scene();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
