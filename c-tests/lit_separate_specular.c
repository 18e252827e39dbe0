/*
 * lit_separate_specular.c - GL_LIGHT_MODEL_COLOR_CONTROL.  Left half:
 * GL_SINGLE_COLOR (set explicitly): ambient + diffuse + specular are summed
 * and clamped per vertex, then interpolated.  Right half:
 * GL_SEPARATE_SPECULAR_COLOR: the specular term is a secondary colour,
 * clamped and interpolated on its own and added per fragment, so on these
 * coarse spheres with a bright diffuse the highlights spread differently
 * across the facets.  OpenGL 1.5 sections 2.14.1 and 3.9 (color sum).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int half, i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.1f, 1.0f, 0.9f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, half ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        common_ortho(-1.5, 1.5, -3.0, 3.0, -10.0, 10.0);
        for (i = 0; i < 3; i++) {
            if (i == 0)
                mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.95f, 0.5f, 0.2f, 1.0f);
            else if (i == 1)
                mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.8f, 0.95f, 1.0f);
            else
                mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
            glPushMatrix();
            glTranslatef(0.0f, 2.0f - 2.0f * (GLfloat)i, 0.0f);
            draw_sphere(0.9f, 12 + 4 * i, 6 + 2 * i);
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
