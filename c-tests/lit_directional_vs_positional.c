/*
 * lit_directional_vs_positional.c - directional (w = 0) versus positional
 * (w != 0) lights (lecture "Lights in OpenGL": w = 0 infinite light along
 * (x,y,z), w != 0 local light at (x/w, y/w, z/w)).  The same floor, sphere
 * row and cube in two viewports: left, light 0 at (1, 1.5, 1, 0): parallel
 * rays, the floor evenly lit; right, light 0 at (2, 3, 2, 2), that is the
 * point (1, 1.5, 1) close to the objects: the floor brightens under it and
 * each sphere is lit from a different side.  OpenGL 1.5 section 2.14.1.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int half, i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        common_perspective(50.0, 0.5, 1.0, 30.0);
        glTranslatef(0.0f, -1.0f, -7.0f);
        glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
        if (half == 0)
            light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.5f, 1.0f, 0.0f);
        else
            light4(GL_LIGHT0, GL_POSITION, 2.0f, 3.0f, 2.0f, 2.0f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.6f, 0.6f, 0.55f, 1.0f);
        draw_floor(96, 6.0f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
        for (i = 0; i < 3; i++)
            draw_sphere_at(0.0f, 0.35f, 2.0f - 1.4f * (GLfloat)i, 0.35f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.4f, 0.2f, 1.0f);
        glPushMatrix();
        glTranslatef(-1.2f, 0.4f, 0.0f);
        glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
        draw_cube(0.8f);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
