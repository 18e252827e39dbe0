/*
 * edge_matrix_stack.c - matrix stack overflow and underflow (issue 7).
 * Pushing a full stack raises GL_STACK_OVERFLOW and popping the last matrix
 * GL_STACK_UNDERFLOW; either leaves depth and top matrix as they were
 * (modelview and projection 32 deep, texture 10).  The checks are drawn as
 * squares (green pass, red fail) in the top rows; below, a quad drawn with the
 * top matrix left by 40 pushes (same place as with none), and one drawn after
 * an underflow.
 */
#include "edge_common.h"

static int same(const GLfloat *a, const GLfloat *b)
{
    return memcmp(a, b, 16 * sizeof(GLfloat)) == 0;
}

static void stack_checks(GLenum mode, GLenum depth_q, GLenum matrix_q, GLint max)
{
    GLfloat top[16], now[16];
    GLint depth = 0, i;
    glMatrixMode(mode);
    glLoadIdentity();
    glTranslatef(0.25f, 0.5f, 0.75f);
    for (i = 1; i < max; i++)
        glPushMatrix();
    edge_check(edge_error() == GL_NO_ERROR);
    glGetIntegerv(depth_q, &depth);
    edge_check(depth == max);
    glScalef(2.0f, 3.0f, 4.0f);
    glGetFloatv(matrix_q, top);
    glPushMatrix();
    edge_check(edge_error() == GL_STACK_OVERFLOW);
    glGetIntegerv(depth_q, &depth);
    edge_check(depth == max);
    glGetFloatv(matrix_q, now);
    edge_check(same(top, now));
    for (i = 1; i < max; i++)
        glPopMatrix();
    glGetFloatv(matrix_q, top);
    glPopMatrix();
    edge_check(edge_error() == GL_STACK_UNDERFLOW);
    glGetIntegerv(depth_q, &depth);
    edge_check(depth == 1);
    glGetFloatv(matrix_q, now);
    edge_check(same(top, now) && now[12] == 0.25f);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLint v = 0;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &v);
    edge_check(v == 32);
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &v);
    edge_check(v == 32);
    glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &v);
    edge_check(v == 10);
    stack_checks(GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_MATRIX, 32);
    stack_checks(GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_PROJECTION_MATRIX, 32);
    stack_checks(GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_TEXTURE_MATRIX, 10);

    /* Drawing after an overflow and after an underflow. */
    glViewport(0, 0, CT_W, 128);
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glTranslatef(-0.5f, 0.0f, 0.0f);
    for (i = 0; i < 40; i++) {
        glPushMatrix();
        glTranslatef(0.0f, 0.01f, 0.0f);
    }
    edge_check(edge_error() == GL_STACK_OVERFLOW);
    glColor3f(1.0f, 0.9f, 0.1f);
    glBegin(GL_QUADS);
    glVertex2f(-0.3f, -0.6f);
    glVertex2f(0.3f, -0.6f);
    glVertex2f(0.3f, 0.3f);
    glVertex2f(-0.3f, 0.3f);
    glEnd();
    for (i = 0; i < 40; i++)
        glPopMatrix();
    edge_check(edge_error() == GL_STACK_UNDERFLOW);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glColor3f(0.1f, 0.5f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(-0.3f, -0.6f);
    glVertex2f(0.3f, -0.6f);
    glVertex2f(0.3f, 0.3f);
    glVertex2f(-0.3f, 0.3f);
    glEnd();
    edge_draw_checks();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
