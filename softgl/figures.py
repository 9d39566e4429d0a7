"""``softgl figures OUTDIR``: write the course-algorithm and colour figures as PNG files.

    python -m softgl figures OUTDIR [--only NAME ...] [--list]

Each figure is a function of :mod:`softgl.algorithms.figures` or :mod:`softgl.color.figures`
returning a Pillow image; this module only names and saves them.
"""
from __future__ import annotations

import argparse
import pathlib
import sys

__all__ = ["FIGURES", "main", "write_figures"]


def _figures():
    from .algorithms import figures as af
    from .color import figures as cf
    return {
        "line_midpoint": lambda: af.line_figure(algorithm="midpoint"),
        "line_double_step": lambda: af.line_figure(algorithm="double-step"),
        "line_double_step_aa": lambda: af.line_figure(algorithm="double-step-aa"),
        "circle_midpoint": lambda: af.circle_figure(10, integer=True),
        "antialias": af.antialias_figure,
        "polygon_fill": af.polygon_fill_figure,
        "warnock": af.warnock_figure,
        "halftone_levels": cf.halftone_levels_figure,
        "cie_xy": cf.cie_diagram_figure,
        "hsv_hexcone": cf.hsv_hexcone_figure,
        "rgb_cube": cf.rgb_cube_figure,
        "cmy_cube": cf.cmy_cube_figure,
    }


FIGURES = ("line_midpoint", "line_double_step", "line_double_step_aa", "circle_midpoint",
           "antialias", "polygon_fill", "warnock", "halftone_levels", "cie_xy", "hsv_hexcone",
           "rgb_cube", "cmy_cube")


def write_figures(outdir, names=None):
    """Write the named figures (default: all) as OUTDIR/NAME.png; returns the paths."""
    table = _figures()
    names = list(FIGURES) if not names else list(names)
    unknown = [n for n in names if n not in table]
    if unknown:
        raise ValueError(f"unknown figure(s) {', '.join(unknown)}; known: {', '.join(FIGURES)}")
    out = pathlib.Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name in names:
        path = out / f"{name}.png"
        table[name]().save(path)
        paths.append(path)
    return paths


def main(argv=None) -> int:
    """Command line: ``softgl figures OUTDIR [--only NAME ...] [--list]``."""
    parser = argparse.ArgumentParser(prog="softgl figures",
                                     description="Write the figures of the course's raster "
                                                 "algorithms and colour models as PNG files.")
    parser.add_argument("outdir", nargs="?", help="directory for the PNG files")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="just these figures")
    parser.add_argument("--list", action="store_true", help="list the figure names and exit")
    args = parser.parse_args(argv)
    if args.list:
        print("\n".join(FIGURES))
        return 0
    if not args.outdir:
        parser.error("OUTDIR is required (or --list)")
    try:
        paths = write_figures(args.outdir, args.only)
    except ValueError as exc:
        print(f"softgl figures: {exc}", file=sys.stderr)
        return 2
    for p in paths:
        print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
