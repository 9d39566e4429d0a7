"""softgl.GLUT in real windows (softgl.GLUT.tkwindow), under an Xvfb X server of its own.

GLUT programs run in subprocesses with SOFTGL_WINDOW=tk and print what their callbacks
receive.  The tests talk to the X server from Python with python-xlib (the `test` extra):
real keyboard and mouse input through the XTEST extension, window search by title,
geometry and resizing, and WM_DELETE_WINDOW messages (sent as a window manager would)
that close windows; screenshots of the X screen (Pillow's ImageGrab) show what the
windows display.  Needs the Debian package xvfb (the Xvfb server) besides the Python
packages; without it the window tests fail, they are not skipped.

The window programs draw with glClear (and scissored clears) only, so they do not wait
for the rasterizer's compiled kernels; the example test draws polygons.
"""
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

try:
    from Xlib import X, XK, Xatom, error as xerror
    from Xlib.display import Display as XDisplay
    from Xlib.protocol import event as xevent
except ImportError:         # the x11 fixture says so; the headless example test runs without
    XDisplay = None

PROJECT_ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = PROJECT_ROOT / "examples" / "interactive_rotate.py"
SCREEN = (400, 360)
INSTALL_HINT = "apt-get install xvfb (the Debian/Ubuntu package)"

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


# ---------------------------------------------------------------- the X server
def _require(tool):
    path = shutil.which(tool)
    if path is None:
        pytest.fail("%s is not installed; the window tests need it: %s" % (tool, INSTALL_HINT))
    return path


@pytest.fixture(scope="module")
def display():
    """An Xvfb server on a free display number (Xvfb picks it: -displayfd)."""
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


@pytest.fixture(scope="module")
def x11(display):
    """A python-xlib connection to the test's X server (see XClient)."""
    if XDisplay is None:
        pytest.fail("python-xlib is not installed; the window tests need it: "
                    "pip install -e '.[test]'")
    client = XClient(display)
    yield client
    client.close()


class XClient:
    """What the tests do to the X server, as a user and a window manager would: keyboard and
    mouse input through the XTEST extension (as xdotool sends it: the server takes it for
    real device input), window search by title, geometry, resizing and WM_DELETE_WINDOW.

    Key names are X keysym names (r, Escape, F1, Left, Prior, ...) or the modifier aliases
    ctrl, shift, alt, super, meta; a chord joins names with "+" (shift+a, ctrl+b)."""

    KEY_DELAY = 0.012            # xdotool key's default --delay, between key strokes
    CLICK_DELAY = 0.012          # xdotool click: between the press and the release
    ALIASES = {"ctrl": "Control_L", "control": "Control_L", "shift": "Shift_L",
               "alt": "Alt_L", "super": "Super_L", "meta": "Meta_L"}

    def __init__(self, name):
        self.display = XDisplay(name)
        if not self.display.has_extension("XTEST"):
            self.display.close()
            pytest.fail("the X server %s has no XTEST extension for synthetic input" % name)
        self.root = self.display.screen().root

    def close(self):
        self.display.close()

    # ------------------------------------------------------------ keyboard
    def _keycode(self, name):
        """The keycode of keysym `name` and whether it needs shift (its level 2)."""
        keysym = XK.string_to_keysym(self.ALIASES.get(name.lower(), name))
        for code, index in self.display.keysym_to_keycodes(keysym) if keysym else ():
            if index in (0, 1):          # sorted by index: the unshifted level comes first
                return code, index == 1
        raise ValueError("no key for the keysym %r in the X server's keyboard map" % name)

    def _chord(self, chord):
        """The keycodes to hold for a chord, in press order (shift added where needed)."""
        codes = []
        for name in chord.split("+"):
            code, shifted = self._keycode(name)
            if shifted:
                codes.append(self._keycode("Shift_L")[0])
            codes.append(code)
        return list(dict.fromkeys(codes))

    def key_down(self, chord):
        for code in self._chord(chord):
            self.display.xtest_fake_input(X.KeyPress, code)
        self.display.sync()

    def key_up(self, chord):
        for code in reversed(self._chord(chord)):
            self.display.xtest_fake_input(X.KeyRelease, code)
        self.display.sync()

    def key(self, *chords, delay=KEY_DELAY):
        """Press and release each chord in turn (xdotool key)."""
        for chord in chords:
            self.key_down(chord)
            time.sleep(delay / 2)
            self.key_up(chord)
            time.sleep(delay / 2)

    # ------------------------------------------------------------ mouse
    def move(self, x, y):
        """The pointer to (x, y) on the screen (xdotool mousemove)."""
        self.display.xtest_fake_input(X.MotionNotify, detail=0, root=self.root, x=x, y=y)
        self.display.sync()

    def button_down(self, button):
        self.display.xtest_fake_input(X.ButtonPress, button)
        self.display.sync()

    def button_up(self, button):
        self.display.xtest_fake_input(X.ButtonRelease, button)
        self.display.sync()

    def click(self, button):
        """Press and release `button` where the pointer is (4/5: wheel up/down)."""
        self.button_down(button)
        time.sleep(self.CLICK_DELAY)
        self.button_up(button)

    # ------------------------------------------------------------ windows
    def _names(self, window):
        names = set()
        for prop in (self.display.get_atom("_NET_WM_NAME"), Xatom.WM_NAME):
            value = window.get_full_text_property(prop)
            if value is not None:
                names.add(value if isinstance(value, str) else value.decode("latin-1"))
        return names

    def find_windows(self, title):
        """Every window (at any depth) whose WM_NAME or _NET_WM_NAME is `title`."""
        found, pending = [], [self.root]
        while pending:
            window = pending.pop()
            try:
                if window is not self.root and title in self._names(window):
                    found.append(window)
                pending.extend(window.query_tree().children)
            except xerror.BadWindow:     # gone while we looked
                pass
        return found

    def find_window(self, title):
        windows = self.find_windows(title)
        assert len(windows) == 1, "windows named %r: %s" % (title, [w.id for w in windows])
        return windows[0]

    def geometry(self, window):
        """(x, y, width, height): the window's position on the screen and its size."""
        size = window.get_geometry()
        origin = self.root.translate_coords(window, 0, 0)
        return origin.x, origin.y, size.width, size.height

    def resize(self, window, width, height):
        """Resize the window, as the user does by its frame (xdotool windowsize)."""
        window.configure(width=width, height=height)
        self.display.sync()

    def close_window(self, window):
        """Send WM_DELETE_WINDOW to a toplevel, as a window manager's close button does."""
        message = xevent.ClientMessage(
            window=window, client_type=self.display.get_atom("WM_PROTOCOLS"),
            data=(32, [self.display.get_atom("WM_DELETE_WINDOW"), X.CurrentTime, 0, 0, 0]))
        window.send_event(message, event_mask=0)
        self.display.sync()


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


def point_at(x11, origin, x, y):
    x11.move(origin[0] + x, origin[1] + y)
    time.sleep(0.1)


# ---------------------------------------------------------------- the tests
def test_windows_show_their_frames_and_redisplay(app, display, x11):
    app.drain()
    point_at(x11, W1, 10, 5)
    x11.key("c")
    _, width, height, color = app.expect("display1")
    assert (width, height) == ("64", "48")
    shot = wait_for_pixels(display, frame_pixels(int(color)))
    assert tuple(shot[W1[1] + 2, W1[0] + 4]) != YELLOW      # the corner is not at the top
    assert tuple(shot[W2[1] + 20, W2[0] + 20]) == GREEN     # window 2: its own clear colour
    assert tuple(shot[SUB[1] + 6, SUB[0] + 8]) == MAGENTA   # the subwindow inside window 1
    x11.key("c")
    _, _, _, color2 = app.expect("display1")
    assert int(color2) == int(color) % 3 + 1
    wait_for_pixels(display, frame_pixels(int(color2)))


def test_redisplay_is_coalesced(app, x11):
    app.drain()
    point_at(x11, W1, 10, 5)
    x11.key("m")
    app.expect("posted")
    x11.key("n")
    lines = app.until("marker")
    assert sum(1 for line in lines if line.startswith("display1")) == 1, lines


def test_keyboard_special_keys_and_modifiers(app, x11):
    app.drain()
    point_at(x11, W1, 10, 5)
    x11.key("a")
    assert app.expect("key ") == ["key", "1", "b'a'", "10", "5", "0"]
    assert app.expect("keyup") == ["keyup", "1", "b'a'", "10", "5"]
    x11.key("shift+a")
    assert app.expect("key ") == ["key", "1", "b'A'", "10", "5", "1"]
    x11.key("ctrl+b")
    assert app.expect("key ") == ["key", "1", "b'\\x02'", "10", "5", "2"]
    x11.key("Escape", "Return", "Delete")
    assert app.expect("key ")[2] == "b'\\x1b'"
    assert app.expect("key ")[2] == "b'\\r'"
    assert app.expect("key ")[2] == "b'\\x7f'"
    keys = ["F1", "F12", "Left", "Up", "Right", "Down", "Prior", "Next", "Home", "End",
            "Insert"]
    codes = [1, 12, 100, 101, 102, 103, 104, 105, 106, 107, 108]
    x11.key(*keys)
    for code in codes:
        assert app.expect("special") == ["special", "1", str(code), "10", "5", "0"]
    x11.key("shift+F2")
    assert app.expect("special 1 2 ") == ["special", "1", "2", "10", "5", "1"]
    point_at(x11, W2, 3, 7)
    x11.key("z")
    assert app.expect("key ") == ["key", "2", "b'z'", "3", "7", "0"]


def test_mouse_buttons_wheel_motion_and_entry(app, x11):
    app.drain()
    point_at(x11, W2, 30, 30)
    point_at(x11, W1, 12, 6)
    assert app.expect("entry") == ["entry", "1", "1"]
    assert app.expect("passive") == ["passive", "1", "12", "6"]
    x11.click(1)
    assert app.expect("mouse") == ["mouse", "1", "0", "0", "12", "6", "0"]
    assert app.expect("mouse") == ["mouse", "1", "0", "1", "12", "6", "0"]
    x11.click(2)
    assert app.expect("mouse") == ["mouse", "1", "1", "0", "12", "6", "0"]
    assert app.expect("mouse") == ["mouse", "1", "1", "1", "12", "6", "0"]
    x11.key_down("ctrl")
    x11.click(1)
    x11.key_up("ctrl")
    assert app.expect("mouse") == ["mouse", "1", "0", "0", "12", "6", "2"]
    x11.click(4)                         # wheel: glutMouseWheelFunc is set
    x11.click(5)
    assert app.expect("wheel") == ["wheel", "1", "0", "1", "12", "6"]
    assert app.expect("wheel") == ["wheel", "1", "0", "-1", "12", "6"]
    x11.button_down(1)
    x11.move(W1[0] + 20, W1[1] + 9)
    x11.button_up(1)
    assert app.expect("motion") == ["motion", "1", "20", "9"]
    assert app.expect("mouse 1 0 1") == ["mouse", "1", "0", "1", "20", "9", "0"]
    point_at(x11, W2, 5, 6)
    assert app.expect("entry") == ["entry", "1", "0"]
    x11.click(4)                         # no wheel callback: buttons 3, 4
    assert app.expect("mouse") == ["mouse", "2", "3", "0", "5", "6", "0"]
    assert app.expect("mouse") == ["mouse", "2", "3", "1", "5", "6", "0"]


def test_subwindow_gets_its_own_events(app, x11):
    app.drain()
    point_at(x11, SUB, 3, 4)
    x11.click(1)
    assert app.expect("mouse") == ["mouse", "3", "0", "0", "3", "4", "0"]
    x11.key("k")
    assert app.expect("key ") == ["key", "3", "b'k'", "3", "4", "0"]


def test_popup_menu_with_submenu(app, display, x11):
    app.drain()
    point_at(x11, W1, 10, 5)
    x11.click(3)
    time.sleep(0.3)
    # the menu is posted at the pointer: "Color" (a submenu), "Quit"
    x11.key("Down")
    time.sleep(0.1)
    x11.key("Right")
    time.sleep(0.2)
    x11.key("Down", "Return")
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


def test_title_position_size_and_fullscreen(app, display, x11):
    app.drain()
    point_at(x11, W1, 10, 5)
    x11.key("t")
    app.expect("key 1 b't'")
    deadline = time.monotonic() + 5
    while not x11.find_windows("tk renamed"):
        assert time.monotonic() < deadline, "glutSetWindowTitle did not reach the window"
        time.sleep(0.05)
    window = x11.find_window("tk renamed")
    x11.key("p")                # glutPositionWindow(200, 100), glutReshapeWindow(50, 40)
    assert app.expect("reshape1") == ["reshape1", "50", "40"]
    assert app.expect("display1")[1:3] == ["50", "40"]
    wait_for_pixels(display, frame_pixels(2, (200, 100), (50, 40)))
    assert x11.geometry(window) == (200, 100, 50, 40)
    x11.resize(window, 100, 80)  # the user resizes the window
    assert app.expect("reshape1") == ["reshape1", "100", "80"]
    assert app.expect("display1")[1:3] == ["100", "80"]
    wait_for_pixels(display, frame_pixels(2, (200, 100), (100, 80)))
    x11.move(210, 110)
    time.sleep(0.1)
    x11.key("f")
    assert app.expect("reshape1") == ["reshape1", "%d" % SCREEN[0], "%d" % SCREEN[1]]
    wait_for_pixels(display, frame_pixels(2, (0, 0), SCREEN))
    x11.key("g")
    assert app.expect("reshape1") == ["reshape1", "100", "80"]
    wait_for_pixels(display, frame_pixels(2, (200, 100), (100, 80)))


def test_close_continues_then_leave_returns(app, x11):
    """GLUT_ACTION_CONTINUE_EXECUTION: closing window 2 runs its close callback and the
    loop goes on; glutLeaveMainLoop then returns from glutMainLoop after the close
    callbacks of the remaining windows (subwindow first)."""
    app.drain()
    x11.close_window(x11.find_window("tk second"))
    assert app.expect("close") == ["close", "2"]
    deadline = time.monotonic() + 5
    while x11.find_windows("tk second"):
        assert time.monotonic() < deadline, "window 2 is still there"
        time.sleep(0.05)
    first = x11.find_window("tk renamed")
    x, y, w, h = x11.geometry(first)
    x11.move(x + 5, y + h - 5)
    time.sleep(0.1)
    x11.key("q")
    assert app.expect("key") [2] == "b'q'"
    assert app.expect("close") == ["close", "3"]
    assert app.expect("close") == ["close", "1"]
    last = app.expect("after main loop")
    assert int(last[3]) > 50
    assert app.finish() == 0


def test_close_exits_by_default_or_returns_from_the_loop(display, tmp_path, x11):
    """GLUT_ACTION_EXIT (the default): closing a window runs every close callback and
    exits with status 0; GLUT_ACTION_GLUTMAINLOOP_RETURNS: glutMainLoop returns."""
    exits = Program(display, PROGRAM, ["-1", "ex"], tmp_path)
    returns = Program(display, PROGRAM, ["1", "re"], tmp_path)
    try:
        for program in (exits, returns):
            program.expect("display2", timeout=60)
        time.sleep(0.3)
        x11.close_window(x11.find_window("ex second"))
        x11.close_window(x11.find_window("re first"))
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


def test_own_loop_with_glutMainLoopEvent_and_a_failing_callback(display, tmp_path, x11):
    program = Program(display, OWN_LOOP_PROGRAM, [], tmp_path)
    try:
        program.expect("display", timeout=60)
        wait_for_pixels(display, {(250, 170): (0, 255, 255)})
        x11.move(244, 166)
        time.sleep(0.1)
        x11.key("y", "x")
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


def test_example_in_a_window(display, tmp_path, x11):
    # 64x64 (SOFTGL_SIZE) at (100, 100), as the headless test: the same compiled kernels
    program = Program(display, None, [], tmp_path, script=EXAMPLE, env={"SOFTGL_SIZE": "64x64"})
    try:
        # the first frame may wait for the compiled rasterizer (loaded from its cache)
        shot = wait_for_pixels(display, {(132, 132): (255, 0, 0)}, timeout=240)
        before = _polygon_mask(shot[100:164, 100:164])
        assert 0.2 < before.mean() < 0.7, "the window is not at (100, 100)"
        x11.move(110, 110)
        time.sleep(0.1)
        x11.key(*["r"] * 9)
        deadline = time.monotonic() + 20
        while True:
            after = _polygon_mask(screenshot(display)[100:164, 100:164])
            if (np.rot90(before) != after).mean() < 0.03:
                break
            assert time.monotonic() < deadline, "the polygon did not turn by 90 degrees"
            time.sleep(0.1)
        x11.key("q")
        assert program.finish(timeout=20) == 0
    finally:
        program.kill()
