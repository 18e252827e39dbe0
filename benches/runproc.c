/*
 * runproc.c - run one command, report its wall time and peak memory.
 *
 *     runproc RESULT_FILE PROGRAM [ARGS...]
 *
 * Forks, execs PROGRAM, waits for it with wait4() and writes to RESULT_FILE:
 *     wall_ms=<spawn to exit, CLOCK_MONOTONIC>
 *     maxrss_kib=<ru_maxrss of the child>
 *     status=exit <code> | signal <number>
 * then exits with the child's exit code (128 + signal if it was killed).
 *
 * Why not Python's resource/os.wait4 directly: on exec Linux keeps the
 * larger of the old and new address space's high-water mark in the
 * process's maxrss, so a child forked from the (large) Python runner would
 * report at least the runner's own peak.  This helper is a few hundred KiB,
 * below anything a GL program uses.  /usr/bin/time -f %M gives the same
 * number but its wall time has only 10 ms resolution.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1.0e6;
}

int main(int argc, char **argv)
{
    struct rusage ru;
    double t0, t1;
    pid_t pid;
    int st = 0, code;
    FILE *f;

    if (argc < 3) {
        fprintf(stderr, "usage: %s RESULT_FILE PROGRAM [ARGS...]\n", argv[0]);
        return 125;
    }
    t0 = now_ms();
    pid = fork();
    if (pid < 0) {
        perror("runproc: fork");
        return 126;
    }
    if (pid == 0) {
        execvp(argv[2], argv + 2);
        fprintf(stderr, "runproc: cannot run %s: %s\n", argv[2], strerror(errno));
        _exit(127);
    }
    memset(&ru, 0, sizeof ru);
    while (wait4(pid, &st, 0, &ru) < 0) {
        if (errno != EINTR) {
            perror("runproc: wait4");
            return 126;
        }
    }
    t1 = now_ms();
    if (WIFSIGNALED(st))
        code = 128 + WTERMSIG(st);
    else
        code = WEXITSTATUS(st);
    f = fopen(argv[1], "w");
    if (!f) {
        perror("runproc: result file");
        return 126;
    }
    fprintf(f, "wall_ms=%.3f\n", t1 - t0);
    fprintf(f, "maxrss_kib=%ld\n", (long)ru.ru_maxrss);
    if (WIFSIGNALED(st))
        fprintf(f, "status=signal %d\n", WTERMSIG(st));
    else
        fprintf(f, "status=exit %d\n", WEXITSTATUS(st));
    fclose(f);
    return code;
}
