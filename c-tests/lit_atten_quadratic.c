/*
 * lit_atten_quadratic.c - GL_QUADRATIC_ATTENUATION: a positional light just above
 * a finely tessellated floor, kc = 0.3 and kq = 0.3, so the floor and a row
 * of spheres darken with distance d from the light as 1 / (0.3 + 0.3 d^2),
 * faster than linear attenuation.  Perspective view.  OpenGL 1.5 section 2.14.1.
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
    common_perspective(50.0, 1.0, 1.0, 40.0);
    glTranslatef(0.0f, -1.0f, -8.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.05f, 0.05f, 0.05f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -2.0f, 0.6f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.95f, 0.8f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.3f);
    glEnable(GL_LIGHT0);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.7f, 0.75f, 0.8f, 1.0f);
    draw_floor(96, 12.0f);

    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.4f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    for (i = 0; i < 5; i++)
        draw_sphere_at(-3.0f + 1.6f * (GLfloat)i, 0.5f, -0.5f - 0.8f * (GLfloat)i, 0.5f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
