/*
 * lit_light_defaults.c - the spec's default light, material and light
 * model state.  Lights 0-3 are enabled and nothing about them is set except
 * the positions of lights 1-3: light 0 keeps its default white diffuse and
 * specular and its default position (0,0,1,0), lights 1-3 have black
 * diffuse and specular by default and add nothing.  The material is the
 * default one (ambient 0.2, diffuse 0.8, specular 0, shininess 0) and the
 * global ambient the default 0.2.  A sphere, a torus and a cube.
 * OpenGL 1.5 section 2.14.1, table 2.10 (lecture "Lights in OpenGL").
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
    common_perspective(40.0, 1.0, 1.0, 30.0);
    glTranslatef(0.0f, 0.0f, -8.0f);

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT1, GL_POSITION, -1.0f, 0.0f, 0.5f, 0.0f);
    light4(GL_LIGHT2, GL_POSITION, 2.0f, 2.0f, 2.0f, 1.0f);
    light4(GL_LIGHT3, GL_POSITION, 0.0f, -1.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glEnable(GL_LIGHT3);

    draw_sphere_at(-1.3f, 0.9f, 0.0f, 0.9f);
    glPushMatrix();
    glTranslatef(1.3f, 0.9f, 0.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    draw_torus(0.3f, 0.6f, 24, 48);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, -1.3f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    draw_cube(1.3f);
    glPopMatrix();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
