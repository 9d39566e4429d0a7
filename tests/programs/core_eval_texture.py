# core_eval_texture: evaluated texture coordinates (GL_MAP2_TEXTURE_COORD_2) on a filled
# glEvalMesh2 with a checker texture, a rational surface (GL_MAP2_VERTEX_4) with automatic
# normals lit flat and smooth, glEvalMesh2 inside a display list, and glPushAttrib(GL_EVAL_BIT).
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np
import sys

checker = np.zeros((8, 8, 3), np.uint8)
checker[(np.add.outer(np.arange(8), np.arange(8)) % 2) == 0] = (255, 255, 255)
checker[(np.add.outer(np.arange(8), np.arange(8)) % 2) == 1] = (200, 30, 30)
flat = np.array([[[-0.8, -0.8, 0], [-0.8, 0.8, 0]], [[0.8, -0.8, 0], [0.8, 0.8, 0]]], np.float32)
texcoords = np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], np.float32)
# a cylinder quarter: rational in u (weights 1, 1/sqrt2, 1), linear in v
s = np.sqrt(0.5)
ring = [(0.8, 0.0, 1.0), (0.8 * s, 0.8 * s, s), (0.0, 0.8, 1.0)]
cyl = np.zeros((3, 2, 4), np.float32)
for i, (x, z, w) in enumerate(ring):
    for j, y in enumerate((-0.7, 0.7)):
        cyl[i, j] = (x - 0.4 * w, y * w, z, w)


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -2, 2)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    # left: texture coordinates from a map
    glViewport(0, 32, 64, 64)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, flat)
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, texcoords)
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_MAP2_TEXTURE_COORD_2)
    glMapGrid2f(5, 0.0, 1.0, 5, 0.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 5, 0, 5)
    glDisable(GL_TEXTURE_2D)
    glDisable(GL_MAP2_TEXTURE_COORD_2)
    glDisable(GL_MAP2_VERTEX_3)
    # right: rational surface, lit, in a display list; GL_EVAL_BIT restores the grid
    glViewport(64, 32, 64, 64)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 0.3, -0.6, 0.0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 0, 1, cyl)
    glEnable(GL_MAP2_VERTEX_4)
    glEnable(GL_AUTO_NORMAL)
    glPushAttrib(GL_EVAL_BIT)
    glMapGrid2f(10, 0.0, 1.0, 3, 0.0, 1.0)
    glNewList(1, GL_COMPILE)
    glEvalMesh2(GL_FILL, 0, 10, 0, 3)
    glEndList()
    glPopAttrib()
    glMapGrid2f(16, 0.0, 1.0, 4, 0.0, 1.0)     # the list evaluates with the grid of its call
    glRotatef(-30, 1, 0, 0)
    glCallList(1)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_eval_texture")
glutDisplayFunc(display)
glutMainLoop()
