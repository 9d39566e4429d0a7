# tex_wrap_modes: texture coordinates from -1 to 2 under GL_REPEAT, GL_CLAMP_TO_EDGE,
# GL_CLAMP (with GL_LINEAR: blends towards the border colour at the edge), GL_CLAMP with
# GL_NEAREST, and GL_MIRRORED_REPEAT; s and t wrap independently in the last cell.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

texels = np.zeros((4, 4, 4), np.uint8)
for i in range(4):
    for j in range(4):
        texels[i, j] = (60 * j + 40, 60 * i + 40, 200 if (i + j) % 2 else 60, 255)
CELLS = [(GL_REPEAT, GL_REPEAT, GL_NEAREST), (GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, GL_LINEAR),
         (GL_CLAMP, GL_CLAMP, GL_LINEAR), (GL_CLAMP, GL_CLAMP, GL_NEAREST),
         (GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT, GL_NEAREST),
         (GL_REPEAT, GL_CLAMP_TO_EDGE, GL_NEAREST)]


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [1.0, 0.0, 1.0, 1.0])
    for i, (wrap_s, wrap_t, filt) in enumerate(CELLS):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_s)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_t)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt)
        x0, y0 = 2 + 64 * (i % 3), 66 - 64 * (i // 3)
        glBegin(GL_QUADS)
        glTexCoord2f(-1, -1); glVertex2f(x0, y0)
        glTexCoord2f(2, -1); glVertex2f(x0 + 60, y0)
        glTexCoord2f(2, 2); glVertex2f(x0 + 60, y0 + 60)
        glTexCoord2f(-1, 2); glVertex2f(x0, y0 + 60)
        glEnd()
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 192, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 128)
glutCreateWindow(b"tex_wrap_modes")
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
