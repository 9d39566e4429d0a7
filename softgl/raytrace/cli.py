"""Command line: ``softgl trace SCENE.pov -W 640 -H 480 -o out.png [options]``.

POV-Ray style switches are accepted too: +W640 +H480 +Oout.png, +A[threshold] (adaptive
antialiasing), -A, +R<n> (antialias depth), +J[amount] (jitter), +WT<n> (threads).
"""
from __future__ import annotations

import argparse
import os
import re
import sys
import time

USAGE = "softgl trace SCENE.pov [-W 640] [-H 480] [-o out.png] [--accel bvh|grid] " \
        "[--threads N] [+A[0.3]] [+R3] [+J[1.0]]"


def _translate_pov_switches(argv):
    """Turn POV-Ray's +X / -X switches into argparse options."""
    out = []
    for a in argv:
        m = re.fullmatch(r"([+-])([A-Za-z]+)(.*)", a)
        if not m or a.startswith("--") or (a.startswith("-") and a[1:2] in ("W", "H", "o") and len(a) == 2):
            out.append(a)
            continue
        sign, key, val = m.group(1), m.group(2).upper(), m.group(3)
        if key == "W" and val:
            out += ["--width", val]
        elif key == "H" and val:
            out += ["--height", val]
        elif key == "O" and val:
            out += ["--output", val]
        elif key == "WT" and val:
            out += ["--threads", val]
        elif key == "A":
            if sign == "+":
                out += ["--antialias"] + (["--aa-threshold", val] if val else [])
            else:
                out += ["--no-antialias"]
        elif key == "AM":
            pass        # only POV-Ray's method 1 is implemented
        elif key == "R" and val:
            out += ["--aa-depth", val]
        elif key == "J":
            if sign == "+":
                out += ["--jitter"] + (["--jitter-amount", val] if val else [])
        elif key in ("D", "P", "V", "GA", "FN", "Q"):
            pass        # display, pause, verbosity, file type, quality: no effect here
        else:
            out.append(a)
    return out


def build_parser():
    p = argparse.ArgumentParser(prog="softgl trace", usage=USAGE,
                                description="Ray trace a POV-Ray 3.7 scene (softgl's SDL subset).")
    p.add_argument("scene", help="the .pov file")
    p.add_argument("-W", "--width", type=int, default=640)
    p.add_argument("-H", "--height", type=int, default=480)
    p.add_argument("-o", "--output", default=None, help="output PNG (default: scene name .png)")
    p.add_argument("--accel", choices=("bvh", "grid"), default="bvh")
    p.add_argument("--threads", type=int, default=None, help="default: all cores")
    p.add_argument("--antialias", action="store_true", help="+A: adaptive supersampling")
    p.add_argument("--no-antialias", dest="antialias", action="store_false")
    p.add_argument("--aa-threshold", type=float, default=0.3)
    p.add_argument("--aa-depth", type=int, default=3)
    p.add_argument("--jitter", action="store_true")
    p.add_argument("--jitter-amount", type=float, default=1.0)
    p.add_argument("--include-path", action="append", default=[],
                   help="extra folder #include may read from")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--quiet", action="store_true", help="no statistics")
    return p


def main(argv=None) -> int:
    """Entry point of ``softgl trace``; returns the process exit code."""
    from . import SceneError, load

    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(_translate_pov_switches(argv))
    out = args.output or os.path.splitext(os.path.basename(args.scene))[0] + ".png"
    t0 = time.perf_counter()
    try:
        scene = load(args.scene, library_paths=args.include_path)
    except SceneError as e:
        print(f"softgl trace: {e}", file=sys.stderr)
        return 1
    t_parse = time.perf_counter() - t0
    for w in scene.description.warnings:
        print(f"softgl trace: warning: {w}", file=sys.stderr)
    try:
        image = scene.render(args.width, args.height, threads=args.threads, accel=args.accel,
                             antialias=args.antialias, aa_threshold=args.aa_threshold,
                             aa_depth=args.aa_depth, jitter=args.jitter,
                             jitter_amount=args.jitter_amount, progress=not args.no_progress)
    except ValueError as e:
        print(f"softgl trace: {e}", file=sys.stderr)
        return 1
    try:
        scene.save(image, out)
    except (OSError, ValueError) as e:
        print(f"softgl trace: cannot write {out}: {e}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(scene.last_stats.report())
        print(f"Parse Time:       {t_parse:8.3f} s    Total: {time.perf_counter() - t0:.3f} s")
        print(f"Wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
