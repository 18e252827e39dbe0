/*
 * lit_two_side.c - GL_LIGHT_MODEL_TWO_SIDE with a distinct back material.
 * A cut-open sphere (top) and an open cylinder (bottom), tilted so their
 * insides (back faces) are visible.  Left half: one-sided lighting (the
 * default): back faces use the front material and the unflipped normal,
 * so the inside is lit as if from outside and mostly dark.  Right half:
 * two-sided lighting: back faces use the back material (green) with the
 * normal negated.  OpenGL 1.5 section 2.14.1 (two-sided lighting).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int half;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.5f, 0.15f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, half ? GL_TRUE : GL_FALSE);
        common_ortho(-1.5, 1.5, -3.0, 3.0, -10.0, 10.0);
        glPushMatrix();
        glTranslatef(0.0f, 1.4f, 0.0f);
        glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
        draw_sphere_band(1.1f, 48, 24, -90.0f, 30.0f);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(0.0f, -1.5f, 0.0f);
        glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
        draw_cylinder(0.9f, 1.6f, 48, 8);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
