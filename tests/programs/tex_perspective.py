# tex_perspective: texture coordinates are interpolated perspective-correctly: a
# checkerboard on a floor and a wall seen in perspective, each one quad (two triangles);
# affine interpolation would bend the checker lines at the diagonal.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

y, x = np.mgrid[0:16, 0:16]
checker = np.where(((x // 2 + y // 2) % 2)[:, :, None] == 0, (250, 250, 250), (40, 80, 200))
checker = checker.astype(np.uint8)


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glLoadIdentity()
    glBegin(GL_TRIANGLES)
    for (s, t, x, y, z) in ((0, 0, -3, -1, -1.5), (1, 0, 3, -1, -1.5), (1, 1, 3, -1, -20),
                            (0, 0, -3, -1, -1.5), (1, 1, 3, -1, -20), (0, 1, -3, -1, -20)):
        glTexCoord2f(s, t)
        glVertex3f(x, y, z)
    glEnd()
    glBegin(GL_TRIANGLE_STRIP)                    # a wall on the right
    for (s, t, x, y, z) in ((0, 0, 2, -1, -2), (0, 1, 2, 2, -2), (2, 0, 2, -1, -16),
                            (2, 1, 2, 2, -16)):
        glTexCoord2f(s, t)
        glVertex3f(x, y, z)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60, w / float(h), 1, 30)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(160, 120)
glutCreateWindow(b"tex_perspective")
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
