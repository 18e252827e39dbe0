/*
 * params.h - the parameters of the chart's lighting scenes, the one place the C side keeps them.
 *
 * tools/chart/src/params.rs holds the same numbers for the analytic ground truth; its test
 * `params_h_matches_rust` parses this file and fails if any value differs or is missing.
 * Every value list below is a plain comma-separated list of numbers (no expressions).
 *
 * Layouts (all lights are given in eye coordinates: they are set with an identity modelview):
 *   LIGHT (24): position[4], ambient[4], diffuse[4], specular[4], spot_direction[3],
 *               spot_exponent, spot_cutoff, constant, linear, quadratic attenuation
 *   MATERIAL (17): ambient[4], diffuse[4], specular[4], emission[4], shininess (front and back)
 *   MODEL (6): light-model ambient[4], local_viewer, separate_specular_color
 * The modelview of the surface is glTranslatef(0, 0, -DIST) then glRotatef(TILT, 1, 0, 0).
 */
#ifndef CHART_PARAMS_H
#define CHART_PARAMS_H

/* glFrustum(left, right, bottom, top, near, far); every scene is square. */
#define FRUSTUM -0.5, 0.5, -0.5, 0.5, 1.0, 20.0
/* Clear colour (RGB); alpha is 1. */
#define CLEAR_RGB 0.0, 0.0, 0.0

/* (a) One coarse sphere, a close positional light, a sharp highlight, local viewer.
 * GEOM: distance, tilt (degrees), radius. The slice count is the program's argument
 * (stacks = slices); the scene "sphere" uses SPH_SLICES. */
#define SPH_GEOM 3.0, -60.0, 1.0
#define SPH_SLICES 16
#define SPH_NLIGHTS 1
#define SPH_LIGHTS \
    1.2, 1.0, -1.2, 1.0,   0.0, 0.0, 0.0, 1.0,   0.8, 0.8, 0.8, 1.0,   1.0, 1.0, 1.0, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0
#define SPH_MATERIAL \
    0.2, 0.1, 0.1, 1.0,   0.7, 0.2, 0.2, 1.0,   0.9, 0.9, 0.9, 1.0,   0.0, 0.0, 0.0, 1.0,   80.0
#define SPH_MODEL 0.2, 0.2, 0.2, 1.0, 1.0, 0.0

/* (b) A large tilted plane of PLN quads, a close local light and a spotlight.
 * GEOM: distance, tilt (degrees), half extent, quads per side. */
#define PLN_GEOM 3.0, -55.0, 2.0, 2.0
#define PLN_NLIGHTS 2
#define PLN_LIGHTS \
    0.3, 0.5, -2.7, 1.0,   0.0, 0.0, 0.0, 1.0,   0.9, 0.8, 0.6, 1.0,   1.0, 1.0, 1.0, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.5, \
    -1.0, 1.5, -2.0, 1.0,   0.0, 0.0, 0.0, 1.0,   0.2, 0.4, 0.9, 1.0,   0.5, 0.5, 0.5, 1.0, \
    0.2, -1.156, -1.49, 8.0, 25.0,   1.0, 0.0, 0.0
#define PLN_MATERIAL \
    0.2, 0.2, 0.2, 1.0,   0.6, 0.6, 0.6, 1.0,   0.8, 0.8, 0.8, 1.0,   0.0, 0.0, 0.0, 1.0,   40.0
#define PLN_MODEL 0.2, 0.2, 0.2, 1.0, 1.0, 0.0

/* (c) Eight lights of every kind on a sphere, local viewer, separate specular colour.
 * GEOM: distance, tilt (degrees), radius, slices (= stacks). */
#define EGT_GEOM 3.0, -30.0, 1.0, 32.0
#define EGT_NLIGHTS 8
#define EGT_LIGHTS \
    0.5, 0.5, 1.0, 0.0,    0.05, 0.05, 0.05, 1.0,  0.3, 0.3, 0.3, 1.0,  0.5, 0.5, 0.5, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0, \
    -1.5, 1.0, -1.5, 1.0,  0.05, 0.0, 0.0, 1.0,    0.7, 0.2, 0.1, 1.0,  0.6, 0.3, 0.3, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.3, 0.0, \
    1.5, -1.0, -1.0, 1.0,  0.0, 0.05, 0.0, 1.0,    0.1, 0.7, 0.2, 1.0,  0.3, 0.6, 0.3, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.2, \
    0.0, 2.0, -1.0, 1.0,   0.0, 0.0, 0.05, 1.0,    0.2, 0.3, 0.9, 1.0,  0.4, 0.4, 0.9, 1.0, \
    0.0, -1.0, -1.0, 4.0, 30.0,   1.0, 0.0, 0.0, \
    -1.0, 0.0, 0.3, 0.0,   0.0, 0.0, 0.0, 1.0,     0.3, 0.3, 0.0, 1.0,  0.2, 0.2, 0.0, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0, \
    0.0, 0.0, 0.0, 1.0,    0.0, 0.0, 0.0, 1.0,     0.1, 0.1, 0.1, 1.0,  0.4, 0.4, 0.4, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   1.0, 0.0, 0.0, \
    2.0, 2.0, -3.0, 1.0,   0.0, 0.0, 0.0, 1.0,     0.6, 0.1, 0.6, 1.0,  0.6, 0.2, 0.6, 1.0, \
    -2.0, -2.0, 0.0, 2.0, 45.0,   1.0, 0.0, 0.0, \
    0.0, -2.0, -2.0, 1.0,  0.0, 0.03, 0.03, 1.0,   0.1, 0.5, 0.5, 1.0,  0.2, 0.5, 0.5, 1.0, \
    0.0, 0.0, -1.0, 0.0, 180.0,   0.5, 0.2, 0.1
#define EGT_MATERIAL \
    0.3, 0.3, 0.3, 1.0,   0.6, 0.6, 0.6, 1.0,   0.7, 0.7, 0.7, 1.0,   0.05, 0.0, 0.05, 1.0,   30.0
#define EGT_MODEL 0.1, 0.1, 0.1, 1.0, 1.0, 1.0

#endif
