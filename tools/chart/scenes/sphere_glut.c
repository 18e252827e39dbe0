/* The glutSolidSphere tessellation sweep: scene (a) (params.h, SPH_*) drawn with
 * glutSolidSphere(radius, SLICES, SLICES). A classic GLUT program: under gl_lite's headless GLUT
 * (no DISPLAY) or under freeglut + Mesa on an X server (the reference). The display callback
 * renders all the frames, reads the last one back with glReadPixels, writes it and exits.
 * Double-buffered and never swapped: the frames are read from the back buffer (Mesa's softpipe
 * under GLX fails to read a single-buffered window's front buffer, X_GetImage BadMatch). */
#include <GL/glut.h>
#include "chart_common.h"

static struct chart_args args;

static void display(void)
{
    const float lights[] = {SPH_LIGHTS};
    const float mat[] = {SPH_MATERIAL};
    const float model[] = {SPH_MODEL};
    const float g[] = {SPH_GEOM};
    unsigned char *buf = calloc((size_t)args.size * (size_t)args.size, 4);
    int f, bad;
    if (!buf)
        exit(1);
    glViewport(0, 0, args.size, args.size);
    chart_projection();
    chart_lighting(lights, SPH_NLIGHTS, mat, model);
    for (f = 0; f < args.frames; f++) {
        chart_frame_start(f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        chart_place(g[0], g[1]);
        glutSolidSphere(g[2], args.slices, args.slices);
        glFinish();
    }
    chart_report();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, args.size, args.size, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    bad = chart_gl_ok("sphere_glut");
    bad |= chart_write_ppm(args.out, buf, args.size, args.size);
    free(buf);
    exit(bad);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    args = chart_parse(argc, argv, SPH_SLICES);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(args.size, args.size);
    glutCreateWindow("chart sphere_glut");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
