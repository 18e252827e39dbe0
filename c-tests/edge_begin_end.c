/*
 * edge_begin_end.c - commands between glBegin and glEnd (issue 7).  A command
 * not allowed there raises GL_INVALID_OPERATION, changes nothing and leaves
 * the primitive being specified intact; vertex attributes and glMaterial are
 * allowed; glEnd without glBegin is GL_INVALID_OPERATION; glGetError there
 * returns 0 and raises GL_INVALID_OPERATION.  Each check is a square (green
 * pass, red fail); below them, the triangle strips drawn around the rejected
 * calls, which join into one unbroken band.
 */
#include "edge_common.h"

static int strip_i = 0;

/* One more pair of strip vertices (the strip runs left to right). */
static void strip_step(void)
{
    GLfloat x = -0.95f + 0.03f * (GLfloat)strip_i;
    color_index(strip_i++);
    glVertex2f(x, -0.9f);
    glVertex2f(x, -0.2f);
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLfloat v[4] = { 0.5f, 0.5f, 0.5f, 1.0f }, f[16];
    GLint iv[4];
    unsigned char px[16];
    int ok;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glEnd();
    edge_check(edge_error() == GL_INVALID_OPERATION);

#define INSIDE(call)                                                                                 \
    do {                                                                                             \
        glBegin(GL_TRIANGLE_STRIP);                                                                  \
        strip_step();                                                                                \
        call;                                                                                        \
        strip_step();                                                                                \
        glEnd();                                                                                     \
        edge_check(edge_error() == GL_INVALID_OPERATION);                                            \
    } while (0)

    INSIDE(glEnable(GL_LIGHTING));
    INSIDE(glDisable(GL_DITHER));
    INSIDE(glLightfv(GL_LIGHT0, GL_DIFFUSE, v));
    INSIDE(glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1));
    INSIDE(glShadeModel(GL_FLAT));
    INSIDE(glMatrixMode(GL_PROJECTION));
    INSIDE(glLoadIdentity());
    INSIDE(glPushMatrix());
    INSIDE(glPopMatrix());
    INSIDE(glTranslatef(0.5f, 0.0f, 0.0f));
    INSIDE(glOrtho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0));
    INSIDE(glViewport(0, 0, 10, 10));
    INSIDE(glClear(GL_COLOR_BUFFER_BIT));
    INSIDE(glClearColor(1.0f, 1.0f, 1.0f, 1.0f));
    INSIDE(glPolygonMode(GL_FRONT_AND_BACK, GL_LINE));
    INSIDE(glCullFace(GL_FRONT));
    INSIDE(glPointSize(4.0f));
    INSIDE(glDepthFunc(GL_ALWAYS));
    INSIDE(glBegin(GL_POINTS));
    INSIDE(glFinish());
    INSIDE(glFlush());
    INSIDE(glGetFloatv(GL_CURRENT_COLOR, f));
    INSIDE(glGetIntegerv(GL_VIEWPORT, iv));
    INSIDE(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    INSIDE(glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f));
    INSIDE(glIsEnabled(GL_LIGHTING));
    INSIDE(glGetString(GL_VENDOR));
    INSIDE(ok = (int)glGetError(); edge_check(ok == GL_NO_ERROR));

    /* Allowed: attributes and glMaterial. */
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glTexCoord2f(0.0f, 0.0f);
    glEdgeFlag(GL_FALSE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    glVertex2f(2.0f, 2.0f);
    glEnd();
    edge_check(edge_error() == GL_NO_ERROR);
    glEdgeFlag(GL_TRUE);

    /* Nothing was changed by the rejected calls. */
    glGetIntegerv(GL_MATRIX_MODE, iv);
    ok = iv[0] == GL_MODELVIEW;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, iv);
    ok = ok && iv[0] == 1;
    glGetIntegerv(GL_VIEWPORT, iv);
    ok = ok && iv[2] == CT_W && iv[3] == CT_H;
    glGetIntegerv(GL_SHADE_MODEL, iv);
    ok = ok && iv[0] == GL_SMOOTH;
    glGetIntegerv(GL_POLYGON_MODE, iv);
    ok = ok && iv[0] == GL_FILL;
    glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
    ok = ok && f[0] == 0.2f && f[2] == 0.3f;
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
    ok = ok && f[0] == 1.0f;
    ok = ok && !glIsEnabled(GL_LIGHTING) && glIsEnabled(GL_DITHER);
    edge_check(ok);
    edge_check(edge_error() == GL_NO_ERROR);

    edge_draw_checks();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
