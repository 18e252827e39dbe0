/*
 * lit_color_material_faces.c - glColorMaterial for every mode and face:
 * columns GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
 * GL_AMBIENT_AND_DIFFUSE; rows GL_FRONT, GL_BACK, GL_FRONT_AND_BACK.
 * Two-sided lighting; each cell is a sphere cut open at the top and tilted
 * toward the viewer, so the outside shows the front material and the
 * inside the back material.  The material is reset before each cell
 * (front grey, back dark blue), then glColor sets a colour of its own for
 * the cell (every cell's differs from the one before, so the tracked
 * parameter changes even on an implementation that updates it only when
 * the current colour changes, as Mesa 22.3 does).  The colour is constant
 * per cell: Mesa 22.3 gives wrong, driver-dependent results for GL_BACK
 * tracking of per-vertex colours given between glBegin and glEnd.
 * OpenGL 1.5 section 2.14.3.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLenum modes[5] = { GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE };
    static const GLenum faces[3] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int r, c;
    double k;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(0.0, 5.0, 0.0, 5.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, 1.5f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);

    for (r = 0; r < 3; r++) {
        for (c = 0; c < 5; c++) {
            glDisable(GL_COLOR_MATERIAL);
            mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
            mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.4f, 1.0f);
            mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 1.0f);
            mat4(GL_BACK, GL_DIFFUSE, 0.1f, 0.1f, 0.4f, 1.0f);
            mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
            mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
            glColorMaterial(faces[r], modes[c]);
            glEnable(GL_COLOR_MATERIAL);
            k = 0.9 * (r * 5 + c);
            glColor3f(0.5f + 0.45f * (GLfloat)cos(k), 0.5f + 0.45f * (GLfloat)cos(k + 2.1),
                      0.5f + 0.45f * (GLfloat)cos(k + 4.2));
            glPushMatrix();
            glTranslatef(0.5f + (GLfloat)c, 5.0f * (5.0f - 2.0f * (GLfloat)r) / 6.0f, 0.0f);
            glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
            draw_sphere_band(0.46f, 32, 16, -90.0f, 30.0f);
            glPopMatrix();
        }
    }
    glDisable(GL_COLOR_MATERIAL);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
