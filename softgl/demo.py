"""`python -m softgl demo [-o demo.png] [--size WxH]`: render a small scene to a PNG.

The scene exercises the pipeline end to end: perspective projection, the matrix stack,
smooth shading, depth testing, clipping against the near plane, lines and points.
"""
import argparse
import math
import time

import numpy as np


def draw_scene(width, height):
    """Draw the demo scene into the current context."""
    from softgl.GL import (GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST, GL_LINES,
                           GL_MODELVIEW, GL_POINTS, GL_PROJECTION, GL_QUADS, GL_TRIANGLE_FAN,
                           GL_TRIANGLES, GL_LINE_LOOP, glBegin, glClear, glClearColor, glColor3f,
                           glEnable, glEnd, glFrustum, glLineWidth, glLoadIdentity, glMatrixMode,
                           glPointSize, glPopMatrix, glPushMatrix, glRotatef, glTranslatef,
                           glVertex3f, glViewport)
    glViewport(0, 0, width, height)
    glClearColor(0.08, 0.09, 0.12, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / float(height)
    glFrustum(-0.1 * aspect, 0.1 * aspect, -0.1, 0.1, 0.2, 50.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, -0.4, -4.0)
    glRotatef(25.0, 1.0, 0.0, 0.0)
    # a checkerboard floor reaching past the near plane
    glBegin(GL_QUADS)
    for i in range(-6, 6):
        for j in range(-8, 6):
            c = 0.75 if (i + j) % 2 == 0 else 0.25
            glColor3f(c, c, c * 1.1)
            glVertex3f(i * 0.5, -0.5, j * 0.5)
            glVertex3f(i * 0.5, -0.5, (j + 1) * 0.5)
            glVertex3f((i + 1) * 0.5, -0.5, (j + 1) * 0.5)
            glVertex3f((i + 1) * 0.5, -0.5, j * 0.5)
    glEnd()
    # a smooth-shaded cube, turned on the matrix stack
    faces = [((1, 0, 0), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
             ((0, 1, 0), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
             ((0, 0, 1), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
             ((1, 1, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
             ((1, 0, 1), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
             ((0, 1, 1), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]
    glPushMatrix()
    glTranslatef(-0.9, 0.1, 0.0)
    glRotatef(35.0, 0.0, 1.0, 0.0)
    glRotatef(20.0, 1.0, 0.0, 0.0)
    s = 0.45
    glBegin(GL_QUADS)
    for color, quad in faces:
        for k, (x, y, z) in enumerate(quad):
            f = 0.55 + 0.45 * (k % 2)
            glColor3f(color[0] * f, color[1] * f, color[2] * f)
            glVertex3f(x * s, y * s, z * s)
    glEnd()
    glPopMatrix()
    # a colour wheel standing on the floor
    glPushMatrix()
    glTranslatef(0.9, 0.25, 0.2)
    glRotatef(-30.0, 0.0, 1.0, 0.0)
    glBegin(GL_TRIANGLE_FAN)
    glColor3f(1.0, 1.0, 1.0)
    glVertex3f(0.0, 0.0, 0.0)
    for k in range(37):
        a = 2.0 * math.pi * k / 36
        glColor3f(0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.cos(a - 2.094), 0.5 + 0.5 * math.cos(a + 2.094))
        glVertex3f(0.7 * math.cos(a), 0.7 * math.sin(a), 0.0)
    glEnd()
    glLineWidth(2.0)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_LINE_LOOP)
    for k in range(36):
        a = 2.0 * math.pi * k / 36
        glVertex3f(0.75 * math.cos(a), 0.75 * math.sin(a), 0.0)
    glEnd()
    glPopMatrix()
    # a triangle piercing the wheel and the cube's neighbourhood: depth test at work
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.5, 0.1)
    glVertex3f(-0.3, -0.5, 0.8)
    glColor3f(0.2, 0.6, 1.0)
    glVertex3f(1.6, -0.3, -0.6)
    glColor3f(1.0, 0.9, 0.2)
    glVertex3f(0.6, 0.9, 0.4)
    glEnd()
    # stars
    glPointSize(2.0)
    glBegin(GL_POINTS)
    rng = np.random.default_rng(7)
    for x, y in rng.uniform(-3, 3, (60, 2)):
        glColor3f(0.9, 0.9, 1.0)
        glVertex3f(x * 2, 1.5 + abs(y), -8.0)
    glEnd()
    glLineWidth(1.0)
    glBegin(GL_LINES)
    glColor3f(0.3, 0.9, 0.4)
    for k in range(-6, 7):
        glVertex3f(k * 0.5, -0.49, -4.0)
        glVertex3f(k * 0.5, -0.49, 3.0)
    glEnd()


def main(argv=()):
    ap = argparse.ArgumentParser(prog="softgl demo", description="render the demo scene")
    ap.add_argument("-o", "--output", default="demo.png")
    ap.add_argument("--size", default="640x480")
    a = ap.parse_args(list(argv))
    w, h = (int(v) for v in a.size.lower().split("x"))
    import softgl
    from softgl.GL import GL_RGB, GL_UNSIGNED_BYTE, glReadPixels
    from PIL import Image
    t0 = time.perf_counter()
    softgl.offscreen(w, h, double=False)
    draw_scene(w, h)
    image = np.frombuffer(glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE), np.uint8)
    Image.fromarray(image.reshape(h, w, 3)[::-1]).save(a.output)
    print("wrote %s (%dx%d) in %.2f s" % (a.output, w, h, time.perf_counter() - t0))
    return 0
