/*
 * depth_clear.c - glClearDepth.  The depth buffer is cleared to 0.5
 * instead of 1.0; with GL_LESS only fragments nearer than the middle of
 * the depth range survive.  A lit tilted floor running from near to far
 * and three spheres at increasing distance: the far part of the floor and
 * the far sphere are cut away where their depth passes 0.5.  Then
 * glClearDepth(1.0) is set (no clear) and glGetDoublev checks it.
 * OpenGL 1.5 section 4.2.3.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLdouble cd = 0.0;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -6.0, 6.0);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.7f, 0.4f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, -1.0f, 0.0f);
    draw_floor(64, 7.0f);
    glPopMatrix();
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.6f, 0.9f, 1.0f);
    draw_sphere_at(-1.7f, 0.0f, 2.0f, 0.9f);
    draw_sphere_at(0.0f, 0.0f, -0.5f, 0.9f);
    draw_sphere_at(1.7f, 0.0f, -2.0f, 0.9f);
    glClearDepth(1.0);
    glGetDoublev(GL_DEPTH_CLEAR_VALUE, &cd);
    if (cd != 1.0) {
        fprintf(stderr, "GL_DEPTH_CLEAR_VALUE = %g\n", cd);
        return 1;
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
