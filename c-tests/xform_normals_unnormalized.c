/*
 * xform_normals_unnormalized.c - normals that are not unit length (lecture
 * "Surface Normals": use unit normals for proper lighting).  Three spheres
 * whose glNormal3f vectors have length 0.4, 1 and 2.5.  Top row: neither
 * GL_NORMALIZE nor GL_RESCALE_NORMAL, so N.L and N.H scale with the length
 * (dim, correct, over-bright and saturated).  Bottom row: GL_NORMALIZE,
 * all three identical.  OpenGL 1.5 section 2.11.3.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat ns[3] = { 0.4f, 1.0f, 2.5f };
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
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.4f, 0.6f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    for (i = 0; i < 6; i++) {
        if (i == 3)
            glEnable(GL_NORMALIZE);
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)(i % 3), i < 3 ? 1.1f : -1.1f, 0.0f);
        ct_sphere(0.9f, 48, 24, -90.0f, 90.0f, ns[i % 3], 0);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
