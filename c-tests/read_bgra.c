/*
 * read_bgra.c - glReadPixels(GL_BGRA, GL_UNSIGNED_BYTE) (GL_BGRA =
 * 0x80E1, OpenGL 1.2) with GL_PACK_ROW_LENGTH.  The demo scene is read
 * back as a left and a right half (128 x 256 each) straight into one
 * 256-pixel-wide BGRA image: GL_PACK_ROW_LENGTH 256, the right half's
 * pointer offset by 128 pixels.  The program swaps B and R to RGBA for
 * the PNG.  OpenGL 1.5 sections 4.3.2 and 3.6.1.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf, *img;
    OSMesaContext ctx;
    int i, rc;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    img = (unsigned char *)calloc(CT_W * CT_H, 4);
    if (!img)
        return 1;
    draw_demo_scene();
    glFinish();
    glPixelStorei(GL_PACK_ROW_LENGTH, CT_W);
    glReadPixels(0, 0, 128, CT_H, GL_BGRA, GL_UNSIGNED_BYTE, img);
    glReadPixels(128, 0, 128, CT_H, GL_BGRA, GL_UNSIGNED_BYTE, img + 128 * 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    for (i = 0; i < CT_W * CT_H; i++) {
        unsigned char t = img[i * 4];
        img[i * 4] = img[i * 4 + 2];
        img[i * 4 + 2] = t;
    }
    rc = common_end_image(ctx, buf, CT_W, CT_H, out, img, 1);
    free(img);
    return rc;
}
