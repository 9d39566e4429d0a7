"""Run an unmodified PyOpenGL/GLUT program on softgl (`python -m softgl run program.py`).

The program's `import OpenGL...` resolves to softgl (softgl.compat), and its
glutMainLoop runs headless for the requested number of frames, writing PNG files or,
through `run_program`, returning the frames as arrays.
"""
import os
import runpy
import sys

import numpy as np

from softgl import compat


def _reset_engine():
    from softgl.engine import display_list, immediate
    immediate.reset()
    immediate.in_begin = False
    immediate.compiling = None
    display_list.replaying = 0


class VirtualTime:
    """Python's clocks follow GLUT's virtual clock while a program runs headless: frame k
    is at k / fps seconds after the start, and time.sleep returns at once, so animations
    driven by time.time() advance by exactly one frame time per frame."""

    NAMES = ("time", "perf_counter", "monotonic", "process_time")

    def __init__(self):
        import time
        self.time = time
        self.saved = {}

    def now(self):
        from softgl.GLUT import window
        ms = window._virtual_ms
        return (ms or 0.0) / 1000.0

    def __enter__(self):
        t = self.time
        base = {n: getattr(t, n)() for n in self.NAMES}
        for n in self.NAMES + tuple(n + "_ns" for n in self.NAMES) + ("sleep",):
            self.saved[n] = getattr(t, n)
        for n in self.NAMES:
            b = base[n]
            setattr(t, n, (lambda b: lambda: b + self.now())(b))
            setattr(t, n + "_ns", (lambda b: lambda: int((b + self.now()) * 1e9))(b))
        t.sleep = lambda seconds: None
        return self

    def __exit__(self, *exc):
        for n, f in self.saved.items():
            setattr(self.time, n, f)


def run_program(path, frames=1, size=None, argv=(), output=None, events=(), collect=True,
                fps=None, virtual_time=True):
    """Run a GLUT program in this process; the frames it showed, top row first, as
    (H, W, 3) uint8 arrays (when collect), else written to `output` (printf pattern).

    size: (width, height) overriding the program's window size; events: GLUT input
    events (softgl.GLUT.events.Event) delivered before the frames they name; virtual_time:
    Python's clocks follow the frames (see VirtualTime)."""
    import softgl.GLUT as GLUT
    compat.install()
    _reset_engine()
    GLUT.reset()
    shown = []

    def sink(window, image):
        shown.append(np.ascontiguousarray(image[:, :, :3]))

    GLUT.configure(frames=frames, output=output if not collect else "-", size=size, fps=fps,
                   backend="headless", sink=sink if collect else None, events=list(events))
    path = os.path.abspath(path)
    old_argv, old_cwd, old_path = sys.argv, os.getcwd(), list(sys.path)
    sys.argv = [path] + list(argv)
    sys.path.insert(0, os.path.dirname(path))
    clock = VirtualTime() if virtual_time else None
    try:
        os.chdir(os.path.dirname(path))
        if clock is not None:
            clock.__enter__()
        runpy.run_path(path, run_name="__main__")
    except SystemExit as exc:
        if exc.code not in (None, 0):
            raise
    finally:
        if clock is not None:
            clock.__exit__()
        os.chdir(old_cwd)
        sys.argv = old_argv
        sys.path[:] = old_path
        GLUT.configure()
    return shown


def main(argv):
    """`softgl run PROGRAM.py [--frames N] [--output PATTERN] [--size WxH] [events] [-- args]`"""
    import argparse
    from softgl.GLUT import events as ev
    ap = argparse.ArgumentParser(prog="softgl run", description=main.__doc__)
    ap.add_argument("program")
    ap.add_argument("--frames", type=int, default=1, help="frames to render (default 1)")
    ap.add_argument("--output", default="frame%03d.png",
                    help="PNG file name pattern (default frame%%03d.png; - writes none)")
    ap.add_argument("--size", help="window size WxH, overriding the program's")
    ap.add_argument("--fps", type=float, default=30.0, help="virtual frames per second")
    ap.add_argument("--real-time", action="store_true",
                    help="leave Python's clocks alone (by default they follow the frames)")
    for kind in ("key", "special", "mouse", "motion", "menu"):
        ap.add_argument("--" + kind, action="append", default=[], metavar="SPEC[@FRAME]",
                        help="deliver a GLUT %s event before frame FRAME (default 0)" % kind)
    ap.add_argument("args", nargs=argparse.REMAINDER, help="arguments for the program")
    a = ap.parse_args(argv)
    size = None
    if a.size:
        w, h = a.size.lower().split("x")
        size = (int(w), int(h))
    events = []
    for kind in ("key", "special", "mouse", "motion", "menu"):
        for spec in getattr(a, kind):
            events.append(ev.parse(kind, spec))
    events.sort(key=lambda e: e.frame)
    args = a.args[1:] if a.args[:1] == ["--"] else a.args
    if not os.path.exists(a.program):
        print("softgl run: no such program: %s" % a.program, file=sys.stderr)
        return 2
    output = os.path.abspath(a.output) if a.output != "-" else "-"
    run_program(a.program, frames=a.frames, size=size, argv=args, output=output,
                events=events, collect=False, fps=a.fps, virtual_time=not a.real_time)
    return 0
