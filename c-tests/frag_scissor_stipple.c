/*
 * frag_scissor_stipple.c - scissor test (section 4.1.2), polygon stipple
 * (3.5.2) and line stipple (3.4.2): a lit sphere drawn through two scissor
 * boxes, a stippled lit quad (checker / diagonal patterns), and stippled lines
 * and line strips with several factors and patterns, plus glClear under scissor.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLubyte pat[128];
    int i, j;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_ortho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0);

    /* scissored clear of a strip */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 240, 256, 16);
    glClearColor(0.1f, 0.3f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0.2f, 0.0f, 0.3f, 1.0f);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.7f, 1.0f, 0.0f);
    glPushMatrix();
    glTranslatef(-1.0f, 1.0f, 0.0f);
    glScissor(20, 140, 50, 100);
    draw_sphere(0.9f, 32, 16);
    glScissor(75, 150, 40, 40);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.3f, 0.2f, 1.0f);
    draw_sphere(0.9f, 32, 16);
    glPopMatrix();
    glDisable(GL_SCISSOR_TEST);

    for (j = 0; j < 32; j++)
        for (i = 0; i < 4; i++)
            pat[j * 4 + i] = (GLubyte)(((j / 4) % 2) ? 0xF0 : 0x0F) ^ (GLubyte)(j * 7 + i * 13);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(pat);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.6f, 0.9f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRectf(0.2f, 0.2f, 1.9f, 1.9f);
    glDisable(GL_POLYGON_STIPPLE);

    glDisable(GL_LIGHTING);
    glEnable(GL_LINE_STIPPLE);
    for (i = 0; i < 6; i++) {
        GLushort p = (GLushort)(i % 2 ? 0x0F0F : 0xAAAA + i);
        glLineStipple(1 + i, p);
        glColor3f(1.0f, 0.3f + 0.1f * i, 0.2f);
        glBegin(GL_LINES);
        glVertex2f(-1.9f, -0.2f - 0.25f * i);
        glVertex2f(-0.2f, -0.1f - 0.3f * i);
        glEnd();
    }
    glLineStipple(2, 0x3F07);
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 8; i++)
        glVertex2f(0.2f + 0.22f * i, (i % 2) ? -0.3f : -1.8f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
