/*
 * lit_global_ambient.c - GL_LIGHT_MODEL_AMBIENT, the scene's ambient
 * intensity (lecture "Lighting Models").  Five spheres, each drawn after
 * changing the global ambient: the first uses the default (0.2,0.2,0.2),
 * then 0, the lecture's "medium light" 0.5, the lecture's blue-ish
 * (0.3,0.5,0.8) and 1.0.  Light 0 is the lecture's dim diffuse
 * (0.25,0.25,0.25).  Bottom row: the same with an orange material ambient,
 * so a_cm * a_cs shows per channel.  OpenGL 1.5 section 2.14.1 (a_cm a_cs).
 */
#include "common.h"

static void set_ambient(int i)
{
    switch (i) {
    case 1:
        model4(GL_LIGHT_MODEL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
        break;
    case 2:
        model4(GL_LIGHT_MODEL_AMBIENT, 0.5f, 0.5f, 0.5f, 1.0f);
        break;
    case 3:
        model4(GL_LIGHT_MODEL_AMBIENT, 0.3f, 0.5f, 0.8f, 1.0f);
        break;
    case 4:
        model4(GL_LIGHT_MODEL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
        break;
    default:
        break; /* i == 0: keep the default on the first use */
    }
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i, row;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-5.0, 5.0, -5.0, 5.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.25f, 0.25f, 0.25f, 1.0f);
    glEnable(GL_LIGHT0);
    for (row = 0; row < 2; row++) {
        if (row == 0) {
            mat4(GL_FRONT, GL_AMBIENT, 0.8f, 0.8f, 0.8f, 1.0f);
            mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
        } else {
            model4(GL_LIGHT_MODEL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
            mat4(GL_FRONT, GL_AMBIENT, 1.0f, 0.5f, 0.1f, 1.0f);
            mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.4f, 0.3f, 1.0f);
        }
        for (i = 0; i < 5; i++) {
            set_ambient(i);
            glPushMatrix();
            glTranslatef(-4.0f + 2.0f * (GLfloat)i, row == 0 ? 1.5f : -1.5f, 0.0f);
            draw_sphere(0.9f, 48, 24);
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
