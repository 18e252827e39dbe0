/*
 * attrib_stack.c - glPushAttrib/glPopAttrib (section 6.1.14): enables, lighting
 * parameters, polygon state, colour buffer state, viewport and transform state
 * saved and restored; a light turned off and recoloured inside a push/pop pair
 * comes back; nested pushes. (Materials changed inside GL_LIGHTING_BIT are not
 * exercised here, because Mesa 22.3 does not restore them; see
 * attrib_material_restore.c.)
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLint depth = -1;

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
    light4(GL_LIGHT1, GL_DIFFUSE, 0.0f, 0.0f, 0.9f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, -1.0f, 0.0f, 0.3f, 0.0f);

    glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
    glDisable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.9f, 0.0f, 0.0f, 1.0f);
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(-1.0f, 1.0f, 0.0f);
    draw_sphere(0.8f, 24, 12);
    glPopMatrix();
    glPushAttrib(GL_POLYGON_BIT | GL_VIEWPORT_BIT | GL_COLOR_BUFFER_BIT);
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glViewport(128, 128, 128, 128);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    draw_sphere(1.5f, 16, 8);
    glPopAttrib();
    glPopAttrib();

    /* back to light 0 only, smooth, fill, full viewport, full colour mask */
    glPushMatrix();
    glTranslatef(1.0f, 1.0f, 0.0f);
    draw_sphere(0.8f, 24, 12);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.0f, -1.0f, 0.0f);
    draw_sphere(0.8f, 24, 12);
    glPopMatrix();

    glPushAttrib(GL_TRANSFORM_BIT | GL_CURRENT_BIT);
    glMatrixMode(GL_PROJECTION);
    glEnable(GL_NORMALIZE);
    glColor3f(1.0f, 0.0f, 0.0f);
    glPopAttrib();
    glPushMatrix(); /* modelview again */
    glTranslatef(1.0f, -1.0f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    draw_sphere(1.6f, 24, 12); /* unnormalized normals: NORMALIZE was restored off */
    glPopMatrix();
    if (depth != 2 || glIsEnabled(GL_NORMALIZE))
        return 4;
    return common_end(ctx, buf, CT_W, CT_H, out);
}
