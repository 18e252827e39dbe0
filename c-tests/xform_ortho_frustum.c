/*
 * xform_ortho_frustum.c - glOrtho versus glFrustum.  The same scene, a
 * 3 x 3 grid of lit cubes receding from z = -3 to z = -9, in two
 * viewports: top with glOrtho (parallel projection: all cubes the same
 * size, no convergence), bottom with an asymmetric glFrustum (perspective:
 * far cubes smaller, the off-axis frustum shifts the view).
 * OpenGL 1.5 section 2.11.2 (Ortho, Frustum).
 */
#include "common.h"

static void scene(void)
{
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f + 0.3f * (GLfloat)i, 0.8f - 0.25f * (GLfloat)j, 0.4f, 1.0f);
            glPushMatrix();
            glTranslatef(-1.2f + 1.2f * (GLfloat)i, -1.2f + 1.2f * (GLfloat)j, -3.0f - 3.0f * (GLfloat)j);
            glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
            glRotatef(35.0f + 10.0f * (GLfloat)i, 0.0f, 1.0f, 0.0f);
            draw_cube(0.7f);
            glPopMatrix();
        }
    }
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
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 2.0f, 3.0f, 0.0f);
    glEnable(GL_LIGHT0);

    glViewport(0, 128, 256, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.6, 3.6, -1.8, 1.8, 1.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    scene();

    glViewport(0, 0, 256, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.9, 1.3, -0.55, 0.55, 1.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    scene();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
