# tex_env_modes: the texture functions GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND (with
# GL_TEXTURE_ENV_COLOR) and GL_ADD, for an RGBA texture with varying alpha (top row) and an
# RGB texture (bottom row), over a smooth-shaded fragment colour and with blending on.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

y, x = np.mgrid[0:8, 0:8]
rgba = np.stack([x * 32, 255 - y * 32, np.full_like(x, 128), (x + y) * 16], axis=-1).astype(np.uint8)
rgb = np.ascontiguousarray(rgba[:, :, :3])
MODES = [GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD]
textures = {}


def setup():
    ids = glGenTextures(2)
    textures.update(rgba=ids[0], rgb=ids[1])
    for key, data, fmt in (("rgba", rgba, GL_RGBA), ("rgb", rgb, GL_RGB)):
        glBindTexture(GL_TEXTURE_2D, textures[key])
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glTexImage2D(GL_TEXTURE_2D, 0, fmt, 8, 8, 0, fmt, GL_UNSIGNED_BYTE, data)


def display():
    glClearColor(0.3, 0.3, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, [0.1, 0.9, 0.3, 0.5])
    for row, key in enumerate(("rgba", "rgb")):
        glBindTexture(GL_TEXTURE_2D, textures[key])
        for col, mode in enumerate(MODES):
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
            x0, y0 = 2.25 + 40 * col, 42.25 - 40 * row   # no pixel centre on a texel edge
            glBegin(GL_QUADS)
            glColor4f(1, 0.5, 0.2, 1.0); glTexCoord2f(0, 0); glVertex2f(x0, y0)
            glColor4f(0.2, 0.5, 1.0, 1.0); glTexCoord2f(1, 0); glVertex2f(x0 + 36, y0)
            glColor4f(0.2, 0.5, 1.0, 0.6); glTexCoord2f(1, 1); glVertex2f(x0 + 36, y0 + 36)
            glColor4f(1, 0.5, 0.2, 0.6); glTexCoord2f(0, 1); glVertex2f(x0, y0 + 36)
            glEnd()
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glDisable(GL_BLEND)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 200, 0, 80)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(200, 80)
glutCreateWindow(b"tex_env_modes")
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
setup()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
