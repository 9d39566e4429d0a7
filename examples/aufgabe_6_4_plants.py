# reference: frames=1 size=256x192
"""Aufgabe 6.4 (Pflanzen): plants from RGBA textures on two crossed rectangles.

Each plant is two upright quads crossing at right angles, textured with an RGBA image in
which only the leaves and twigs are opaque (alpha 1) and everything around them is
transparent (alpha 0).  The alpha test (glAlphaFunc(GL_GREATER, 0.5)) drops the
transparent fragments before the depth test, so the plants need no sorting and cast no
rectangular outlines on each other.  The images are generated with NumPy (a trunk, twigs
and a crown of leaf discs, seeded), so the example needs no files; a photo of a bush with
an alpha channel works the same way (softgl.textures.load_texture reads one).

Key b switches to blending instead (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, the quads then
drawn back to front with depth writes off), which gives soft leaf edges.

    python -m softgl run examples/aufgabe_6_4_plants.py --output plants.png
    python -m softgl run examples/aufgabe_6_4_plants.py --frames 90 --output plants%03d.png
    keys: b alpha test / blending, space pauses, q quits
"""
import math
import sys
import time

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 128
# (x, z, height, rotation in degrees, texture index) of every plant
PLANTS = [(-1.6, -1.2, 2.2, 10.0, 0), (1.3, -1.9, 2.6, 35.0, 1), (0.1, -0.3, 1.6, 60.0, 2),
          (-0.9, 1.0, 1.2, 20.0, 1), (1.7, 0.6, 1.8, 75.0, 0), (-2.6, 0.2, 1.5, 5.0, 2)]
state = {"start": time.time(), "paused_at": None, "blend": False, "textures": [],
         "ground": None}


def plant_image(seed, kind):
    """An RGBA plant: a trunk, twigs and leaves opaque, the rest transparent."""
    rng = np.random.default_rng(seed)
    c = (np.arange(SIZE) + 0.5) / SIZE
    x, y = np.meshgrid(c, c)                 # y = 0 at the bottom row (t = 0)
    rgba = np.zeros((SIZE, SIZE, 4))
    # trunk: a tapering stem from the bottom to two thirds up
    top = 0.65 if kind != 2 else 0.35
    width = 0.035 * (1.2 - y)
    trunk = (np.abs(x - 0.5) < width) & (y < top)
    rgba[trunk] = (0.36, 0.24, 0.13, 1.0)
    # twigs: straight lines from the trunk outwards
    for _ in range(7):
        y0 = rng.uniform(0.25, top)
        ang = rng.uniform(0.3, 1.2) * rng.choice([-1, 1])
        dx, dy = math.sin(ang), math.cos(ang)
        along = (x - 0.5) * dx + (y - y0) * dy
        across = np.abs(-(x - 0.5) * dy + (y - y0) * dx)
        twig = (across < 0.008) & (along > 0) & (along < 0.3)
        rgba[twig] = (0.33, 0.22, 0.12, 1.0)
    # crown: many leaf discs in shades of green (a bush for kind 2, a tree otherwise)
    cy, ry = (0.7, 0.27) if kind != 2 else (0.38, 0.33)
    n = 160 if kind != 2 else 220
    for _ in range(n):
        r = math.sqrt(rng.uniform(0, 1))
        a = rng.uniform(0, 2 * math.pi)
        lx = 0.5 + 0.38 * r * math.cos(a)
        ly = cy + ry * r * math.sin(a)
        size = rng.uniform(0.018, 0.035)
        leaf = (x - lx) ** 2 + ((y - ly) * 1.4) ** 2 < size * size
        g = rng.uniform(0.35, 0.75)
        rgba[leaf] = (0.15 + 0.25 * (kind == 1) * rng.uniform(), g, 0.12, 1.0)
    rgba[0, :, 3] = 0.0                        # keep the edges clear (no wrap bleeding)
    rgba[:, 0, 3] = rgba[:, -1, 3] = rgba[-1, :, 3] = 0.0
    return np.ascontiguousarray(np.floor(rgba * 255 + 0.5).astype(np.uint8))


def ground_image():
    """A grass-and-soil texture (RGB), tiled over the ground."""
    rng = np.random.default_rng(7)
    base = rng.uniform(0.0, 1.0, (16, 16))
    img = np.kron(base, np.ones((4, 4)))
    rgb = np.stack([0.25 + 0.15 * img, 0.42 + 0.2 * img, 0.16 + 0.06 * img], axis=-1)
    return np.ascontiguousarray(np.floor(rgb * 255 + 0.5).astype(np.uint8))


def make_texture(image, fmt):
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE if fmt == GL_RGBA else GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE if fmt == GL_RGBA else GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    h, w = image.shape[:2]
    glTexImage2D(GL_TEXTURE_2D, 0, fmt, w, h, 0, fmt, GL_UNSIGNED_BYTE, image)
    return name


def angle():
    now = state["paused_at"] if state["paused_at"] is not None else time.time()
    return 8.0 * (now - state["start"])          # the camera circles slowly


def cross_quads(height, texture):
    """Two crossed upright rectangles, height x height, standing on y = 0."""
    glBindTexture(GL_TEXTURE_2D, texture)
    h = height
    glBegin(GL_QUADS)
    for dx, dz in ((1.0, 0.0), (0.0, 1.0)):
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            glTexCoord2f(s, t)
            glVertex3f((s - 0.5) * h * dx, t * h, (s - 0.5) * h * dz)
    glEnd()


def eye_position():
    a = math.radians(angle())
    return 6.5 * math.sin(a), 2.2, 6.5 * math.cos(a)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    ex, ey, ez = eye_position()
    gluLookAt(ex, ey, ez, 0.0, 0.9, 0.0, 0.0, 1.0, 0.0)
    # the ground
    glDisable(GL_ALPHA_TEST)
    glDisable(GL_BLEND)
    glDepthMask(GL_TRUE)
    glBindTexture(GL_TEXTURE_2D, state["ground"])
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_QUADS)
    for x, z in ((-4, 4), (4, 4), (4, -4), (-4, -4)):
        glTexCoord2f((x + 4) * 0.6, (z + 4) * 0.6)
        glVertex3f(x, 0.0, z)
    glEnd()
    plants = list(PLANTS)
    if state["blend"]:
        # back to front (farthest from the eye first), depth test on, depth writes off
        plants.sort(key=lambda p: -((p[0] - ex) ** 2 + (p[1] - ez) ** 2))
        glEnable(GL_BLEND)
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        glDepthMask(GL_FALSE)
    else:
        glEnable(GL_ALPHA_TEST)
        glAlphaFunc(GL_GREATER, 0.5)
    for x, z, height, rot, k in plants:
        glPushMatrix()
        glTranslatef(x, 0.0, z)
        glRotatef(rot, 0.0, 1.0, 0.0)
        cross_quads(height, state["textures"][k])
        glPopMatrix()
    glDepthMask(GL_TRUE)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(max(h, 1)), 0.5, 30.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"b":
        state["blend"] = not state["blend"]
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
    glClearColor(0.62, 0.78, 0.93, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    state["textures"] = [make_texture(plant_image(11 + k, k), GL_RGBA) for k in range(3)]
    state["ground"] = make_texture(ground_image(), GL_RGB)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"Aufgabe 6.4: plants")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
