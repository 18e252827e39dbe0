/*
 * b_display_list.c - issue 6 scene (b): the geometry and lighting of
 * scene (a), with the sphere compiled once into a display list
 * (glNewList(GL_COMPILE) around the immediate-mode calls) and drawn with
 * glCallList 64 times a frame (OpenGL 1.5 section 5.4).  The material and
 * modelview changes stay outside the list.
 *
 * usage: b_display_list OUTPUT.png|- [FRAMES (10)] [SPHERES PER SIDE (8)]
 */
#include "sphere_grid.h"

static GLuint list;

static void sphere(void)
{
    glCallList(list);
}

static void draw(void)
{
    grid_draw(sphere);
}

int main(int argc, char **argv)
{
    BenchArgs a;
    unsigned char *buf;
    OSMesaContext ctx;
    double t0;
    int rc;

    if (bench_args(argc, argv, GRID_DEFAULT_FRAMES, GRID_DEFAULT_SIDE, &a))
        return BENCH_EXIT_USAGE;
    ctx = grid_begin(a.detail, &buf);
    if (!ctx)
        return BENCH_EXIT_SETUP;
    grid_view();
    grid_lights_eight();
    t0 = bench_now_ms();
    list = glGenLists(1);
    if (list == 0) {
        fprintf(stderr, "glGenLists returned 0\n");
        bench_check("in glGenLists");
        return BENCH_EXIT_GL_ERROR;
    }
    glNewList(list, GL_COMPILE);
    sphere_draw_immediate(&grid_mesh);
    glEndList();
    if (bench_check("compiling the display list"))
        return BENCH_EXIT_GL_ERROR;
    if (!glIsList(list)) {
        fprintf(stderr, "glIsList is false after glEndList\n");
        return BENCH_EXIT_GL_ERROR;
    }
    printf("setup_ms=%.3f\n", bench_now_ms() - t0);
    rc = bench_run(a.frames, draw);
    if (rc)
        return rc;
    glDeleteLists(list, 1);
    return grid_end(ctx, buf, a.output);
}
