"""Solid textures (§6.3, Fig. 6.7): a teapot and a cube carved from one block of wood.

A 3D texture holds the wood grain (softgl.textures.wood: concentric, slightly eccentric
rings around a tilted axis, perturbed by noise); glTexGen(GL_OBJECT_LINEAR) gives every
vertex its position in the block as (s, t, r), so the surfaces show the rings where they
cut them -- circles on one face, parabola-like stripes on the others, and no seams.

On real PyOpenGL (no softgl) the block is made with a few lines of NumPy instead (exact
cylinders, no noise).

    python -m softgl run examples/solid_wood.py --output wood.png
    python -m softgl run examples/solid_wood.py --frames 90 --output wood%03d.png
    keys: space pauses, q quits
"""
import sys
import time

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 64
state = {"start": time.time(), "paused_at": None}


def wood_block():
    """(SIZE, SIZE, SIZE, 3) uint8 wood for the cube [-1, 1]^3."""
    try:
        from softgl import textures
        return textures.wood(SIZE, rings=5.0)
    except ImportError:
        c = 2.0 * (np.arange(SIZE) + 0.5) / SIZE - 1.0
        z, y, x = np.meshgrid(c, c, c, indexing="ij")
        r = np.hypot(x - 0.1 - 0.1 * z, y + 0.15)
        g = (0.5 - 0.5 * np.cos(2 * np.pi * 5.0 * r)) ** 2
        light, dark = np.array([0.87, 0.72, 0.53]), np.array([0.50, 0.31, 0.14])
        rgb = light + g[..., None] * (dark - light)
        return np.ascontiguousarray(np.floor(rgb * 255 + 0.5).astype(np.uint8))


def angle():
    now = state["paused_at"] if state["paused_at"] is not None else time.time()
    return 20.0 * (now - state["start"])


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [-3.0, 4.0, 5.0, 1.0])
    for x, shape in ((-1.3, "teapot"), (1.4, "cube")):
        glPushMatrix()
        glTranslatef(x, 0.0, 0.0)
        glRotatef(angle() + 30.0, 0.0, 1.0, 0.0)
        if shape == "teapot":
            glutSolidTeapot(0.8)
        else:
            glutSolidCube(1.4)
        glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(max(h, 1)), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b" ":
        if state["paused_at"] is None:
            state["paused_at"] = time.time()
        else:
            state["start"] += time.time() - state["paused_at"]
            state["paused_at"] = None
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(0.1, 0.1, 0.12, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.3, 0.3, 0.3, 1.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.3, 0.3, 0.3, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    block = wood_block()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glBindTexture(GL_TEXTURE_3D, glGenTextures(1))
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    for wrap in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
        glTexParameteri(GL_TEXTURE_3D, wrap, GL_REPEAT)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, SIZE, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, block)
    glEnable(GL_TEXTURE_3D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    # object coordinates [-1, 1]^3 -> (s, t, r) in [0, 1]^3: the objects cut the block
    for coord, cap, plane in ((GL_S, GL_TEXTURE_GEN_S, [0.5, 0.0, 0.0, 0.5]),
                              (GL_T, GL_TEXTURE_GEN_T, [0.0, 0.5, 0.0, 0.5]),
                              (GL_R, GL_TEXTURE_GEN_R, [0.0, 0.0, 0.5, 0.5])):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glTexGenfv(coord, GL_OBJECT_PLANE, plane)
        glEnable(cap)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 270)
glutCreateWindow(b"Solid wood (3D texture)")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
