/*
 * clip_user_planes.c - user clip planes (glClipPlane), several enabled at
 * once, all six used.  Left half: a lit sphere cut by plane 0 (keep
 * y <= 0.35) and plane 1 (given under a 40-degree rotation about z, so the
 * modelview current at glClipPlane time turns it), two-sided lighting so
 * the inside shows green.  Right half: a torus cut by planes 2, 3 and 4
 * (x >= -0.6, z <= 0.2 in its own frame, and a diagonal), above a floor
 * grid cut by plane 5 to a half.  GL_MAX_CLIP_PLANES is checked.
 * OpenGL 1.5 section 2.12 (clipping, user clip planes in eye coordinates).
 */
#include "common.h"

static void plane(GLenum p, GLdouble a, GLdouble b, GLdouble c, GLdouble d)
{
    GLdouble eq[4];
    eq[0] = a;
    eq[1] = b;
    eq[2] = c;
    eq[3] = d;
    glClipPlane(p, eq);
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLint maxp = 0;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &maxp);
    if (maxp < 6) {
        fprintf(stderr, "GL_MAX_CLIP_PLANES = %d\n", (int)maxp);
        return 1;
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, 2.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.5f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);

    /* left */
    glViewport(0, 0, 128, 256);
    common_ortho(-1.5, 1.5, -3.0, 3.0, -10.0, 10.0);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    plane(GL_CLIP_PLANE0, 0.0, -1.0, 0.0, 1.5);
    glPushMatrix();
    glRotatef(40.0f, 0.0f, 0.0f, 1.0f);
    plane(GL_CLIP_PLANE1, 1.0, 0.0, 0.0, -0.2);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    draw_sphere(1.2f, 48, 24);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE1);
    /* plane 0 again, given in the lower sphere's own frame: keep y <= 0.3 */
    glPushMatrix();
    glTranslatef(0.0f, -1.6f, 0.0f);
    plane(GL_CLIP_PLANE0, 0.0, -1.0, 0.0, 0.3);
    draw_sphere(0.9f, 48, 24);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE0);

    /* right */
    glViewport(128, 0, 128, 256);
    common_ortho(-1.5, 1.5, -3.0, 3.0, -10.0, 10.0);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    plane(GL_CLIP_PLANE2, 1.0, 0.0, 0.0, 0.6);
    plane(GL_CLIP_PLANE3, 0.0, 0.0, -1.0, 0.2);
    plane(GL_CLIP_PLANE4, -1.0, -1.0, 0.0, 1.0);
    glEnable(GL_CLIP_PLANE2);
    glEnable(GL_CLIP_PLANE3);
    glEnable(GL_CLIP_PLANE4);
    draw_torus(0.35f, 0.8f, 24, 48);
    glDisable(GL_CLIP_PLANE2);
    glDisable(GL_CLIP_PLANE3);
    glDisable(GL_CLIP_PLANE4);
    glPopMatrix();
    plane(GL_CLIP_PLANE5, 1.0, 0.0, 1.0, 0.0);
    glEnable(GL_CLIP_PLANE5);
    glPushMatrix();
    glTranslatef(0.0f, -1.2f, 0.0f);
    draw_floor(32, 2.6f);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE5);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
