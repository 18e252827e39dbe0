/*
 * bench_common.h - helpers shared by the gl_lite benchmark scenes (issue 6).
 *
 * Header-only, one translation unit per scene, built unchanged against
 * Mesa's headers and gl_lite's:
 *     cc -O2 scene.c -lOSMesa -lm
 *     cc -O2 -Iinclude scene.c -Ltarget/release -lgl_lite -lm
 *
 * Every scene is `scene OUTPUT.png|- [FRAMES] [DETAIL]`:
 *   - OUTPUT.png: the last frame is written there with write_png() from
 *     c-tests/common.h; "-" writes nothing (the timed runs);
 *   - FRAMES: number of frames rendered (default per scene);
 *   - DETAIL: a scene-specific size knob (spheres per side of the grid
 *     scenes), used to shrink the work under valgrind.
 * Each frame is timed with clock_gettime(CLOCK_MONOTONIC) from before its
 * first GL call to after its glFinish.  On success the scene prints
 * key=value lines on stdout, among them `frame_ms=<median frame time>` and
 * `peak_rss_kib=<VmHWM>`, and exits 0.  A GL error (glGetError after the
 * set-up, after the first frame and at the end) is reported on stderr and
 * makes it exit 3; other failures exit 1 (set-up) or 2 (usage).
 *
 * Frames are rendered through the non-inlined function bench_frame(), so
 * that `valgrind --tool=callgrind --dump-before=bench_frame
 * --dump-after=bench_frame` can separate per-frame instruction counts from
 * start-up and tear-down.
 */
#ifndef GL_LITE_BENCH_COMMON_H
#define GL_LITE_BENCH_COMMON_H

#define _POSIX_C_SOURCE 199309L
#include "../../c-tests/common.h"
#include <time.h>

#define BENCH_MAX_FRAMES 10000
#define BENCH_EXIT_SETUP 1
#define BENCH_EXIT_USAGE 2
#define BENCH_EXIT_GL_ERROR 3

#if defined(__clang__)
#define BENCH_NOINLINE __attribute__((noinline, used))
#elif defined(__GNUC__)
#define BENCH_NOINLINE __attribute__((noinline, noclone, used))
#else
#define BENCH_NOINLINE
#endif

/* Parsed command line. */
typedef struct {
    const char *output; /* NULL when "-" */
    int frames;
    int detail;
} BenchArgs;

/* Parses `prog OUTPUT.png|- [FRAMES] [DETAIL]`; returns 0 on success. */
static CT_UNUSED int bench_args(int argc, char **argv, int default_frames, int default_detail, BenchArgs *a)
{
    a->output = NULL;
    a->frames = default_frames;
    a->detail = default_detail;
    if (argc < 2 || argc > 4) {
        fprintf(stderr, "usage: %s OUTPUT.png|- [FRAMES (default %d)] [DETAIL (default %d)]\n",
                argc > 0 ? argv[0] : "scene", default_frames, default_detail);
        return 1;
    }
    if (strcmp(argv[1], "-") != 0)
        a->output = argv[1];
    if (argc > 2)
        a->frames = atoi(argv[2]);
    if (argc > 3)
        a->detail = atoi(argv[3]);
    if (a->frames < 1 || a->frames > BENCH_MAX_FRAMES || a->detail < 1) {
        fprintf(stderr, "%s: bad FRAMES or DETAIL\n", argv[0]);
        return 1;
    }
    return 0;
}

/* Monotonic time in milliseconds. */
static CT_UNUSED double bench_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1.0e6;
}

/* One frame: draw() then glFinish().  Not inlined (see the file comment). */
BENCH_NOINLINE void bench_frame(void (*draw)(void));
BENCH_NOINLINE void bench_frame(void (*draw)(void))
{
    draw();
    glFinish();
}

static int bench_cmp_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

/* Peak resident set size of this process (VmHWM) in KiB, or -1. */
static CT_UNUSED long bench_peak_rss_kib(void)
{
    char line[256];
    long kib = -1;
    FILE *f = fopen("/proc/self/status", "r");
    if (!f)
        return -1;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "VmHWM:", 6) == 0) {
            kib = atol(line + 6);
            break;
        }
    }
    fclose(f);
    return kib;
}

/* Reports pending GL errors with a label; returns non-zero if there were any. */
static CT_UNUSED int bench_check(const char *where)
{
    if (common_gl_errors(where)) {
        fprintf(stderr, "bench: GL error %s (feature not implemented?)\n", where);
        return 1;
    }
    return 0;
}

/* Prints the renderer (so the runner can tell which library really ran). */
static CT_UNUSED void bench_print_renderer(void)
{
    const GLubyte *r = glGetString(GL_RENDERER);
    const GLubyte *v = glGetString(GL_VERSION);
    printf("renderer=%s\n", r ? (const char *)r : "?");
    printf("version=%s\n", v ? (const char *)v : "?");
}

/*
 * Renders frames frames of draw (each through bench_frame), checks for GL
 * errors after the first one, and prints the timing lines.  Returns 0 or
 * BENCH_EXIT_GL_ERROR.
 */
static CT_UNUSED int bench_run(int frames, void (*draw)(void))
{
    static double t[BENCH_MAX_FRAMES], sorted[BENCH_MAX_FRAMES];
    double total = 0.0, median;
    int i;
    for (i = 0; i < frames; i++) {
        double t0 = bench_now_ms();
        bench_frame(draw);
        t[i] = bench_now_ms() - t0;
        total += t[i];
        if (i == 0 && bench_check("after the first frame"))
            return BENCH_EXIT_GL_ERROR;
    }
    memcpy(sorted, t, sizeof(double) * (size_t)frames);
    qsort(sorted, (size_t)frames, sizeof(double), bench_cmp_double);
    if (frames % 2)
        median = sorted[frames / 2];
    else
        median = 0.5 * (sorted[frames / 2 - 1] + sorted[frames / 2]);
    printf("frames=%d\n", frames);
    printf("first_ms=%.3f\n", t[0]);
    printf("min_ms=%.3f\n", sorted[0]);
    printf("mean_ms=%.3f\n", total / frames);
    printf("frame_ms=%.3f\n", median);
    return 0;
}

/*
 * Ends a scene: checks GL errors, writes img (w x h RGBA, bottom row first)
 * to out unless out is NULL, prints peak_rss_kib, destroys the context and
 * frees buf.  Returns the exit code.
 */
static CT_UNUSED int bench_end(OSMesaContext ctx, unsigned char *buf, int w, int h, const char *out,
                               const unsigned char *img)
{
    int rc = 0;
    glFinish();
    if (bench_check("at the end"))
        rc = BENCH_EXIT_GL_ERROR;
    if (rc == 0 && out && write_png(out, w, h, img, 1))
        rc = BENCH_EXIT_SETUP;
    printf("peak_rss_kib=%ld\n", bench_peak_rss_kib());
    fflush(stdout);
    OSMesaDestroyContext(ctx);
    free(buf);
    return rc;
}

#endif /* GL_LITE_BENCH_COMMON_H */
