/*
 * clip_behind_eye.c - primitives with vertices behind the eye (eye-space
 * z > 0, clip w < 0), glFrustum projection.  A big smooth-coloured floor
 * triangle with one vertex far behind the viewer and two far ahead; a
 * vertical triangle passing through the eye plane z = 0 beside the
 * viewer; and lines from behind the eye to points ahead.  Only the parts
 * in front of the near plane may appear, with no wrap-around from the
 * behind-the-eye part, and colours interpolated in perspective.
 * OpenGL 1.5 section 2.12 (clipping before the divide by w).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3f(-6.0f, -1.0f, -20.0f);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex3f(6.0f, -1.0f, -20.0f);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex3f(0.5f, -1.0f, 12.0f);

    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex3f(-1.5f, -0.8f, -6.0f);
    glColor3f(1.0f, 0.3f, 1.0f);
    glVertex3f(-1.2f, 2.0f, -4.0f);
    glColor3f(0.2f, 1.0f, 1.0f);
    glVertex3f(-0.8f, 0.5f, 3.0f);
    glEnd();

    glLineWidth(2.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        color_index(i);
        glVertex3f(0.3f + 0.25f * (GLfloat)i, 1.5f, 4.0f);
        color_index(i + 3);
        glVertex3f(0.2f + 0.3f * (GLfloat)i, -0.2f + 0.3f * (GLfloat)i, -8.0f);
    }
    glEnd();
    glLineWidth(1.0f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
