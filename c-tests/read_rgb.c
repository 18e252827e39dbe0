/*
 * read_rgb.c - glReadPixels(GL_RGB, GL_UNSIGNED_BYTE) with
 * GL_PACK_ALIGNMENT.  The demo scene is read back as three vertical strips
 * of widths 85, 85 and 86 (rows of 255, 255 and 258 bytes): the first with
 * GL_PACK_ALIGNMENT 1 (tightly packed), the second with 4 (rows padded to
 * 256 bytes), the third with 8 (rows padded to 264 bytes).  The program
 * unpacks each with its own stride into an RGBA image (alpha 255) for the
 * PNG.  OpenGL 1.5 sections 4.3.2 and 3.6.1 (pixel storage modes).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const int xs[3] = { 0, 85, 170 }, ws[3] = { 85, 85, 86 }, al[3] = { 1, 4, 8 };
    const char *out = common_output(argc, argv);
    unsigned char *buf, *img, *strip;
    OSMesaContext ctx;
    int s, x, y, rc;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    img = (unsigned char *)calloc(CT_W * CT_H, 4);
    strip = (unsigned char *)malloc(264 * CT_H);
    if (!img || !strip)
        return 1;
    draw_demo_scene();
    glFinish();
    for (s = 0; s < 3; s++) {
        int stride = ws[s] * 3;
        stride = (stride + al[s] - 1) / al[s] * al[s];
        memset(strip, 0xEE, 264 * CT_H);
        glPixelStorei(GL_PACK_ALIGNMENT, al[s]);
        glReadPixels(xs[s], 0, ws[s], CT_H, GL_RGB, GL_UNSIGNED_BYTE, strip);
        for (y = 0; y < CT_H; y++) {
            for (x = 0; x < ws[s]; x++) {
                const unsigned char *p = strip + (size_t)y * stride + (size_t)x * 3;
                unsigned char *d = img + ((size_t)y * CT_W + xs[s] + x) * 4;
                d[0] = p[0];
                d[1] = p[1];
                d[2] = p[2];
                d[3] = 255;
            }
        }
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    rc = common_end_image(ctx, buf, CT_W, CT_H, out, img, 1);
    free(strip);
    free(img);
    return rc;
}
