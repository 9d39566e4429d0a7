"""Render reference images of the test scenes with the installed POV-Ray 3.7.

    python tools/povray_references.py                 # 160x120 refs for the tests
    python tools/povray_references.py -W 640 -H 480 --out /tmp/refs640 SCENE...

Writes <out>/<scene>_<W>x<H>.png, made as POV-Ray's own renders of the course scenes
were: no antialiasing, sRGB output, one thread, run from the scene's folder.  Needs
the `povray` command (Debian package povray); tests only read the committed PNGs.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = os.path.join(ROOT, "tests", "data", "povray", "scenes")
REFS = os.path.join(ROOT, "tests", "data", "povray", "refs")
# scenes the image tests compare at small size (fast to render and to trace)
TEST_SCENES = ["a_refraction_ior150", "b_transp_reflect", "c_recursion_L03", "d_table_matte",
               "d_table_softshadow", "e_spheres_N00100", "g_primitives", "h_features",
               "i_features", "j_orthographic"]


def povray_command(scene_path, out_png, width, height, threads=1, antialias=False):
    aa = ["+A0.3", "+AM1", "+R3", "-J"] if antialias else ["-A"]
    return ["povray", f"+I{os.path.basename(scene_path)}", f"+O{os.path.abspath(out_png)}",
            f"+W{width}", f"+H{height}", *aa, "-D", "+FN8", "+Q9", f"+WT{threads}",
            "File_Gamma=sRGB"]


def render(scene_path, out_png, width, height, threads=1, antialias=False):
    """Run POV-Ray on one scene; returns its reported trace time in seconds (or None)."""
    if shutil.which("povray") is None:
        raise RuntimeError("povray is not installed (apt-get install povray)")
    cmd = povray_command(scene_path, out_png, width, height, threads, antialias)
    p = subprocess.run(cmd, cwd=os.path.dirname(os.path.abspath(scene_path)),
                       capture_output=True, text=True)
    if p.returncode != 0 or not os.path.exists(out_png):
        raise RuntimeError(f"povray failed on {scene_path}:\n{p.stderr[-2000:]}")
    return trace_seconds(p.stderr + p.stdout)


def trace_seconds(log):
    """POV-Ray's 'Trace Time: ... (x.xxx seconds)' from its console output."""
    m = re.search(r"Trace Time:.*?\(([\d.]+) seconds\)", log)
    return float(m.group(1)) if m else None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenes", nargs="*", help="scene names (default: the test scenes)")
    ap.add_argument("-W", "--width", type=int, default=160)
    ap.add_argument("-H", "--height", type=int, default=120)
    ap.add_argument("--out", default=REFS)
    ap.add_argument("--aa", action="store_true",
                    help="+A0.3 +AM1 +R3 -J (adaptive antialiasing, no jitter): <scene>_<W>x<H>_aa.png")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    for name in args.scenes or TEST_SCENES:
        name = os.path.splitext(os.path.basename(name))[0]
        out = os.path.join(args.out, f"{name}_{args.width}x{args.height}{'_aa' if args.aa else ''}.png")
        t = render(os.path.join(SCENES, name + ".pov"), out, args.width, args.height,
                   antialias=args.aa)
        print(f"{name:24s} -> {os.path.relpath(out, ROOT)}  (POV-Ray trace {t} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
