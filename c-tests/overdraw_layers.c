/*
 * overdraw_layers.c - eight lit spheres on the view axis, each covering the
 * whole viewport, drawn back to front with the depth test (GL_LEQUAL) and
 * back faces culled: eight layers of depth-passing fragments per pixel, in
 * one frame (OpenGL 1.5 sections 2.14, 3.5.1, 4.1.5); gl_lite draws it
 * deferred (src/raster/deferred.rs), one colour per pixel.  The layers alternate
 * flat and smooth shading, and the separate specular colour is on, so the
 * colour sum is added per fragment (section 3.9).  The front sphere
 * fills the middle; the layers behind it, each a little off the axis, show
 * at its silhouette and in the corners.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int k;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    common_perspective(40.0, 1.0, 0.5, 30.0);
    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    light4(GL_LIGHT0, GL_POSITION, -2.0f, 2.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.75f, 0.7f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, 2.5f, -1.0f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.3f, 0.6f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.3f, 0.4f, 0.8f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glMatrixMode(GL_MODELVIEW);
    for (k = 7; k >= 0; k--) {
        GLfloat d = 3.0f + 0.5f * (GLfloat)k, r = (0.40f + 0.02f * (GLfloat)k) * d;
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f + 0.08f * (GLfloat)k, 0.8f - 0.07f * (GLfloat)k,
             0.4f + 0.08f * (GLfloat)(k % 3), 1.0f);
        glShadeModel(k % 2 ? GL_FLAT : GL_SMOOTH);
        glPushMatrix();
        glTranslatef(0.12f * d * (GLfloat)(k % 3 - 1), 0.1f * d * (GLfloat)(k % 2 ? 1 : -1), -d);
        glRotatef(90.0f + 23.0f * (GLfloat)k, 1.0f, 0.2f * (GLfloat)k, 0.0f);
        draw_sphere(r, 20, 14);
        glPopMatrix();
    }
    if (common_gl_errors("drawing"))
        return 1;
    return common_end(ctx, buf, CT_W, CT_H, out);
}
