/*
 * lit_spot_directional.c - a spot cutoff on directional lights.  The spot
 * test uses the direction from the light to the vertex, which for a light
 * at infinity is the same for every vertex, so the spot factor is constant:
 * light 0 (spot direction along its rays) is at full strength, light 1
 * (direction 26.6 degrees off its rays, cutoff 30, exponent 8) is uniformly
 * dimmed, light 2 (45 degrees off, cutoff 30) contributes nothing.  Mesa
 * applies the spot to directional lights as the spec's formula does.
 * Three columns of spheres and tori, one light each.  OpenGL 1.5 2.14.1.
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
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    for (i = 0; i < 3; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        light4(l, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
        light4(l, GL_DIFFUSE, 1.0f, 0.9f, 0.7f, 1.0f);
        light4(l, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
        glLightf(l, GL_SPOT_CUTOFF, 30.0f);
    }
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    light4(GL_LIGHT1, GL_SPOT_DIRECTION, 0.5f, 0.0f, -1.0f, 0.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8.0f);
    light4(GL_LIGHT2, GL_SPOT_DIRECTION, 1.0f, 0.0f, -1.0f, 0.0f);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.4f, 0.6f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    for (i = 0; i < 3; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        glEnable(l);
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)i, 1.1f, 0.0f);
        draw_sphere(0.85f, 48, 24);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)i, -1.2f, 0.0f);
        glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
        draw_torus(0.25f, 0.6f, 20, 40);
        glPopMatrix();
        glDisable(l);
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
