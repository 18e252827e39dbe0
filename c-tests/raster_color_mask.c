// BACKGROUND 255 0 76
/*
 * raster_color_mask.c - glColorMask.  After the standard clear, a second
 * glClear to white with glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE)
 * changes only the red channel of the whole buffer: the background
 * becomes (255, 0, 76).  Then four lit white spheres with diffuse alpha 0.5:
 *   top left:     mask R only;
 *   top right:    mask G and B only;
 *   bottom left:  mask R, G, B but not A (alpha stays 255);
 *   bottom right: all masked off - nothing drawn, but the sphere still
 *                 writes depth, hiding part of a smaller sphere drawn
 *                 behind it afterwards with all channels on.
 * OpenGL 1.5 section 4.2.2.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int q;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 0.5f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 0.5f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 0.5f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    common_ortho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);

    for (q = 0; q < 4; q++) {
        if (q == 0)
            glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
        else if (q == 1)
            glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
        else if (q == 2)
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        else
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        draw_sphere_at(q % 2 ? 1.0f : -1.0f, q < 2 ? 1.0f : -1.0f, 1.0f, 0.9f);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);
    draw_sphere_at(1.35f, -1.35f, -1.0f, 0.6f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
