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

STEREO_CHOICES = ("pair", "left", "right", "anaglyph", "anaglyph-color", "anaglyph-green")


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
                fps=None, virtual_time=True, stereo=None, dump_buffers=None,
                watch_pixel=None):
    """Run a GLUT program in this process; the frames it showed, top row first, as
    (H, W, 3) uint8 arrays (when collect), else written to `output` (printf pattern).

    size: (width, height) overriding the program's window size; events: GLUT input
    events (softgl.GLUT.events.Event) delivered before the frames they name; virtual_time:
    Python's clocks follow the frames (see VirtualTime).  stereo: what the frames of a
    GLUT_STEREO window are (softgl.GLUT.window.STEREO_MODES; collected frames are the left
    eye's by default, (left, right) pairs with "pair"; files: a -left/-right pair by
    default).  dump_buffers: a directory that receives, after every frame, its colour,
    depth, stencil and accumulation buffers as frameNNN_<buffer>.png (softgl.inspect).
    watch_pixel: (x, y) whose fragments are recorded (softgl.inspect.fragments); the last
    frame's history is printed at the end (and written to dump_buffers/pixel.txt)."""
    import softgl.GLUT as GLUT
    compat.install()
    _reset_engine()
    GLUT.reset()
    shown = []

    def sink(window, image, right=None):
        if right is None:
            shown.append(np.ascontiguousarray(image[:, :, :3]))
        else:
            shown.append((np.ascontiguousarray(image[:, :, :3]),
                          np.ascontiguousarray(right[:, :, :3])))

    def on_window(window):
        if watch_pixel is not None:
            from softgl import inspect
            inspect.watch_pixel(int(watch_pixel[0]), int(watch_pixel[1]), window.context)

    def after_frame(window, index):
        if dump_buffers is not None:
            from softgl import inspect
            inspect.save_buffers(dump_buffers, window.context, prefix="frame%03d_" % index,
                                 color="front")

    if stereo is None and collect:
        stereo = "left"
    GLUT.configure(frames=frames, output=output if not collect else "-", size=size, fps=fps,
                   backend="headless", sink=sink if collect else None, events=list(events),
                   stereo=stereo, after_frame=after_frame, on_window=on_window)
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
    if watch_pixel is not None:
        _report_watched_pixel(dump_buffers)
    return shown


def _report_watched_pixel(directory):
    """Print (and save) the watched pixel's history of the last frame of each window."""
    from softgl import inspect
    from softgl.engine import inspector
    from softgl.GLUT import window as glut_window
    texts = []
    for w in glut_window._windows.values():
        if inspector.watch_of(w.context) is not None:
            texts.append(inspect.report(w.context))
    text = "\n\n".join(texts)
    if text:
        print(text)
        if directory is not None:
            os.makedirs(directory, exist_ok=True)
            with open(os.path.join(directory, "pixel.txt"), "w") as f:
                f.write(text + "\n")


def main(argv):
    """`softgl run PROGRAM.py [--frames N] [--output PATTERN] [--size WxH] [--stereo MODE]
    [--dump-buffers DIR] [--watch-pixel X,Y] [events] [-- args]`: options before or after
    the program; other arguments, and all after --, go to the program."""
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
    ap.add_argument("--stereo", choices=STEREO_CHOICES,
                    help="GLUT_STEREO frames: left/right image pairs (default), a red/cyan "
                         "anaglyph, its colour variant, red/green, or one eye")
    ap.add_argument("--dump-buffers", metavar="DIR",
                    help="write each frame's colour, depth, stencil and accumulation "
                         "buffers as PNG images into DIR (the pipeline inspector)")
    ap.add_argument("--watch-pixel", metavar="X,Y",
                    help="print every fragment that reached window pixel X,Y (0,0 bottom "
                         "left) in the last frame: primitive, tests, colours")
    ap.add_argument("--phong", choices=("blinn", "phong"),
                    help="light every fragment (softgl's Phong shading) with Blinn's or "
                         "Phong's specular term (sets SOFTGL_PHONG_SHADING)")
    for kind in ("key", "special", "mouse", "motion", "menu"):
        ap.add_argument("--" + kind, action="append", default=[], metavar="SPEC[@FRAME]",
                        help="deliver a GLUT %s event before frame FRAME (default 0)" % kind)
    argv = list(argv)
    program_args = []
    if "--" in argv:                     # everything after -- belongs to the program
        cut = argv.index("--")
        argv, program_args = argv[:cut], argv[cut + 1:]
    # options may come before or after the program; what softgl does not know is the
    # program's (parse_known_args)
    a, extra = ap.parse_known_args(argv)
    size = None
    if a.size:
        w, h = a.size.lower().split("x")
        size = (int(w), int(h))
    events = []
    for kind in ("key", "special", "mouse", "motion", "menu"):
        for spec in getattr(a, kind):
            events.append(ev.parse(kind, spec))
    events.sort(key=lambda e: e.frame)
    args = extra + program_args
    if not os.path.exists(a.program):
        print("softgl run: no such program: %s" % a.program, file=sys.stderr)
        return 2
    output = os.path.abspath(a.output) if a.output != "-" else "-"
    watch = None
    if a.watch_pixel:
        try:
            wx, wy = (int(v) for v in a.watch_pixel.split(","))
        except ValueError:
            print("softgl run: --watch-pixel wants X,Y (integers), not %r" % a.watch_pixel,
                  file=sys.stderr)
            return 2
        watch = (wx, wy)
    dump = os.path.abspath(a.dump_buffers) if a.dump_buffers else None
    if a.phong:
        os.environ["SOFTGL_PHONG_SHADING"] = a.phong
    run_program(a.program, frames=a.frames, size=size, argv=args, output=output,
                events=events, collect=False, fps=a.fps, virtual_time=not a.real_time,
                stereo=a.stereo, dump_buffers=dump, watch_pixel=watch)
    return 0
