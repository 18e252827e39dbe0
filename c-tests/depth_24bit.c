/*
 * depth_24bit.c - the scene of depth_16bit.c with a 24-bit depth buffer
 * (GL_DEPTH_BITS must be 24): the gap between the orange and the blue
 * panel is now about 25 depth steps, so the orange one stays in front.
 * OpenGL 1.5 section 4.1.6.
 */
#define CT_DEPTH_BITS 24
#include "depth_16bit.c"
