/*
 * clip_near_plane.c - geometry crossing the near plane (glFrustum with
 * near = 1).  A floor grid that runs from behind the eye to far away; a
 * lit sphere whose front is cut off by the near plane, showing its inside
 * (green, two-sided lighting); a large smooth-coloured quad that slants
 * through the near plane; and a cube partly in front of the near plane.
 * Clipping is done in homogeneous clip space before the perspective
 * divide, so the cut edges are straight and colours stay perspective
 * correct.  OpenGL 1.5 section 2.12 (clipping).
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
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.6f, 0.6f, 0.7f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, -1.0f, -8.0f);
    draw_floor(64, 20.0f); /* spans z = +2 .. -18 in eye space */
    glPopMatrix();

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.5f, 0.2f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.25f, 0.2f, -1.3f);
    draw_sphere(0.5f, 48, 24);
    glPopMatrix();

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
    glPushMatrix();
    glTranslatef(0.7f, -0.6f, -1.4f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    draw_cube(0.8f);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3f(-3.0f, 0.4f, 0.5f);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex3f(-0.6f, 0.4f, -6.0f);
    glColor3f(0.2f, 1.0f, 1.0f);
    glVertex3f(-0.6f, 2.5f, -6.0f);
    glColor3f(1.0f, 0.2f, 1.0f);
    glVertex3f(-3.0f, 2.5f, 0.5f);
    glEnd();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
