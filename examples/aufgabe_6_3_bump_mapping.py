"""Aufgabe 6.3 (Bump Mapping): a smooth sphere beside a bump-mapped one, one light.

mySphere(nb, nl, bump) draws a sphere of nb latitude and nl longitude steps with normals
and texture coordinates (s around, t from pole to pole).  As the exercise asks, with
bump = 1 each vertex normal is perturbed by three random factors fx, fy, fz in [0.5, 2]
and renormalised -- plain OpenGL, lit per vertex, so the "bumps" are as coarse as the
mesh.

On softgl the right sphere is bump-mapped per fragment instead (§6.4, a softgl
extension): a height field (smooth noise sampled on the sphere, an orange-peel texture)
perturbs the interpolated normal of every fragment, N' = N + D, with the tangents from the
texture coordinates -- so the bumps are independent of nb and nl.  On real PyOpenGL the
program runs with the per-vertex variant only.

Both spheres turn about their own axis under a common light.

    python -m softgl run examples/aufgabe_6_3_bump_mapping.py --output bump.png
    python -m softgl run examples/aufgabe_6_3_bump_mapping.py --frames 90 --output bump%03d.png
    keys: b / B fewer / more latitude steps, l / L fewer / more longitude steps,
          m per-fragment bump map (softgl) / per-vertex perturbation, space pauses, q quits
"""
import math
import sys
import time

import numpy as np
import OpenGL.GL as GL_MODULE
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

try:                                   # the softgl extension, when running on softgl
    import softgl
    from softgl import textures as softgl_textures
    HAVE_BUMP_MAPS = GL_MODULE.__name__.startswith("softgl") and hasattr(softgl, "set_bump_map")
except ImportError:
    HAVE_BUMP_MAPS = False

state = {"start": time.time(), "paused_at": None, "nb": 24, "nl": 48,
         "bump_map": HAVE_BUMP_MAPS, "factors": {}, "heights": None}


def bump_factors(nb, nl):
    """Three random factors in [0.5, 2] per vertex (fixed per subdivision, no flicker)."""
    key = (nb, nl)
    if key not in state["factors"]:
        rng = np.random.default_rng(nb * 1000 + nl)
        state["factors"][key] = rng.uniform(0.5, 2.0, (nb + 1, nl + 1, 3))
    return state["factors"][key]


def mySphere(nb, nl, bump):
    """A unit sphere of nb latitude bands and nl longitude segments, with normals (the
    true ones, or with bump randomly perturbed ones) and texture coordinates."""
    f = bump_factors(nb, nl) if bump else None
    for i in range(nb):
        glBegin(GL_QUAD_STRIP)
        for j in range(nl + 1):
            lon = 2.0 * math.pi * j / nl
            for ii in (i + 1, i):
                lat = math.pi * ii / nb - math.pi / 2.0
                x = math.cos(lat) * math.cos(lon)
                y = math.sin(lat)
                z = -math.cos(lat) * math.sin(lon)
                nx, ny, nz = x, y, z
                if bump:
                    # the seam (j = nl) and the poles share the perturbation of j = 0
                    fx, fy, fz = f[ii, j % nl] if 0 < ii < nb else f[ii, 0]
                    nx, ny, nz = nx * fx, ny * fy, nz * fz
                    length = math.sqrt(nx * nx + ny * ny + nz * nz)
                    nx, ny, nz = nx / length, ny / length, nz / length
                glNormal3f(nx, ny, nz)
                glTexCoord2f(j / nl, ii / nb)
                glVertex3f(x, y, z)
        glEnd()


def orange_peel(width=256, height=128):
    """Heights for the bump map: fractal noise sampled on the sphere itself, so the map
    has no seam and no pole pinch in 3D (rows bottom-up: t = 0 at the south pole)."""
    s = (np.arange(width) + 0.5) / width
    t = (np.arange(height) + 0.5) / height
    lon, lat = np.meshgrid(2 * np.pi * s, np.pi * t - np.pi / 2)
    p = np.stack([np.cos(lat) * np.cos(lon), np.sin(lat), -np.cos(lat) * np.sin(lon)], -1)
    h = softgl_textures.fbm(p, frequency=10.0, octaves=3, seed=3)
    return 0.5 + 0.5 * h


def angle():
    now = state["paused_at"] if state["paused_at"] is not None else time.time()
    return 25.0 * (now - state["start"])


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.6, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [-2.0, 3.0, 4.0, 1.0])
    nb, nl = state["nb"], state["nl"]
    # left: the smooth sphere
    glPushMatrix()
    glTranslatef(-1.3, 0.0, 0.0)
    glRotatef(angle(), 0.0, 1.0, 0.0)
    mySphere(nb, nl, False)
    glPopMatrix()
    # right: the bumpy one
    glPushMatrix()
    glTranslatef(1.3, 0.0, 0.0)
    glRotatef(angle(), 0.0, 1.0, 0.0)
    if state["bump_map"]:
        if state["heights"] is None:
            state["heights"] = orange_peel()
        softgl.set_bump_map(state["heights"], scale=0.03)
        mySphere(nb, nl, False)
        softgl.set_bump_map(None)
    else:
        mySphere(nb, nl, True)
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
    if key == b"b":
        state["nb"] = max(3, state["nb"] - 2)
    elif key == b"B":
        state["nb"] = min(96, state["nb"] + 2)
    elif key == b"l":
        state["nl"] = max(4, state["nl"] - 4)
    elif key == b"L":
        state["nl"] = min(192, state["nl"] + 4)
    elif key == b"m" and HAVE_BUMP_MAPS:
        state["bump_map"] = not state["bump_map"]
    elif key == b" ":
        if state["paused_at"] is None:
            state["paused_at"] = time.time()
        else:
            state["start"] += time.time() - state["paused_at"]
            state["paused_at"] = None
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    print("nb %d, nl %d, %s" % (state["nb"], state["nl"],
                                "bump map" if state["bump_map"] else "perturbed vertex normals"))
    glutPostRedisplay()


def init():
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glShadeModel(GL_SMOOTH)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.15, 0.15, 0.15, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.95, 0.55, 0.12, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 270)
glutCreateWindow(b"Aufgabe 6.3: bump mapping")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
