/*
 * lit_material_params.c - each glMaterial parameter changed on its own.
 * Six spheres share a base material (set with GL_FRONT_AND_BACK); each
 * then changes one parameter with GL_FRONT:
 *   GL_AMBIENT (blue), GL_DIFFUSE (red), GL_SPECULAR (yellow),
 *   GL_EMISSION (purple), GL_SHININESS (90, via glMateriali),
 *   GL_AMBIENT_AND_DIFFUSE (green).
 * The light has a strong ambient so the ambient change shows.
 * OpenGL 1.5 section 2.14.2 (glMaterial, table 2.11).
 */
#include "common.h"

static void base_material(void)
{
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
}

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
    model4(GL_LIGHT_MODEL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 2.0f, 3.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.6f, 0.6f, 0.6f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);

    for (i = 0; i < 6; i++) {
        base_material();
        switch (i) {
        case 0:
            mat4(GL_FRONT, GL_AMBIENT, 0.1f, 0.3f, 0.9f, 1.0f);
            break;
        case 1:
            mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.2f, 0.15f, 1.0f);
            break;
        case 2:
            mat4(GL_FRONT, GL_SPECULAR, 1.0f, 0.9f, 0.1f, 1.0f);
            break;
        case 3:
            mat4(GL_FRONT, GL_EMISSION, 0.4f, 0.0f, 0.35f, 1.0f);
            break;
        case 4:
            glMateriali(GL_FRONT, GL_SHININESS, 90);
            break;
        default:
            mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);
            break;
        }
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)(i % 3), i < 3 ? 1.1f : -1.1f, 0.0f);
        draw_sphere(0.9f, 64, 32);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
