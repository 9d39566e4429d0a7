"""softgl against Mesa on the same PyOpenGL workloads, measured in the same run.

    python benchmarks/run.py                                   # everything (~15-30 min)
    python benchmarks/run.py -w mesh_lit,fill_flat --threads 1,2 --mesa llvmpipe,llvmpipe-0t
    python benchmarks/run.py -w fill_flat --profile            # + time per pipeline stage
    python benchmarks/run.py --list                            # the workloads

Every (workload, implementation, thread count) runs in its own child process
(benchmarks/measure.py): softgl through softgl.compat with NUMBA_NUM_THREADS=N, Mesa
through PyOpenGL in a virtualenv that has it ($SOFTGL_MESA_PYTHON, default
.mesa-venv/bin/python in the project) on an EGL surfaceless pbuffer, or for the
accumulation-buffer workload in a GLUT window on an Xvfb this script starts
(LIBGL_ALWAYS_SOFTWARE=1).  The runs of one workload follow each other, so the numbers
compared were taken close together in time.  Without a usable Mesa, softgl's numbers are
printed alone.

The machine is shared: before each child the script waits (a bounded time) for a quiet
moment, each child reports the share of the cores other processes used during its timed
frames, and a run disturbed by more than --max-foreign is repeated (--retries); the
least-disturbed attempt is kept, the minimum frame time is over all attempts, and the load
stays visible next to every number.  Ratios are softgl / Mesa: below 1 means softgl is
faster.  Nothing is asserted: these are measurements, not tests.
"""
import argparse
import importlib.metadata
import json
import os
import statistics
import platform
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

import machine_load  # noqa: E402
import workloads  # noqa: E402   (the registry only; GL is imported by the children)

CORES = machine_load.CPU_COUNT
MESA_CONFIGS = {
    # name: (environment, cores it may use; None = not comparable to a softgl thread count)
    "llvmpipe": ({"GALLIUM_DRIVER": "llvmpipe"}, CORES),
    "llvmpipe-0t": ({"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "0"}, 1),
    "llvmpipe-1t": ({"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "1"}, None),
    "softpipe": ({"GALLIUM_DRIVER": "softpipe"}, 1),
}
MESA_LABELS = {
    "llvmpipe": f"llvmpipe ({CORES} threads)",
    "llvmpipe-0t": "llvmpipe-0t (1 core)",
    "llvmpipe-1t": "llvmpipe-1t (1 raster thread + app)",
    "softpipe": "softpipe (1 core)",
}
# The performance bars of the issue: softgl time / Mesa time at most this, for softgl on
# as many threads as the Mesa configuration uses cores.
BARS = {
    ("fill_flat", "llvmpipe-0t"): 1.0, ("fill_flat", "llvmpipe"): 1.0,
    ("lines", "llvmpipe-0t"): 1.0, ("lines", "llvmpipe"): 1.0,
    ("immediate", "llvmpipe-0t"): 0.7, ("immediate", "llvmpipe"): 0.7,
    ("mesh_lit", "llvmpipe-0t"): 1.0, ("mesh_lit", "llvmpipe"): 1.0,
    ("fill_textured", "llvmpipe-0t"): 1.0,
    ("accum", "llvmpipe-0t"): 1.0,
    ("lines_smooth", "llvmpipe-0t"): 1.0,
}
BLEND_FOG_BAR = 1.5     # fill_flat_blend_fog / fill_flat on softgl, same thread count
# workloads also run on softgl with its per-pixel Phong shading (an extension Mesa lacks:
# the lighting issue asks for it beside the per-vertex numbers); the mode's environment
PHONG_WORKLOADS = ("mesh_lit",)
PHONG = "softgl-phong"
PHONG_ENVIRONMENT = {"SOFTGL_PHONG_SHADING": "blinn"}
CLEARED_VARIABLES = ("GALLIUM_DRIVER", "LP_NUM_THREADS", "LIBGL_ALWAYS_SOFTWARE",
                     "PYOPENGL_PLATFORM", "EGL_PLATFORM", "NUMBA_NUM_THREADS",
                     "SOFTGL_PHONG_SHADING")


def say(text=""):
    print(text, flush=True)


# ------------------------------------------------------------------ child processes
class Runner:
    def __init__(self, args, mesa_python):
        self.args = args
        self.mesa_python = mesa_python
        self.display = os.environ.get("DISPLAY")
        self.xvfb = None

    def environment(self, impl, setting, context):
        env = {k: v for k, v in os.environ.items() if k not in CLEARED_VARIABLES}
        if impl in ("softgl", PHONG):
            env["NUMBA_NUM_THREADS"] = str(setting)
            env["PYTHONPATH"] = ROOT + os.pathsep + env.get("PYTHONPATH", "")
            if impl == PHONG:
                env.update(PHONG_ENVIRONMENT)
        else:
            env.update(MESA_CONFIGS[setting][0])
            if context == "egl":
                env.update(PYOPENGL_PLATFORM="egl", EGL_PLATFORM="surfaceless")
            else:
                env.update(PYOPENGL_PLATFORM="glx", LIBGL_ALWAYS_SOFTWARE="1",
                           DISPLAY=self.x_display())
        return env

    def x_display(self):
        if self.display:
            return self.display
        exe = shutil.which("Xvfb")
        if exe is None:
            raise RuntimeError("the accumulation workload needs Xvfb on Mesa "
                               "(Debian: apt-get install xvfb freeglut3)")
        number = next(n for n in range(140, 400)
                      if not os.path.exists(f"/tmp/.X11-unix/X{n}")
                      and not os.path.exists(f"/tmp/.X{n}-lock"))
        self.xvfb = subprocess.Popen([exe, f":{number}", "-screen", "0", "1280x1024x24",
                                      "-nolisten", "tcp"], stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        for _ in range(200):
            if os.path.exists(f"/tmp/.X11-unix/X{number}"):
                break
            time.sleep(0.05)
        time.sleep(0.3)
        self.display = f":{number}"
        return self.display

    def close(self):
        if self.xvfb is not None:
            self.xvfb.send_signal(signal.SIGTERM)
            try:
                self.xvfb.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.xvfb.kill()
            self.xvfb = None

    def child(self, impl, setting, workload, extra=(), timeout=None):
        """Run measure.py once; returns its result dict (or one with 'error')."""
        a = self.args
        soft = impl in ("softgl", PHONG)
        context = "softgl" if soft else (
            "glut" if workload in workloads.NEEDS_ACCUM else "egl")
        try:
            env = self.environment(impl, setting, context)
        except RuntimeError as err:
            return {"error": str(err)}
        python = sys.executable if soft else self.mesa_python
        cmd = [python, os.path.join(HERE, "measure.py"), "--impl", "softgl" if soft else impl,
               "--context", context,
               "--workload", workload, "--warmup", str(a.warmup), "--min-time", str(a.min_time),
               "--min-frames", str(a.min_frames), "--max-frames", str(a.max_frames), *extra]
        try:
            done = subprocess.run(cmd, env=env, capture_output=True, text=True,
                                  timeout=timeout or a.timeout)
        except subprocess.TimeoutExpired:
            return {"error": f"timed out after {timeout or a.timeout:.0f} s"}
        lines = [ln for ln in done.stdout.splitlines() if ln.startswith("RESULT ")]
        if not lines:
            tail = (done.stderr or done.stdout).strip().splitlines()[-6:]
            return {"error": f"exit {done.returncode}: " + " | ".join(tail)}
        return json.loads(lines[-1][len("RESULT "):])

    def measure(self, impl, setting, workload):
        """The child, repeated while other processes disturb it; the least disturbed
        attempt, with the minimum frame time over all attempts."""
        a = self.args
        attempts = []
        for attempt in range(1 + a.retries):
            waited, _ = machine_load.wait_until_quiet(a.max_foreign, a.quiet_wait, report=say)
            extra = []
            if a.images:
                os.makedirs(a.images, exist_ok=True)
                extra = ["--image", os.path.join(a.images, f"{workload}-{impl}-{setting}.png")]
            result = self.child(impl, setting, workload, extra)
            result["waited_s"] = waited
            attempts.append(result)
            if "error" in result:
                break
            share = result.get("foreign_share")
            if share is None or share <= a.max_foreign or attempt == a.retries:
                break
            say(f"    other processes took {100 * share:.0f}% of the cores "
                f"({result['ms_median']:.1f} ms/frame); measuring again")
        good = [r for r in attempts if "error" not in r]
        if not good:
            return attempts[-1]
        best = dict(min(good, key=lambda r: r.get("foreign_share") or 0.0))
        best["ms_min_all"] = min(r["ms_min"] for r in good)
        best["attempts"] = len(attempts)
        best["attempt_medians"] = [round(r["ms_median"], 3) for r in good]
        best["attempt_shares"] = [r.get("foreign_share") for r in good]
        return best


def combine_rounds(rounds):
    """One result from the rounds of a job (run.py --rounds): the round with the median
    median, its median replaced by the median of the rounds' medians (likewise CPU time),
    the minimum over all of them, the largest foreign share.  The machine's speed drifts
    over minutes; rounds interleaved with Mesa's spread that drift over both sides."""
    good = [r for r in rounds if "error" not in r]
    if not good:
        return rounds[-1]
    if len(good) == 1:
        return good[0]
    order = sorted(good, key=lambda r: r["ms_median"])
    out = dict(order[(len(order) - 1) // 2])
    out["ms_median"] = statistics.median(r["ms_median"] for r in good)
    out["cpu_ms_median"] = statistics.median(r["cpu_ms_median"] for r in good)
    out["ms_min_all"] = min(r["ms_min_all"] for r in good)
    shares = [r.get("foreign_share") for r in good if r.get("foreign_share") is not None]
    out["foreign_share"] = max(shares) if shares else None
    out["frames"] = sum(r["frames"] for r in good)
    out["attempts"] = sum(r.get("attempts", 1) for r in good)
    out["round_medians"] = [round(r["ms_median"], 3) for r in good]
    return out


def probe_mesa(runner):
    """None if Mesa + PyOpenGL work in the venv (EGL), else the reason they don't."""
    python = runner.mesa_python
    if not python or not os.path.exists(python):
        return (f"no Python with PyOpenGL for Mesa at {python!r} (make one: python -m venv "
                ".mesa-venv && .mesa-venv/bin/pip install pyopengl numpy; or set "
                "SOFTGL_MESA_PYTHON)")
    result = runner.child("mesa", "llvmpipe", "clear", extra=["--probe"], timeout=120)
    if "error" in result:
        return "Mesa EGL context failed: " + result["error"]
    runner.mesa_renderer = result.get("renderer")
    return None


# ------------------------------------------------------------------ formatting
def fmt_ms(r, max_foreign):
    if r is None:
        return ""
    if "error" in r:
        return "error"
    share = r.get("foreign_share")
    load = "?" if share is None else f"{100 * share:.0f}%"
    flag = "!" if share is not None and share > max_foreign else ""
    return f"{r['ms_median']:.4g} ({r['ms_min_all']:.4g}) [{load}{flag}]"


def ratio_of(a, b, key="ms_median", key_b=None):
    if not a or not b or "error" in a or "error" in b:
        return None
    den = b[key_b or key]
    return a[key] / den if den > 0 else None


def fmt_ratio(soft, mesa, single_core):
    r = ratio_of(soft, mesa)
    if r is None:
        return ""
    text = f"{r:.2f} ({ratio_of(soft, mesa, 'ms_min_all'):.2f}"
    if single_core:   # one thread each: CPU time hardly grows with foreign load
        text += f", cpu {ratio_of(soft, mesa, 'cpu_ms_median'):.2f}"
    return text + ")"


def fmt_bar(limit, ratio):
    if limit is None:
        return ""
    if ratio is None:
        return f"<= {limit:.1f}: n/a"
    return f"<= {limit:.1f}: {'yes' if ratio <= limit else 'NO'}"


def pairs(threads, mesa_configs):
    """[(softgl threads, [mesa configs using as many cores])] + unpaired Mesa configs."""
    out = [(t, [c for c in mesa_configs if MESA_CONFIGS[c][1] == t]) for t in threads]
    used = {c for _, cs in out for c in cs}
    return out, [c for c in mesa_configs if c not in used]


def ratio_table(results, wls, threads, mesa_configs, max_foreign):
    grouped, unpaired = pairs(threads, mesa_configs)
    head, align = ["workload"], ["---"]
    for t, cs in grouped:
        head.append(f"softgl {t} thread{'s' if t > 1 else ''}")
        for c in cs:
            head += [MESA_LABELS[c], "ratio"]
            if any((w, c) in BARS for w in wls):
                head.append("bar")
    for c in unpaired:
        head.append(MESA_LABELS[c])
    rows = []
    for w in wls:
        row = [f"`{w}`"]
        for t, cs in grouped:
            soft = results.get((w, "softgl", t))
            row.append(fmt_ms(soft, max_foreign))
            for c in cs:
                mesa = results.get((w, "mesa", c))
                row += [fmt_ms(mesa, max_foreign), fmt_ratio(soft, mesa, t == 1)]
                if any((x, c) in BARS for x in wls):
                    row.append(fmt_bar(BARS.get((w, c)), ratio_of(soft, mesa)))
        for c in unpaired:
            row.append(fmt_ms(results.get((w, "mesa", c)), max_foreign))
        rows.append(row)
    return markdown_table(head, rows)


def blend_fog_table(results, threads, mesa_configs):
    rows = []
    for impl, settings in (("softgl", threads), ("mesa", mesa_configs)):
        for s in settings:
            plain = results.get(("fill_flat", impl, s))
            extra = results.get(("fill_flat_blend_fog", impl, s))
            r = ratio_of(extra, plain)
            if r is None:
                continue
            label = f"softgl {s} thread{'s' if s > 1 else ''}" if impl == "softgl" else MESA_LABELS[s]
            rows.append([label, f"{plain['ms_median']:.4g}", f"{extra['ms_median']:.4g}",
                         f"{r:.2f} (cpu {ratio_of(extra, plain, 'cpu_ms_median'):.2f})",
                         fmt_bar(BLEND_FOG_BAR, r) if impl == "softgl" else "(reference)"])
    if not rows:
        return ""
    return markdown_table(["implementation", "fill_flat ms", "fill_flat_blend_fog ms",
                           "ratio", "bar"], rows)


def phong_table(results, threads, mesa_configs):
    """Per-pixel Phong shading beside per-vertex lighting: softgl's own cost of the mode,
    and the Phong frame against Mesa's (per-vertex) frame of the same program."""
    grouped, _ = pairs(threads, mesa_configs)
    rows = []
    for w in PHONG_WORKLOADS:
        for t, cs in grouped or [(t, []) for t in threads]:
            gouraud, phong = results.get((w, "softgl", t)), results.get((w, PHONG, t))
            if ratio_of(phong, gouraud) is None:
                continue
            row = [f"`{w}`", f"softgl {t} thread{'s' if t > 1 else ''}",
                   f"{gouraud['ms_median']:.4g}", f"{phong['ms_median']:.4g}",
                   f"{ratio_of(phong, gouraud):.2f}"]
            vs = [f"{MESA_LABELS[c]} {ratio_of(phong, results.get((w, 'mesa', c))):.2f}"
                  for c in cs if ratio_of(phong, results.get((w, "mesa", c))) is not None]
            rows.append(row + ["; ".join(vs) or "-"])
    if not rows:
        return ""
    return markdown_table(["workload", "threads", "per-vertex ms", "Phong ms",
                           "Phong / per-vertex", "Phong / Mesa per-vertex"], rows)


def detail_table(results, wls, threads, mesa_configs):
    rows = []
    for w in wls:
        for impl, settings in (("softgl", threads), (PHONG, threads), ("mesa", mesa_configs)):
            for s in settings:
                r = results.get((w, impl, s))
                if r is None:
                    continue
                label = {"softgl": f"softgl {s}t", PHONG: f"softgl Phong {s}t"}.get(impl, s)
                if "error" in r:
                    rows.append([f"`{w}`", label, "error: " + r["error"][:160]] + [""] * 6)
                    continue
                rows.append([f"`{w}`", label, f"{r['first_frame_ms']:.0f}",
                             f"{r['ms_median']:.4g}", f"{r['ms_min_all']:.4g}",
                             f"{r['cpu_ms_median']:.4g}", str(r["frames"]),
                             ", ".join(f"{100 * x:.0f}%" for x in r["attempt_shares"]
                                       if x is not None),
                             rate_text(r)])
    return markdown_table(["workload", "run", "first frame ms (cold)", "median ms",
                           "min ms", "CPU ms", "frames", "others' load per attempt",
                           "rate at median"], rows)


def rate_text(r):
    counts, seconds = r.get("counts") or {}, r["ms_median"] / 1e3
    parts = []
    for key, unit in (("triangles", "Mtri/s"), ("lines", "Mlines/s"), ("gl_calls", "Mcalls/s"),
                      ("fragments", "Mfrag/s")):
        if counts.get(key) and len(parts) < 2 and not (key == "triangles" and counts[key] < 1000):
            parts.append(f"{counts[key] / seconds / 1e6:.3g} {unit}")
    return ", ".join(parts)


def profile_table(profiles):
    out = []
    for (w, t), r in profiles.items():
        if "error" in r:
            out.append(f"`{w}` (softgl {t} thread(s)): error {r['error'][:200]}")
            continue
        out.append(f"`{w}`, softgl {t} thread(s), one frame after warm-up: "
                   f"{r['profile_frame_ms']:.1f} ms")
        out.append("")
        out.append(markdown_table(["stage", "ms", "calls"],
                                  [[s, f"{ms:.2f}", str(n) if n else ""]
                                   for s, ms, n in r["profile"]]))
        out.append("")
    return "\n".join(out)


def markdown_table(head, rows):
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def machine_description():
    cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name"))
    except (OSError, StopIteration):
        pass
    versions = []
    for dist in ("numpy", "numba"):
        try:
            versions.append(f"{dist} {importlib.metadata.version(dist)}")
        except importlib.metadata.PackageNotFoundError:
            pass
    return (f"{cpu}, {CORES} cores, {platform.system()} {platform.release()}, "
            f"Python {platform.python_version()}, " + ", ".join(versions))


def softgl_revision():
    try:
        head = subprocess.run(["git", "-C", ROOT, "log", "-1", "--format=%h %cs"],
                              capture_output=True, text=True, timeout=20).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--", "softgl"],
                               capture_output=True, text=True, timeout=20).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "?"
    n = len(dirty.splitlines())
    return head + (f" + uncommitted changes in {n} softgl files" if n else "")


LEGEND = """\
Cells: median ms per frame (minimum over all attempts) [share of the {cores} cores that
other processes used during the timed frames; `!` = still above {maxf:.0f}% after the
retries].  With --rounds R > 1 (here {rounds}) every job ran R times, interleaved with the
others, and the median is the median of the R rounds' medians.  A frame is the workload's frame() + glFinish(), after the first (cold) frame
and {warmup} warm-up frames.  ratio = softgl / Mesa on the median (on the minimum; for one
thread each also on CPU time, which foreign load inflates much less): below 1 means softgl
is faster.  bar = the target ratio and whether this run's median ratio meets it."""


def write_markdown(path, meta, sections):
    text = [f"# softgl vs Mesa: benchmark results", "",
            f"Measured {meta['date']} on {meta['machine']}.  softgl {meta['softgl']}; "
            f"Mesa: {meta['mesa']}.", "",
            f"Command: `{meta['command']}`", "",
            f"Machine load: load average {meta['load_start']} at the start, "
            f"{meta['load_end']} at the end; {meta['busy_note']}", ""]
    for title, body in sections:
        if body:
            text += [f"## {title}", "", body, ""]
    with open(path, "w") as f:
        f.write("\n".join(text))


# ------------------------------------------------------------------ main
def parse_list(text, allowed, what):
    items = [x.strip() for x in text.split(",") if x.strip()]
    bad = [x for x in items if x not in allowed]
    if bad:
        raise SystemExit(f"unknown {what}: {', '.join(bad)} (choose from {', '.join(allowed)})")
    return items


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-w", "--workloads", default="all", help="comma list, or 'all'")
    ap.add_argument("--threads", default=f"1,{CORES}" if CORES > 1 else "1",
                    help="softgl thread counts (NUMBA_NUM_THREADS), comma list")
    ap.add_argument("--mesa", default="llvmpipe-0t,llvmpipe",
                    help="Mesa configurations: " + ", ".join(MESA_CONFIGS) + "; 'none' to skip")
    ap.add_argument("--mesa-python", default=os.environ.get(
        "SOFTGL_MESA_PYTHON", os.path.join(ROOT, ".mesa-venv", "bin", "python")))
    ap.add_argument("--warmup", type=int, default=2, help="frames after the cold one")
    ap.add_argument("--min-time", type=float, default=2.0, help="seconds of timed frames")
    ap.add_argument("--min-frames", type=int, default=5)
    ap.add_argument("--max-frames", type=int, default=200)
    ap.add_argument("--max-foreign", type=float, default=0.10,
                    help="foreign share of the cores above which a run is repeated")
    ap.add_argument("--retries", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=3,
                    help="measure each workload's jobs this many times, interleaved (softgl, "
                         "Mesa, softgl, ...), and keep the median round")
    ap.add_argument("--quiet-wait", type=float, default=15.0,
                    help="at most this many seconds of waiting for a quiet machine per run")
    ap.add_argument("--timeout", type=float, default=1800.0,
                    help="per child (the first softgl run may compile kernels for minutes)")
    ap.add_argument("--profile", action="store_true",
                    help="also time one softgl frame per pipeline stage")
    ap.add_argument("--md", default=os.path.join(HERE, "results.md"),
                    help="markdown output ('' for none)")
    ap.add_argument("--json", default="", help="raw results as JSON to this file")
    ap.add_argument("--images", default="",
                    help="save each run's last frame as a PNG in this folder, to check that "
                         "softgl and Mesa draw the same picture")
    ap.add_argument("--list", action="store_true", help="list the workloads and exit")
    args = ap.parse_args(argv)

    if args.list:
        for name in workloads.ALL:
            say(f"{name:<20} {workloads.describe(name)}")
        return 0
    wls = workloads.ALL if args.workloads == "all" else parse_list(
        args.workloads, workloads.ALL, "workload")
    try:
        threads = [int(t) for t in args.threads.split(",") if t.strip()]
    except ValueError:
        raise SystemExit(f"--threads wants integers, got {args.threads!r}")
    if args.rounds < 1:
        raise SystemExit("--rounds: at least 1")
    if any(t < 1 for t in threads):
        raise SystemExit("--threads: thread counts start at 1")
    mesa_configs = [] if args.mesa == "none" else parse_list(args.mesa, list(MESA_CONFIGS),
                                                             "Mesa configuration")

    runner = Runner(args, args.mesa_python)
    runner.mesa_renderer = None
    mesa_note = "not measured (--mesa none)"
    if mesa_configs:
        problem = probe_mesa(runner)
        if problem:
            say(f"Mesa is unavailable: {problem}")
            say("Printing softgl's numbers alone.")
            mesa_note = "unavailable (" + problem + ")"
            mesa_configs = []
        else:
            mesa_note = f"{runner.mesa_renderer} through PyOpenGL ({args.mesa_python})"
    load_start = machine_load.load_average()
    share_now = machine_load.sample_share(1.0)
    say(f"Machine: {machine_description()}")
    say(f"Load average {load_start}; right now other processes use "
        f"{100 * (share_now or 0):.0f}% of the {CORES} cores.")

    results, profiles = {}, {}
    shares = []
    try:
        for w in wls:
            say(f"{w}: {workloads.describe(w)}")
            jobs = [("softgl", t) for t in threads] + [("mesa", c) for c in mesa_configs]
            if w in PHONG_WORKLOADS:
                jobs += [(PHONG, t) for t in threads]
            rounds = {job: [] for job in jobs}
            for k in range(args.rounds):
                for impl, setting in jobs:
                    r = runner.measure(impl, setting, w)
                    rounds[(impl, setting)].append(r)
                    label = (f"softgl {setting} thread{'s' if setting > 1 else ''}"
                             if impl == "softgl" else MESA_LABELS.get(setting, ""))
                    if impl == PHONG:
                        label = f"softgl Phong {setting} thread{'s' if setting > 1 else ''}"
                    if args.rounds > 1:
                        label += f" [{k + 1}/{args.rounds}]"
                    if "error" in r:
                        say(f"  {label:<28} ERROR {r['error'][:400]}")
                        continue
                    shares.append(r.get("foreign_share") or 0.0)
                    say(f"  {label:<28} {r['ms_median']:9.2f} ms/frame (min {r['ms_min_all']:.2f}, "
                        f"cpu {r['cpu_ms_median']:.1f}, first {r['first_frame_ms']:.0f} ms, "
                        f"{r['frames']} frames, others {100 * (r.get('foreign_share') or 0):.0f}%"
                        f"{', attempts %d' % r['attempts'] if r['attempts'] > 1 else ''})")
            for job, rs in rounds.items():
                results[(w,) + job] = combine_rounds(rs)
            if args.profile:
                t = threads[0]
                r = runner.child("softgl", t, w, extra=["--profile"])
                profiles[(w, t)] = r
    finally:
        runner.close()

    ratios = ratio_table(results, wls, threads, mesa_configs, args.max_foreign)
    blend = blend_fog_table(results, threads, mesa_configs)
    phong = phong_table(results, threads, mesa_configs)
    details = detail_table(results, wls, threads, mesa_configs)
    prof = profile_table(profiles) if profiles else ""
    legend = LEGEND.format(cores=CORES, maxf=100 * args.max_foreign, warmup=args.warmup,
                           rounds=args.rounds)
    say()
    say(ratios)
    say()
    say(legend)
    if blend:
        say()
        say(blend)
    if phong:
        say()
        say(phong)
    if prof:
        say()
        say(prof)
    busy = (f"other processes used {100 * min(shares):.0f}-{100 * max(shares):.0f}% "
            f"(median {100 * sorted(shares)[len(shares) // 2]:.0f}%) of the cores during "
            "the kept runs." if shares else "no run completed.")
    meta = dict(date=time.strftime("%Y-%m-%d %H:%M %Z"), machine=machine_description(),
                softgl=softgl_revision(), mesa=mesa_note,
                command="python benchmarks/run.py " + " ".join(argv if argv is not None
                                                               else sys.argv[1:]),
                load_start=tuple(round(x, 2) for x in load_start) if load_start else "?",
                load_end=tuple(round(x, 2) for x in machine_load.load_average() or ()),
                busy_note=busy)
    if args.md:
        write_markdown(args.md, meta, [
            ("Ratios", ratios + "\n\n" + legend),
            ("Blending + fog against plain fill (softgl's own ratio)", blend),
            ("Per-pixel Phong shading (softgl extension) beside per-vertex lighting", phong),
            ("Every run", details + "\n\nfirst frame = the cold one in a fresh process "
             "(softgl: Numba kernels loaded from the cache, or compiled when the sources "
             "changed; llvmpipe: shader compilation)."),
            ("Time per pipeline stage (softgl)", prof),
            ("Workloads", "\n".join(f"- `{w}`: {workloads.describe(w)}" for w in wls)),
        ])
        say(f"\nwritten: {os.path.relpath(args.md)}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"meta": meta, "results": [
                dict(r, key=list(k)) for k, r in results.items()],
                "profiles": [dict(r, key=list(k)) for k, r in profiles.items()]}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
