"""Reproduce the shape of Table 7.1 (Foley et al.): four visible-surface algorithms, 100 to
60 000 polygons, timings normalised to depth sort at 100 polygons.

    python benchmarks/table71_visible_surface.py [--size 512] [--repeat 5] [--counts 100 2500 60000]

The scene keeps its picture content constant as the polygon count grows (as the table's
scene did): N random convex quadrilaterals whose projected areas add up to twice the
screen, at random depths with a small tilt.  Each algorithm is timed best-of-``repeat``
after a warm-up run (Numba compilation is excluded); all four images are checked to agree.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from softgl.algorithms import depth_sort, prepare_scene, random_scene, scan_line, warnock, z_buffer

TABLE_7_1 = {                       # Foley et al., p. 473, as printed in the notes
    "depth sort": (1, 10, 507),
    "z-buffer": (54, 54, 54),
    "scan line": (5, 21, 100),
    "Warnock": (11, 64, 307),
}
RUN = {"depth sort": depth_sort, "z-buffer": z_buffer, "scan line": scan_line, "Warnock": warnock}


def best_time(fn, scene, size, repeat):
    best = np.inf
    image = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        image = fn(scene, size, size)
        best = min(best, time.perf_counter() - t0)
    return best, image


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=512, help="screen width and height")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--counts", type=int, nargs="+", default=[100, 2500, 60000])
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)

    warm = prepare_scene(random_scene(20, 32, 32, seed=0))
    for fn in RUN.values():
        fn(warm, 32, 32)

    times = {name: [] for name in RUN}
    for n in args.counts:
        scene = prepare_scene(random_scene(n, args.size, args.size, depth_complexity=2.0,
                                           tilt=0.3, depth_range=1000.0, seed=args.seed))
        images = {}
        for name, fn in RUN.items():
            t, images[name] = best_time(fn, scene, args.size, args.repeat)
            times[name].append(t)
        ref = images["z-buffer"]
        for name, img in images.items():
            diff = int((img != ref).sum())
            if diff:
                print(f"warning: {name} differs from the z-buffer in {diff} pixels at N={n}")

    unit = times["depth sort"][0]
    head = "".join(f"{n:>16,}" for n in args.counts)
    print(f"screen {args.size}x{args.size}, best of {args.repeat}; "
          f"unit = depth sort at {args.counts[0]} polygons = {unit * 1e3:.2f} ms")
    print(f"{'polygons':<12}{head}")
    print(f"{'':<12}" + "".join(f"{'ours (Table)':>16}" for _ in args.counts))
    for name in RUN:
        cells = []
        for k, t in enumerate(times[name]):
            ref = TABLE_7_1[name][k] if len(args.counts) == 3 else None
            ours = t / unit
            cells.append(f"{ours:>9.1f} ({ref})" if ref is not None else f"{ours:>16.1f}")
        print(f"{name:<12}" + "".join(f"{c:>16}" for c in cells))
    print("absolute times [ms]:")
    for name in RUN:
        print(f"{name:<12}" + "".join(f"{t * 1e3:>16.2f}" for t in times[name]))


if __name__ == "__main__":
    main()
