// BACKGROUND 0 0 0
/*
 * read_depth.c - glReadPixels(GL_DEPTH_COMPONENT, GL_FLOAT).  A scene of
 * lit spheres, a torus and a tilted plane under glOrtho (so window depth
 * is linear in eye z) with the near and far planes close around it, 24-bit
 * depth buffer.  The depth is read back and written as grey,
 * 255 * (1 - depth) rounded, with alpha 255: near is bright, the cleared
 * far value 1.0 is black.  OpenGL 1.5 section 4.3.2.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf, *img;
    float *depth;
    OSMesaContext ctx;
    int i, rc;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    img = (unsigned char *)malloc(CT_W * CT_H * 4);
    depth = (float *)malloc(CT_W * CT_H * sizeof(float));
    if (!img || !depth)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-2.0, 2.0, -2.0, 2.0, -1.6, 1.6);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glPushMatrix();
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -0.4f);
    draw_grid(16, 3.6f);
    glPopMatrix();
    draw_sphere_at(-0.9f, 0.8f, 0.3f, 0.7f);
    draw_sphere_at(0.9f, 0.9f, -0.6f, 0.6f);
    glPushMatrix();
    glTranslatef(0.2f, -0.9f, 0.5f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    draw_torus(0.3f, 0.7f, 24, 48);
    glPopMatrix();
    glFinish();
    glReadPixels(0, 0, CT_W, CT_H, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    for (i = 0; i < CT_W * CT_H; i++) {
        float d = depth[i];
        int g;
        if (d < 0.0f)
            d = 0.0f;
        if (d > 1.0f)
            d = 1.0f;
        g = (int)floor(255.0 * (1.0 - d) + 0.5);
        img[i * 4] = (unsigned char)g;
        img[i * 4 + 1] = (unsigned char)g;
        img[i * 4 + 2] = (unsigned char)g;
        img[i * 4 + 3] = 255;
    }
    rc = common_end_image(ctx, buf, CT_W, CT_H, out, img, 1);
    free(depth);
    free(img);
    return rc;
}
