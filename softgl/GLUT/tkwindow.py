"""GLUT windows on a screen, through Tk (standard library): freeglut's event loop.

softgl.GLUT.window calls `main_loop(glut)` from glutMainLoop when there is a display
(or SOFTGL_WINDOW=tk).  Each GLUT window becomes a Tk toplevel holding a canvas that
shows the window's frame: the front buffer after the display callback (single-buffered
windows; also whenever the front buffer changed after other callbacks, as drawing into a
single-buffered window shows at once), or the image presented at glutSwapBuffers
(double-buffered).  A subwindow is a canvas placed inside its parent's canvas.

One round of the loop, as freeglut's: input events (their callbacks run as Tk delivers
them), due timers, a reshape and one display of every window that asked for them
(glutPostRedisplay is coalesced to one display per round), then the idle callback.  The
rounds run as Tk idle handlers, so Tk's own drawing and input always get their turn; with
no idle callback and nothing to display the loop sleeps until the next event or timer.

Times are real (glutGet(GLUT_ELAPSED_TIME), glutTimerFunc).  An exception in a callback
ends the loop and is raised from glutMainLoop; glutLeaveMainLoop, closing a window and
GLUT_ACTION_ON_WINDOW_CLOSE behave as in freeglut (GLUT_ACTION_EXIT, the default, exits
the program with status 0 once every window's close callback has run).
"""
import os
import sys

import numpy as np

from softgl.GLUT import constants as G
from softgl.error import GLUTError

try:
    import tkinter as tk
except ImportError:          # reported by main_loop, which is only called with a display
    tk = None

try:
    from PIL import Image, ImageTk
except (ImportError, OSError):
    Image = ImageTk = None

# Tk's X11 event.state bits
_SHIFT, _CONTROL, _MOD1, _MOD4 = 0x1, 0x4, 0x8, 0x40
_BUTTONS_MASK = 0x100 | 0x200 | 0x400          # Button1..3 held

# X keysyms (Tk's names) that freeglut reports to the special callback; keys that have a
# character (Escape, Return, Delete, BackSpace, Tab, letters...) go to the keyboard one.
SPECIAL_KEYSYMS = {"F%d" % i: getattr(G, "GLUT_KEY_F%d" % i) for i in range(1, 13)}
SPECIAL_KEYSYMS.update({
    "Left": G.GLUT_KEY_LEFT, "Right": G.GLUT_KEY_RIGHT, "Up": G.GLUT_KEY_UP,
    "Down": G.GLUT_KEY_DOWN, "Prior": G.GLUT_KEY_PAGE_UP, "Page_Up": G.GLUT_KEY_PAGE_UP,
    "Next": G.GLUT_KEY_PAGE_DOWN, "Page_Down": G.GLUT_KEY_PAGE_DOWN,
    "Home": G.GLUT_KEY_HOME, "End": G.GLUT_KEY_END, "Insert": G.GLUT_KEY_INSERT,
    "KP_Left": G.GLUT_KEY_LEFT, "KP_Right": G.GLUT_KEY_RIGHT, "KP_Up": G.GLUT_KEY_UP,
    "KP_Down": G.GLUT_KEY_DOWN, "KP_Prior": G.GLUT_KEY_PAGE_UP,
    "KP_Page_Up": G.GLUT_KEY_PAGE_UP, "KP_Next": G.GLUT_KEY_PAGE_DOWN,
    "KP_Page_Down": G.GLUT_KEY_PAGE_DOWN, "KP_Home": G.GLUT_KEY_HOME,
    "KP_End": G.GLUT_KEY_END, "KP_Insert": G.GLUT_KEY_INSERT,
    "KP_Begin": G.GLUT_KEY_BEGIN, "KP_Delete": G.GLUT_KEY_DELETE,
    "Num_Lock": G.GLUT_KEY_NUM_LOCK,
    "Shift_L": G.GLUT_KEY_SHIFT_L, "Shift_R": G.GLUT_KEY_SHIFT_R,
    "Control_L": G.GLUT_KEY_CTRL_L, "Control_R": G.GLUT_KEY_CTRL_R,
    "Alt_L": G.GLUT_KEY_ALT_L, "Alt_R": G.GLUT_KEY_ALT_R,
    "Super_L": G.GLUT_KEY_SUPER_L, "Super_R": G.GLUT_KEY_SUPER_R,
})

_app = None               # the running TkApp


def modifiers(state):
    """GLUT_ACTIVE_* bits of a Tk event state."""
    m = 0
    if state & _SHIFT:
        m |= G.GLUT_ACTIVE_SHIFT
    if state & _CONTROL:
        m |= G.GLUT_ACTIVE_CTRL
    if state & _MOD1:
        m |= G.GLUT_ACTIVE_ALT
    if state & _MOD4:
        m |= G.GLUT_ACTIVE_SUPER
    return m


def key_of(char, keysym):
    """('keyboard', b'x') for a key with a Latin-1 character, ('special', GLUT_KEY_*) for
    the special keys, None for the rest (as freeglut: the character decides first)."""
    if char and len(char) == 1 and ord(char) < 256:
        return "keyboard", bytes([ord(char)])
    code = SPECIAL_KEYSYMS.get(keysym)
    if code is not None:
        return "special", code
    return None


def _text(label):
    if isinstance(label, (bytes, bytearray)):
        return bytes(label).decode("utf-8", "replace")
    return str(label)


def ppm(image):
    """Binary PPM bytes of the RGB channels of an (H, W, >=3) uint8 image, top row first."""
    h, w = image.shape[:2]
    rgb = np.ascontiguousarray(image[:, :, :3], dtype=np.uint8)
    return b"P6 %d %d 255\n" % (w, h) + rgb.tobytes()


class TkWindow:
    """The on-screen side of one GLUT window (its presenter): a canvas in a toplevel, or
    in the parent's canvas for a subwindow."""

    def __init__(self, app, window):
        self.app = app
        self.window = window
        self.photo = None
        self.photo_size = None
        self.last = None            # the image shown last
        self.alive = True
        self.fullscreen = False
        self.saved_geometry = None
        self.size = (window.width, window.height)
        self.position = window.position
        self.visible = window.visible
        self.title = _text(window.title)
        parent = app.windows.get(getattr(window, "parent", 0))
        self.parent = parent if parent is not None and parent.alive else None
        if self.parent is None:
            self.top = tk.Toplevel(app.root, background="black")
            self.top.title(self.title)
            self.top.protocol("WM_DELETE_WINDOW", app.handler(self.on_wm_close))
            geometry = "%dx%d" % self.size
            if self.position[0] >= 0 and self.position[1] >= 0:
                geometry += "+%d+%d" % self.position
            self.top.geometry(geometry)
            self.canvas = tk.Canvas(self.top, width=self.size[0], height=self.size[1],
                                    highlightthickness=0, borderwidth=0, background="black")
            self.canvas.pack(fill="both", expand=True)
            self.top.bind("<KeyPress>", app.handler(self.on_key, True))
            self.top.bind("<KeyRelease>", app.handler(self.on_key, False))
            self.top.bind("<Configure>", app.handler(self.on_top_configure))
            self.top.bind("<Map>", app.handler(self.on_map, True))
            self.top.bind("<Unmap>", app.handler(self.on_map, False))
            self.canvas.bind("<Configure>", app.handler(self.on_canvas_configure))
            if not self.visible:
                self.top.withdraw()
        else:
            self.top = self.parent.top
            self.canvas = tk.Canvas(self.parent.canvas, width=self.size[0],
                                    height=self.size[1], highlightthickness=0,
                                    borderwidth=0, background="black")
            if self.visible:
                self._place()
            self.canvas.bind("<Map>", app.handler(self.on_map, True))
            self.canvas.bind("<Unmap>", app.handler(self.on_map, False))
        self.item = self.canvas.create_image(0, 0, anchor="nw")
        for sequence, method in (("<ButtonPress>", self.on_button),
                                 ("<ButtonRelease>", self.on_button),
                                 ("<Motion>", self.on_motion), ("<Enter>", self.on_entry),
                                 ("<Leave>", self.on_entry)):
            self.canvas.bind(sequence, app.handler(method))
        self.canvas.bind("<Destroy>", self.on_destroy)
        window.presenter = self

    def _place(self):
        x, y = self.position
        self.canvas.place(x=x, y=y, width=self.size[0], height=self.size[1])

    # ------------------------------------------------------------ presenter protocol
    def frame(self, window, image):
        """glutSwapBuffers: the presented image, shown at once."""
        window.captured = image
        self.show(image)

    def emit(self, window, image):
        """After the display callback: the frame of the window (unless already shown)."""
        if image is not self.last:
            self.show(image)

    def close(self):
        """The GLUT window is destroyed: take its Tk widgets away."""
        if self.window.presenter is self:
            self.window.presenter = None
        self.app.windows.pop(self.window.id, None)
        if self.alive:
            self.alive = False
            try:
                (self.top if self.parent is None else self.canvas).destroy()
            except tk.TclError:
                pass

    def show(self, image):
        """Put an (H, W, 4) uint8 image, top row first, on the canvas."""
        self.last = image
        if not self.alive:
            return
        h, w = image.shape[:2]
        if ImageTk is not None:
            if self.photo is None or self.photo_size != (w, h):
                self.photo = ImageTk.PhotoImage("RGB", (w, h), master=self.canvas)
                self.photo_size = (w, h)
                self.canvas.itemconfigure(self.item, image=self.photo)
            self.photo.paste(Image.fromarray(np.ascontiguousarray(image[:, :, :3])))
        else:
            if self.photo is None:
                self.photo = tk.PhotoImage(master=self.canvas)
                self.canvas.itemconfigure(self.item, image=self.photo)
            self.photo.configure(data=ppm(image), format="PPM", width=w, height=h)

    def show_front_if_changed(self):
        """A single-buffered window shows what was drawn into its front buffer."""
        w = self.window
        if w.context.framebuffer.double or not self.alive:
            return
        front = w.front_image()
        last = self.last
        if last is None or last.shape != front.shape or not np.array_equal(last, front):
            self.show(front)

    # ------------------------------------------------------------ program -> screen
    def apply(self):
        """Carry the GLUT window's title, size, position, visibility and full-screen
        state (as the program set them) over to Tk."""
        w = self.window
        title = _text(w.title)
        if self.parent is None and title != self.title:
            self.title = title
            self.top.title(title)
        size = (w.width, w.height)
        if size != self.size:
            self.size = size
            self.canvas.configure(width=size[0], height=size[1])
            if self.parent is None:
                self.top.geometry("%dx%d" % size)
            elif self.visible:
                self._place()
        if tuple(w.position) != tuple(self.position):
            self.position = tuple(w.position)
            if self.parent is not None:
                if self.visible:
                    self._place()
            elif self.position[0] >= 0 and self.position[1] >= 0:
                self.top.geometry("+%d+%d" % self.position)
        if w.visible != self.visible:
            self.visible = w.visible
            if self.parent is not None:
                self._place() if self.visible else self.canvas.place_forget()
            elif self.visible:
                self.top.deiconify()
            else:
                self.top.withdraw()
        fullscreen = bool(getattr(w, "fullscreen", False))
        if self.parent is None and fullscreen != self.fullscreen:
            self.fullscreen = fullscreen
            self._set_fullscreen(fullscreen)

    def _set_fullscreen(self, on):
        # the window manager's full-screen state where there is one; the screen's size
        # and origin for the window where there is none (as freeglut does)
        top = self.top
        if on:
            self.saved_geometry = top.geometry()
            top.geometry("%dx%d+0+0" % (top.winfo_screenwidth(), top.winfo_screenheight()))
        try:
            top.attributes("-fullscreen", on)
        except tk.TclError:
            pass
        if not on and self.saved_geometry:
            top.geometry(self.saved_geometry)

    # ------------------------------------------------------------ screen -> program
    def on_canvas_configure(self, event):
        w = self.window
        size = (max(1, event.width), max(1, event.height))
        if size != (w.width, w.height):      # the user (or window manager) resized it
            w.resize(*size)
            w.reshaped = True
            w.redisplay = True
            self.size = size

    def on_top_configure(self, event):
        if event.widget is not self.top:
            return
        w = self.window
        if tuple(w.position) == tuple(self.position):    # nothing pending from the program
            pos = (self.canvas.winfo_rootx(), self.canvas.winfo_rooty())
            w.position = self.position = pos

    def on_map(self, event, mapped):
        if event.widget is not (self.top if self.parent is None else self.canvas):
            return
        glut = self.app.glut
        glut._call(self.window, "visibility", G.GLUT_VISIBLE if mapped else G.GLUT_NOT_VISIBLE)
        glut._call(self.window, "window_status",
                   G.GLUT_FULLY_RETAINED if mapped else G.GLUT_HIDDEN)
        if mapped:
            self.window.redisplay = True

    def on_destroy(self, event):
        if event.widget is self.canvas:
            self.alive = False

    def on_wm_close(self):
        self.app.window_closed(self)

    def _target(self, x_root, y_root):
        """The GLUT window under the pointer inside this toplevel (subwindows get the
        keys while the pointer is over them, as under X), else this one."""
        widget = self.top.winfo_containing(x_root, y_root)
        target = self.app.by_canvas.get(str(widget)) if widget is not None else None
        if target is None or target.top is not self.top:
            target = self
        return target

    def on_key(self, event, down):
        # Tk gives no character with a key release: the press's key is remembered
        if down:
            key = key_of(event.char, event.keysym)
            self.app.keys_down[event.keycode] = key
        else:
            key = self.app.keys_down.pop(event.keycode, None)
            if key is None:
                key = key_of(event.keysym if len(event.keysym) == 1 else "", event.keysym)
        if key is None:
            return
        target = self._target(event.x_root, event.y_root)
        x = event.x_root - target.canvas.winfo_rootx()
        y = event.y_root - target.canvas.winfo_rooty()
        name = key[0] if down else key[0] + "_up"
        self.app.deliver(target.window, event.state, name, key[1], x, y)

    def on_button(self, event):
        w = self.window
        button = event.num - 1
        down = event.type == tk.EventType.ButtonPress
        if button in w.menus:              # the attached menu takes the button
            if down:
                self.app.popup_menu(self, w.menus[button], event.x_root, event.y_root)
            return
        glut = self.app.glut
        if "mouse" not in w.callbacks and "mouse_wheel" not in w.callbacks:
            return
        buttons = glut.glutDeviceGet(G.GLUT_NUM_MOUSE_BUTTONS)
        if button < buttons or "mouse_wheel" not in w.callbacks:
            self.app.deliver(w, event.state, "mouse", button, G.GLUT_DOWN if down else G.GLUT_UP,
                             event.x, event.y)
        elif down:                         # X buttons 4/5 (6/7) are wheel 0 (1) steps
            wheel = (button - buttons) // 2
            direction = 1 if button % 2 else -1
            self.app.deliver(w, event.state, "mouse_wheel", wheel, direction, event.x, event.y)

    def on_motion(self, event):
        name = "motion" if event.state & _BUTTONS_MASK else "passive_motion"
        self.app.deliver(self.window, None, name, event.x, event.y)

    def on_entry(self, event):
        state = G.GLUT_ENTERED if event.type == tk.EventType.Enter else G.GLUT_LEFT
        self.app.deliver(self.window, None, "entry", state)


class TkApp:
    """The Tk root and the loop that drives every GLUT window."""

    def __init__(self, glut):
        if tk is None:
            raise GLUTError(
                "a GLUT window needs tkinter (or run headless: SOFTGL_WINDOW=headless)")
        self.glut = glut
        name = os.path.splitext(os.path.basename(sys.argv[0] if sys.argv and sys.argv[0]
                                                 else "softgl"))[0] or "softgl"
        try:
            self.root = tk.Tk(className=name)
        except tk.TclError as exc:
            raise GLUTError(
                "cannot open a window (%s); set SOFTGL_WINDOW=headless to render to "
                "files" % exc) from None
        self.root.withdraw()
        self.windows = {}            # GLUT window id -> TkWindow
        self.by_canvas = {}          # canvas path -> TkWindow
        self.pending = None          # (due_ms, serial) of the next round
        self.serial = 0
        self.error = None            # an exception from a callback, raised by main_loop
        self.stopping = False
        self.manual = False          # glutMainLoopEvent drives it (no rounds of its own)
        self.menu = None
        self.closed_exit = False     # a window closed under GLUT_ACTION_EXIT
        self.keys_down = {}          # keycode -> key of a press (for its release)
        glut._virtual_ms = None
        glut._screen = (self.root.winfo_screenwidth(), self.root.winfo_screenheight(),
                        self.root.winfo_screenmmwidth(), self.root.winfo_screenmmheight())
        self.root.after(200, self._heartbeat)

    # ------------------------------------------------------------ callbacks, guarded
    def handler(self, method, *extra, wake=True):
        """A Tk callback that runs `method(*args, *extra)`; an exception ends the loop.
        After an input event a round follows when Tk is idle (so a burst of events
        leads to one display)."""
        def run(*args):
            if self.stopping:
                return
            try:
                method(*(args + extra))
            except BaseException as exc:        # SystemExit too: raised by main_loop
                self.fail(exc)
                return
            if self.glut._leave:
                self.stop()
            elif wake:
                self.wake(0)
        return run

    def fail(self, exc):
        if self.error is None:
            self.error = exc
        self.stop()

    def deliver(self, window, state, name, *args):
        """Call a window's input callback with glutGetModifiers() valid during it."""
        glut = self.glut
        if state is not None:
            glut._modifiers = modifiers(state)
        try:
            glut._call(window, name, *args)
        finally:
            glut._modifiers = 0

    # ------------------------------------------------------------ the loop
    def run(self):
        self.stopping = False
        self.sync()
        self.wake(0)
        while not self.stopping:
            self.root.mainloop()

    def stop(self):
        self.stopping = True
        try:
            self.root.quit()
        except tk.TclError:
            pass

    def _heartbeat(self):
        # a Tk event now and then lets Python see Ctrl+C while Tk waits for input
        if not self.stopping:
            self.root.after(200, self._heartbeat)

    def wake(self, delay_ms):
        """Run the next round in delay_ms, or as soon as Tk is idle (delay 0); one round
        is pending at a time, the earliest asked for (later ones lapse)."""
        if self.stopping or self.manual:
            return
        due = self.glut._now_ms() + delay_ms
        if self.pending is not None and self.pending[0] <= due:
            return
        self.serial += 1
        self.pending = (due, self.serial)
        run = self.handler(self.round, self.serial, wake=False)
        if delay_ms > 0:
            self.root.after(delay_ms, run)
        else:
            # "after idle" then "after 0": Tk's own idle work (drawing, geometry, mapping
            # windows, which waits until no idle handler is left) goes first
            self.root.after_idle(self._after_zero, run)

    def _after_zero(self, run):
        try:
            self.root.after(0, run)
        except tk.TclError:
            pass

    def round(self, serial):
        """freeglut's glutMainLoopEvent plus the idle callback."""
        if self.pending is None or self.pending[1] != serial:
            return
        self.pending = None
        self.events_round(idle=True)
        self.schedule()

    def events_round(self, idle):
        glut = self.glut
        self.sync()
        glut._fire_timers()
        for w in list(glut._windows.values()):
            tkw = self.windows.get(w.id)
            if tkw is None or not tkw.alive or glut._windows.get(w.id) is not w:
                continue
            if w.reshaped:
                w.reshaped = False
                glut._reshape(w)
            if w.redisplay and w.visible:
                glut._display(w, tkw)
        if idle and glut._idle_func is not None and not glut._leave:
            glut._idle_func()
        self.sync()
        for tkw in list(self.windows.values()):
            tkw.show_front_if_changed()

    def schedule(self):
        glut = self.glut
        if self.stopping:
            return
        busy = glut._idle_func is not None or any(
            (w.redisplay and w.visible) or w.reshaped
            for w in glut._windows.values() if w.id in self.windows)
        if busy:
            self.wake(0)
        elif glut._timers:
            due = min(t[0] for t in glut._timers)
            self.wake(max(1, due - glut._now_ms() + 1))

    def sync(self):
        """Tk windows for new GLUT windows, program changes applied, destroyed ones and
        orphaned subwindows removed; no windows left ends the loop (as freeglut)."""
        glut = self.glut
        for wid, tkw in list(self.windows.items()):
            w = glut._windows.get(wid)
            if w is None or w is not tkw.window:
                tkw.close()
            elif not tkw.alive:                    # its parent went away
                self.destroy_window(w)
        for w in sorted(glut._windows.values(), key=lambda w: w.id):
            tkw = self.windows.get(w.id)
            if tkw is None:
                tkw = TkWindow(self, w)
                self.windows[w.id] = tkw
                self.by_canvas[str(tkw.canvas)] = tkw
                w.reshaped = True
                w.redisplay = True
            elif tkw.alive:
                tkw.apply()
        for path, tkw in list(self.by_canvas.items()):
            if not tkw.alive:
                del self.by_canvas[path]
        if not glut._windows:
            self.stop()

    # ------------------------------------------------------------ closing
    def destroy_window(self, w):
        """glutDestroyWindow with the window current (its close callback sees it), its
        subwindows first."""
        glut = self.glut
        for child in [c for c in glut._windows.values() if getattr(c, "parent", 0) == w.id]:
            self.destroy_window(child)
        if w.id in glut._windows:
            glut._current = w
            glut._cx.make_current(w.context)
            glut.glutDestroyWindow(w.id)
        tkw = self.windows.get(w.id)
        if tkw is not None:
            tkw.close()

    def window_closed(self, tkw):
        """The user closed a toplevel (WM_DELETE_WINDOW)."""
        glut = self.glut
        self.destroy_window(tkw.window)
        action = _exit_status(glut)
        if action == G.GLUT_ACTION_EXIT:
            self.closed_exit = True
        if action in (G.GLUT_ACTION_EXIT, G.GLUT_ACTION_GLUTMAINLOOP_RETURNS):
            self.stop()
        elif not glut._windows:
            self.stop()

    def finish(self):
        """Destroy every window left (close callbacks run, as freeglut's deinit) and Tk."""
        glut = self.glut
        if self.error is None:
            for w in sorted(glut._windows.values(), key=lambda w: w.id):
                if w.id in glut._windows and getattr(w, "parent", 0) not in glut._windows:
                    try:
                        self.destroy_window(w)
                    except BaseException as exc:
                        self.error = exc
                        break
        for tkw in list(self.windows.values()):
            tkw.close()
        if self.menu is not None:
            try:
                self.menu.unpost()
            except tk.TclError:
                pass
        try:
            self.root.destroy()
        except tk.TclError:
            pass

    # ------------------------------------------------------------ menus
    def popup_menu(self, tkw, menu_id, x_root, y_root):
        """Pop up GLUT menu `menu_id` (with its submenus) at the pointer."""
        from softgl.GLUT import menus
        if self.menu is not None:
            try:
                self.menu.destroy()
            except tk.TclError:
                pass
        self.menu = self._build_menu(tkw, menus, menu_id, self.root, ())
        if self.menu is not None:
            self.menu.tk_popup(x_root, y_root)

    def _build_menu(self, tkw, menus, menu_id, master, seen):
        m = menus._menus.get(menu_id)
        if m is None or menu_id in seen:
            return None
        widget = tk.Menu(master, tearoff=0)
        for label, value, sub in m.entries:
            if sub is None:
                widget.add_command(label=_text(label), command=self.handler(
                    self.menu_chosen, tkw.window, m, value))
            else:
                child = self._build_menu(tkw, menus, sub, widget, seen + (menu_id,))
                if child is not None:
                    widget.add_cascade(label=_text(label), menu=child)
        return widget

    def menu_chosen(self, window, menu, value):
        from softgl.GLUT import menus
        glut = self.glut
        if glut._windows.get(window.id) is not window:
            return
        glut._current = window
        glut._cx.make_current(window.context)
        menus._current = menu.id
        menu.func(value)


def _exit_status(glut):
    return glut._options.get(G.GLUT_ACTION_ON_WINDOW_CLOSE, G.GLUT_ACTION_EXIT)


def main_loop(glut):
    """glutMainLoop with Tk windows: returns on glutLeaveMainLoop or when the windows
    are closed (GLUT_ACTION_GLUTMAINLOOP_RETURNS / _CONTINUE_EXECUTION), else exits."""
    global _app
    app = _app or TkApp(glut)
    app.manual = False
    _app = app
    try:
        app.run()
    except BaseException as exc:          # Ctrl+C while Tk waited, or Tk itself failing
        if app.error is None:
            app.error = exc
    finally:
        _app = None
        app.finish()
        glut._leave = False
    if app.error is not None:
        raise app.error
    if _exit_status(glut) == G.GLUT_ACTION_EXIT:
        sys.exit(0)


def main_loop_event(glut):
    """glutMainLoopEvent with Tk windows (a program's own loop): the pending Tk events
    with their callbacks, due timers, pending reshapes and displays; no idle callback.
    Closing a window with GLUT_ACTION_EXIT exits, as in freeglut."""
    global _app
    if _app is None:
        _app = TkApp(glut)
        _app.manual = True
    app = _app
    app.stopping = False
    try:
        app.events_round(idle=False)
        app.root.update()
        if app.error is None:
            app.events_round(idle=False)
    except BaseException as exc:
        if app.error is None:
            app.error = exc
    glut._leave = False
    closed = app.closed_exit
    if app.error is not None or closed:
        _app = None
        app.finish()
        if app.error is not None:
            raise app.error
        sys.exit(0)
