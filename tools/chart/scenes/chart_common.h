/*
 * chart_common.h - what the chart's scene programs share: arguments, the frame clock, the
 * lighting state from params.h, and the PPM writer.
 *
 * Every program is `prog SIZE FRAMES OUT.ppm [SLICES]`: it renders FRAMES frames of SIZE x SIZE,
 * times them with clock_gettime (the first frame, which pays for warm-up, is excluded when there
 * are two or more), prints `ms_per_frame X` and writes the last frame as a binary PPM (P6, top
 * row first). It exits non-zero on bad arguments or a GL error.
 */
#ifndef CHART_COMMON_H
#define CHART_COMMON_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "params.h"

struct chart_args {
    int size;
    int frames;
    const char *out;
    int slices;
};

/* Parses the arguments; slices defaults to `default_slices`. Exits with status 2 on bad input. */
static struct chart_args chart_parse(int argc, char **argv, int default_slices)
{
    struct chart_args a;
    if (argc < 4) {
        fprintf(stderr, "usage: %s SIZE FRAMES OUT.ppm [SLICES]\n", argv[0]);
        exit(2);
    }
    a.size = atoi(argv[1]);
    a.frames = atoi(argv[2]);
    a.out = argv[3];
    a.slices = argc > 4 ? atoi(argv[4]) : default_slices;
    if (a.size < 1 || a.size > 4096 || a.frames < 1 || a.frames > 100000 || a.slices < 3 ||
        a.slices > 1024) {
        fprintf(stderr, "%s: argument out of range\n", argv[0]);
        exit(2);
    }
    return a;
}

static double chart_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* The frame clock: call chart_frame_start(f) before frame f (0-based), chart_report() after. */
static double chart_t_first, chart_t_steady;
static int chart_frames;

static void chart_frame_start(int f)
{
    double t = chart_now();
    if (f == 0)
        chart_t_first = t;
    if (f == 1)
        chart_t_steady = t;
    chart_frames = f + 1;
}

static void chart_report(void)
{
    double t = chart_now();
    double ms = chart_frames > 1 ? (t - chart_t_steady) * 1000.0 / (chart_frames - 1)
                                 : (t - chart_t_first) * 1000.0;
    printf("ms_per_frame %.6f\n", ms);
    fflush(stdout);
}

static void chart_projection(void)
{
    const double f[6] = {FRUSTUM};
    const float clear[3] = {CLEAR_RGB};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(f[0], f[1], f[2], f[3], f[4], f[5]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(clear[0], clear[1], clear[2], 1.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

/* Sets lights 0..n-1 from the LIGHT layout of params.h (with the current modelview, which the
 * caller keeps at identity so that the values are eye coordinates), the material and the model. */
static void chart_lighting(const float *lights, int n, const float *mat, const float *model)
{
    int i;
    glEnable(GL_LIGHTING);
    for (i = 0; i < n; i++) {
        const float *l = lights + 24 * i;
        GLenum id = GL_LIGHT0 + (GLenum)i;
        glEnable(id);
        glLightfv(id, GL_POSITION, l);
        glLightfv(id, GL_AMBIENT, l + 4);
        glLightfv(id, GL_DIFFUSE, l + 8);
        glLightfv(id, GL_SPECULAR, l + 12);
        glLightfv(id, GL_SPOT_DIRECTION, l + 16);
        glLightf(id, GL_SPOT_EXPONENT, l[19]);
        glLightf(id, GL_SPOT_CUTOFF, l[20]);
        glLightf(id, GL_CONSTANT_ATTENUATION, l[21]);
        glLightf(id, GL_LINEAR_ATTENUATION, l[22]);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l[23]);
    }
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat + 4);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat + 8);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, mat + 12);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, mat[16]);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model[4] != 0.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  model[5] != 0.0f ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
}

/* The surface's modelview: translate by -dist along z, then tilt about x. */
static void chart_place(float dist, float tilt)
{
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -dist);
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
}

/* Writes an RGBA image whose first row is the bottom one as a P6 PPM, top row first. */
static int chart_write_ppm(const char *path, const unsigned char *rgba, int w, int h)
{
    int x, y;
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--)
        for (x = 0; x < w; x++)
            fwrite(rgba + 4 * ((size_t)y * (size_t)w + (size_t)x), 1, 3, f);
    return fclose(f) != 0;
}

/* 0 when no GL error is pending, else prints it and returns 1. */
static int chart_gl_ok(const char *who)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "%s: GL error 0x%04x\n", who, (unsigned)e);
        return 1;
    }
    return 0;
}

#endif
