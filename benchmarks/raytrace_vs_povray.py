"""softgl's ray tracer against POV-Ray 3.7 on one thread, measured in the same run.

    python benchmarks/raytrace_vs_povray.py            # course scenes + N-spheres, 640x480
    python benchmarks/raytrace_vs_povray.py --cold     # also the cold first-call cost

For every scene: POV-Ray's reported Trace Time with +WT1 (best of --repeat runs) and
softgl's trace time with threads=1 on a second render call (scene loaded, kernels
compiled and cached, acceleration built), best of --repeat.  softgl's CPU time is shown
too, since the machine may be shared.  The bar: ratio <= 1, and growth with N no faster
than POV-Ray's.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tools"))

from povray_references import SCENES, render as povray_render  # noqa: E402

COURSE = ["a_refraction_ior150", "b_transp_reflect", "c_recursion_L03", "d_table_matte",
          "d_table_softshadow", "f_mesh_torus_26k", "g_primitives"]
SPHERES = ["e_spheres_N00010", "e_spheres_N00100", "e_spheres_N01000", "e_spheres_N10000"]

COLD_SNIPPET = """
import time, sys
t0 = time.perf_counter()
import softgl.raytrace as rt
t1 = time.perf_counter()
s = rt.load(sys.argv[1])
t2 = time.perf_counter()
s.render(640, 480, threads=1)
t3 = time.perf_counter()
print(f"{t1 - t0:.2f} {t2 - t1:.2f} {t3 - t2:.2f} {s.last_stats.trace_s:.3f}")
"""


def measure(name, width, height, repeat):
    import softgl.raytrace as rt
    path = os.path.join(SCENES, name + ".pov")
    tmp = tempfile.mkdtemp(prefix="bench_")
    pov = min(povray_render(path, os.path.join(tmp, "p.png"), width, height, threads=1)
              for _ in range(repeat))
    t0 = time.perf_counter()
    scene = rt.load(path)
    t_parse = time.perf_counter() - t0
    scene.render(width, height, threads=1)            # first call: compile / build
    walls, cpus = [], []
    for _ in range(repeat):
        c0 = time.process_time()
        scene.render(width, height, threads=1)
        cpus.append(time.process_time() - c0)
        walls.append(scene.last_stats.trace_s)
    return pov, min(walls), min(cpus), t_parse


def cold(name):
    """First render in a fresh process: with the compile cache as it is, and empty."""
    env = dict(os.environ, PYTHONPATH=ROOT)
    path = os.path.join(SCENES, name + ".pov")
    out = {}
    empty = tempfile.mkdtemp()
    for label, extra in (("warm cache", {}),
                         ("empty cache", {"SOFTGL_CACHE_DIR": empty, "NUMBA_CACHE_DIR": empty})):
        p = subprocess.run([sys.executable, "-c", COLD_SNIPPET, path], env=dict(env, **extra),
                           capture_output=True, text=True, check=True)
        out[label] = [float(x) for x in p.stdout.split()]
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("-W", "--width", type=int, default=640)
    ap.add_argument("-H", "--height", type=int, default=480)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cold", action="store_true", help="also measure the cold first call")
    ap.add_argument("scenes", nargs="*")
    args = ap.parse_args(argv)
    names = args.scenes or COURSE + SPHERES
    print(f"{args.width}x{args.height}, one thread; times in seconds (best of {args.repeat})")
    print(f"{'scene':22s} {'POV-Ray':>8s} {'softgl':>8s} {'ratio':>6s} {'sg cpu':>8s} {'sg parse':>9s}")
    res = {}
    for name in names:
        pov, wall, cpu, parse = measure(name, args.width, args.height, args.repeat)
        res[name] = (pov, wall)
        print(f"{name:22s} {pov:8.3f} {wall:8.3f} {wall / pov:6.2f} {cpu:8.3f} {parse:9.2f}",
              flush=True)
    if all(n in res for n in (SPHERES[0], SPHERES[-1])):
        gp = res[SPHERES[-1]][0] / res[SPHERES[0]][0]
        gs = res[SPHERES[-1]][1] / res[SPHERES[0]][1]
        print(f"growth N=10 -> 10000: POV-Ray x{gp:.2f}, softgl x{gs:.2f}")
    if args.cold:
        c = cold("d_table_matte")
        for label, (imp, load, first, trace) in c.items():
            print(f"cold first call ({label}): import {imp:.2f} s, load {load:.2f} s, "
                  f"first render {first:.2f} s (trace {trace:.3f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
