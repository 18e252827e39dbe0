/*
 * lit_color_material_modes.c - glColorMaterial(GL_FRONT, mode) for every
 * mode: GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
 * GL_AMBIENT_AND_DIFFUSE, and a sixth sphere with GL_COLOR_MATERIAL
 * disabled (glColor ignored while lighting).  Each sphere carries a
 * per-vertex glColor that varies with its normal, so the tracked material
 * parameter changes across the surface.  The material is reset to the same
 * base before each sphere.  OpenGL 1.5 section 2.14.3.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLenum modes[5] = { GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE };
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
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.5f, 2.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);

    for (i = 0; i < 6; i++) {
        glDisable(GL_COLOR_MATERIAL);
        mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
        mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.4f, 1.0f);
        mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
        mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
        if (i < 5) {
            glColorMaterial(GL_FRONT, modes[i]);
            glEnable(GL_COLOR_MATERIAL);
        }
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)(i % 3), i < 3 ? 1.1f : -1.1f, 0.0f);
        draw_sphere_colored(0.9f, 48, 24);
        glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
