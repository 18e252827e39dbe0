/*
 * edge_viewport_extremes.c - the smallest and largest viewports (issue 7).
 * Top half: 32 viewports of 1 x 1 pixel, each filled by a full-viewport quad
 * (exactly one pixel each), and lines through 1 x 1 viewports.  Bottom left:
 * the maximum viewport, 16384 x 16384 (GL_MAX_VIEWPORT_DIMS), placed so that
 * this 128 x 128 corner of the buffer shows its centre, with a colour fan
 * around the centre.  Bottom right: glViewport asking for 100000 x 100000,
 * clamped to the maximum, showing the same.
 */
#include "edge_common.h"

static void centre_fan(void)
{
    int i;
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    for (i = 0; i <= 12; i++) {
        double a = 2.0 * CT_PI * i / 12.0;
        color_index(i);
        glVertex2f((GLfloat)(0.006 * cos(a)), (GLfloat)(0.006 * sin(a)));
    }
    glEnd();
}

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
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    for (i = 0; i < 32; i++) {
        glViewport(8 + (i % 8) * 30, 150 + (i / 8) * 25, 1, 1);
        color_index(i);
        glBegin(GL_QUADS);
        glVertex2f(-1.0f, -1.0f);
        glVertex2f(1.0f, -1.0f);
        glVertex2f(1.0f, 1.0f);
        glVertex2f(-1.0f, 1.0f);
        glEnd();
        glViewport(20 + (i % 8) * 30, 150 + (i / 8) * 25, 1, 1);
        glBegin(GL_LINES);
        glVertex2f(-1.0f, -1.0f);
        glVertex2f(1.0f, 1.0f);
        glEnd();
    }
    /* 8192 - 64: the viewport's centre at buffer (64, 64). */
    glViewport(64 - 8192, 64 - 8192, 16384, 16384);
    centre_fan();
    glViewport(192 - 8192, 64 - 8192, 100000, 100000);
    centre_fan();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
