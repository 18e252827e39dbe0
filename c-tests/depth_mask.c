/*
 * depth_mask.c - glDepthMask.  Both halves draw a near lit red sphere,
 * then a far blue plane behind it.  Left: depth writes on, so the plane
 * stays behind the sphere.  Right: the sphere is drawn with
 * glDepthMask(GL_FALSE), leaves no depth, and the plane drawn afterwards
 * covers it.  Then, with the mask still GL_FALSE, glClear(GL_DEPTH_BUFFER_BIT)
 * must leave the depth buffer alone (the clear honours the mask), so a
 * green torus drawn at middle depth is hidden behind the left sphere where
 * it overlaps.  OpenGL 1.5 sections 4.2.2 and 4.2.3.
 */
#include "common.h"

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
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    glEnable(GL_LIGHT0);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        common_ortho(-1.5, 1.5, -3.0, 3.0, -10.0, 10.0);
        glDepthMask(half == 0 ? GL_TRUE : GL_FALSE);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.2f, 0.2f, 1.0f);
        draw_sphere_at(0.0f, 0.8f, 2.0f, 1.1f);
        glDepthMask(GL_TRUE);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.4f, 0.9f, 1.0f);
        glPushMatrix();
        glTranslatef(0.0f, 1.2f, -2.0f);
        draw_grid(16, 2.6f);
        glPopMatrix();
    }

    glDepthMask(GL_FALSE);
    glClear(GL_DEPTH_BUFFER_BIT); /* must do nothing to the depth buffer */
    glDepthMask(GL_TRUE);
    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        common_ortho(-1.5, 1.5, -3.0, 3.0, -10.0, 10.0);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.9f, 0.3f, 1.0f);
        glPushMatrix();
        glTranslatef(0.0f, -0.6f, 0.0f);
        glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
        draw_torus(0.35f, 0.85f, 24, 48);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
