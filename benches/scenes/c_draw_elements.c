/*
 * c_draw_elements.c - issue 6 scene (c): the geometry and lighting of
 * scene (a) from client vertex arrays: glVertexPointer and glNormalPointer
 * over the sphere's 3136 shared vertices, one
 * glDrawElements(GL_TRIANGLES, 18432, GL_UNSIGNED_SHORT) per sphere
 * (OpenGL 1.5 section 2.8).  The triangles are the decomposition of
 * scene (a)'s strips, so the image is the same.
 *
 * usage: c_draw_elements OUTPUT.png|- [FRAMES (10)] [SPHERES PER SIDE (8)]
 */
#include "sphere_grid.h"

static void sphere(void)
{
    sphere_draw_elements(&grid_mesh);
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
    int rc;

    if (bench_args(argc, argv, GRID_DEFAULT_FRAMES, GRID_DEFAULT_SIDE, &a))
        return BENCH_EXIT_USAGE;
    ctx = grid_begin(a.detail, &buf);
    if (!ctx)
        return BENCH_EXIT_SETUP;
    grid_view();
    grid_lights_eight();
    sphere_bind_arrays(&grid_mesh);
    if (bench_check("in the set-up (vertex arrays)"))
        return BENCH_EXIT_GL_ERROR;
    rc = bench_run(a.frames, draw);
    if (rc)
        return rc;
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    return grid_end(ctx, buf, a.output);
}
