/* Scene (a) and the gluSphere tessellation sweep: one sphere (gluSphere, SLICES slices and
 * stacks, default SPH_SLICES) under a close positional light with a sharp highlight.
 * Parameters: params.h, SPH_*. */
// LINK -lGLU
#include <GL/glu.h>
#define SCENE_DEFAULT_SLICES SPH_SLICES
#include "osmesa_main.h"

static GLUquadric *quad;

static void scene_setup(const struct chart_args *a)
{
    const float lights[] = {SPH_LIGHTS};
    const float mat[] = {SPH_MATERIAL};
    const float model[] = {SPH_MODEL};
    (void)a;
    chart_lighting(lights, SPH_NLIGHTS, mat, model);
    quad = gluNewQuadric();
}

static void scene_draw(const struct chart_args *a)
{
    const float g[] = {SPH_GEOM};
    chart_place(g[0], g[1]);
    gluSphere(quad, g[2], a->slices, a->slices);
}
