/*
 * lit_colored_surfaces.c - coloured surfaces under a white light (lecture
 * "Colored Lights and Surfaces": I = Ia ka Od + f Ip kd Od (N.L)).
 * Six spheres with diffuse (= ambient) colours red, green, blue, yellow,
 * cyan, magenta; the top row has a white specular colour, the bottom row a
 * coloured one (gold, copper-like, and so on), so the highlight takes the
 * material's specular colour, not the diffuse one.  OpenGL 1.5 section 2.14.1.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat od[6][3] = {
        { 0.9f, 0.1f, 0.1f }, { 0.1f, 0.8f, 0.2f }, { 0.15f, 0.25f, 0.95f },
        { 0.9f, 0.8f, 0.1f }, { 0.1f, 0.8f, 0.8f }, { 0.8f, 0.1f, 0.8f } };
    static const GLfloat sp[6][3] = {
        { 1.0f, 1.0f, 1.0f }, { 1.0f, 1.0f, 1.0f }, { 1.0f, 1.0f, 1.0f },
        { 1.0f, 0.5f, 0.1f }, { 0.2f, 0.2f, 1.0f }, { 0.3f, 1.0f, 0.3f } };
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
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.5f, 2.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    glEnable(GL_LIGHT0);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    for (i = 0; i < 6; i++) {
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.6f * od[i][0], 0.6f * od[i][1], 0.6f * od[i][2], 1.0f);
        mat4(GL_FRONT, GL_SPECULAR, sp[i][0], sp[i][1], sp[i][2], 1.0f);
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)(i % 3), i < 3 ? 1.1f : -1.1f, 0.0f);
        draw_sphere(0.9f, 48, 24);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
