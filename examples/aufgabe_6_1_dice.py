# reference: frames=1 size=240x240
"""Aufgabe 6.1 (Texturierter Würfel): a die, each face with its own texture image.

Six texture objects, one per face, generated with NumPy (no image files): a tinted face
with one to six pips, opposite faces adding up to seven as on a real die.  The cube is
lit (GL_MODULATE multiplies the texel by the lit colour) and turns slowly.

The exercise's own variant -- the number is told by how often one texture repeats on the
face -- is key r: then every face shows a single-pip texture, repeated with GL_REPEAT and
texture coordinates beyond 1 (1 x 1, 2 x 1, 3 x 1, 2 x 2, 5 x 1, 3 x 2 times).

    python -m softgl run examples/aufgabe_6_1_dice.py --output dice.png
    python -m softgl run examples/aufgabe_6_1_dice.py --frames 90 --output dice%03d.png
    keys: r repeated-texture variant, space pauses, q quits
"""
import math
import sys
import time

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 64                                   # texels per side of a face image
TINTS = [(0.97, 0.95, 0.90), (0.90, 0.95, 0.99), (0.93, 0.99, 0.90),
         (0.99, 0.93, 0.88), (0.95, 0.90, 0.99), (0.99, 0.97, 0.80)]
PIP_COLOUR = (0.12, 0.10, 0.35)
# pip centres of each number, in units of the face (0..1), as on a real die
PIPS = {1: [(0.5, 0.5)],
        2: [(0.27, 0.27), (0.73, 0.73)],
        3: [(0.25, 0.25), (0.5, 0.5), (0.75, 0.75)],
        4: [(0.27, 0.27), (0.73, 0.27), (0.27, 0.73), (0.73, 0.73)],
        5: [(0.25, 0.25), (0.75, 0.25), (0.5, 0.5), (0.25, 0.75), (0.75, 0.75)],
        6: [(0.27, 0.22), (0.27, 0.5), (0.27, 0.78), (0.73, 0.22), (0.73, 0.5), (0.73, 0.78)]}
REPEATS = {1: (1, 1), 2: (2, 1), 3: (3, 1), 4: (2, 2), 5: (5, 1), 6: (3, 2)}
# the faces: number, outward normal, corners (counter-clockwise seen from outside)
FACES = [(1, (0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
         (6, (0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
         (2, (1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
         (5, (-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
         (3, (0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
         (4, (0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]
state = {"start": time.time(), "paused_at": None, "repeat": False, "textures": {},
         "single": None}


def face_image(centres, tint, radius=0.1):
    """An RGB face: the tint, dark pips (soft-edged discs) at the centres, a rounded rim."""
    c = (np.arange(SIZE) + 0.5) / SIZE
    x, y = np.meshgrid(c, c)
    ink = np.zeros((SIZE, SIZE))
    for px, py in centres:
        d = np.hypot(x - px, y - py)
        ink = np.maximum(ink, np.clip((radius - d) * SIZE + 0.5, 0.0, 1.0))
    # a darker rim towards the edges, like the rounded edge of a die
    edge = np.minimum(np.minimum(x, 1 - x), np.minimum(y, 1 - y))
    shade = 0.75 + 0.25 * np.clip(edge / 0.12, 0.0, 1.0)
    tint = np.array(tint) * shade[..., None]
    rgb = tint * (1 - ink[..., None]) + np.array(PIP_COLOUR) * ink[..., None]
    return np.ascontiguousarray(np.floor(rgb * 255 + 0.5).astype(np.uint8))


def make_texture(image):
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    return name


def angle():
    now = state["paused_at"] if state["paused_at"] is not None else time.time()
    return 20.0 * (now - state["start"])          # degrees: 20 per second


def draw_die():
    for number, normal, corners in FACES:
        if state["repeat"]:
            glBindTexture(GL_TEXTURE_2D, state["single"])
            rs, rt = REPEATS[number]
        else:
            glBindTexture(GL_TEXTURE_2D, state["textures"][number])
            rs, rt = 1, 1
        glBegin(GL_QUADS)
        glNormal3f(*normal)
        for (s, t), corner in zip(((0, 0), (1, 0), (1, 1), (0, 1)), corners):
            glTexCoord2f(s * rs, t * rt)
            glVertex3f(*corner)
        glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [-0.4, 0.7, 1.0, 0.0])
    glRotatef(27.0, 1.0, 0.0, 0.0)
    glRotatef(-33.0 + angle(), 0.0, 1.0, 0.0)
    glRotatef(11.0, 0.0, 0.0, 1.0)
    draw_die()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35.0, w / float(max(h, 1)), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"r":
        state["repeat"] = not state["repeat"]
    elif key == b" ":
        if state["paused_at"] is None:
            state["paused_at"] = time.time()
        else:
            state["start"] += time.time() - state["paused_at"]
            state["paused_at"] = None
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(0.16, 0.22, 0.20, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.35, 0.35, 0.35, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.75, 0.75, 0.75, 1.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for k in range(1, 7):
        state["textures"][k] = make_texture(face_image(PIPS[k], TINTS[k - 1]))
    state["single"] = make_texture(face_image(PIPS[1], TINTS[0], radius=0.22))


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 400)
glutCreateWindow(b"Aufgabe 6.1: textured die")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
