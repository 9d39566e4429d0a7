# reference: frames=1 size=240x240
"""Aufgabe 5.2 (Farbsysteme): a transparent RGB cube in Gouraud shading with a smaller CMY
cube inside it.

The RGB cube has the colour (r, g, b) at its corner (r, g, b): black at the origin, white at
the opposite corner, the primaries and their mixtures at the others; glShadeModel(GL_SMOOTH)
interpolates the corner colours over each face (Gouraud shading).  The CMY cube is the
subtractive model: the corner (c, m, y) shows the colour (1 - c, 1 - m, 1 - y), so white
sits at its origin and black opposite.  It is opaque; the RGB cube around it is drawn with
alpha 0.45 and glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA).

In which order must the cubes be drawn?  The opaque inner cube first, with depth writes, so
that the depth buffer knows it; then the transparent cube with the depth test still on (the
inner cube hides the outer faces behind it) but glDepthMask(GL_FALSE), since a transparent
face must not hide what is drawn after it.  Blending is not commutative, so the six faces of
the transparent cube go back to front, sorted by the eye-space depth of their centres.
Drawn the other way round (key o), the transparent cube's depth values hide the inner cube.
Both cubes stand the same way, so behind each corner of the RGB cube lies the corner of the
CMY cube with the complementary colour (behind white black, behind red cyan, ...): seen
through a transparent face, a colour mixes with its complement and turns grey.  The larger
the inner cube (keys + and -), the more of the picture is such desaturated, greyish
mixtures; a small one leaves mostly the RGB cube's back faces behind its front faces, and the
colours stay bright.

    python -m softgl run examples/aufgabe_5_2_colour_cubes.py --output cubes.png
    python -m softgl run examples/aufgabe_5_2_colour_cubes.py --frames 30 --mouse left,down,100,100 \\
        --motion 160,120@5 --output drag%03d.png
    mouse: drag with the left button to turn about the y and x axes, with the middle button
           about the z axis;  keys: + / - inner cube larger / smaller, o wrong drawing order,
           s sorting of the faces on / off, q quits
"""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ALPHA = 0.45
CORNERS = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
FACES = ((0, 1, 3, 2), (4, 6, 7, 5),      # x = 0, x = 1
         (0, 4, 5, 1), (2, 3, 7, 6),      # y = 0, y = 1
         (0, 2, 6, 4), (1, 5, 7, 3))      # z = 0, z = 1

state = {"rot": [-28.0, 36.0, 0.0], "inner": 0.45, "wrong_order": False, "sort": True,
         "drag": None}


def rgb_colour(corner):
    return corner


def cmy_colour(corner):
    return tuple(1.0 - c for c in corner)


def face(indices, colour_of, alpha):
    glBegin(GL_QUADS)
    for i in indices:
        corner = CORNERS[i]
        r, g, b = colour_of(corner)
        glColor4f(r, g, b, alpha)
        glVertex3f(*corner)
    glEnd()


def eye_depth(matrix, point):
    """z of a point in eye coordinates (matrix as glGetFloatv returns it: column-major)."""
    return sum(matrix[k][2] * point[k] for k in range(3)) + matrix[3][2]


def cmy_cube():
    size = state["inner"]
    glPushMatrix()
    glTranslatef(0.5 - size / 2, 0.5 - size / 2, 0.5 - size / 2)
    glScalef(size, size, size)
    for indices in FACES:
        face(indices, cmy_colour, 1.0)
    glPopMatrix()


def rgb_cube():
    order = list(FACES)
    if state["sort"]:
        matrix = glGetFloatv(GL_MODELVIEW_MATRIX)

        def centre_depth(indices):
            centre = [sum(CORNERS[i][k] for i in indices) / 4.0 for k in range(3)]
            return eye_depth(matrix, centre)

        order.sort(key=centre_depth)                 # most negative z = farthest first
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glDepthMask(GL_FALSE)
    for indices in order:
        face(indices, rgb_colour, ALPHA)
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.2)
    glRotatef(state["rot"][0], 1.0, 0.0, 0.0)
    glRotatef(state["rot"][1], 0.0, 1.0, 0.0)
    glRotatef(state["rot"][2], 0.0, 0.0, 1.0)
    glTranslatef(-0.5, -0.5, -0.5)                  # turn about the cube's centre
    if state["wrong_order"]:
        glDepthMask(GL_TRUE)                         # the mistake: transparent first, with
        glEnable(GL_BLEND)                           # depth writes; the inner cube is lost
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        for indices in FACES:
            face(indices, rgb_colour, ALPHA)
        glDisable(GL_BLEND)
        cmy_cube()
    else:
        cmy_cube()
        rgb_cube()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35.0, w / float(max(h, 1)), 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def mouse(button, button_state, x, y):
    if button_state == GLUT_DOWN and button in (GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON):
        state["drag"] = (button, x, y)
    else:
        state["drag"] = None


def motion(x, y):
    if state["drag"] is None:
        return
    button, x0, y0 = state["drag"]
    if button == GLUT_LEFT_BUTTON:
        state["rot"][1] += 0.5 * (x - x0)
        state["rot"][0] += 0.5 * (y - y0)
    else:
        state["rot"][2] += 0.5 * (x - x0)
    state["drag"] = (button, x, y)
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"+":
        state["inner"] = min(0.95, state["inner"] + 0.05)
    elif key == b"-":
        state["inner"] = max(0.05, state["inner"] - 0.05)
    elif key == b"o":
        state["wrong_order"] = not state["wrong_order"]
    elif key == b"s":
        state["sort"] = not state["sort"]
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(0.5, 0.5, 0.5, 1.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH)
glutInitWindowSize(480, 480)
glutCreateWindow(b"Aufgabe 5.2: RGB- und CMY-Wuerfel")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutKeyboardFunc(keyboard)
glutMainLoop()
