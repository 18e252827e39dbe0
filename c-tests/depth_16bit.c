/*
 * depth_16bit.c - a 16-bit depth buffer (OSMesaCreateContextExt(...,
 * 16, ...)); GL_DEPTH_BITS must be 16.  Interpenetrating lit objects (a
 * sphere through a cube, a torus through a tilted plane) on a floor, whose
 * intersection curves depend on per-pixel depth; and above them a tilted
 * orange panel, then with GL_LEQUAL a blue panel only 0.0003 behind it
 * (about a tenth of a 16-bit depth step at that distance, 25 steps at 24
 * bits): with 16 bits both mostly quantize to the same depth and the blue
 * one, drawn second, wins except along thin bands where a step boundary
 * falls between them.
 * depth_24bit.c draws the same scene with 24 bits.  OpenGL 1.5 4.1.6.
 */
#include "common.h"

#ifndef CT_DEPTH_BITS
#define CT_DEPTH_BITS 16
#endif

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLint bits = 0;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, CT_DEPTH_BITS, &buf);
    if (!ctx)
        return 1;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    if (bits != CT_DEPTH_BITS) {
        fprintf(stderr, "GL_DEPTH_BITS = %d\n", (int)bits);
        return 1;
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_perspective(50.0, 1.0, 0.5, 200.0);
    glTranslatef(0.0f, -1.0f, -4.0f);
    glRotatef(12.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 2.0f, 2.0f, 0.0f);
    glEnable(GL_LIGHT0);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.52f, 0.52f, 0.57f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -3.0f);
    draw_floor(16, 8.0f);
    glPopMatrix();

    /* an orange panel, then with GL_LEQUAL a blue one 0.0003 behind it
       (about 0.1 of a 16-bit depth step there, 25 steps at 24 bits) */
    glPushMatrix();
    glTranslatef(0.0f, 3.2f, -10.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(10.0f, 1.0f, 0.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 1.0f, 0.6f, 0.2f, 1.0f);
    draw_grid(8, 5.0f);
    glDepthFunc(GL_LEQUAL);
    glTranslatef(0.0f, 0.0f, -0.0003f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.3f, 0.9f, 1.0f);
    draw_grid(8, 5.0f);
    glDepthFunc(GL_LESS);
    glPopMatrix();

    /* interpenetrating objects */
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.3f, 0.3f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.9f, 0.9f, -1.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    draw_cube(0.9f);
    glPopMatrix();
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.9f, 0.4f, 1.0f);
    draw_sphere_at(-0.6f, 1.0f, -0.7f, 0.55f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.8f, 0.3f, 1.0f);
    glPushMatrix();
    glTranslatef(1.0f, 0.8f, -1.2f);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    draw_torus(0.2f, 0.55f, 24, 48);
    glPopMatrix();
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.6f, 0.6f, 0.7f, 1.0f);
    glPushMatrix();
    glTranslatef(1.0f, 0.8f, -1.2f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    draw_grid(8, 1.1f);
    glPopMatrix();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
