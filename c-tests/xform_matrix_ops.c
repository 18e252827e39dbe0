/*
 * xform_matrix_ops.c - the matrix entry points placing lit objects:
 * glLoadMatrixf (a hand-made view matrix, column-major), glMultMatrixf (a
 * shear), glMultMatrixd, glRotated/glTranslated/glScaled, glLoadIdentity
 * and nested glPushMatrix/glPopMatrix.  Four objects (cube, sheared cube,
 * torus, ellipsoid with GL_NORMALIZE) around the centre.
 * OpenGL 1.5 section 2.11.2.
 */
#include "common.h"

int main(int argc, char **argv)
{
    /* view: rotate 20 degrees about x, then translate (0, 0, -8); column-major */
    static const GLfloat view[16] = {
        1.0f, 0.0f, 0.0f, 0.0f,
        0.0f, 0.9396926f, 0.3420201f, 0.0f,
        0.0f, -0.3420201f, 0.9396926f, 0.0f,
        0.0f, 0.0f, -8.0f, 1.0f };
    static const GLfloat shear[16] = {
        1.0f, 0.0f, 0.0f, 0.0f,
        0.5f, 1.0f, 0.0f, 0.0f,
        0.0f, 0.0f, 1.0f, 0.0f,
        0.0f, 0.0f, 0.0f, 1.0f };
    static const GLdouble lift[16] = {
        1.0, 0.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0,
        0.0, 0.0, 1.0, 0.0,
        0.0, 0.3, 0.0, 1.0 };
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
    common_perspective(40.0, 1.0, 1.0, 30.0);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 2.0f, 3.0f, 0.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    glLoadMatrixf(view);
    glPushMatrix();
    glTranslated(-1.4, 1.1, 0.0);
    glRotated(30.0, 1.0, 1.0, 0.0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.3f, 0.2f, 1.0f);
    draw_cube(1.1f);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.4f, 1.1f, 0.0f);
    glMultMatrixf(shear);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.7f, 0.9f, 1.0f);
    draw_cube(1.0f);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.4f, -1.3f, 0.0f);
    glPushMatrix();
    glMultMatrixd(lift);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.8f, 0.2f, 1.0f);
    draw_torus(0.25f, 0.6f, 24, 48);
    glPopMatrix();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.4f, -1.2f, 0.0f);
    glScaled(1.4, 0.7, 1.0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.5f, 0.9f, 0.4f, 1.0f);
    draw_sphere(0.7f, 48, 24);
    glPopMatrix();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
