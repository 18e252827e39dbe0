/*
 * raster_front_face.c - glFrontFace(GL_CCW) versus glFrontFace(GL_CW).
 * The same scene in both halves: a lit sphere and a cut-open sphere (both
 * counter-clockwise from outside) and three unlit triangles, two wound
 * counter-clockwise and one clockwise on screen, with GL_CULL_FACE
 * (GL_BACK) and two-sided lighting (front orange, back green).
 * Left, GL_CCW: outsides drawn, the clockwise triangle culled.  Right,
 * GL_CW: the roles swap - only the far insides of the spheres (now "front"
 * faces, lit with the front material) and the clockwise triangle remain.
 * OpenGL 1.5 section 3.5.1.
 */
#include "common.h"

static void scene(void)
{
    glEnable(GL_LIGHTING);
    draw_sphere_at(0.0f, 1.25f, 0.0f, 0.6f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    draw_sphere_band(0.6f, 40, 20, -90.0f, 20.0f);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    /* counter-clockwise */
    color_index(0);
    glVertex3f(-0.9f, -0.8f, 0.0f);
    color_index(1);
    glVertex3f(-0.1f, -0.85f, 0.0f);
    color_index(2);
    glVertex3f(-0.5f, -0.2f, 0.0f);
    /* clockwise */
    color_index(3);
    glVertex3f(0.1f, -0.9f, 0.0f);
    color_index(4);
    glVertex3f(0.5f, -0.25f, 0.0f);
    color_index(5);
    glVertex3f(0.9f, -0.95f, 0.0f);
    /* counter-clockwise */
    color_index(6);
    glVertex3f(-0.8f, -1.9f, 0.0f);
    color_index(7);
    glVertex3f(0.85f, -1.6f, 0.0f);
    color_index(0);
    glVertex3f(-0.2f, -1.1f, 0.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int half;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 1.0f, 0.55f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.9f, 0.3f, 1.0f);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        common_ortho(-1.0, 1.0, -2.0, 2.0, -10.0, 10.0);
        glFrontFace(half == 0 ? GL_CCW : GL_CW);
        scene();
    }
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
