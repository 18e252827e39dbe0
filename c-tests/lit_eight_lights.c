/*
 * lit_eight_lights.c - all eight lights at once (lecture "Lights in
 * OpenGL": at least eight, GL_LIGHT0 to GL_LIGHT7; GL_MAX_LIGHTS is
 * queried and must be >= 8).  Eight coloured positional lights around a
 * central sphere on a floor, alternately high and low, each with its own
 * diffuse and specular colour and a little linear attenuation.
 * OpenGL 1.5 section 2.14.1 (the sum over lights).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat col[8][3] = {
        { 1.0f, 0.2f, 0.2f }, { 1.0f, 0.6f, 0.1f }, { 0.9f, 0.9f, 0.1f }, { 0.2f, 1.0f, 0.2f },
        { 0.1f, 0.9f, 0.9f }, { 0.2f, 0.3f, 1.0f }, { 0.7f, 0.2f, 1.0f }, { 1.0f, 0.3f, 0.7f } };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLint maxl = 0;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glGetIntegerv(GL_MAX_LIGHTS, &maxl);
    if (maxl < 8) {
        fprintf(stderr, "GL_MAX_LIGHTS = %d\n", (int)maxl);
        return 1;
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_perspective(45.0, 1.0, 1.0, 30.0);
    glTranslatef(0.0f, -0.8f, -8.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    for (i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        double a = 2.0 * CT_PI * i / 8.0;
        light4(l, GL_POSITION, (GLfloat)(2.6 * cos(a)), (i % 2) ? 0.4f : 1.6f, (GLfloat)(2.6 * sin(a)), 1.0f);
        light4(l, GL_DIFFUSE, 0.5f * col[i][0], 0.5f * col[i][1], 0.5f * col[i][2], 1.0f);
        light4(l, GL_SPECULAR, col[i][0], col[i][1], col[i][2], 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.2f);
        glEnable(l);
    }
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    draw_floor(96, 8.0f);
    draw_sphere_at(0.0f, 1.0f, 0.0f, 1.0f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
