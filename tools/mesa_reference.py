#!/usr/bin/env python3
"""Render the test programs on Mesa and store them as softgl's reference data.

    .mesa-venv/bin/python tools/mesa_reference.py                 # every case
    .mesa-venv/bin/python tools/mesa_reference.py core_rect tex_1d  # some cases
    .mesa-venv/bin/python tools/mesa_reference.py --list           # what the cases are
    options: --no-calibrate (skip the softpipe run)  --prune (drop references of
             vanished programs)  --timeout S  --out DIR (default tests/references)

Cases are every `tests/programs/*.py` (files starting with "_" excepted) and every
`examples/*.py` whose header asks for it (case name "example_<stem>").  A header comment in
the first 30 lines sets the capture:

    # reference: frames=3 size=128x128 timeout=60      (image case; all keys optional)
    # reference: text                                  (the case is the program's stdout)
    # reference: calibrate=no       (no softpipe run: the fixed tolerance floors apply; for
                                     programs softpipe cannot run, e.g. front-buffer drawing)

Each program is a plain PyOpenGL + GLUT program.  It runs in a child process on Mesa
(llvmpipe, then softpipe for calibration) with GLUT's main loop taken over; softgl's launcher
implements the same capture semantics, which are:

  * glutDisplayFunc / glutReshapeFunc / glutIdleFunc / glutTimerFunc / glutVisibilityFunc
    are recorded; the window gets the header's size, else the program's
    glutInitWindowSize, else 300x300; glutFullScreen / glutReshapeWindow /
    glutPositionWindow are ignored.
  * glutMainLoop: visibility(GLUT_VISIBLE), reshape(w, h), then frame k = 0..N-1:
    for k > 0 the fake clock advances 1/30 s, then idle() runs, then every timer whose due
    time has come (in due order; a timer registered meanwhile waits for the next frame);
    then display().
  * Double-buffered: the frame is read inside glutSwapBuffers just before the swap, during
    the last display(), from GL_BACK.  Single-buffered (or no swap in the last display()):
    after display() returns, from GL_FRONT (GL_BACK if double-buffered).  glReadPixels
    RGBA/UNSIGNED_BYTE with default pack and transfer state; stored as RGB, top row first.
  * time.time / perf_counter / monotonic / process_time (and *_ns) and
    glutGet(GLUT_ELAPSED_TIME) follow the fake clock (0 at the first frame); time.sleep
    returns at once; `random` and `numpy.random` are seeded with 0.

Output (tests/references/): <name>.png (llvmpipe), <name>.txt (text cases) and
calibration.json: per case the program path, its SHA-256, frames, size, the image size and
the llvmpipe-vs-softpipe metrics that tests/imagecompare.py turns into tolerances.
"""
import argparse
import hashlib
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mesa_common  # noqa: E402

DEFAULT_TIMEOUT = 120.0
DEFAULT_WINDOW_SIZE = (300, 300)
FRAME_PERIOD = 1.0 / 30.0
HEADER_LINES = 30


# ---------------------------------------------------------------------------------------
# case discovery
# ---------------------------------------------------------------------------------------

def parse_reference_header(path):
    """The `# reference: ...` options of a program, or None if it has no such line."""
    with open(path, encoding="utf-8", errors="replace") as handle:
        head = [handle.readline() for _ in range(HEADER_LINES)]
    options = None
    for line in head:
        match = re.match(r"\s*#\s*reference:\s*(.*)$", line)
        if not match:
            continue
        options = options or {}
        for token in match.group(1).split():
            key, sep, value = token.partition("=")
            options[key.strip()] = value.strip() if sep else True
    return options


def parse_size(text):
    """'128x96' -> (128, 96)."""
    match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", str(text))
    if not match:
        raise ValueError("size must look like 128x96, not %r" % (text,))
    width, height = int(match.group(1)), int(match.group(2))
    if not (1 <= width <= 1024 and 1 <= height <= 768):
        raise ValueError("size %dx%d does not fit the virtual screen" % (width, height))
    return width, height


def case_from_program(path, name):
    """A case description (dict) for one program file."""
    header = parse_reference_header(path) or {}
    unknown = set(header) - {"frames", "size", "text", "timeout", "calibrate"}
    if unknown:
        raise ValueError("%s: unknown reference option(s) %s" % (path, sorted(unknown)))
    frames = int(header.get("frames", 1))
    if frames < 1:
        raise ValueError("%s: frames must be >= 1" % path)
    size = parse_size(header["size"]) if "size" in header else None
    if header.get("calibrate", "yes") not in ("yes", "no"):
        raise ValueError("%s: calibrate must be yes or no" % path)
    return {
        "name": name,
        "path": Path(path),
        "kind": "text" if header.get("text") is True else "image",
        "frames": frames,
        "size": size,
        "timeout": float(header.get("timeout", DEFAULT_TIMEOUT)),
        "calibrate": header.get("calibrate", "yes") == "yes",
    }


def discover_cases():
    """All cases, sorted by name: tests/programs/*.py and opted-in examples/*.py."""
    cases = []
    for path in sorted(mesa_common.PROGRAM_DIR.glob("*.py")):
        if not path.name.startswith("_"):
            cases.append(case_from_program(path, path.stem))
    for path in sorted(mesa_common.EXAMPLE_DIR.glob("*.py")):
        if parse_reference_header(path) is not None:
            cases.append(case_from_program(path, "example_" + path.stem))
    names = [case["name"] for case in cases]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ValueError("duplicate case names: %s" % duplicates)
    return cases


def file_sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# ---------------------------------------------------------------------------------------
# child side: run one program on Mesa with GLUT's main loop taken over
# ---------------------------------------------------------------------------------------

class _MainLoopFinished(BaseException):
    """Raised out of the taken-over glutMainLoop (BaseException: programs' `except
    Exception` blocks must not swallow it)."""


class FakeClock:
    """Time that advances only when the frame loop says so."""

    EPOCH = 1_600_000_000.0

    def __init__(self):
        self.now = 0.0

    def install(self):
        import time as time_module
        clock = self
        time_module.time = lambda: clock.EPOCH + clock.now
        time_module.time_ns = lambda: int((clock.EPOCH + clock.now) * 1e9)
        for name in ("perf_counter", "monotonic", "process_time", "thread_time"):
            setattr(time_module, name, lambda: clock.now)
            setattr(time_module, name + "_ns", lambda: int(clock.now * 1e9))
        time_module.sleep = lambda seconds: None


class GlutTakeover:
    """Replaces GLUT's main loop and callbacks registration with the capture protocol."""

    def __init__(self, glut, gl, clock, frames, size, out_png, force_double=False):
        self.glut = glut
        self.force_double = force_double
        self.gl = gl
        self.frames = frames
        self.size_override = size
        self.out_png = out_png
        self.clock = clock
        self.requested_size = DEFAULT_WINDOW_SIZE
        self.display_mode = None
        self.window_size = None
        self.window_id = None
        self.exposed = False
        self.callbacks = {}
        self.timers = []           # [due_time, order, func, value]
        self.timer_order = 0
        self.capturing = False
        self.captured = None
        self.real = {}

    # -- installation -------------------------------------------------------------------
    def install(self):
        replacements = {
            "glutInitWindowSize": self.init_window_size,
            "glutInitDisplayMode": self.init_display_mode,
            "glutCreateWindow": self.create_window,
            "glutDisplayFunc": self.recorder("display"),
            "glutReshapeFunc": self.recorder("reshape"),
            "glutIdleFunc": self.recorder("idle"),
            "glutVisibilityFunc": self.recorder("visibility"),
            "glutTimerFunc": self.timer_func,
            "glutSwapBuffers": self.swap_buffers,
            "glutMainLoop": self.main_loop,
            "glutGet": self.get,
            "glutPostRedisplay": lambda *args: None,
            "glutFullScreen": lambda *args: None,
            "glutReshapeWindow": lambda *args: None,
            "glutPositionWindow": lambda *args: None,
            "glutLeaveMainLoop": lambda *args: None,
        }
        for name, replacement in replacements.items():
            self.real[name] = getattr(self.glut, name)
            setattr(self.glut, name, replacement)

    def recorder(self, slot):
        def register(func, *args):
            self.callbacks[slot] = func
        return register

    def init_window_size(self, width, height):
        self.requested_size = (int(width), int(height))
        self.real["glutInitWindowSize"](width, height)

    def init_display_mode(self, mode):
        self.display_mode = int(mode)
        if self.force_double:
            mode = int(mode) | int(self.glut.GLUT_DOUBLE)
        self.real["glutInitDisplayMode"](mode)

    def create_window(self, title):
        if self.window_id is not None:
            raise RuntimeError("the reference harness supports one window per program")
        self.window_size = tuple(self.size_override or self.requested_size)
        self.real["glutInitWindowSize"](*self.window_size)
        self.window_id = self.real["glutCreateWindow"](title)
        # freeglut insists on a display callback; ours only notes that the window is mapped.
        self.real["glutDisplayFunc"](self.on_expose)
        return self.window_id

    def on_expose(self):
        self.exposed = True

    def timer_func(self, msecs, func, value):
        due = self.clock.now + max(0, int(msecs)) / 1000.0
        self.timers.append([due, self.timer_order, func, value])
        self.timer_order += 1

    def get(self, what):
        if int(what) == int(self.glut.GLUT_ELAPSED_TIME):
            return int(round(self.clock.now * 1000.0))
        return self.real["glutGet"](what)

    @property
    def double_buffered(self):
        mode = self.display_mode or 0
        return bool(mode & int(self.glut.GLUT_DOUBLE))

    # -- the frame loop -----------------------------------------------------------------
    def swap_buffers(self):
        if not self.double_buffered:
            # GLUT ignores a swap of a single-buffered window (also when the visual was
            # made double-buffered behind the program's back, see run_child).
            self.gl.glFlush()
            return
        if self.capturing and self.captured is None:
            self.captured = self.read_frame(self.gl.GL_BACK)
        self.real["glutSwapBuffers"]()

    def main_loop(self):
        if self.window_id is None:
            raise RuntimeError("glutMainLoop called before glutCreateWindow")
        for _ in range(10000):
            if self.exposed:
                break
            self.glut.glutMainLoopEvent()
        if not self.exposed:
            raise RuntimeError("the window was never mapped")
        actual = (self.real["glutGet"](self.glut.GLUT_WINDOW_WIDTH),
                  self.real["glutGet"](self.glut.GLUT_WINDOW_HEIGHT))
        if tuple(actual) != self.window_size:
            raise RuntimeError("window is %dx%d, wanted %dx%d" % (*actual, *self.window_size))
        width, height = self.window_size
        if "visibility" in self.callbacks:
            self.callbacks["visibility"](self.glut.GLUT_VISIBLE)
        if "reshape" in self.callbacks:
            self.callbacks["reshape"](width, height)
        display = self.callbacks.get("display")
        for frame in range(self.frames):
            if frame > 0:
                self.clock.now = frame * FRAME_PERIOD
                if self.callbacks.get("idle") is not None:
                    self.callbacks["idle"]()
                self.fire_due_timers()
            last = frame == self.frames - 1
            self.capturing = last
            if display is not None:
                display()
            if last and self.captured is None:
                front_is_real = not (self.double_buffered or self.force_double)
                buffer = self.gl.GL_FRONT if front_is_real else self.gl.GL_BACK
                self.captured = self.read_frame(buffer)
        self.capturing = False
        self.save_capture()
        raise _MainLoopFinished()

    def fire_due_timers(self):
        due = sorted((t for t in self.timers if t[0] <= self.clock.now + 1e-9),
                     key=lambda t: (t[0], t[1]))
        for timer in due:
            self.timers.remove(timer)
        for _, _, func, value in due:
            func(value)

    def read_frame(self, buffer):
        """Read the colour buffer as (H, W, 3) uint8, top row first, without disturbing
        the program's pixel state."""
        import numpy
        gl = self.gl
        width, height = self.window_size
        gl.glFinish()
        gl.glPushAttrib(gl.GL_PIXEL_MODE_BIT)
        gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
        pack_buffer = int(gl.glGetIntegerv(gl.GL_PIXEL_PACK_BUFFER_BINDING))
        try:
            gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, 0)
            for pname, value in ((gl.GL_PACK_ALIGNMENT, 1), (gl.GL_PACK_ROW_LENGTH, 0),
                                 (gl.GL_PACK_SKIP_ROWS, 0), (gl.GL_PACK_SKIP_PIXELS, 0),
                                 (gl.GL_PACK_SWAP_BYTES, 0), (gl.GL_PACK_LSB_FIRST, 0)):
                gl.glPixelStorei(pname, value)
            gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
            for channel in ("RED", "GREEN", "BLUE", "ALPHA"):
                gl.glPixelTransferf(getattr(gl, "GL_%s_SCALE" % channel), 1.0)
                gl.glPixelTransferf(getattr(gl, "GL_%s_BIAS" % channel), 0.0)
            gl.glReadBuffer(buffer)
            data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        finally:
            gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, pack_buffer)
            gl.glPopClientAttrib()
            gl.glPopAttrib()
        pixels = numpy.frombuffer(bytes(data) if not isinstance(data, numpy.ndarray)
                                  else data.tobytes(), dtype=numpy.uint8)
        return pixels.reshape(height, width, 4)[::-1, :, :3].copy()

    def save_capture(self):
        if self.out_png is None:
            return
        from PIL import Image
        Image.fromarray(self.captured, "RGB").save(self.out_png)


class _InstallWhenImported:
    """A sys.meta_path finder that runs a hook right after one module is imported.

    The GLUT takeover must not import OpenGL.GL before the program does: PyOpenGL reads
    switches such as OpenGL.ERROR_CHECKING when OpenGL.GL is first imported, and programs
    set them after `import OpenGL`.  So the takeover is installed when the program itself
    imports OpenGL.GLUT.
    """

    def __init__(self, module_name, hook):
        self.module_name = module_name
        self.hook = hook

    def find_spec(self, fullname, path=None, target=None):
        if fullname != self.module_name:
            return None
        import importlib.machinery
        spec = importlib.machinery.PathFinder.find_spec(fullname, path)
        if spec is None or spec.loader is None:
            return None
        original_exec = spec.loader.exec_module
        hook = self.hook

        def exec_module(module):
            original_exec(module)
            hook(module)
        spec.loader.exec_module = exec_module
        sys.meta_path.remove(self)
        return spec


def run_child(config):
    """Entry point of the child process (runs on Mesa)."""
    import random
    import runpy
    program = Path(config["program"])
    os.chdir(program.parent)
    sys.path.insert(0, str(program.parent))
    sys.argv = [str(program)]
    random.seed(0)
    import numpy
    numpy.random.seed(0)
    clock = FakeClock()
    clock.install()
    takeovers = []

    def take_over(glut_module):
        import OpenGL.GL as gl
        # Mesa 22's softpipe cannot render into a single-buffered GLX window on Xvfb (its
        # fake-front update fails with BadMatch in X_GetImage), so for softpipe the visual
        # is made double-buffered and the frame read from GL_BACK; the program does not
        # notice except through GL_DOUBLEBUFFER / GL_DRAW_BUFFER queries.  llvmpipe (the
        # reference) always gets the visual the program asked for.
        takeover = GlutTakeover(glut_module, gl, clock, config["frames"],
                                tuple(config["size"]) if config["size"] else None,
                                config["out_png"], force_double=config["force_double"])
        takeover.install()
        takeovers.append(takeover)

    sys.meta_path.insert(0, _InstallWhenImported("OpenGL.GLUT", take_over))
    try:
        runpy.run_path(str(program), run_name="__main__")
    except _MainLoopFinished:
        pass
    except SystemExit as exit_request:
        if exit_request.code not in (None, 0):
            raise
    sys.stdout.flush()
    if config["out_png"] and (not takeovers or takeovers[0].captured is None):
        print("mesa_reference: the program ended without reaching glutMainLoop",
              file=sys.stderr)
        sys.stderr.flush()
        os._exit(3)
    # freeglut's atexit handlers may touch the (now unwanted) window: leave at once.
    sys.stderr.flush()
    os._exit(0)


# ---------------------------------------------------------------------------------------
# parent side
# ---------------------------------------------------------------------------------------

def run_on_mesa(case, driver, out_png, out_txt):
    """Run one case on one Mesa driver; raises RuntimeError with the program's stderr."""
    config = {"program": str(case["path"]), "frames": case["frames"],
              "size": list(case["size"]) if case["size"] else None,
              "out_png": str(out_png) if out_png else None,
              "force_double": driver == "softpipe"}
    command = [mesa_common.mesa_python(), str(Path(__file__).resolve()),
               "--child", json.dumps(config)]
    with open(out_txt, "wb") as stdout_file:
        try:
            completed = subprocess.run(
                command, stdout=stdout_file, stderr=subprocess.PIPE,
                stdin=subprocess.DEVNULL, env=mesa_common.mesa_env(driver),
                timeout=case["timeout"])
        except subprocess.TimeoutExpired:
            raise RuntimeError("%s on %s: timed out after %.0f s"
                               % (case["name"], driver, case["timeout"]))
    if completed.returncode != 0:
        raise RuntimeError("%s on %s: exit code %d\n%s" % (
            case["name"], driver, completed.returncode,
            completed.stderr.decode("utf-8", "replace")[-3000:]))


def load_imagecompare():
    sys.path.insert(0, str(mesa_common.PROJECT_ROOT / "tests"))
    import imagecompare
    return imagecompare


def generate_case(case, out_dir, calibrate, imagecompare):
    """Render one case; return its calibration.json entry."""
    calibrate = calibrate and case["calibrate"]
    entry = {
        "program": case["path"].resolve().relative_to(mesa_common.PROJECT_ROOT).as_posix(),
        "sha256": file_sha256(case["path"]),
        "kind": case["kind"],
        "frames": case["frames"],
        "size": list(case["size"]) if case["size"] else None,
    }
    with tempfile.TemporaryDirectory(prefix="mesa_ref_") as scratch:
        scratch = Path(scratch)
        if case["kind"] == "text":
            outputs = {}
            for driver in (mesa_common.DRIVERS if calibrate else mesa_common.DRIVERS[:1]):
                txt = scratch / ("%s.txt" % driver)
                run_on_mesa(case, driver, None, txt)
                outputs[driver] = txt.read_text(encoding="utf-8")
            text = outputs["llvmpipe"]
            if not text.strip():
                raise RuntimeError("%s: the text program printed nothing" % case["name"])
            if calibrate and (imagecompare.normalize_text(outputs["softpipe"])
                              != imagecompare.normalize_text(text)):
                raise RuntimeError("%s: llvmpipe and softpipe print different text; the "
                                   "program shows implementation-dependent values"
                                   % case["name"])
            (out_dir / ("%s.txt" % case["name"])).write_text(text, encoding="utf-8")
            return entry
        images = {}
        for driver in (mesa_common.DRIVERS if calibrate else mesa_common.DRIVERS[:1]):
            png = scratch / ("%s.png" % driver)
            run_on_mesa(case, driver, png, scratch / ("%s.txt" % driver))
            images[driver] = imagecompare.load_png(png)
        reference = images["llvmpipe"]
        imagecompare.save_png(out_dir / ("%s.png" % case["name"]), reference)
        entry["width"], entry["height"] = int(reference.shape[1]), int(reference.shape[0])
        if calibrate:
            entry["calibration"] = imagecompare.image_metrics(images["softpipe"], reference)
        elif not case["calibrate"]:
            entry["calibration"] = None
        return entry


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--child"]:
        run_child(json.loads(argv[1]))
        return 0
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("names", nargs="*", help="case names (default: all)")
    parser.add_argument("--list", action="store_true", help="list the cases and exit")
    parser.add_argument("--no-calibrate", action="store_true",
                        help="skip softpipe (keeps the stored calibration)")
    parser.add_argument("--prune", action="store_true",
                        help="delete references whose program is gone")
    parser.add_argument("--out", type=Path, default=mesa_common.REFERENCE_DIR)
    args = parser.parse_args(argv)

    cases = discover_cases()
    if args.list:
        for case in cases:
            print("%-32s %-5s frames=%d size=%s  %s" % (
                case["name"], case["kind"], case["frames"],
                "x".join(map(str, case["size"])) if case["size"] else "program's",
                case["path"].relative_to(mesa_common.PROJECT_ROOT)))
        return 0
    by_name = {case["name"]: case for case in cases}
    unknown = [name for name in args.names if name not in by_name]
    if unknown:
        parser.error("unknown case(s): %s (see --list)" % ", ".join(unknown))
    selected = [by_name[name] for name in args.names] if args.names else cases

    mesa_common.ensure_display([str(Path(__file__).resolve()), *argv])
    imagecompare = load_imagecompare()
    args.out.mkdir(parents=True, exist_ok=True)
    calibration_path = args.out / "calibration.json"
    calibration = (json.loads(calibration_path.read_text()) if calibration_path.exists()
                   else {})
    failures = []
    started = time.time()
    for index, case in enumerate(selected, 1):
        t0 = time.time()
        try:
            entry = generate_case(case, args.out, not args.no_calibrate, imagecompare)
        except RuntimeError as problem:
            failures.append(case["name"])
            print("[%d/%d] %-30s FAILED\n%s" % (index, len(selected), case["name"], problem))
            continue
        if (args.no_calibrate and case["calibrate"]
                and "calibration" in calibration.get(case["name"], {})):
            entry["calibration"] = calibration[case["name"]]["calibration"]
        calibration[case["name"]] = entry
        cal = entry.get("calibration")
        summary = ("diff>8 %.4f  unmatched %.4f  psnr %s" % (
            cal["frac_diff"], cal["frac_unmatched"],
            "inf" if cal["psnr"] is None else "%.1f" % cal["psnr"])) if cal else (
            entry["kind"] + ("" if case["calibrate"] else " (not calibrated)"))
        print("[%d/%d] %-30s %5.1fs  %s" % (index, len(selected), case["name"],
                                             time.time() - t0, summary))
        sys.stdout.flush()
    if args.prune:
        for name in sorted(set(calibration) - set(by_name)):
            del calibration[name]
            for suffix in (".png", ".txt"):
                (args.out / (name + suffix)).unlink(missing_ok=True)
            print("pruned", name)
    calibration_path.write_text(json.dumps(calibration, indent=1, sort_keys=True) + "\n")
    print("%d cases in %.0f s, %d failed%s" % (
        len(selected), time.time() - started, len(failures),
        (": " + ", ".join(failures)) if failures else ""))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
