/*
 * attrib_material_restore.c - a material changed between glPushAttrib(GL_LIGHTING_BIT)
 * and glPopAttrib is restored by the pop (OpenGL 1.5 section 6.1.14, table 6.11:
 * material properties belong to the lighting group). The right sphere must be grey
 * (the material before the push), like the left one.
 */
// TOLERANCE mean=30 over2=40 coverage=0.05 : Mesa 22.3 does not restore materials on glPopAttrib(GL_LIGHTING_BIT) and draws the right sphere red; gl_lite follows the spec. The spheres' coverage must still agree exactly.
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLfloat d[4];

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.7f, 1.0f, 0.0f);
    glPushMatrix();
    glTranslatef(-1.0f, 0.0f, 0.0f);
    draw_sphere(0.9f, 32, 16);
    glPopMatrix();
    glPushAttrib(GL_LIGHTING_BIT);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.1f, 0.1f, 1.0f);
    glPopAttrib();
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    glPushMatrix();
    glTranslatef(1.0f, 0.0f, 0.0f);
    draw_sphere(0.9f, 32, 16);
    glPopMatrix();
    (void)d;
    return common_end(ctx, buf, CT_W, CT_H, out);
}
