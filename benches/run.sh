#!/usr/bin/env bash
# gl_lite benchmarks (issue 6): gl_lite against Mesa OSMesa llvmpipe (1 and 2 threads).
#
#   bash benches/run.sh               # timed table -> target/bench/results.md, results.csv, runs.csv
#   bash benches/run.sh --callgrind   # single-threaded instruction counts -> target/bench/callgrind.md
#
# Builds the library (cargo build --release), compiles every benches/scenes/*.c program against
# gl_lite (-Iinclude -Ltarget/release -lgl_lite) and against Mesa (-lOSMesa), checks the gl_lite
# images against llvmpipe, then runs the scenes round-robin across the configurations and prints
# median times, ratios and peak memory. Needs cargo, cc, python3, libosmesa6-dev (and valgrind for
# --callgrind). Knobs (environment): BENCH_RUNS=5 rounds, BENCH_TIMEOUT=120 s per run,
# BENCH_SCENES=a,d (subset), BENCH_FRAMES (frames per timed run), BENCH_QUIET=25 (wait for and
# redo runs disturbed by other processes above 25 % CPU), GL_LITE_THREADS (passed to
# gl_lite), BENCH_CALLGRIND_TIMEOUT=600, CC. Benchmarks are not tests: nothing here runs under
# cargo test. Scenes whose gl_lite build or run fails (a feature not implemented yet) show
# "n/a (not implemented)".
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
exec python3 benches/bench.py "$@"
