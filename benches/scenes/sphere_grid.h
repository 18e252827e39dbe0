/*
 * sphere_grid.h - the vertex-bound benchmark scene shared by scenes a, b,
 * c and f: a DETAIL x DETAIL grid (default 8 x 8 = 64) of lit spheres of
 * 64 slices x 48 stacks (6144 triangles each, 393,216 for 64) in a
 * 512 x 512 RGBA buffer with a 24-bit depth buffer, seen in perspective.
 * Each sphere has its own GL_AMBIENT_AND_DIFFUSE material; the scenes
 * differ only in how the sphere is submitted and in the lighting set-up.
 */
#ifndef GL_LITE_BENCH_SPHERE_GRID_H
#define GL_LITE_BENCH_SPHERE_GRID_H

#include "sphere_mesh.h"

#define GRID_W 512
#define GRID_H 512
#define GRID_SLICES 64
#define GRID_STACKS 48
#define GRID_DEFAULT_FRAMES 10
#define GRID_DEFAULT_SIDE 8

static int grid_side = GRID_DEFAULT_SIDE;
static SphereMesh grid_mesh;

/* Creates the context and the mesh; returns NULL on failure. */
static CT_UNUSED OSMesaContext grid_begin(int side, unsigned char **buf)
{
    OSMesaContext ctx = common_begin(GRID_W, GRID_H, 24, buf);
    if (!ctx)
        return NULL;
    grid_side = side;
    if (sphere_build(&grid_mesh, 0.42f * 8.0f / (GLfloat)side, GRID_SLICES, GRID_STACKS)) {
        fprintf(stderr, "out of memory\n");
        return NULL;
    }
    bench_print_renderer();
    printf("triangles_per_frame=%ld\n", sphere_triangles(&grid_mesh) * side * side);
    return ctx;
}

/* Projection and view: the grid fills most of the square viewport, tilted back. */
static CT_UNUSED void grid_view(void)
{
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    common_perspective(40.0, 1.0, 5.0, 30.0);
    glTranslatef(0.0f, 0.0f, -12.0f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
}

/* Eight coloured positional lights in a ring above the grid, a little linear
 * attenuation, local viewer, separate specular colour. Call after grid_view(). */
static CT_UNUSED void grid_lights_eight(void)
{
    static const GLfloat col[8][3] = {
        { 1.0f, 0.3f, 0.3f }, { 1.0f, 0.7f, 0.2f }, { 0.9f, 0.9f, 0.3f }, { 0.3f, 1.0f, 0.3f },
        { 0.2f, 0.9f, 0.9f }, { 0.3f, 0.4f, 1.0f }, { 0.7f, 0.3f, 1.0f }, { 1.0f, 0.4f, 0.8f } };
    int i;
    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.08f, 0.08f, 0.08f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    for (i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        double a = 2.0 * CT_PI * (i + 0.5) / 8.0;
        light4(l, GL_POSITION, (GLfloat)(4.5 * cos(a)), (GLfloat)(4.5 * sin(a)), (i % 2) ? 1.5f : 3.0f, 1.0f);
        light4(l, GL_DIFFUSE, 0.4f * col[i][0], 0.4f * col[i][1], 0.4f * col[i][2], 1.0f);
        light4(l, GL_SPECULAR, 0.7f * col[i][0], 0.7f * col[i][1], 0.7f * col[i][2], 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.05f);
        glEnable(l);
    }
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

/* The "fastest lighting" case: one directional light, infinite viewer,
 * single specular colour (the defaults). Call after grid_view(). */
static CT_UNUSED void grid_light_one(void)
{
    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.5f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.9f, 0.85f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

/* Clears and draws the grid, calling sphere() for each sphere with its
 * modelview and material set. */
static CT_UNUSED void grid_draw(void (*sphere)(void))
{
    int r, c, n = grid_side;
    GLfloat step = 8.0f / (GLfloat)n;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (r = 0; r < n; r++) {
        for (c = 0; c < n; c++) {
            GLfloat u = n > 1 ? (GLfloat)c / (GLfloat)(n - 1) : 0.5f;
            GLfloat v = n > 1 ? (GLfloat)r / (GLfloat)(n - 1) : 0.5f;
            mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.35f + 0.6f * u, 0.35f + 0.6f * v, 0.95f - 0.6f * u, 1.0f);
            glPushMatrix();
            glTranslatef(-4.0f + step * ((GLfloat)c + 0.5f), -4.0f + step * ((GLfloat)r + 0.5f), 0.0f);
            glRotatef(15.0f * (GLfloat)(r * n + c), 0.3f, 1.0f, 0.2f);
            sphere();
            glPopMatrix();
        }
    }
}

/* Ends a grid scene (see bench_end) and frees the mesh. */
static CT_UNUSED int grid_end(OSMesaContext ctx, unsigned char *buf, const char *out)
{
    int rc = bench_end(ctx, buf, GRID_W, GRID_H, out, buf);
    sphere_free(&grid_mesh);
    return rc;
}

#endif /* GL_LITE_BENCH_SPHERE_GRID_H */
