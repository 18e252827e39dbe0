/*
 * d_fill_1080p.c - issue 6 scene (d): fill-bound.  1920 x 1080 RGBA with a
 * 24-bit depth buffer; six lit spheres (64 x 48, immediate mode, back faces
 * culled) on the view axis, each so large and close that its front half
 * covers the whole screen, drawn back to front with the depth test on: six
 * layers of shaded, depth-tested, depth-passing fragments per pixel
 * (about 12.4 million a frame) for only 37k triangles.  Three positional
 * lights, Gouraud shading (OpenGL 1.5 sections 2.14, 3.5.1, 4.1.5).
 *
 * usage: d_fill_1080p OUTPUT.png|- [FRAMES (10)] [LAYERS (6)]
 */
#include "sphere_mesh.h"

#define FILL_W 1920
#define FILL_H 1080

static SphereMesh mesh;
static int layers = 6;

static void draw(void)
{
    int k;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (k = layers - 1; k >= 0; k--) {
        GLfloat d = 3.0f + (GLfloat)k, r = 0.72f * d;
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f + 0.12f * (GLfloat)k, 0.8f - 0.1f * (GLfloat)k,
             0.4f + 0.08f * (GLfloat)(k % 3), 1.0f);
        glPushMatrix();
        glTranslatef((GLfloat)(0.04 * d * cos(1.3 * k)), (GLfloat)(0.04 * d * sin(1.3 * k)), -d);
        glRotatef(90.0f + 23.0f * (GLfloat)k, 1.0f, 0.2f * (GLfloat)k, 0.0f);
        glScalef(r, r, r);
        sphere_draw_immediate(&mesh);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    BenchArgs a;
    unsigned char *buf;
    OSMesaContext ctx;
    int rc;

    if (bench_args(argc, argv, 10, 6, &a))
        return BENCH_EXIT_USAGE;
    layers = a.detail;
    ctx = common_begin(FILL_W, FILL_H, 24, &buf);
    if (!ctx)
        return BENCH_EXIT_SETUP;
    if (sphere_build(&mesh, 1.0f, 64, 48)) {
        fprintf(stderr, "out of memory\n");
        return BENCH_EXIT_SETUP;
    }
    bench_print_renderer();
    printf("triangles_per_frame=%ld\n", sphere_triangles(&mesh) * layers);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    common_perspective(40.0, (double)FILL_W / FILL_H, 0.5, 30.0);
    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -2.0f, 2.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.75f, 0.7f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, 2.5f, -1.0f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.3f, 0.6f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.3f, 0.4f, 0.8f, 1.0f);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT2, GL_POSITION, 0.0f, 3.0f, -1.0f, 1.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.3f, 0.25f, 0.1f, 1.0f);
    glEnable(GL_LIGHT2);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    if (bench_check("in the set-up"))
        return BENCH_EXIT_GL_ERROR;

    rc = bench_run(a.frames, draw);
    if (rc)
        return rc;
    rc = bench_end(ctx, buf, FILL_W, FILL_H, a.output, buf);
    sphere_free(&mesh);
    return rc;
}
