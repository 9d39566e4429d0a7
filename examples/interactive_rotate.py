"""Aufgaben 2.1 and 2.2 (Keyboard-Callback, Popup-Menü): a polygon turned by key presses.

The keyboard callback changes an angle by +10 degrees (key r) or -10 degrees (key l);
the display callback draws a convex polygon turned by that angle about the window's
centre.  q or Esc ends the program.  The right mouse button opens a pop-up menu with a
submenu Color (red, green, blue) that sets the polygon's colour, and Quit.

    python examples/interactive_rotate.py          # a window (softgl's, or PyOpenGL's)
    python -m softgl run --key r@0 --output rotate.png examples/interactive_rotate.py
    python -m softgl run --frames 3 --key r@1 --menu 2@2 --output rotate%d.png \\
        examples/interactive_rotate.py             # headless: one frame per event
"""
try:
    from OpenGL.GL import *
    from OpenGL.GLUT import *
except ImportError:                # no PyOpenGL here: softgl stands in for it
    import softgl.compat
    softgl.compat.install()
    from OpenGL.GL import *
    from OpenGL.GLUT import *

STEP = 10.0                        # degrees per key press
COLORS = {1: (1.0, 0.0, 0.0), 2: (0.0, 0.8, 0.0), 3: (0.1, 0.3, 1.0)}
QUIT = 99
# a convex pentagon without symmetry (so every turn shows), inside the unit circle
POLYGON = [(0.0, 0.8), (-0.55, 0.35), (-0.45, -0.5), (0.3, -0.6), (0.6, 0.05)]
state = {"angle": 0.0, "color": 1}


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(state["angle"], 0.0, 0.0, 1.0)
    glColor3fv(COLORS[state["color"]])
    glBegin(GL_POLYGON)
    for x, y in POLYGON:
        glVertex2f(x, y)
    glEnd()
    glutSwapBuffers()


def reshape(width, height):
    """The square [-1, 1]^2 stays visible and undistorted whatever the window's shape."""
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / max(height, 1)
    if aspect >= 1.0:
        glOrtho(-aspect, aspect, -1.0, 1.0, -1.0, 1.0)
    else:
        glOrtho(-1.0, 1.0, -1.0 / aspect, 1.0 / aspect, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    if key in (b"r", b"R"):
        state["angle"] += STEP
    elif key in (b"l", b"L"):
        state["angle"] -= STEP
    elif key in (b"q", b"Q", b"\x1b"):
        glutLeaveMainLoop()
        return
    glutPostRedisplay()


def menu(value):
    if value == QUIT:
        glutLeaveMainLoop()
        return
    state["color"] = value
    glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
    glutInitWindowSize(250, 250)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"Aufgabe 2.1: r / l turn the polygon")
    glClearColor(1.0, 1.0, 1.0, 1.0)
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    colors = glutCreateMenu(menu)
    glutAddMenuEntry(b"red", 1)
    glutAddMenuEntry(b"green", 2)
    glutAddMenuEntry(b"blue", 3)
    glutCreateMenu(menu)
    glutAddSubMenu(b"Color", colors)
    glutAddMenuEntry(b"Quit", QUIT)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    glutMainLoop()


if __name__ == "__main__":
    main()
