/*
 * read_rgba.c - glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE).  The standard
 * demo scene is rendered, then read back in four 128 x 128 quadrant reads
 * (x, y offsets) into a separate image, which is what the PNG shows; the
 * image is bottom row first, as glReadPixels returns it.
 * OpenGL 1.5 section 4.3.2 (ReadPixels).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf, *img, *tile;
    OSMesaContext ctx;
    int q, y, rc;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    img = (unsigned char *)calloc(CT_W * CT_H, 4);
    tile = (unsigned char *)malloc(128 * 128 * 4);
    if (!img || !tile)
        return 1;
    draw_demo_scene();
    glFinish();
    for (q = 0; q < 4; q++) {
        int x0 = (q % 2) * 128, y0 = (q / 2) * 128;
        glReadPixels(x0, y0, 128, 128, GL_RGBA, GL_UNSIGNED_BYTE, tile);
        for (y = 0; y < 128; y++)
            memcpy(img + ((size_t)(y0 + y) * CT_W + x0) * 4, tile + (size_t)y * 128 * 4, 128 * 4);
    }
    rc = common_end_image(ctx, buf, CT_W, CT_H, out, img, 1);
    free(tile);
    free(img);
    return rc;
}
