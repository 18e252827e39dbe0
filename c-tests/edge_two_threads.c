/*
 * edge_two_threads.c - two contexts in two threads at once (issue 7).  The
 * current context is per thread (as in Mesa): two threads each create their
 * own OSMesa context and buffer, wait for each other, then render at the same
 * time, 40 frames each, with different state (left: a sphere lit by a warm
 * directional light, depth test on; right: a sphere lit by a cool spotlight
 * with GL_NORMALIZE under a non-uniform scale, depth test off).  Any state shared between the contexts would show in the final frames,
 * which the main thread puts side by side.
 */
#include "edge_common.h"
#include <pthread.h>

#define HALF (CT_W / 2)
#define FRAMES 40

struct job {
    int which;
    unsigned char *pixels;
    int ok;
};

static pthread_barrier_t start;

static void scene(int which, int frame)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    edge_lighting();
    if (which == 0) {
        glEnable(GL_DEPTH_TEST);
        glShadeModel(GL_SMOOTH);
        light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.8f, 0.5f, 1.0f);
        light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
        glRotatef((GLfloat)frame * 3.0f, 0.0f, 1.0f, 0.0f);
        draw_sphere(0.8f, 32, 16);
    } else {
        glDisable(GL_DEPTH_TEST);
        glShadeModel(GL_SMOOTH);
        glEnable(GL_NORMALIZE);
        light4(GL_LIGHT0, GL_DIFFUSE, 0.4f, 0.7f, 1.0f, 1.0f);
        light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.5f, 2.0f, 1.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0f);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
        {
            GLfloat dir[3] = { 0.25f, -0.25f, -1.0f };
            glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        }
        glScalef(2.0f, 0.5f, 1.0f);
        glRotatef((GLfloat)frame * -2.0f, 1.0f, 0.0f, 0.0f);
        draw_sphere(0.45f, 24, 12);
    }
}

static void *render(void *arg)
{
    struct job *job = (struct job *)arg;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int f;

    job->ok = 0;
    pthread_barrier_wait(&start);
    if (!ctx || !OSMesaMakeCurrent(ctx, job->pixels, GL_UNSIGNED_BYTE, HALF, CT_H)) {
        fprintf(stderr, "thread %d: no context\n", job->which);
        return NULL;
    }
    glViewport(0, 0, HALF, CT_H);
    glClearColor(0.2f, 0.0f, 0.3f, 1.0f);
    for (f = 0; f < FRAMES; f++) {
        glLoadIdentity();
        scene(job->which, f);
        glFinish();
    }
    job->ok = glGetError() == GL_NO_ERROR;
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return NULL;
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf, *img;
    OSMesaContext ctx;
    pthread_t threads[2];
    struct job jobs[2];
    int i, y;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    img = (unsigned char *)calloc((size_t)CT_W * CT_H, 4);
    if (!img)
        return 1;
    pthread_barrier_init(&start, NULL, 2);
    for (i = 0; i < 2; i++) {
        jobs[i].which = i;
        jobs[i].pixels = (unsigned char *)calloc((size_t)HALF * CT_H, 4);
        if (!jobs[i].pixels || pthread_create(&threads[i], NULL, render, &jobs[i]) != 0)
            return 1;
    }
    for (i = 0; i < 2; i++)
        pthread_join(threads[i], NULL);
    for (i = 0; i < 2; i++) {
        if (!jobs[i].ok) {
            fprintf(stderr, "thread %d failed\n", i);
            return 1;
        }
        for (y = 0; y < CT_H; y++)
            memcpy(img + ((size_t)y * CT_W + (size_t)i * HALF) * 4, jobs[i].pixels + (size_t)y * HALF * 4,
                   (size_t)HALF * 4);
        free(jobs[i].pixels);
    }
    pthread_barrier_destroy(&start);
    i = common_end_image(ctx, buf, CT_W, CT_H, out, img, 1);
    free(img);
    return i;
}
