"""Input events for headless runs: keys, special keys, mouse buttons and motion, menu
choices, delivered before the display of a given frame (the launcher's --key, --special,
--mouse, --motion and --menu options), so that interactive course programs can be driven
from a script or a test.
"""
from dataclasses import dataclass

from softgl.GLUT import constants as G

SPECIAL_KEYS = {"F%d" % i: getattr(G, "GLUT_KEY_F%d" % i) for i in range(1, 13)}
SPECIAL_KEYS.update(LEFT=G.GLUT_KEY_LEFT, RIGHT=G.GLUT_KEY_RIGHT, UP=G.GLUT_KEY_UP,
                    DOWN=G.GLUT_KEY_DOWN, PAGE_UP=G.GLUT_KEY_PAGE_UP,
                    PAGE_DOWN=G.GLUT_KEY_PAGE_DOWN, HOME=G.GLUT_KEY_HOME, END=G.GLUT_KEY_END,
                    INSERT=G.GLUT_KEY_INSERT)
NAMED_KEYS = {"ESC": b"\x1b", "ESCAPE": b"\x1b", "SPACE": b" ", "ENTER": b"\r",
              "RETURN": b"\r", "TAB": b"\t", "BACKSPACE": b"\x08", "DELETE": b"\x7f"}
BUTTONS = {"left": G.GLUT_LEFT_BUTTON, "middle": G.GLUT_MIDDLE_BUTTON,
           "right": G.GLUT_RIGHT_BUTTON}


@dataclass
class Event:
    frame: int
    kind: str            # key, special, mouse, motion, menu
    args: tuple


def parse(kind, text):
    """An Event from a launcher option value like 'a', 'ESC@2', 'left,down,10,20@1'."""
    spec, _, frame = text.rpartition("@") if "@" in text else (text, "", "0")
    frame = int(frame)
    if kind == "key":
        key = NAMED_KEYS.get(spec.upper(), spec.encode("latin-1"))
        if len(key) != 1:
            raise ValueError("--key takes one character or ESC/SPACE/ENTER/TAB: %r" % spec)
        return Event(frame, "key", (key,))
    if kind == "special":
        if spec.upper() not in SPECIAL_KEYS:
            raise ValueError("--special takes one of %s: %r" % (", ".join(SPECIAL_KEYS), spec))
        return Event(frame, "special", (SPECIAL_KEYS[spec.upper()],))
    if kind == "mouse":
        parts = spec.split(",")
        if len(parts) != 4 or parts[0] not in BUTTONS or parts[1] not in ("down", "up"):
            raise ValueError("--mouse takes BUTTON,down|up,X,Y (BUTTON left/middle/right): %r" % spec)
        state = G.GLUT_DOWN if parts[1] == "down" else G.GLUT_UP
        return Event(frame, "mouse", (BUTTONS[parts[0]], state, int(parts[2]), int(parts[3])))
    if kind == "motion":
        x, y = spec.split(",")
        return Event(frame, "motion", (int(x), int(y)))
    if kind == "menu":
        return Event(frame, "menu", (int(spec),))
    raise ValueError("unknown event kind %r" % kind)


def deliver(glut, events):
    """Call the current window's callbacks for the events (in order)."""
    for e in events:
        w = glut._current
        if w is None:
            return
        if e.kind == "key":
            glut._call(w, "keyboard", e.args[0], 0, 0)
        elif e.kind == "special":
            glut._call(w, "special", e.args[0], 0, 0)
        elif e.kind == "mouse":
            glut._call(w, "mouse", *e.args)
        elif e.kind == "motion":
            glut._call(w, "motion", *e.args)
        elif e.kind == "menu":
            from softgl.GLUT import menus
            menus.choose(e.args[0])
        w.redisplay = True
