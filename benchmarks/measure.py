"""The measuring child process of run.py: one workload on one implementation, one JSON line.

    python benchmarks/measure.py --impl softgl --workload fill_flat
    PYOPENGL_PLATFORM=egl EGL_PLATFORM=surfaceless GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0 \\
        .mesa-venv/bin/python benchmarks/measure.py --impl mesa --context egl --workload fill_flat

Sequence: import GL (softgl through softgl.compat, or PyOpenGL), make the context, the
workload's setup, the first frame (the cold one: Numba loads or compiles its kernels,
llvmpipe compiles its shaders; reported on its own), `--warmup` more frames, then timed
frames until both --min-time seconds and --min-frames frames have passed (at most
--max-frames).  A timed frame is frame() + glFinish() on the wall clock; CPU time is the
process's (all threads).  Over the timed frames it also records how much CPU other
processes took (machine_load), since the machine is shared.  The result is printed as
one line `RESULT {json}`; nothing is asserted.
"""
import argparse
import json
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def prepare_imports(impl):
    sys.path.insert(0, HERE)
    if impl == "softgl":
        sys.path.insert(0, ROOT)
        import softgl.compat
        softgl.compat.install()     # `OpenGL.GL` etc. now resolve to softgl


def gl_string(GL, name):
    value = GL.glGetString(name)
    return value.decode() if isinstance(value, bytes) else str(value)


def timed_frames(workload, finish, min_time, min_frames, max_frames):
    import machine_load
    wall, cpu = [], []
    busy_before = machine_load.busy_seconds()
    cpu_start, wall_start = time.process_time(), time.perf_counter()
    while True:
        c0, t0 = time.process_time(), time.perf_counter()
        workload.frame()
        finish()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        elapsed = time.perf_counter() - wall_start
        if len(wall) >= max_frames or (len(wall) >= min_frames and elapsed >= min_time):
            break
    total_wall = time.perf_counter() - wall_start
    total_cpu = time.process_time() - cpu_start
    share = machine_load.foreign_share(busy_before, machine_load.busy_seconds(), total_cpu,
                                       total_wall)
    return wall, cpu, total_wall, share


def save_frame(GL, width, height, path):
    import numpy as np
    from PIL import Image
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    data = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
    rows = np.frombuffer(bytes(data), np.uint8).reshape(height, width, 3)
    Image.fromarray(np.ascontiguousarray(rows[::-1])).save(path)   # GL rows are bottom-up


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--impl", choices=["softgl", "mesa"], required=True)
    ap.add_argument("--context", choices=["auto", "softgl", "egl", "glut"], default="auto")
    ap.add_argument("--workload", required=True)
    ap.add_argument("--warmup", type=int, default=2)
    ap.add_argument("--min-time", type=float, default=3.0)
    ap.add_argument("--min-frames", type=int, default=5)
    ap.add_argument("--max-frames", type=int, default=200)
    ap.add_argument("--profile", action="store_true",
                    help="softgl only: after warm-up, time one frame per pipeline stage")
    ap.add_argument("--image", default="",
                    help="save the last frame as a PNG here (to check both draw the same)")
    ap.add_argument("--probe", action="store_true",
                    help="only make a context and report the renderer (availability check)")
    args = ap.parse_args(argv)

    started = time.perf_counter()
    prepare_imports(args.impl)
    import contexts
    import workloads
    if args.workload not in workloads.REGISTRY:
        raise SystemExit(f"unknown workload {args.workload!r}")
    workload = workloads.create(args.workload)
    from OpenGL import GL
    kind = args.context
    if kind == "auto":
        kind = "softgl" if args.impl == "softgl" else ("glut" if workload.accum else "egl")
    width, height = workload.size
    contexts.create(kind, width, height, workload.accum)
    result = {"impl": args.impl, "workload": args.workload, "context": kind,
              "size": [width, height], "renderer": gl_string(GL, GL.GL_RENDERER),
              "numba_threads": os.environ.get("NUMBA_NUM_THREADS"),
              "lp_threads": os.environ.get("LP_NUM_THREADS")}
    if workload.accum:
        result["accum_red_bits"] = int(GL.glGetIntegerv(GL.GL_ACCUM_RED_BITS))
    result["startup_s"] = time.perf_counter() - started
    if args.probe:
        print("RESULT " + json.dumps(result), flush=True)
        os._exit(0)

    t0 = time.perf_counter()
    workload.setup(width, height)
    GL.glFinish()
    result["setup_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    workload.frame()
    GL.glFinish()
    result["first_frame_ms"] = 1e3 * (time.perf_counter() - t0)
    for _ in range(args.warmup):
        workload.frame()
        GL.glFinish()
    result["thread_count"] = len(os.listdir("/proc/self/task")) if os.path.isdir(
        "/proc/self/task") else None

    if args.profile:
        import stage_profile
        extra = [vars(m) for name, m in list(sys.modules.items())
                 if name.startswith("workloads.")]
        frame_ms, rows = stage_profile.profile_frame(workload.frame, GL.glFinish, extra)
        result.update(profile_frame_ms=frame_ms, profile=rows)
    else:
        wall, cpu, total_wall, share = timed_frames(workload, GL.glFinish, args.min_time,
                                                   args.min_frames, args.max_frames)
        result.update(frames=len(wall), ms_median=1e3 * statistics.median(wall),
                      ms_min=1e3 * min(wall), ms_max=1e3 * max(wall),
                      ms_mean=1e3 * total_wall / len(wall),
                      cpu_ms_median=1e3 * statistics.median(cpu),
                      cpu_ms_mean=1e3 * sum(cpu) / len(cpu),
                      foreign_share=share, counts=workload.counts)
    result["gl_error"] = int(GL.glGetError())
    if args.image:
        save_frame(GL, width, height, args.image)
    print("RESULT " + json.dumps(result), flush=True)
    sys.stdout.flush()
    os._exit(0)     # skip context teardown (EGL/GLUT exit handlers)


if __name__ == "__main__":
    main()
