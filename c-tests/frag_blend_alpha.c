/*
 * frag_blend_alpha.c - blending (section 4.1.8) and the alpha test (4.1.4) with
 * lighting: translucent lit spheres (material alpha from the diffuse colour)
 * over an opaque background scene with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA,
 * an additive pair (GL_ONE, GL_ONE), a GL_DST_COLOR modulate, and a ramp quad
 * cut by glAlphaFunc(GL_GREATER, 0.5).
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
    common_ortho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.7f, 1.0f, 0.0f);

    /* opaque bars behind */
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.7f, 0.3f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRectf(-1.9f, -0.2f, 1.9f, 0.3f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.8f, 0.2f, 1.0f);
    glRectf(-0.3f, -1.9f, 0.2f, 1.9f);

    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.2f, 0.2f, 0.5f);
    glPushMatrix();
    glTranslatef(-1.0f, 1.0f, 1.0f);
    draw_sphere(0.8f, 32, 16);
    glPopMatrix();
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.3f, 0.9f, 0.3f);
    glPushMatrix();
    glTranslatef(1.0f, 1.0f, 1.0f);
    draw_sphere(0.8f, 32, 16);
    glPopMatrix();

    glBlendFunc(GL_ONE, GL_ONE);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.4f, 0.2f, 0.1f, 1.0f);
    glPushMatrix();
    glTranslatef(-1.0f, -1.0f, 1.0f);
    draw_sphere(0.8f, 32, 16);
    glPopMatrix();

    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.9f, 0.3f, 1.0f);
    glPushMatrix();
    glTranslatef(0.2f, -0.4f, 1.5f);
    draw_sphere(0.5f, 24, 12);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);

    /* alpha test on an unlit ramp */
    glDisable(GL_LIGHTING);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
    glVertex3f(0.2f, -1.9f, 2.0f);
    glColor4f(0.2f, 1.0f, 1.0f, 1.0f);
    glVertex3f(1.9f, -1.9f, 2.0f);
    glVertex3f(1.9f, -0.4f, 2.0f);
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
    glVertex3f(0.2f, -0.4f, 2.0f);
    glEnd();
    glDisable(GL_ALPHA_TEST);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
