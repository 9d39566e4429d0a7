"""Render every course scene with softgl and with POV-Ray 3.7 and print the comparison.

    python tools/povray_compare.py                  # 640x480, all scenes
    python tools/povray_compare.py -W 320 -H 240 d_table_matte g_primitives
    python tools/povray_compare.py --refs ../shared/povray/refs   # stored POV-Ray PNGs
                                                   # <scene>.png (POV-Ray renders the rest)

Prints PSNR and the share of pixels within +-8 per channel (the issue's bar: PSNR >= 30 dB
and >= 97 %).  POV-Ray renders come from the installed `povray` unless --refs is given.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile

import numpy as np
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tools"))

import softgl.raytrace as rt  # noqa: E402
from povray_references import SCENES, render as povray_render  # noqa: E402


def compare(a, b):
    d = np.abs(a.astype(float) - b.astype(float))
    mse = (d ** 2).mean()
    return 10 * np.log10(255.0 ** 2 / max(mse, 1e-12)), 100.0 * (d.max(axis=2) <= 8).mean()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("-W", "--width", type=int, default=640)
    ap.add_argument("-H", "--height", type=int, default=480)
    ap.add_argument("--refs", help="folder with POV-Ray renders <scene>.png at this size")
    ap.add_argument("--save", help="folder to write softgl's renders to")
    args = ap.parse_args(argv)
    names = args.scenes or sorted(os.path.splitext(f)[0] for f in os.listdir(SCENES)
                                  if f.endswith(".pov"))
    tmp = tempfile.mkdtemp(prefix="povray_ref_")
    ok_all = True
    print(f"{'scene':24s} {'PSNR dB':>8s} {'within8 %':>10s}  verdict")
    for name in names:
        scene_path = os.path.join(SCENES, name + ".pov")
        ref_path = os.path.join(args.refs, name + ".png") if args.refs else ""
        if not os.path.exists(ref_path):
            # no stored render of this scene (e.g. h_features): ask POV-Ray itself
            ref_path = os.path.join(tmp, name + ".png")
            try:
                povray_render(scene_path, ref_path, args.width, args.height)
            except RuntimeError as e:
                print(f"{name:24s} {'-':>8s} {'-':>10s}  no reference ({e})", flush=True)
                continue
        ref = np.asarray(Image.open(ref_path).convert("RGB"))
        img = rt.load(scene_path).render(args.width, args.height)
        if args.save:
            os.makedirs(args.save, exist_ok=True)
            Image.fromarray(img).save(os.path.join(args.save, name + ".png"))
        psnr, within = compare(img, ref)
        ok = psnr >= 30 and within >= 97
        ok_all &= ok
        print(f"{name:24s} {psnr:8.2f} {within:10.2f}  {'ok' if ok else 'FAIL'}", flush=True)
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main())
