"""GLUT windows, callbacks and the main loop, headless first (freeglut's API and defaults).

Without a display a window is a framebuffer: glutMainLoop calls the reshape callback,
then for each of N frames the idle callback, the timers that are due and the display
callback, on a virtual clock that advances 1/30 s per frame (so animations are
deterministic), and hands every frame to a sink that writes PNG files (or, in-process,
collects arrays: softgl.launcher).  With a display, softgl.GLUT.tkwindow shows the frames
in a Tk window and delivers keyboard and mouse events.

Settings for headless runs come from `configure()` (the launcher uses it) or from the
environment: SOFTGL_FRAMES (default 1), SOFTGL_OUTPUT (default frame%03d.png; "-" for
no files), SOFTGL_SIZE (WxH, overrides the window size), SOFTGL_FPS (30),
SOFTGL_WINDOW (tk or headless; default tk when $DISPLAY is set and tkinter works),
SOFTGL_STEREO (what a GLUT_STEREO window's frames become: "pair" (default) writes
frame000-left.png and frame000-right.png, "anaglyph" one red/cyan anaglyph (red from the
left eye, green and blue from the right), "anaglyph-color" its colour-keeping variant,
"anaglyph-green" red/green glasses, "left" or "right" one eye).
"""
import os
import sys
import time

import numpy as np

import softgl
from softgl.engine import context as _cx
from softgl.GLUT import constants as G

__all__ = ['glutCloseFunc', 'glutCreateSubWindow', 'glutCreateWindow', 'glutDestroyWindow', 'glutDeviceGet', 'glutDisplayFunc', 'glutEntryFunc', 'glutExtensionSupported', 'glutForceJoystickFunc', 'glutFullScreen', 'glutFullScreenToggle', 'glutGet', 'glutGetModifiers', 'glutGetWindow', 'glutHideWindow', 'glutIconifyWindow', 'glutIdleFunc', 'glutIgnoreKeyRepeat', 'glutInit', 'glutInitContextFlags', 'glutInitContextProfile', 'glutInitContextVersion', 'glutInitDisplayMode', 'glutInitDisplayString', 'glutInitWindowPosition', 'glutInitWindowSize', 'glutJoystickFunc', 'glutKeyboardFunc', 'glutKeyboardUpFunc', 'glutLayerGet', 'glutLeaveFullScreen', 'glutLeaveMainLoop', 'glutMainLoop', 'glutMainLoopEvent', 'glutMotionFunc', 'glutMouseFunc', 'glutMouseWheelFunc', 'glutOverlayDisplayFunc', 'glutPassiveMotionFunc', 'glutPopWindow', 'glutPositionWindow', 'glutPostRedisplay', 'glutPostWindowRedisplay', 'glutPushWindow', 'glutReportErrors', 'glutReshapeFunc', 'glutReshapeWindow', 'glutSetCursor', 'glutSetIconTitle', 'glutSetKeyRepeat', 'glutSetOption', 'glutSetWindow', 'glutSetWindowTitle', 'glutShowWindow', 'glutSpecialFunc', 'glutSpecialUpFunc', 'glutSwapBuffers', 'glutTimerFunc', 'glutVisibilityFunc', 'glutWMCloseFunc', 'glutWarpPointer', 'glutWindowStatusFunc'] + ["configure", "reset"]

# ------------------------------------------------------------------ module state
_initialized = False
_init_time = time.monotonic()
_display_mode = G.GLUT_RGBA | G.GLUT_SINGLE | G.GLUT_DEPTH        # freeglut's default
_init_size = (300, 300)
_init_position = (-1, -1)
_windows = {}             # id -> Window
_current = None           # the current Window
_next_id = 1
_options = {G.GLUT_ACTION_ON_WINDOW_CLOSE: G.GLUT_ACTION_EXIT}
_idle_func = None
_timers = []              # [due_ms, seq, func, value]
_timer_seq = 0
_leave = False
_virtual_ms = None        # virtual clock of headless runs (None: real time)
_modifiers = 0
_screen = (1920, 1080, 508, 286)   # width, height in pixels and mm (tkwindow: the real one)

config = {"frames": None, "output": None, "size": None, "fps": None, "backend": None,
          "sink": None, "events": None, "stereo": None, "after_frame": None,
          "on_window": None}
STEREO_MODES = ("pair", "left", "right", "anaglyph", "anaglyph-color", "anaglyph-green")
_ANAGLYPHS = {"anaglyph": "red-cyan", "anaglyph-color": "red-cyan-color",
              "anaglyph-green": "red-green"}


def configure(frames=None, output=None, size=None, fps=None, backend=None, sink=None,
              events=None, stereo=None, after_frame=None, on_window=None):
    """Settings of headless runs (see the module docstring); None keeps the default.
    after_frame(window, index) is called after each frame is presented, on_window(window)
    when a window has been created."""
    if stereo is not None and stereo not in STEREO_MODES:
        raise ValueError("stereo must be one of %s, not %r" % (", ".join(STEREO_MODES), stereo))
    config.update(frames=frames, output=output, size=size, fps=fps, backend=backend,
                  sink=sink, events=events, stereo=stereo, after_frame=after_frame,
                  on_window=on_window)


def reset():
    """Forget every window, callback and setting (between programs run in one process)."""
    global _initialized, _display_mode, _init_size, _init_position, _current, _next_id
    global _idle_func, _timers, _leave, _virtual_ms, _timer_seq, _init_time, _modifiers
    for w in list(_windows.values()):
        w.close()
    _windows.clear()
    _initialized = False
    _display_mode = G.GLUT_RGBA | G.GLUT_SINGLE | G.GLUT_DEPTH
    _init_size = (300, 300)
    _init_position = (-1, -1)
    _current = None
    _next_id = 1
    _idle_func = None
    _timers = []
    _timer_seq = 0
    _leave = False
    _virtual_ms = None
    _init_time = time.monotonic()
    _modifiers = 0
    _options.clear()
    _options[G.GLUT_ACTION_ON_WINDOW_CLOSE] = G.GLUT_ACTION_EXIT
    _cx.make_current(None)
    from softgl.GLUT import menus
    menus.reset()


def _setting(name, env, default, convert):
    v = config.get(name)
    if v is not None:
        return v
    e = os.environ.get(env)
    if e:
        return convert(e)
    return default


def _parse_size(s):
    w, h = s.lower().split("x")
    return int(w), int(h)


class Window:
    """A GLUT window: its context, callbacks and presentation."""

    def __init__(self, wid, title, width, height, mode, position):
        self.id = wid
        self.title = title
        self.mode = mode
        self.position = position
        double = bool(mode & G.GLUT_DOUBLE)
        self.context = _cx.Context(
            width, height, double=double, stereo=bool(mode & G.GLUT_STEREO),
            alpha=bool(mode & G.GLUT_ALPHA), depth=bool(mode & G.GLUT_DEPTH),
            stencil=bool(mode & G.GLUT_STENCIL), accum=bool(mode & G.GLUT_ACCUM))
        self.context.window = self
        self.callbacks = {}
        self.redisplay = True
        self.reshaped = False
        self.visible = True
        self.swapped = False
        self.menus = {}          # button -> menu id
        self.frame_index = 0
        self.presenter = None    # set by the main loop (headless sink or Tk window)
        self.fullscreen = False  # glutFullScreen (shown by tkwindow)

    @property
    def width(self):
        return self.context.framebuffer.width

    @property
    def height(self):
        return self.context.framebuffer.height

    def resize(self, width, height):
        width, height = max(1, int(width)), max(1, int(height))
        fb = self.context.framebuffer
        if (width, height) != (fb.width, fb.height):
            fb.resize(width, height)
        self.reshaped = False

    def front_image(self, right=False):
        """The front-left (or front-right) colour buffer as (H, W, 4) uint8, top row first."""
        fb = self.context.framebuffer
        return fb.image(fb.slot_index[2 if right else 0])[::-1].copy()

    def back_image(self, right=False):
        fb = self.context.framebuffer
        slot = (1 if fb.double else 0) + (2 if right else 0)
        return fb.image(fb.slot_index[slot])[::-1].copy()

    def swap(self):
        fb = self.context.framebuffer
        if fb.double:
            si = fb.slot_index
            si[0], si[1] = si[1], si[0]
            if fb.stereo:
                si[2], si[3] = si[3], si[2]

    def close(self):
        if self.presenter is not None and hasattr(self.presenter, "close"):
            self.presenter.close()


def _need_window(op):
    if _current is None:
        raise softgl.error.GLUTError("%s called with no current window" % op)
    return _current


# ------------------------------------------------------------------ initialisation
def glutInit(*args):
    """Initialise GLUT; returns the argument list with GLUT's own options removed."""
    global _initialized, _init_time
    argv = list(args[0]) if args and isinstance(args[0], (list, tuple)) else list(args)
    if len(args) == 2 and not isinstance(args[0], (list, tuple)):
        argv = list(args[1]) if isinstance(args[1], (list, tuple)) else []
    if not _initialized:
        _init_time = time.monotonic()
    _initialized = True
    out = []
    skip = 0
    for i, a in enumerate(argv):
        if skip:
            skip -= 1
            continue
        s = a.decode() if isinstance(a, bytes) else str(a)
        if s in ("-display", "-geometry"):
            skip = 1
            continue
        if s in ("-direct", "-indirect", "-iconic", "-gldebug", "-sync"):
            continue
        out.append(a)
    return out


def glutInitDisplayMode(mode):
    global _display_mode
    _display_mode = int(mode)


def glutInitDisplayString(string):
    """Accepted; the display mode bits decide the buffers."""


def glutInitWindowSize(width, height):
    global _init_size
    _init_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    global _init_position
    _init_position = (int(x), int(y))


def glutInitContextVersion(major, minor):
    """Accepted: softgl is GL 1.5 whatever is asked."""


def glutInitContextFlags(flags):
    """Accepted and ignored."""


def glutInitContextProfile(profile):
    """Accepted and ignored."""


def glutSetOption(what, value):
    _options[int(what)] = int(value)


# ------------------------------------------------------------------ windows
def glutCreateWindow(title):
    global _current, _next_id
    if not _initialized:
        glutInit()
    size = _setting("size", "SOFTGL_SIZE", None, _parse_size) or _init_size
    w = Window(_next_id, title, max(1, size[0]), max(1, size[1]), _display_mode, _init_position)
    _windows[w.id] = w
    _next_id += 1
    _current = w
    _cx.make_current(w.context)
    hook = config.get("on_window")
    if hook is not None:
        hook(w)
    return w.id


def glutCreateSubWindow(win, x, y, width, height):
    """Subwindows are separate framebuffers here (not composited into the parent)."""
    global _current, _next_id
    w = Window(_next_id, b"", max(1, int(width)), max(1, int(height)), _display_mode, (x, y))
    w.parent = int(win)
    _windows[w.id] = w
    _next_id += 1
    _current = w
    _cx.make_current(w.context)
    return w.id


def glutDestroyWindow(win):
    global _current
    w = _windows.pop(int(win), None)
    if w is None:
        return
    if "close" in w.callbacks:
        w.callbacks["close"]()
    w.close()
    if _current is w:
        _current = next(iter(_windows.values()), None)
        _cx.make_current(_current.context if _current else None)


def glutSetWindow(win):
    global _current
    w = _windows.get(int(win))
    if w is not None:
        _current = w
        _cx.make_current(w.context)


def glutGetWindow():
    return _current.id if _current is not None else 0


def glutSetWindowTitle(title):
    _need_window("glutSetWindowTitle").title = title


def glutSetIconTitle(title):
    """Accepted."""


def glutReshapeWindow(width, height):
    w = _need_window("glutReshapeWindow")
    w.resize(width, height)
    w.reshaped = True
    w.redisplay = True


def glutPositionWindow(x, y):
    _need_window("glutPositionWindow").position = (int(x), int(y))


def glutFullScreen():
    """The whole screen in a Tk window; headless the window keeps its size."""
    _need_window("glutFullScreen").fullscreen = True


def glutLeaveFullScreen():
    _need_window("glutLeaveFullScreen").fullscreen = False


def glutFullScreenToggle():
    w = _need_window("glutFullScreenToggle")
    w.fullscreen = not w.fullscreen


def glutShowWindow():
    _need_window("glutShowWindow").visible = True


def glutHideWindow():
    _need_window("glutHideWindow").visible = False


def glutIconifyWindow():
    _need_window("glutIconifyWindow").visible = False


def glutPopWindow():
    """Accepted."""


def glutPushWindow():
    """Accepted."""


def glutSetCursor(cursor):
    """Accepted."""


def glutWarpPointer(x, y):
    """Accepted."""


def glutPostRedisplay():
    _need_window("glutPostRedisplay").redisplay = True


def glutPostWindowRedisplay(win):
    w = _windows.get(int(win))
    if w is not None:
        w.redisplay = True


def glutSwapBuffers():
    w = _need_window("glutSwapBuffers")
    w.swapped = True
    if w.presenter is not None:
        fb = w.context.framebuffer
        w.presenter.frame(w, w.back_image() if fb.double else w.front_image())
        if fb.stereo:
            w.captured_right = w.back_image(True) if fb.double else w.front_image(True)
    w.swap()


# ------------------------------------------------------------------ callbacks
def _register(name):
    def register(func):
        w = _need_window("glut%sFunc" % name.capitalize())
        if func is None:
            w.callbacks.pop(name, None)
        else:
            w.callbacks[name] = func
    register.__name__ = "glut%sFunc" % "".join(p.capitalize() for p in name.split("_"))
    return register


glutDisplayFunc = _register("display")
glutReshapeFunc = _register("reshape")
glutKeyboardFunc = _register("keyboard")
glutKeyboardUpFunc = _register("keyboard_up")
glutSpecialFunc = _register("special")
glutSpecialUpFunc = _register("special_up")
glutMouseFunc = _register("mouse")
glutMotionFunc = _register("motion")
glutPassiveMotionFunc = _register("passive_motion")
glutEntryFunc = _register("entry")
glutVisibilityFunc = _register("visibility")
glutWindowStatusFunc = _register("window_status")
glutCloseFunc = _register("close")
glutWMCloseFunc = glutCloseFunc
glutMouseWheelFunc = _register("mouse_wheel")
glutOverlayDisplayFunc = _register("overlay_display")


def glutIdleFunc(func):
    global _idle_func
    _idle_func = func


def glutTimerFunc(msecs, func, value):
    global _timer_seq
    _timer_seq += 1
    _timers.append([_now_ms() + max(0, int(msecs)), _timer_seq, func, value])


def glutGetModifiers():
    return _modifiers


def glutIgnoreKeyRepeat(ignore):
    """Accepted."""


def glutSetKeyRepeat(mode):
    """Accepted."""


# ------------------------------------------------------------------ state queries
def _now_ms():
    if _virtual_ms is not None:
        return int(_virtual_ms)
    return int((time.monotonic() - _init_time) * 1000)


def glutGet(state):
    s = int(state)
    w = _current
    fb = w.context.framebuffer if w is not None else None
    if s == G.GLUT_ELAPSED_TIME:
        return _now_ms()
    if s == G.GLUT_INIT_WINDOW_WIDTH:
        return _init_size[0]
    if s == G.GLUT_INIT_WINDOW_HEIGHT:
        return _init_size[1]
    if s == G.GLUT_INIT_WINDOW_X:
        return _init_position[0]
    if s == G.GLUT_INIT_WINDOW_Y:
        return _init_position[1]
    if s == G.GLUT_INIT_DISPLAY_MODE:
        return _display_mode
    if s == G.GLUT_SCREEN_WIDTH:
        return _screen[0]
    if s == G.GLUT_SCREEN_HEIGHT:
        return _screen[1]
    if s == G.GLUT_SCREEN_WIDTH_MM:
        return _screen[2]
    if s == G.GLUT_SCREEN_HEIGHT_MM:
        return _screen[3]
    if s == G.GLUT_DISPLAY_MODE_POSSIBLE:
        return 1
    if s == G.GLUT_VERSION:
        return 30400
    if s == G.GLUT_ACTION_ON_WINDOW_CLOSE:
        return _options.get(s, G.GLUT_ACTION_EXIT)
    if s == G.GLUT_MENU_NUM_ITEMS:
        from softgl.GLUT import menus
        return menus.num_items()
    if w is None:
        return 0
    if s == G.GLUT_WINDOW_WIDTH:
        return w.width
    if s == G.GLUT_WINDOW_HEIGHT:
        return w.height
    if s == G.GLUT_WINDOW_X:
        return max(w.position[0], 0)
    if s == G.GLUT_WINDOW_Y:
        return max(w.position[1], 0)
    if s == G.GLUT_WINDOW_DOUBLEBUFFER:
        return int(fb.double)
    if s == G.GLUT_WINDOW_STEREO:
        return int(fb.stereo)
    if s == G.GLUT_WINDOW_RGBA:
        return 1
    if s == G.GLUT_WINDOW_BUFFER_SIZE:
        return 32
    if s in (G.GLUT_WINDOW_RED_SIZE, G.GLUT_WINDOW_GREEN_SIZE, G.GLUT_WINDOW_BLUE_SIZE):
        return 8
    if s == G.GLUT_WINDOW_ALPHA_SIZE:         # an alpha buffer only with GLUT_ALPHA
        return 8 if fb.has_alpha else 0
    if s == G.GLUT_WINDOW_DEPTH_SIZE:
        return 24 if fb.has_depth else 0
    if s == G.GLUT_WINDOW_STENCIL_SIZE:
        return 8 if fb.has_stencil else 0
    if s in (G.GLUT_WINDOW_ACCUM_RED_SIZE, G.GLUT_WINDOW_ACCUM_GREEN_SIZE,
             G.GLUT_WINDOW_ACCUM_BLUE_SIZE, G.GLUT_WINDOW_ACCUM_ALPHA_SIZE):
        return 16 if fb.has_accum else 0
    if s == G.GLUT_WINDOW_NUM_SAMPLES:
        return 0
    if s == G.GLUT_WINDOW_PARENT:
        return getattr(w, "parent", 0)
    if s == G.GLUT_WINDOW_NUM_CHILDREN:
        return sum(1 for o in _windows.values() if getattr(o, "parent", 0) == w.id)
    if s == G.GLUT_WINDOW_CURSOR:
        return 0
    if s == G.GLUT_WINDOW_FORMAT_ID:
        return 1
    return 0


def glutDeviceGet(what):
    what = int(what)
    if what in (G.GLUT_HAS_KEYBOARD, G.GLUT_HAS_MOUSE):
        return 1
    if what == G.GLUT_NUM_MOUSE_BUTTONS:
        return 3
    return 0


def glutLayerGet(what):
    return 0


def glutExtensionSupported(name):
    from softgl.GL.state_queries import EXTENSIONS
    if isinstance(name, str):
        name = name.encode()
    return int(name in EXTENSIONS.split())


# ------------------------------------------------------------------ main loop
class HeadlessPresenter:
    """Collects or writes the frames of a window: the image at glutSwapBuffers for
    double-buffered windows, after the display callback for single-buffered ones."""

    def __init__(self, output, sink):
        self.output = output
        self.sink = sink
        self.count = 0

    def frame(self, window, image):
        window.captured = image

    def emit(self, window, image, right=None):
        """Present a frame; right: the right eye's image of a stereo window (see
        SOFTGL_STEREO for what becomes of the pair)."""
        views = [("", image)]
        if right is not None:
            mode = _setting("stereo", "SOFTGL_STEREO", "pair", str)
            if mode in _ANAGLYPHS:
                views = [("", stereo_anaglyph(image, right, _ANAGLYPHS[mode]))]
            elif mode == "right":
                views = [("", right)]
            elif mode == "pair":
                views = [("-left", image), ("-right", right)]
        if self.sink is not None:
            self.sink(window, *[v for _, v in views])
        elif self.output and self.output != "-":
            from PIL import Image
            path = self.output % self.count if "%" in self.output else self.output
            for suffix, view in views:
                root, ext = os.path.splitext(path)
                Image.fromarray(np.ascontiguousarray(view[:, :, :3])).save(root + suffix + ext)
        self.count += 1


def stereo_anaglyph(left, right, mode="red-cyan"):
    """An anaglyph (H, W, 4) uint8 of a stereo pair of frames (softgl.color.anaglyph)."""
    from softgl.color.anaglyph import make_anaglyph
    rgb = make_anaglyph(left[:, :, :3], right[:, :, :3], mode)
    out = np.full(left.shape[:2] + (4,), 255, np.uint8)
    out[:, :, :3] = np.floor(np.clip(rgb, 0.0, 1.0) * 255.0 + 0.5)
    return out


def _call(w, name, *args):
    f = w.callbacks.get(name)
    if f is None:
        return False
    global _current
    _current = w
    _cx.make_current(w.context)
    f(*args)
    return True


def _reshape(w):
    if not _call(w, "reshape", w.width, w.height):
        _cx.make_current(w.context)
        from softgl.GL import glViewport
        glViewport(0, 0, w.width, w.height)


def _fire_timers():
    now = _now_ms()
    due = sorted([t for t in _timers if t[0] <= now], key=lambda t: (t[0], t[1]))
    for t in due:
        _timers.remove(t)
        t[2](t[3])


def _display(w, presenter):
    w.captured = None
    w.captured_right = None
    w.swapped = False
    w.redisplay = False          # before the callback: a glutPostRedisplay in it holds
    from softgl.engine import inspector
    watch = inspector.watch_of(w.context)
    if watch is not None:        # the pipeline inspector's history starts a new frame
        watch.new_frame()
    _call(w, "display")
    swapped = w.swapped and w.captured is not None
    image = w.captured if swapped else w.front_image()
    if w.context.framebuffer.stereo and isinstance(presenter, HeadlessPresenter):
        right = w.captured_right if swapped else w.front_image(True)
        presenter.emit(w, image, right)
    else:
        presenter.emit(w, image)
    hook = config.get("after_frame")
    if hook is not None:
        hook(w, presenter.count - 1)


def _use_tk():
    backend = _setting("backend", "SOFTGL_WINDOW", None, str)
    if backend == "headless":
        return False
    if backend == "tk":
        return True
    if not os.environ.get("DISPLAY"):
        return False
    try:
        import tkinter  # noqa: F401
    except ImportError:
        return False
    return True


def glutMainLoop():
    """Run the windows: headless for N frames (see the module docstring), or in Tk."""
    global _leave, _virtual_ms
    _leave = False
    if _use_tk():
        from softgl.GLUT import tkwindow
        tkwindow.main_loop(sys.modules[__name__])
        return
    frames = int(_setting("frames", "SOFTGL_FRAMES", 1, int))
    fps = float(_setting("fps", "SOFTGL_FPS", 30.0, float))
    output = _setting("output", "SOFTGL_OUTPUT", "frame%03d.png", str)
    sink = config.get("sink")
    events = config.get("events") or []
    presenter = HeadlessPresenter(output, sink)
    _virtual_ms = 0.0
    windows = list(_windows.values())
    for w in windows:
        w.presenter = presenter
        _call(w, "visibility", G.GLUT_VISIBLE)
        _call(w, "window_status", G.GLUT_FULLY_RETAINED)
        _call(w, "entry", G.GLUT_ENTERED)
        _reshape(w)
    for frame in range(frames):
        if frame > 0:
            _virtual_ms = frame * 1000.0 / fps
            if _idle_func is not None:
                _idle_func()
            _fire_timers()
        from softgl.GLUT import events as ev
        ev.deliver(sys.modules[__name__], [e for e in events if e.frame == frame])
        for w in list(_windows.values()):
            if w.reshaped:
                _reshape(w)
                w.reshaped = False
            _display(w, presenter)
        if _leave:
            break
    for w in list(_windows.values()):
        w.presenter = None


def glutMainLoopEvent():
    """One round of the loop (freeglut): due timers, idle, and a pending redisplay."""
    global _virtual_ms
    if _use_tk():
        from softgl.GLUT import tkwindow
        tkwindow.main_loop_event(sys.modules[__name__])
        return
    presenter = HeadlessPresenter("-", None)
    _fire_timers()
    for w in list(_windows.values()):
        if w.reshaped:
            _reshape(w)
            w.reshaped = False
        if w.redisplay and "display" in w.callbacks:
            w.presenter = presenter
            _display(w, presenter)
            w.presenter = None


def glutLeaveMainLoop():
    global _leave
    _leave = True


def glutReportErrors():
    """GL errors are raised or kept by softgl.GL itself."""


def glutForceJoystickFunc():
    """No joysticks."""


def glutJoystickFunc(func, interval):
    """No joysticks."""

