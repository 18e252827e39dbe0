/*
 * lit_local_viewer.c - GL_LIGHT_MODEL_LOCAL_VIEWER.  The same wide-angle
 * scene (a shiny floor and three spheres under a positional light) in two
 * viewports: left with the default infinite viewer (the view direction is
 * (0,0,1) everywhere), right with a local viewer at the eye (the view
 * direction goes from each vertex to the origin), which moves and reshapes
 * the highlights on the floor and on the off-centre spheres.
 * OpenGL 1.5 section 2.14.1 (v_bs, h_i).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int half;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        if (half == 0)
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
        else
            glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
        common_perspective(80.0, 0.5, 0.5, 30.0);
        glTranslatef(0.0f, -1.2f, -3.0f);
        glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
        light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.8f, 0.8f, 1.0f);

        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.25f, 0.4f, 1.0f);
        draw_floor(128, 14.0f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.3f, 0.2f, 1.0f);
        draw_sphere_at(-0.9f, 0.5f, -1.0f, 0.5f);
        draw_sphere_at(0.9f, 0.5f, -1.0f, 0.5f);
        draw_sphere_at(0.0f, 0.5f, 0.0f, 0.5f);
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
