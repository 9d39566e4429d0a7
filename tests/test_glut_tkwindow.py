"""softgl.GLUT in real windows (softgl.GLUT.tkwindow), under an Xvfb X server of its own.

GLUT programs run in subprocesses with SOFTGL_WINDOW=tk and print what their callbacks
receive; xdotool sends real X keyboard and mouse input, screenshots of the X screen
(Pillow's ImageGrab) show what the windows display, and WM_DELETE_WINDOW messages (sent
as a window manager would) close windows.  Needs the Debian packages xvfb and xdotool.

The window programs draw with glClear (and scissored clears) only, so they do not wait
for the rasterizer's compiled kernels; the example test draws polygons.
"""
import ctypes
import ctypes.util
import os
import queue
import select
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

PROJECT_ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = PROJECT_ROOT / "examples" / "interactive_rotate.py"
SCREEN = (400, 360)
INSTALL_HINT = "apt-get install xvfb xdotool (Debian/Ubuntu packages)"

# ---------------------------------------------------------------- the GLUT programs
# Window 1: double-buffered 64x48 at (20, 30), every callback, a menu on the right button
# and a 16x12 subwindow at (40, 4); window 2: single-buffered 40x40 at (120, 30).
PROGRAM = r'''
import sys
import softgl.compat
softgl.compat.install()
from OpenGL.GL import *
from OpenGL.GLUT import *

ACTION = int(sys.argv[1])
TAG = sys.argv[2]
COLORS = {1: (1, 0, 0), 2: (0, 1, 0), 3: (0, 0, 1)}
state = {"color": 3, "idle": 0}


def say(*args):
    print(*args, flush=True)


def display1():
    r, g, b = COLORS[state["color"]]
    glClearColor(r, g, b, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)              # a yellow 16x8 corner at GL's (0, 0)
    glScissor(0, 0, 16, 8)
    glClearColor(1, 1, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)
    glutSwapBuffers()
    say("display1", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), state["color"])


def display2():
    glClear(GL_COLOR_BUFFER_BIT)           # green: set once, in this window's context
    glFlush()
    say("display2")


def display3():
    glClear(GL_COLOR_BUFFER_BIT)
    glFlush()
    say("display3")


def reshape1(w, h):
    glViewport(0, 0, w, h)
    say("reshape1", w, h)


def keyboard(key, x, y):
    say("key", glutGetWindow(), key, x, y, glutGetModifiers())
    if key == b"c":
        state["color"] = state["color"] % 3 + 1
        glutPostRedisplay()
    elif key == b"m":
        for _ in range(5):
            glutPostRedisplay()
        say("posted")
    elif key == b"n":
        say("marker")
    elif key == b"t":
        glutSetWindowTitle(TAG + " renamed")
    elif key == b"p":
        glutPositionWindow(200, 100)
        glutReshapeWindow(50, 40)
    elif key == b"f":
        glutFullScreen()
    elif key == b"g":
        glutLeaveFullScreen()
    elif key == b"q":
        glutLeaveMainLoop()


def keyboard_up(key, x, y):
    say("keyup", glutGetWindow(), key, x, y)


def special(key, x, y):
    say("special", glutGetWindow(), key, x, y, glutGetModifiers())


def mouse(button, updown, x, y):
    say("mouse", glutGetWindow(), button, updown, x, y, glutGetModifiers())


def wheel(number, direction, x, y):
    say("wheel", glutGetWindow(), number, direction, x, y)


def motion(x, y):
    say("motion", glutGetWindow(), x, y)


def passive(x, y):
    say("passive", glutGetWindow(), x, y)


def entry(s):
    say("entry", glutGetWindow(), s)


def menu(value):
    say("menu", glutGetWindow(), glutGetMenu(), value)
    if value in COLORS:
        state["color"] = value
        glutPostRedisplay()


def timer(value):
    say("timer", value, glutGet(GLUT_ELAPSED_TIME))
    say("screen", glutGet(GLUT_SCREEN_WIDTH), glutGet(GLUT_SCREEN_HEIGHT))


def idle():
    state["idle"] += 1
    if state["idle"] == 50:
        say("idle 50")


def close():
    say("close", glutGetWindow())


glutInit(sys.argv)
if ACTION >= 0:
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, ACTION)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutInitWindowPosition(20, 30)
w1 = glutCreateWindow((TAG + " first").encode())
glutDisplayFunc(display1)
glutReshapeFunc(reshape1)
glutKeyboardFunc(keyboard)
glutKeyboardUpFunc(keyboard_up)
glutSpecialFunc(special)
glutMouseFunc(mouse)
glutMouseWheelFunc(wheel)
glutMotionFunc(motion)
glutPassiveMotionFunc(passive)
glutEntryFunc(entry)
glutCloseFunc(close)
colors = glutCreateMenu(menu)
glutAddMenuEntry(b"red", 1)
glutAddMenuEntry(b"green", 2)
glutAddMenuEntry(b"blue", 3)
glutCreateMenu(menu)
glutAddSubMenu(b"Color", colors)
glutAddMenuEntry(b"Quit", 99)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(40, 40)
glutInitWindowPosition(120, 30)
w2 = glutCreateWindow((TAG + " second").encode())
glClearColor(0, 1, 0, 1)
glutDisplayFunc(display2)
glutKeyboardFunc(keyboard)
glutMouseFunc(mouse)
glutCloseFunc(close)
w3 = glutCreateSubWindow(w1, 40, 4, 16, 12)
glClearColor(1, 0, 1, 1)
glutDisplayFunc(display3)
glutKeyboardFunc(keyboard)
glutMouseFunc(mouse)
glutCloseFunc(close)
glutIdleFunc(idle)
glutTimerFunc(150, timer, 7)
say("windows", w1, w2, w3)
glutMainLoop()
say("after main loop", state["idle"])
'''

# A program with a loop of its own (glutMainLoopEvent), then a display callback that fails.
OWN_LOOP_PROGRAM = r'''
import time
import softgl.compat
softgl.compat.install()
from OpenGL.GL import *
from OpenGL.GLUT import *

running = [True]


def display():
    glClearColor(0, 1, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glFlush()
    print("display", flush=True)


def keyboard(key, x, y):
    print("key", key, x, y, flush=True)
    if key == b"x":
        running[0] = False


def failing_display():
    raise RuntimeError("boom in display")


glutInit()
glutInitWindowSize(32, 32)
glutInitWindowPosition(240, 160)
glutCreateWindow(b"own loop")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
while running[0]:
    glutMainLoopEvent()
    time.sleep(0.005)
print("loop done", flush=True)
glutDisplayFunc(failing_display)
glutPostRedisplay()
glutMainLoop()
print("not reached", flush=True)
'''


# ---------------------------------------------------------------- X server and tools
def _require(tool):
    path = shutil.which(tool)
    if path is None:
        pytest.fail("%s is not installed; the window tests need it: %s" % (tool, INSTALL_HINT))
    return path


@pytest.fixture(scope="module")
def display():
    """An Xvfb server on a free display number (Xvfb picks it: -displayfd)."""
    _require("xdotool")
    xvfb = _require("Xvfb")
    from PIL import features
    if not features.check("xcb"):
        pytest.fail("Pillow without XCB support cannot take screenshots of the X screen")
    read_end, write_end = os.pipe()
    proc = subprocess.Popen(
        [xvfb, "-displayfd", str(write_end), "-screen", "0", "%dx%dx24" % SCREEN,
         "-nolisten", "tcp"], pass_fds=(write_end,), stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    os.close(write_end)
    number = b""
    deadline = time.monotonic() + 15
    while not number.endswith(b"\n") and time.monotonic() < deadline:
        ready, _, _ = select.select([read_end], [], [], 0.2)
        if ready:
            chunk = os.read(read_end, 16)
            if not chunk:
                break
            number += chunk
    os.close(read_end)
    if not number.strip().isdigit():
        proc.kill()
        pytest.fail("Xvfb did not start: %s" % proc.stderr.read().decode(errors="replace"))
    name = ":%d" % int(number)
    yield name
    proc.terminate()
    try:
        proc.wait(timeout=5)
    except subprocess.TimeoutExpired:
        proc.kill()


def xdotool(display, *args):
    """Run xdotool on the display; its output."""
    done = subprocess.run(["xdotool"] + [str(a) for a in args], capture_output=True, text=True,
                          env=dict(os.environ, DISPLAY=display), timeout=15)
    return done.stdout


def find_window(display, title):
    ids = xdotool(display, "search", "--name", "^%s$" % title).split()
    assert len(ids) == 1, "windows named %r: %s" % (title, ids)
    return int(ids[0])


def geometry(display, window):
    out = xdotool(display, "getwindowgeometry", window).split()
    x, y = out[out.index("Position:") + 1].split(",")
    w, h = out[out.index("Geometry:") + 1].split("x")
    return int(x), int(y), int(w), int(h)


def screenshot(display):
    from PIL import ImageGrab
    return np.asarray(ImageGrab.grab(xdisplay=display).convert("RGB"))


def wait_for_pixels(display, expected, timeout=10.0):
    """Poll screenshots until every (x, y): rgb of `expected` is on the screen."""
    deadline = time.monotonic() + timeout
    while True:
        shot = screenshot(display)
        wrong = {p: tuple(shot[p[1], p[0]]) for p, rgb in expected.items()
                 if tuple(shot[p[1], p[0]]) != tuple(rgb)}
        if not wrong:
            return shot
        if time.monotonic() > deadline:
            raise AssertionError("screen pixels %s, expected %s" % (
                wrong, {p: expected[p] for p in wrong}))
        time.sleep(0.05)


class _XClientMessageEvent(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong),
                ("send_event", ctypes.c_int), ("display", ctypes.c_void_p),
                ("window", ctypes.c_ulong), ("message_type", ctypes.c_ulong),
                ("format", ctypes.c_int), ("data", ctypes.c_long * 5)]


class _XEvent(ctypes.Union):
    _fields_ = [("xclient", _XClientMessageEvent), ("pad", ctypes.c_long * 24)]


def close_window(display, window):
    """Send WM_DELETE_WINDOW to a toplevel, as a window manager's close button does."""
    x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XInternAtom.restype = ctypes.c_ulong
    x11.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    x11.XSendEvent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long,
                               ctypes.POINTER(_XEvent)]
    x11.XFlush.argtypes = x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    dpy = x11.XOpenDisplay(display.encode())
    assert dpy, "cannot open display %s" % display
    event = _XEvent()
    event.xclient.type = 33                      # ClientMessage
    event.xclient.window = window
    event.xclient.message_type = x11.XInternAtom(dpy, b"WM_PROTOCOLS", 0)
    event.xclient.format = 32
    event.xclient.data[0] = x11.XInternAtom(dpy, b"WM_DELETE_WINDOW", 0)
    x11.XSendEvent(dpy, window, 0, 0, ctypes.byref(event))
    x11.XFlush(dpy)
    x11.XCloseDisplay(dpy)


class Program:
    """A GLUT program running in a window; its stdout lines as they come."""

    def __init__(self, display, source, args, directory, script=None, env=()):
        if script is None:
            script = directory / ("program_%d.py" % id(self))
            script.write_text(source, encoding="utf-8")
        env = dict(os.environ, DISPLAY=display, SOFTGL_WINDOW="tk",
                   PYTHONPATH=os.pathsep.join([str(PROJECT_ROOT)] + [
                       p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]),
                   **dict(env))
        self.proc = subprocess.Popen([sys.executable, "-u", str(script)] + list(args),
                                     stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, env=env,
                                     cwd=str(directory))
        self.lines = []
        self.queue = queue.Queue()
        self.stderr = []
        threading.Thread(target=self._read, args=(self.proc.stdout, self.queue),
                         daemon=True).start()
        threading.Thread(target=self._read, args=(self.proc.stderr, None), daemon=True).start()

    def _read(self, stream, into):
        for line in stream:
            if into is None:
                self.stderr.append(line)
            else:
                into.put(line.rstrip("\n"))
        if into is not None:
            into.put(None)

    def _report(self):
        return "program output so far:\n%s\nstderr:\n%s" % (
            "\n".join(self.lines), "".join(self.stderr))

    def drain(self, settle=0.2):
        """Take in what the program printed so far (until it is quiet for `settle` s)."""
        while True:
            try:
                line = self.queue.get(timeout=settle)
            except queue.Empty:
                return
            if line is None:
                self.queue.put(None)
                return
            self.lines.append(line)

    def next_line(self, timeout=10.0):
        try:
            line = self.queue.get(timeout=timeout)
        except queue.Empty:
            raise AssertionError("no output within %.0f s; %s" % (timeout, self._report()))
        if line is None:
            self.queue.put(None)
            raise AssertionError("the program ended; %s" % self._report())
        self.lines.append(line)
        return line

    def expect(self, prefix, timeout=10.0):
        """The next line starting with `prefix` (earlier ones are skipped), split."""
        deadline = time.monotonic() + timeout
        while True:
            line = self.next_line(max(0.05, deadline - time.monotonic()))
            if line.startswith(prefix):
                return line.split()

    def until(self, prefix, timeout=10.0):
        """Every line up to and including the next one starting with `prefix`."""
        got = []
        deadline = time.monotonic() + timeout
        while True:
            line = self.next_line(max(0.05, deadline - time.monotonic()))
            got.append(line)
            if line.startswith(prefix):
                return got

    def finish(self, timeout=10.0):
        """The exit status, with the rest of the output read."""
        try:
            code = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            raise AssertionError("the program did not end; %s" % self._report())
        while True:
            line = self.queue.get(timeout=5)
            if line is None:
                break
            self.lines.append(line)
        return code

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


# window 1 at (20, 30) 64x48, its subwindow at (60, 34) 16x12, window 2 at (120, 30) 40x40
W1, SUB, W2 = (20, 30), (60, 34), (120, 30)
RGB = {1: (255, 0, 0), 2: (0, 255, 0), 3: (0, 0, 255)}
YELLOW, GREEN, MAGENTA = (255, 255, 0), (0, 255, 0), (255, 0, 255)


def at(origin, x, y):
    return origin[0] + x, origin[1] + y


def frame_pixels(color, origin=W1, size=(64, 48)):
    """Window 1 shows `color` with the yellow corner at its bottom left (GL's origin)."""
    w, h = size
    return {at(origin, w - 4, 2): RGB[color], at(origin, 4, h - 2): YELLOW,
            at(origin, 4, 2): RGB[color], at(origin, 20, h - 2): RGB[color]}


@pytest.fixture(scope="module")
def app(display, tmp_path_factory):
    """The two-window program, with GLUT_ACTION_CONTINUE_EXECUTION; the last test ends it."""
    program = Program(display, PROGRAM, ["2", "tk"], tmp_path_factory.mktemp("tkwindow"))
    try:
        assert program.expect("windows", timeout=60) == ["windows", "1", "2", "3"]
        program.expect("display1", timeout=30)
        wait_for_pixels(display, {at(W2, 20, 20): GREEN, at(SUB, 8, 6): MAGENTA}, timeout=15)
        yield program
    finally:
        program.kill()


def point_at(display, origin, x, y):
    xdotool(display, "mousemove", origin[0] + x, origin[1] + y)
    time.sleep(0.1)


# ---------------------------------------------------------------- the tests
def test_windows_show_their_frames_and_redisplay(app, display):
    app.drain()
    point_at(display, W1, 10, 5)
    xdotool(display, "key", "c")
    _, width, height, color = app.expect("display1")
    assert (width, height) == ("64", "48")
    shot = wait_for_pixels(display, frame_pixels(int(color)))
    assert tuple(shot[W1[1] + 2, W1[0] + 4]) != YELLOW      # the corner is not at the top
    assert tuple(shot[W2[1] + 20, W2[0] + 20]) == GREEN     # window 2: its own clear colour
    assert tuple(shot[SUB[1] + 6, SUB[0] + 8]) == MAGENTA   # the subwindow inside window 1
    xdotool(display, "key", "c")
    _, _, _, color2 = app.expect("display1")
    assert int(color2) == int(color) % 3 + 1
    wait_for_pixels(display, frame_pixels(int(color2)))


def test_redisplay_is_coalesced(app, display):
    app.drain()
    point_at(display, W1, 10, 5)
    xdotool(display, "key", "m")
    app.expect("posted")
    xdotool(display, "key", "n")
    lines = app.until("marker")
    assert sum(1 for line in lines if line.startswith("display1")) == 1, lines


def test_keyboard_special_keys_and_modifiers(app, display):
    app.drain()
    point_at(display, W1, 10, 5)
    xdotool(display, "key", "a")
    assert app.expect("key ") == ["key", "1", "b'a'", "10", "5", "0"]
    assert app.expect("keyup") == ["keyup", "1", "b'a'", "10", "5"]
    xdotool(display, "key", "shift+a")
    assert app.expect("key ") == ["key", "1", "b'A'", "10", "5", "1"]
    xdotool(display, "key", "ctrl+b")
    assert app.expect("key ") == ["key", "1", "b'\\x02'", "10", "5", "2"]
    xdotool(display, "key", "Escape", "Return", "Delete")
    assert app.expect("key ")[2] == "b'\\x1b'"
    assert app.expect("key ")[2] == "b'\\r'"
    assert app.expect("key ")[2] == "b'\\x7f'"
    keys = ["F1", "F12", "Left", "Up", "Right", "Down", "Prior", "Next", "Home", "End",
            "Insert"]
    codes = [1, 12, 100, 101, 102, 103, 104, 105, 106, 107, 108]
    xdotool(display, "key", *keys)
    for code in codes:
        assert app.expect("special") == ["special", "1", str(code), "10", "5", "0"]
    xdotool(display, "key", "shift+F2")
    assert app.expect("special 1 2 ") == ["special", "1", "2", "10", "5", "1"]
    point_at(display, W2, 3, 7)
    xdotool(display, "key", "z")
    assert app.expect("key ") == ["key", "2", "b'z'", "3", "7", "0"]


def test_mouse_buttons_wheel_motion_and_entry(app, display):
    app.drain()
    point_at(display, W2, 30, 30)
    point_at(display, W1, 12, 6)
    assert app.expect("entry") == ["entry", "1", "1"]
    assert app.expect("passive") == ["passive", "1", "12", "6"]
    xdotool(display, "click", "1")
    assert app.expect("mouse") == ["mouse", "1", "0", "0", "12", "6", "0"]
    assert app.expect("mouse") == ["mouse", "1", "0", "1", "12", "6", "0"]
    xdotool(display, "click", "2")
    assert app.expect("mouse") == ["mouse", "1", "1", "0", "12", "6", "0"]
    assert app.expect("mouse") == ["mouse", "1", "1", "1", "12", "6", "0"]
    xdotool(display, "keydown", "ctrl", "click", "1", "keyup", "ctrl")
    assert app.expect("mouse") == ["mouse", "1", "0", "0", "12", "6", "2"]
    xdotool(display, "click", "4", "click", "5")          # wheel: glutMouseWheelFunc is set
    assert app.expect("wheel") == ["wheel", "1", "0", "1", "12", "6"]
    assert app.expect("wheel") == ["wheel", "1", "0", "-1", "12", "6"]
    xdotool(display, "mousedown", "1")
    xdotool(display, "mousemove", W1[0] + 20, W1[1] + 9)
    xdotool(display, "mouseup", "1")
    assert app.expect("motion") == ["motion", "1", "20", "9"]
    assert app.expect("mouse 1 0 1") == ["mouse", "1", "0", "1", "20", "9", "0"]
    point_at(display, W2, 5, 6)
    assert app.expect("entry") == ["entry", "1", "0"]
    xdotool(display, "click", "4")                       # no wheel callback: buttons 3, 4
    assert app.expect("mouse") == ["mouse", "2", "3", "0", "5", "6", "0"]
    assert app.expect("mouse") == ["mouse", "2", "3", "1", "5", "6", "0"]


def test_subwindow_gets_its_own_events(app, display):
    app.drain()
    point_at(display, SUB, 3, 4)
    xdotool(display, "click", "1")
    assert app.expect("mouse") == ["mouse", "3", "0", "0", "3", "4", "0"]
    xdotool(display, "key", "k")
    assert app.expect("key ") == ["key", "3", "b'k'", "3", "4", "0"]


def test_popup_menu_with_submenu(app, display):
    app.drain()
    point_at(display, W1, 10, 5)
    xdotool(display, "click", "3")
    time.sleep(0.3)
    # the menu is posted at the pointer: "Color" (a submenu), "Quit"
    xdotool(display, "key", "Down")
    time.sleep(0.1)
    xdotool(display, "key", "Right")
    time.sleep(0.2)
    xdotool(display, "key", "Down", "Return")
    assert app.expect("menu") == ["menu", "1", "1", "2"]     # window 1, submenu 1, green
    assert app.expect("display1")[3] == "2"
    wait_for_pixels(display, frame_pixels(2))


def test_timer_idle_and_real_time(app, display):
    app.drain()
    app_lines = app.lines[:]
    timer = [line for line in app_lines if line.startswith("timer")]
    assert timer, app_lines
    _, value, elapsed = timer[0].split()
    assert value == "7" and 150 <= int(elapsed) < 60000          # real milliseconds
    assert "screen %d %d" % SCREEN in app_lines
    assert "idle 50" in app_lines        # idle ran all along, and input was still served


def test_title_position_size_and_fullscreen(app, display):
    app.drain()
    point_at(display, W1, 10, 5)
    xdotool(display, "key", "t")
    app.expect("key 1 b't'")
    deadline = time.monotonic() + 5
    while not xdotool(display, "search", "--name", "^tk renamed$").split():
        assert time.monotonic() < deadline, "glutSetWindowTitle did not reach the window"
        time.sleep(0.05)
    window = find_window(display, "tk renamed")
    xdotool(display, "key", "p")               # glutPositionWindow(200, 100), glutReshapeWindow(50, 40)
    assert app.expect("reshape1") == ["reshape1", "50", "40"]
    assert app.expect("display1")[1:3] == ["50", "40"]
    wait_for_pixels(display, frame_pixels(2, (200, 100), (50, 40)))
    assert geometry(display, window) == (200, 100, 50, 40)
    xdotool(display, "windowsize", window, 100, 80)      # the user resizes the window
    assert app.expect("reshape1") == ["reshape1", "100", "80"]
    assert app.expect("display1")[1:3] == ["100", "80"]
    wait_for_pixels(display, frame_pixels(2, (200, 100), (100, 80)))
    xdotool(display, "mousemove", 210, 110)
    time.sleep(0.1)
    xdotool(display, "key", "f")
    assert app.expect("reshape1") == ["reshape1", "%d" % SCREEN[0], "%d" % SCREEN[1]]
    wait_for_pixels(display, frame_pixels(2, (0, 0), SCREEN))
    xdotool(display, "key", "g")
    assert app.expect("reshape1") == ["reshape1", "100", "80"]
    wait_for_pixels(display, frame_pixels(2, (200, 100), (100, 80)))


def test_close_continues_then_leave_returns(app, display):
    """GLUT_ACTION_CONTINUE_EXECUTION: closing window 2 runs its close callback and the
    loop goes on; glutLeaveMainLoop then returns from glutMainLoop after the close
    callbacks of the remaining windows (subwindow first)."""
    app.drain()
    close_window(display, find_window(display, "tk second"))
    assert app.expect("close") == ["close", "2"]
    deadline = time.monotonic() + 5
    while xdotool(display, "search", "--name", "^tk second$").split():
        assert time.monotonic() < deadline, "window 2 is still there"
        time.sleep(0.05)
    first = find_window(display, "tk renamed")
    x, y, w, h = geometry(display, first)
    xdotool(display, "mousemove", x + 5, y + h - 5)
    time.sleep(0.1)
    xdotool(display, "key", "q")
    assert app.expect("key") [2] == "b'q'"
    assert app.expect("close") == ["close", "3"]
    assert app.expect("close") == ["close", "1"]
    last = app.expect("after main loop")
    assert int(last[3]) > 50
    assert app.finish() == 0


def test_close_exits_by_default_or_returns_from_the_loop(display, tmp_path):
    """GLUT_ACTION_EXIT (the default): closing a window runs every close callback and
    exits with status 0; GLUT_ACTION_GLUTMAINLOOP_RETURNS: glutMainLoop returns."""
    exits = Program(display, PROGRAM, ["-1", "ex"], tmp_path)
    returns = Program(display, PROGRAM, ["1", "re"], tmp_path)
    try:
        for program in (exits, returns):
            program.expect("display2", timeout=60)
        time.sleep(0.3)
        close_window(display, find_window(display, "ex second"))
        close_window(display, find_window(display, "re first"))
        assert exits.finish() == 0
        assert returns.finish() == 0
        closed = [line for line in exits.lines if line.startswith("close")]
        assert closed == ["close 2", "close 3", "close 1"], exits.lines
        assert not any(line.startswith("after main loop") for line in exits.lines)
        closed = [line for line in returns.lines if line.startswith("close")]
        assert closed == ["close 3", "close 1", "close 2"], returns.lines
        assert returns.lines[-1].startswith("after main loop")
    finally:
        exits.kill()
        returns.kill()


def test_own_loop_with_glutMainLoopEvent_and_a_failing_callback(display, tmp_path):
    program = Program(display, OWN_LOOP_PROGRAM, [], tmp_path)
    try:
        program.expect("display", timeout=60)
        wait_for_pixels(display, {(250, 170): (0, 255, 255)})
        xdotool(display, "mousemove", 244, 166)
        time.sleep(0.1)
        xdotool(display, "key", "y", "x")
        assert program.expect("key") == ["key", "b'y'", "4", "6"]
        assert program.expect("key") == ["key", "b'x'", "4", "6"]
        program.expect("loop done")
        assert program.finish() == 1          # the exception ends glutMainLoop
        assert "RuntimeError: boom in display" in "".join(program.stderr)
        assert "not reached" not in program.lines
    finally:
        program.kill()


# ---------------------------------------------------------------- the example
def _polygon_mask(image):
    return np.any(image < 200, axis=2)          # white background, saturated polygon


def test_example_turns_the_polygon_headless():
    """r turns by +10 degrees: nine presses equal a quarter turn counter-clockwise
    (np.rot90 of the unturned image, up to pixels on the edges); l turns back."""
    from softgl.GLUT import events
    from softgl.launcher import run_program
    base = run_program(EXAMPLE, size=(64, 64))[-1]
    turned = run_program(EXAMPLE, size=(64, 64),
                         events=[events.parse("key", "r@0")] * 9)[-1]
    back = run_program(EXAMPLE, size=(64, 64),
                       events=[events.parse("key", "r@0")] * 9 + [events.parse("key", "l@0")] * 9)
    mask, mask_turned = _polygon_mask(base), _polygon_mask(turned)
    assert 0.2 < mask.mean() < 0.7
    assert (mask != mask_turned).mean() > 0.05           # it did turn
    assert (np.rot90(mask) != mask_turned).mean() < 0.03
    assert np.array_equal(back[-1], base)
    green = run_program(EXAMPLE, size=(64, 64), events=[events.parse("menu", "2@0")])[-1]
    assert np.array_equal(_polygon_mask(green), mask)
    assert tuple(green[32, 32]) == (0, 204, 0) and tuple(base[32, 32]) == (255, 0, 0)


def test_example_in_a_window(display, tmp_path):
    # 64x64 (SOFTGL_SIZE) at (100, 100), as the headless test: the same compiled kernels
    program = Program(display, None, [], tmp_path, script=EXAMPLE, env={"SOFTGL_SIZE": "64x64"})
    try:
        # the first frame may wait for the compiled rasterizer (loaded from its cache)
        shot = wait_for_pixels(display, {(132, 132): (255, 0, 0)}, timeout=240)
        before = _polygon_mask(shot[100:164, 100:164])
        assert 0.2 < before.mean() < 0.7, "the window is not at (100, 100)"
        xdotool(display, "mousemove", 110, 110)
        time.sleep(0.1)
        xdotool(display, "key", *["r"] * 9)
        deadline = time.monotonic() + 20
        while True:
            after = _polygon_mask(screenshot(display)[100:164, 100:164])
            if (np.rot90(before) != after).mean() < 0.03:
                break
            assert time.monotonic() < deadline, "the polygon did not turn by 90 degrees"
            time.sleep(0.1)
        xdotool(display, "key", "q")
        assert program.finish(timeout=20) == 0
    finally:
        program.kill()
