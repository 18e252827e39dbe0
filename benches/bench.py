#!/usr/bin/env python3
"""gl_lite benchmark runner (issue 6); started by benches/run.sh, Python 3 standard library only.

Compiles every benches/scenes/*.c program twice (against gl_lite and against Mesa's OSMesa), then:

- default mode: renders each scene once per library to compare the images (this also warms the
  caches), then times every scene under gl_lite, llvmpipe with 1 thread and llvmpipe with 2 threads,
  round-robin (one run of each configuration in turn, the order rotated every round), BENCH_RUNS
  rounds. It prints a Markdown table and writes target/bench/results.md, results.csv and runs.csv.
- --callgrind: runs scenes a, e and f once each under `valgrind --tool=callgrind` single-threaded
  (gl_lite with GL_LITE_THREADS=1, llvmpipe with LP_NUM_THREADS=0) with a reduced workload and prints
  instruction counts (Ir) and ratios; writes target/bench/callgrind.md and callgrind.csv.

Environment: BENCH_RUNS (rounds, default 5), BENCH_TIMEOUT (seconds per run, default 120),
BENCH_QUIET (percent, default 0 = off: before each timed run wait up to 30 s for the machine to be
less busy than that, and redo a run during which other processes used more, at most twice),
BENCH_SCENES (comma-separated scene names or letters, e.g. "a,d"), BENCH_FRAMES (frames per run for
every frame-timed scene), BENCH_CALLGRIND_TIMEOUT (default 600), CC (default cc), GL_LITE_THREADS
(passed through to the gl_lite runs; unset = the library's default).
"""

import csv
import datetime
import os
import resource
import shutil
import signal
import statistics
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENE_DIR = ROOT / "benches" / "scenes"
OUT = ROOT / "target" / "bench"
BIN = OUT / "bin"
IMG = OUT / "img"
LOG = OUT / "log"
BUILT_LIB = ROOT / "target" / "release" / "libgl_lite.so"
# The scenes link a snapshot of the library taken at start, so that a concurrent `cargo build`
# cannot swap it in the middle of a run.
LIBDIR = OUT / "lib"
# llvmpipe's on-disk shader cache for the timed runs (private, so "warm" means the same every time).
MESA_CACHE = OUT / "mesa-shader-cache"

# Conformance tolerances of gl_lite against llvmpipe (tests/conformance/metrics.rs, Tolerance::LLVMPIPE).
TOL_MEAN = 0.5
TOL_OVER2_PCT = 0.2
TOL_COVERAGE_PCT = 0.05
BACKGROUND = (51, 0, 76)  # glClearColor(0.2, 0.0, 0.3, 1.0) in 8 bits
BACKGROUND_SLACK = 2

EXIT_GL_ERROR = 3  # bench_common.h


class Scene:
    def __init__(self, name, src, desc, frames, metric="frame", env_mesa=None, image=True,
                 callgrind_args=None):
        self.name = name
        self.src = src  # file name under benches/scenes/
        self.desc = desc
        self.frames = frames
        self.metric = metric  # "frame": median frame time; "process": whole-process wall time
        self.env_mesa = env_mesa or {}
        self.image = image  # compare images for this row (False for a duplicate of another row)
        self.callgrind_args = callgrind_args  # [frames, detail] under valgrind, or None

    @property
    def binary_stem(self):
        return Path(self.src).stem


SCENES = [
    Scene("a_immediate", "a_immediate.c",
          "(a) vertex-bound, immediate mode: 64 spheres 64x48 (393k tris), 8 positional lights, "
          "local viewer, separate specular, 512x512", 10, callgrind_args=["3", "8"]),
    Scene("b_display_list", "b_display_list.c",
          "(b) as (a), sphere in a display list (glNewList/glCallList)", 10),
    Scene("c_draw_elements", "c_draw_elements.c",
          "(c) as (a), glDrawElements(GL_TRIANGLES) from vertex arrays", 10),
    Scene("d_fill_1080p", "d_fill_1080p.c",
          "(d) fill-bound: 1920x1080, 6 screen-covering lit spheres back to front (~12.4M fragments)",
          10),
    Scene("e_process_256", "e_process_256.c",
          "(e) whole process: start, one lit 256x256 frame, glReadPixels, exit (Mesa shader cache warm)",
          1, metric="process", callgrind_args=["1", "1"]),
    Scene("e_process_256_nocache", "e_process_256.c",
          "(e') as (e) with MESA_SHADER_CACHE_DISABLE=true (llvmpipe compiles its shaders every run, "
          "like a first run in a fresh container)",
          1, metric="process", env_mesa={"MESA_SHADER_CACHE_DISABLE": "true"}, image=False),
    Scene("f_one_light", "f_one_light.c",
          "(f) as (a) with 1 directional light, infinite viewer, no separate specular", 10,
          callgrind_args=["3", "8"]),
]


class Config:
    def __init__(self, name, lib, env):
        self.name = name
        self.lib = lib  # "gl_lite" or "mesa": which binary
        self.env = env


CONFIGS = [
    Config("gl_lite", "gl_lite", {}),
    Config("llvmpipe-1t", "mesa", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "1"}),
    Config("llvmpipe-2t", "mesa", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "2"}),
]
REFERENCE = "llvmpipe-2t"  # the image reference and the default llvmpipe set-up on 2 cores

CALLGRIND_CONFIGS = [
    Config("gl_lite", "gl_lite", {"GL_LITE_THREADS": "1"}),
    Config("llvmpipe-0t", "mesa", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "0"}),
]


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def env_int(name, default):
    v = os.environ.get(name, "")
    try:
        return int(v) if v else default
    except ValueError:
        sys.exit(f"bench: {name}={v!r} is not an integer")


def selected_scenes():
    want = [w.strip() for w in os.environ.get("BENCH_SCENES", "").split(",") if w.strip()]
    if not want:
        return SCENES
    out = [s for s in SCENES if any(s.name == w or s.name.startswith(w + "_") or s.name[0] == w
                                    for w in want)]
    if not out:
        sys.exit(f"bench: BENCH_SCENES={os.environ['BENCH_SCENES']!r} selects no scene")
    return out


# ----------------------------------------------------------------------------------------------
# Building
# ----------------------------------------------------------------------------------------------

def compile_all(scenes):
    """Compiles runproc and both builds of every scene source. Returns {(stem, lib): error or None}."""
    cc = os.environ.get("CC", "cc")
    for d in (BIN, IMG, LOG, LIBDIR):
        d.mkdir(parents=True, exist_ok=True)
    if not BUILT_LIB.exists():
        sys.exit(f"bench: {BUILT_LIB} missing (run cargo build --release)")
    tmp = LIBDIR / "libgl_lite.so.tmp"
    shutil.copy2(BUILT_LIB, tmp)
    os.replace(tmp, LIBDIR / "libgl_lite.so")
    r = subprocess.run([cc, "-O2", "-Wall", str(ROOT / "benches" / "runproc.c"), "-o",
                        str(BIN / "runproc")], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("bench: cannot compile benches/runproc.c:\n" + r.stderr)
    errors = {}
    for stem in sorted({s.binary_stem for s in scenes}):
        src = str(SCENE_DIR / (stem + ".c"))
        cmds = {
            "mesa": [cc, "-O2", "-Wall", src, "-lOSMesa", "-lm", "-o", str(BIN / (stem + ".mesa"))],
            # DT_RPATH (not RUNPATH): found before LD_LIBRARY_PATH, so it is always this build.
            "gl_lite": [cc, "-O2", "-Wall", "-I" + str(ROOT / "include"), src, "-L" + str(LIBDIR),
                        "-Wl,--disable-new-dtags", "-Wl,-rpath," + str(LIBDIR), "-lgl_lite", "-lm",
                        "-o", str(BIN / (stem + ".gl_lite"))],
        }
        for lib, cmd in cmds.items():
            r = subprocess.run(cmd, capture_output=True, text=True)
            (LOG / f"{stem}.{lib}.compile.log").write_text(" ".join(cmd) + "\n" + r.stdout + r.stderr)
            if r.returncode != 0:
                undefined = sorted({ln.split("undefined reference to `")[1].split("'")[0]
                                    for ln in r.stderr.splitlines() if "undefined reference to `" in ln})
                why = ("undefined: " + ", ".join(undefined)) if undefined else r.stderr.strip()[-300:]
                errors[(stem, lib)] = why
                log(f"bench: {stem} does not build against {lib} ({why})")
            else:
                errors[(stem, lib)] = None
    return errors


# ----------------------------------------------------------------------------------------------
# Running
# ----------------------------------------------------------------------------------------------

def cpu_jiffies():
    """(busy, total) CPU time of the whole machine from /proc/stat, in clock ticks."""
    try:
        v = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:9]]
    except (OSError, ValueError):
        return 0, 0
    idle = v[3] + v[4]
    return sum(v) - idle, sum(v)


def wait_quiet(max_pct, max_wait_s):
    """Waits until the machine's CPU is less than max_pct busy over half a second (nothing of
    ours runs meanwhile), at most max_wait_s seconds. Returns the last busy percentage."""
    deadline = time.monotonic() + max_wait_s
    while True:
        b0, t0 = cpu_jiffies()
        time.sleep(0.5)
        b1, t1 = cpu_jiffies()
        pct = 100.0 * (b1 - b0) / (t1 - t0) if t1 > t0 else 0.0
        if pct < max_pct or time.monotonic() >= deadline:
            return pct


def children_cpu_s():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


class Result:
    """One run of one scene under one configuration."""

    def __init__(self):
        self.status = "ok"  # ok | not-implemented | crash | timeout | failed
        self.detail = ""
        self.kv = {}
        self.wall_ms = None
        self.rss_kib = None
        # Share of the machine's CPU capacity used by other processes during the run (percent).
        self.foreign_cpu_pct = None

    @property
    def ok(self):
        return self.status == "ok"

    def value(self, metric):
        if metric == "process":
            return self.wall_ms
        return float(self.kv["frame_ms"])

    def cell(self):
        """The table text of a failed run."""
        if self.status == "not-implemented":
            return "n/a (not implemented)"
        if self.status == "crash":
            return f"n/a (crash: {self.detail.split(':')[0]})"
        if self.status == "timeout":
            return f"n/a (timeout {self.detail})"
        return f"n/a (failed: {self.detail.split(':')[0]})"


def run_env(cfg, scene):
    env = dict(os.environ)
    for k in ("LD_PRELOAD", "GALLIUM_DRIVER", "LP_NUM_THREADS", "LIBGL_ALWAYS_SOFTWARE",
              "MESA_SHADER_CACHE_DISABLE", "MESA_SHADER_CACHE_DIR"):
        env.pop(k, None)
    env.update(cfg.env)
    if cfg.lib == "mesa":
        # A private shader cache, filled by the image pass, so "warm" means the same on every run.
        env["MESA_SHADER_CACHE_DIR"] = str(MESA_CACHE)
        env.update(scene.env_mesa)
    return env


def signal_name(n):
    try:
        return signal.Signals(n).name
    except ValueError:
        return f"signal {n}"


def run_once(scene, cfg, args, tag, timeout, wrapper=None, extra_env=None):
    """Runs scene's binary for cfg with args (through runproc, or through wrapper, a command
    prefix such as valgrind). Logs go to target/bench/log/<scene>.<cfg>.<tag>.*"""
    res = Result()
    exe = BIN / f"{scene.binary_stem}.{cfg.lib}"
    base = LOG / f"{scene.name}.{cfg.name}.{tag}"
    rfile = Path(str(base) + ".runproc")
    rfile.unlink(missing_ok=True)
    if wrapper is None:
        cmd = [str(BIN / "runproc"), str(rfile), str(exe)] + args
    else:
        cmd = wrapper + [str(exe)] + args
    with open(str(base) + ".stdout", "w") as out, open(str(base) + ".stderr", "w") as err:
        env = run_env(cfg, scene)
        env.update(extra_env or {})
        busy0, total0 = cpu_jiffies()
        own0 = children_cpu_s()
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=err, stdin=subprocess.DEVNULL,
                             env=env, cwd=str(ROOT), start_new_session=True)
        try:
            code = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            res.status, res.detail = "timeout", f"{timeout} s"
            return res
        wall = (time.perf_counter() - t0) * 1000.0
        busy1, total1 = cpu_jiffies()
        if total1 > total0:
            hz = os.sysconf("SC_CLK_TCK")
            own = (children_cpu_s() - own0) * hz
            res.foreign_cpu_pct = max(0.0, 100.0 * (busy1 - busy0 - own) / (total1 - total0))
    stdout = Path(str(base) + ".stdout").read_text(errors="replace")
    stderr = Path(str(base) + ".stderr").read_text(errors="replace")
    for line in stdout.splitlines():
        if "=" in line:
            k, v = line.split("=", 1)
            res.kv[k.strip()] = v.strip()
    if wrapper is None and rfile.exists():
        for line in rfile.read_text().splitlines():
            k, v = line.split("=", 1)
            if k == "wall_ms":
                res.wall_ms = float(v)
            elif k == "maxrss_kib":
                res.rss_kib = int(v)
    else:
        res.wall_ms = wall
    if code == 0 and ("frame_ms" in res.kv):
        return res
    first_err = next((ln.strip() for ln in stderr.splitlines() if ln.strip()), "")
    if code >= 128 or code < 0:
        res.status = "crash"
        res.detail = signal_name(code - 128 if code >= 128 else -code)
        if first_err:
            res.detail += ": " + first_err
    elif code in (1, 2, EXIT_GL_ERROR):
        res.status, res.detail = "not-implemented", first_err or f"exit {code}"
    elif code == 0:
        res.status, res.detail = "failed", "no frame_ms printed"
    else:
        res.status, res.detail = "failed", f"exit {code}" + (": " + first_err if first_err else "")
    return res


def cache_signature(cache):
    """Names and sizes of the files in a Mesa shader cache directory."""
    sig = []
    for d, _, files in os.walk(cache):
        for f in files:
            sig.append((os.path.join(d, f), os.path.getsize(os.path.join(d, f))))
    return sorted(sig)


def warm_shader_cache(scene, cfg, args, cache, timeout, measure, wrapper=None):
    """Runs the Mesa build of scene until measure() (a figure of the run just made) stops
    changing, at most 6 runs; returns the number of runs. llvmpipe writes its shader cache from a
    background thread that a short process can outlive (under valgrind, which runs one thread at
    a time, it often does), so one run may leave shaders uncached; args should render a few
    frames, which also compiles the variants that only later frames need."""
    before = None
    for n in range(1, 7):
        run_once(scene, cfg, args, "warmup", timeout, wrapper=wrapper,
                 extra_env={"MESA_SHADER_CACHE_DIR": str(cache)})
        after = measure()
        if before is not None and (after == before or (isinstance(after, int) and before
                                                       and abs(after - before) <= 0.01 * before)):
            return n
        before = after
    return 6


# ----------------------------------------------------------------------------------------------
# Images
# ----------------------------------------------------------------------------------------------

def read_png(path):
    """Decodes an 8-bit RGBA or RGB non-interlaced PNG; returns (w, h, rows of RGB bytes)."""
    data = Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, w = 8, [], None
    while pos + 8 <= len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise ValueError(f"{path}: unsupported PNG format")
            bpp = 4 if ctype == 6 else 3
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    raw = zlib.decompress(b"".join(idat))
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        elif f != 0:
            raise ValueError(f"{path}: bad filter {f}")
        prev = line
        if bpp == 4:
            rgb = bytearray(w * 3)
            rgb[0::3], rgb[1::3], rgb[2::3] = line[0::4], line[1::4], line[2::4]
            rows.append(bytes(rgb))
        else:
            rows.append(bytes(line))
    return w, h, rows


def compare_images(pa, pb):
    """The conformance figures of two images over RGB: mean abs diff, % channels off by > 2,
    % pixels where exactly one is background, max diff."""
    wa, ha, ra = read_png(pa)
    wb, hb, rb = read_png(pb)
    if (wa, ha) != (wb, hb):
        return {"error": f"sizes differ: {wa}x{ha} vs {wb}x{hb}"}
    total = over2 = cover = 0
    mx = 0
    hist = [0] * 256
    br, bg, bb = BACKGROUND
    s = BACKGROUND_SLACK
    for la, lb in zip(ra, rb):
        if la == lb:
            continue
        for a, b in zip(la, lb):
            hist[abs(a - b)] += 1
        for x in range(0, len(la), 3):
            bga = abs(la[x] - br) <= s and abs(la[x + 1] - bg) <= s and abs(la[x + 2] - bb) <= s
            bgb = abs(lb[x] - br) <= s and abs(lb[x + 1] - bg) <= s and abs(lb[x + 2] - bb) <= s
            cover += bga != bgb
    for d in range(1, 256):
        if hist[d]:
            total += d * hist[d]
            mx = d
            if d > 2:
                over2 += hist[d]
    channels = wa * ha * 3
    st = {"mean": total / channels, "over2_pct": 100.0 * over2 / channels,
          "coverage_pct": 100.0 * cover / (wa * ha), "max": mx}
    st["match"] = (st["mean"] <= TOL_MEAN and st["over2_pct"] <= TOL_OVER2_PCT
                   and st["coverage_pct"] <= TOL_COVERAGE_PCT)
    return st


def image_cell(st):
    if st is None:
        return "n/a"
    if "error" in st:
        return "NO (" + st["error"] + ")"
    return "%s (mean %.3f, >2: %.3f %%, cov %.3f %%, max %d)" % (
        "yes" if st["match"] else "NO", st["mean"], st["over2_pct"], st["coverage_pct"], st["max"])


# ----------------------------------------------------------------------------------------------
# Machine description
# ----------------------------------------------------------------------------------------------

def cpu_line():
    model, flags = "unknown CPU", set()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name") and model == "unknown CPU":
                model = line.split(":", 1)[1].strip()
            elif line.startswith("flags") and not flags:
                flags = set(line.split(":", 1)[1].split())
    except OSError:
        pass
    simd = [f for f in ("sse4_2", "avx", "avx2", "fma", "avx512f") if f in flags]
    return f"{model}, {os.cpu_count()} logical CPUs, {' '.join(simd) or 'no SIMD flags listed'}"


def loadavg():
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "?"


def source_line():
    """Which gl_lite was measured: git HEAD, whether src/ differs from it, the library's mtime.
    Read-only git calls (GIT_OPTIONAL_LOCKS=0: git status must not refresh the index)."""
    env = dict(os.environ, GIT_OPTIONAL_LOCKS="0")
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, env=env,
                              capture_output=True, text=True).stdout.strip() or "?"
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "src", "Cargo.toml"],
                               cwd=ROOT, env=env, capture_output=True, text=True).stdout.strip()
    except OSError:
        head, dirty = "?", ""
    built, lib = "?", LIBDIR / "libgl_lite.so"
    if lib.exists():
        built = datetime.datetime.fromtimestamp(lib.stat().st_mtime).astimezone().strftime(
            "%Y-%m-%d %H:%M:%S")
    return (f"gl_lite source: git {head}{' with uncommitted changes in src/' if dirty else ''}; "
            f"libgl_lite.so built {built}")


def date_line():
    return datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")


# ----------------------------------------------------------------------------------------------
# Timed benchmark
# ----------------------------------------------------------------------------------------------

def fmt_ms(v):
    return "%.2f" % v if v is not None else ""


def fmt_mib(kib):
    return "%.1f" % (kib / 1024.0) if kib is not None else ""


def ratio(a, b):
    return a / b if a is not None and b else None


def fmt_ratio(r):
    return "%.3f" % r if r is not None else ""


def benchmark():
    runs = env_int("BENCH_RUNS", 5)
    timeout = env_int("BENCH_TIMEOUT", 120)
    quiet = env_int("BENCH_QUIET", 0)  # percent; 0 = do not wait for a quiet machine
    frames_override = os.environ.get("BENCH_FRAMES", "")
    scenes = selected_scenes()
    load_start = loadavg()
    build_err = compile_all(scenes)
    source = source_line()

    def frames_of(s):
        return frames_override if (frames_override and s.metric == "frame") else str(s.frames)

    # status[(scene, cfg)] holds the first failure; values[(scene, cfg)] the successful runs.
    status, values, images, info = {}, {}, {}, {}
    for s in scenes:
        for c in CONFIGS:
            err = build_err[(s.binary_stem, c.lib)]
            if err is not None:
                r = Result()
                r.status, r.detail = "not-implemented", err
                status[(s.name, c.name)] = r
            values[(s.name, c.name)] = []

    # Image pass (also the warm-up): gl_lite and the reference, 2 frames (1 for process scenes).
    log("bench: image pass")
    for s in scenes:
        if not s.image:
            continue
        for c in CONFIGS:
            if c.name not in ("gl_lite", REFERENCE) or (s.name, c.name) in status:
                continue
            png = IMG / f"{s.name}.{c.name}.png"
            png.unlink(missing_ok=True)
            r = run_once(s, c, [str(png), "1" if s.metric == "process" else "2"], "image", timeout)
            log(f"  {s.name:22s} {c.name:12s} {'ok' if r.ok else r.cell()}")
            if not r.ok:
                status[(s.name, c.name)] = r
            else:
                info[c.lib] = r.kv.get("renderer", "?") + " / " + r.kv.get("version", "?")
        ref, mine = IMG / f"{s.name}.{REFERENCE}.png", IMG / f"{s.name}.gl_lite.png"
        if (s.name, "gl_lite") not in status and (s.name, REFERENCE) not in status:
            images[s.name] = compare_images(mine, ref)

    # Fill llvmpipe's shader cache completely, so that every timed run sees it warm.
    cfg = next(c for c in CONFIGS if c.name == REFERENCE)
    for s in scenes:
        if not s.env_mesa and (s.name, cfg.name) not in status:
            n_warm = warm_shader_cache(s, cfg, ["-", "3"], MESA_CACHE, timeout,
                                       lambda: cache_signature(MESA_CACHE))
            log(f"  {s.name:22s} shader cache stable after {n_warm} more run(s), "
                f"{len(cache_signature(MESA_CACHE))} files")

    # Timed rounds, round-robin across configurations.
    jobs_per_round = len(scenes) * len(CONFIGS)
    total, n = runs * jobs_per_round, 0
    raw_rows = []
    log(f"bench: {runs} rounds x {len(scenes)} scenes x {len(CONFIGS)} configurations")
    for rnd in range(runs):
        for s in scenes:
            order = CONFIGS[rnd % len(CONFIGS):] + CONFIGS[:rnd % len(CONFIGS)]
            for c in order:
                n += 1
                key = (s.name, c.name)
                head = f"[{n:3d}/{total}] round {rnd + 1}/{runs} {s.name:22s} {c.name:12s}"
                if key in status:
                    log(f"{head} skipped: {status[key].cell()}")
                    continue
                for attempt in range(3 if quiet else 1):
                    if quiet:
                        wait_quiet(quiet, 30)
                    r = run_once(s, c, ["-", frames_of(s)], f"run{rnd + 1}", timeout)
                    if not r.ok or r.foreign_cpu_pct is None or r.foreign_cpu_pct < quiet:
                        break
                    log(f"{head} other load {r.foreign_cpu_pct:.0f} % >= BENCH_QUIET={quiet}: again")
                if not r.ok:
                    status[key] = r
                    log(f"{head} {r.cell()}")
                    raw_rows.append([s.name, c.name, rnd + 1, r.status, "", "", "", "", ""])
                    continue
                values[key].append(r)
                v = r.value(s.metric)
                what = "process" if s.metric == "process" else "frame"
                fc = r.foreign_cpu_pct
                log(f"{head} {what} {v:9.2f} ms   rss {r.rss_kib / 1024.0:7.1f} MiB"
                    + (f"   other load {fc:4.0f} %" if fc is not None else ""))
                raw_rows.append([s.name, c.name, rnd + 1, "ok", r.kv.get("frame_ms", ""),
                                 "%.3f" % r.wall_ms, r.rss_kib, r.kv.get("frames", ""),
                                 "%.1f" % fc if fc is not None else ""])

    with open(OUT / "runs.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scene", "config", "round", "status", "frame_ms", "process_wall_ms",
                    "peak_rss_kib", "frames", "other_processes_cpu_pct"])
        w.writerows(raw_rows)

    # Summaries.
    def summary(sname, cname, metric):
        rs = values.get((sname, cname), [])
        if (sname, cname) in status or not rs:
            st = status.get((sname, cname))
            return None, None, (st.cell() if st else "n/a (no runs)")
        return (statistics.median(r.value(metric) for r in rs),
                statistics.median(r.rss_kib for r in rs), None)

    rows, csv_rows = [], []
    for s in scenes:
        sm = {c.name: summary(s.name, c.name, s.metric) for c in CONFIGS}
        g, l1, l2 = sm["gl_lite"], sm["llvmpipe-1t"], sm["llvmpipe-2t"]
        r2, r1 = ratio(g[0], l2[0]), ratio(g[0], l1[0])
        m2, m1 = ratio(g[1], l2[1]), ratio(g[1], l1[1])
        img = images.get(s.name)
        if not s.image:
            img_txt = "(same binary as e)"
        elif g[2]:
            img_txt = "n/a"
        else:
            img_txt = image_cell(img)

        def cell(x):
            return x[2] if x[2] else fmt_ms(x[0])

        def mcell(x):
            return "" if x[2] else fmt_mib(x[1])

        metric = "process wall" if s.metric == "process" else "frame"
        rows.append([s.name, metric, cell(g), cell(l1), cell(l2), fmt_ratio(r2), fmt_ratio(r1),
                     mcell(g), mcell(l1), mcell(l2), fmt_ratio(m2), fmt_ratio(m1), img_txt])
        csv_rows.append([s.name, s.metric, fmt_ms(g[0]), fmt_ms(l1[0]), fmt_ms(l2[0]),
                         fmt_ratio(r2), fmt_ratio(r1), fmt_mib(g[1]), fmt_mib(l1[1]), fmt_mib(l2[1]),
                         fmt_ratio(m2), fmt_ratio(m1),
                         ("" if not img or "error" in img else ("yes" if img["match"] else "no")),
                         ("%.4f" % img["mean"]) if img and "mean" in img else "",
                         ("%.4f" % img["over2_pct"]) if img and "mean" in img else "",
                         ("%.4f" % img["coverage_pct"]) if img and "mean" in img else "",
                         img["max"] if img and "mean" in img else "",
                         g[2] or "ok", l1[2] or "ok", l2[2] or "ok", len(values[(s.name, "gl_lite")]),
                         date_line(), cpu_line()])

    header = ["scene", "metric", "gl_lite ms", "llvmpipe-1t ms", "llvmpipe-2t ms",
              "gl_lite / llvmpipe-2t", "gl_lite / llvmpipe-1t", "gl_lite MiB", "llvmpipe-1t MiB",
              "llvmpipe-2t MiB", "RSS gl_lite / llvmpipe-2t", "RSS gl_lite / llvmpipe-1t",
              "image vs llvmpipe (conformance tolerances)"]
    md = []
    md.append(f"Run {date_line()} on {cpu_line()}; load average {load_start} at start, "
              f"{loadavg()} at end.")
    md.append("")
    md.append(source + ".")
    md.append(f"gl_lite: {info.get('gl_lite', '?')}; GL_LITE_THREADS="
              f"{os.environ.get('GL_LITE_THREADS', '(unset)')}. Mesa: {info.get('mesa', '?')}.")
    md.append(f"Median of {runs} runs, round-robin; frame = median frame time (glFinish-terminated, "
              f"CLOCK_MONOTONIC) within a run (frames per run below); "
              "process wall = spawn to exit; MiB = peak RSS (ru_maxrss) of the process.")
    loads = sorted(r.foreign_cpu_pct for rs in values.values() for r in rs
                   if r.foreign_cpu_pct is not None)
    if loads:
        med, mx = statistics.median(loads), loads[-1]
        md.append(f"Other processes used a median {med:.0f} % (max {mx:.0f} %) of the machine's CPU "
                  "during the timed runs" + (" - NOISY: rerun on a quiet machine." if med > 10 else "."))
    md.append("")
    md.append("| " + " | ".join(header) + " |")
    md.append("|" + "|".join(" --- " for _ in header) + "|")
    for r in rows:
        md.append("| " + " | ".join(str(x) for x in r) + " |")
    md.append("")
    a = {c.name: summary("a_immediate", c.name, "frame")[0] for c in CONFIGS}
    f = {c.name: summary("f_one_light", c.name, "frame")[0] for c in CONFIGS}
    if any(v is not None for v in f.values()) and any(v is not None for v in a.values()):
        parts = [f"{c} {fmt_ratio(ratio(f[c], a[c])) or 'n/a'}" for c in f]
        md.append("f_one_light / a_immediate frame time (work saved by the fastest lighting case): "
                  + ", ".join(parts) + ".")
    md.append("")
    md.append("Scenes:")
    for s in scenes:
        md.append(f"- {s.name} ({frames_of(s)} frame{'s' if frames_of(s) != '1' else ''} per run): "
                  f"{s.desc}.")
    notes = [(k, v) for k, v in status.items()]
    if notes:
        md.append("")
        md.append(f"Failures (first one per scene and configuration; logs in {LOG}):")
        for (sn, cn), r in sorted(notes):
            md.append(f"- {sn} / {cn}: {r.cell()}: {r.detail}")
    text = "\n".join(md) + "\n"
    (OUT / "results.md").write_text(text)
    with open(OUT / "results.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["scene", "metric", "gl_lite_ms", "llvmpipe_1t_ms", "llvmpipe_2t_ms",
                    "ratio_vs_llvmpipe_2t", "ratio_vs_llvmpipe_1t", "gl_lite_rss_mib",
                    "llvmpipe_1t_rss_mib", "llvmpipe_2t_rss_mib", "rss_ratio_vs_llvmpipe_2t",
                    "rss_ratio_vs_llvmpipe_1t", "image_match", "image_mean", "image_over2_pct",
                    "image_coverage_pct", "image_max", "gl_lite_status", "llvmpipe_1t_status",
                    "llvmpipe_2t_status", "gl_lite_runs", "date", "cpu"])
        w.writerows(csv_rows)
    print(text, end="")
    log(f"bench: wrote {OUT / 'results.md'}, {OUT / 'results.csv'} and {OUT / 'runs.csv'}")


# ----------------------------------------------------------------------------------------------
# Instruction counts
# ----------------------------------------------------------------------------------------------

def callgrind_parts(prefix):
    """Reads every dump of a callgrind run: returns (total Ir, [Ir of each bench_frame call])."""
    total, frames = 0, []
    for p in sorted(prefix.parent.glob(prefix.name + "*")):
        ir, trigger = None, ""
        for line in p.read_text(errors="replace").splitlines():
            if line.startswith("desc: Trigger:"):
                trigger = line
            elif line.startswith("totals:") or (line.startswith("summary:") and ir is None):
                ir = int(line.split(":", 1)[1].split()[0])
        if ir is None:
            continue
        total += ir
        if "--dump-after=bench_frame" in trigger:
            frames.append(ir)
    return total, frames


def callgrind():
    timeout = env_int("BENCH_CALLGRIND_TIMEOUT", 600)
    scenes = [s for s in selected_scenes() if s.callgrind_args]
    build_err = compile_all(scenes)
    source = source_line()
    cgdir = OUT / "callgrind"
    cgdir.mkdir(parents=True, exist_ok=True)
    # llvmpipe's shader cache key includes the CPU features, which differ under valgrind, so the
    # callgrind runs get their own cache: emptied before each scene's cold run, warm for the next.
    cache = OUT / "mesa-shader-cache-callgrind"
    # (scene, config, cache state) -> (total Ir, [frame Ir]) or a failure text
    results = {}
    plan = []
    for s in scenes:
        for c in CALLGRIND_CONFIGS:
            for state in (["cold", "warm"] if c.lib == "mesa" else ["-"]):
                plan.append((s, c, state))
    for n, (s, c, state) in enumerate(plan, 1):
        key = (s.name, c.name, state)
        label = c.name + ("" if state == "-" else f" ({state} shader cache)")
        head = f"[{n}/{len(plan)}] callgrind {s.name:14s} {label:34s} args {' '.join(s.callgrind_args)}"
        if build_err[(s.binary_stem, c.lib)] is not None:
            results[key] = "n/a (not implemented)"
            log(f"{head} skipped: does not build")
            continue
        if state == "cold":
            shutil.rmtree(cache, ignore_errors=True)
        elif state == "warm":
            # The cold run may not have written all its shaders (see warm_shader_cache). Warm up
            # under callgrind itself until the Ir stops falling: the cache keys depend on the CPU
            # valgrind presents.
            wprefix = cgdir / "warmup.out"

            def warm_ir():
                ir = callgrind_parts(wprefix)[0]
                for old in cgdir.glob(wprefix.name + "*"):
                    old.unlink()
                return ir

            # The measured workload itself (at least 3 frames): a smaller one may need other
            # shader variants (llvmpipe specializes on triangle sizes, among others).
            wargs = ["-", str(max(3, int(s.callgrind_args[0])))] + s.callgrind_args[1:]
            n_warm = warm_shader_cache(s, c, wargs, cache, timeout, warm_ir,
                                       wrapper=["valgrind", "--tool=callgrind",
                                                "--callgrind-out-file=" + str(wprefix)])
            log(f"{head} shader cache warm after {n_warm} callgrind run(s) of {' '.join(wargs[1:])}")
        prefix = cgdir / f"{s.name}.{c.name}{'' if state == '-' else '.' + state}.out"
        for old in cgdir.glob(prefix.name + "*"):
            old.unlink()
        log(f"{head} ...")
        t0 = time.perf_counter()
        wrapper = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + str(prefix),
                   "--dump-before=bench_frame", "--dump-after=bench_frame"]
        r = run_once(s, c, ["-"] + s.callgrind_args, "callgrind" + ("" if state == "-" else "-" + state),
                     timeout, wrapper=wrapper,
                     extra_env={"MESA_SHADER_CACHE_DIR": str(cache)} if c.lib == "mesa" else None)
        secs = time.perf_counter() - t0
        if not r.ok:
            results[key] = r.cell()
            log(f"{head} {r.cell()} ({secs:.0f} s)")
            continue
        tot, frames = callgrind_parts(prefix)
        results[key] = (tot, frames)
        log(f"{head} total {tot:,} Ir, frames {', '.join(f'{x:,}' for x in frames)} ({secs:.0f} s)")

    def tot(x):
        return x[0] if isinstance(x, tuple) else None

    def frame(x):
        return min(x[1]) if isinstance(x, tuple) and x[1] else None

    def cell(x, v):
        return x if isinstance(x, str) else ("{:,}".format(v) if v is not None else "")

    header = ["scene (frames, detail)", "gl_lite total Ir", "llvmpipe total Ir (warm cache)",
              "total ratio (warm)", "llvmpipe total Ir (cold cache)", "total ratio (cold)",
              "gl_lite frame Ir", "llvmpipe frame Ir", "frame ratio", "llvmpipe first frame Ir (warm)"]
    md = [f"Callgrind instruction counts (Ir), single-threaded, {date_line()}, {cpu_line()}.",
          source + ".", "",
          "gl_lite with GL_LITE_THREADS=1; llvmpipe with LP_NUM_THREADS=0 (rasterizes in the "
          "calling thread; its JIT-compiled code is counted). Total = whole process (start-up, all "
          "frames, tear-down); frame = the cheapest bench_frame() call (steady state); cold cache = "
          "llvmpipe with an empty shader cache (compiles its shaders with LLVM), warm = run again "
          "after the cache has been filled (runs under callgrind until their Ir stops "
          "falling; the cache keys depend on the CPU valgrind presents). Ratios are gl_lite / llvmpipe.", "",
          "| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    csv_rows = []
    mname = CALLGRIND_CONFIGS[1].name
    for s in scenes:
        g = results.get((s.name, "gl_lite", "-"))
        w = results.get((s.name, mname, "warm"))
        k = results.get((s.name, mname, "cold"))
        first = w[1][0] if isinstance(w, tuple) and w[1] else None
        row = [f"{s.name} ({', '.join(s.callgrind_args)})", cell(g, tot(g)), cell(w, tot(w)),
               fmt_ratio(ratio(tot(g), tot(w))), cell(k, tot(k)), fmt_ratio(ratio(tot(g), tot(k))),
               cell(g, frame(g)), cell(w, frame(w)), fmt_ratio(ratio(frame(g), frame(w))),
               cell(w, first)]
        md.append("| " + " | ".join(row) + " |")
        csv_rows.append([s.name, " ".join(s.callgrind_args), tot(g) or "", tot(w) or "",
                         fmt_ratio(ratio(tot(g), tot(w))), tot(k) or "",
                         fmt_ratio(ratio(tot(g), tot(k))), frame(g) or "", frame(w) or "",
                         fmt_ratio(ratio(frame(g), frame(w))), first or "",
                         g if isinstance(g, str) else "ok", w if isinstance(w, str) else "ok",
                         date_line(), cpu_line()])
    text = "\n".join(md) + "\n"
    (OUT / "callgrind.md").write_text(text)
    with open(OUT / "callgrind.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["scene", "args", "gl_lite_total_ir", "llvmpipe_total_ir_warm", "total_ratio_warm",
                     "llvmpipe_total_ir_cold", "total_ratio_cold", "gl_lite_frame_ir",
                     "llvmpipe_frame_ir", "frame_ratio", "llvmpipe_first_frame_ir_warm",
                     "gl_lite_status", "llvmpipe_status", "date", "cpu"])
        wr.writerows(csv_rows)
    print(text, end="")
    log(f"bench: wrote {OUT / 'callgrind.md'} and {OUT / 'callgrind.csv'}")


def main():
    args = sys.argv[1:]
    if args in (["-h"], ["--help"]):
        print(__doc__)
        return
    if args == ["--callgrind"]:
        callgrind()
    elif not args:
        benchmark()
    else:
        sys.exit("usage: bench.py [--callgrind]")


if __name__ == "__main__":
    main()
