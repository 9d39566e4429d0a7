"""Fill-rate workloads: fill_flat (100 full-screen flat quads, each nearer than the last),
fill_flat_blend_fog (the same with blending and linear fog), fill_textured (20
full-screen trilinear, blended, textured quads) and clear (glClear of colour + depth at
1920x1080).  Plain PyOpenGL programs."""
import math

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *


def unit_square_ortho(width, height):
    """Window = the unit square; with glOrtho(..., -1, 1) window depth is (1 - z) / 2."""
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


class FlatQuads:
    """100 full-screen quads at 1024x768 in one glBegin(GL_QUADS), flat shaded, depth test
    GL_LESS; quad k lies at z = -0.99 + 1.98 k / 99, nearer than quad k-1, so every
    fragment passes and writes colour and depth."""
    size = (1024, 768)
    accum = False
    quad_count = 100
    blend_and_fog = False

    def __init__(self):
        self.counts = {}

    def setup(self, width, height):
        unit_square_ortho(width, height)
        glDisable(GL_LIGHTING)
        glDisable(GL_TEXTURE_2D)
        glEnable(GL_DEPTH_TEST)
        glDepthFunc(GL_LESS)
        glShadeModel(GL_FLAT)
        glClearColor(0.0, 0.0, 0.0, 1.0)
        n = self.quad_count
        self.quads = []
        for k in range(n):
            color = tuple(((k * step) % 100) / 99.0 for step in (37, 53, 71))
            if self.blend_and_fog:
                color += (0.75,)
            self.quads.append((-0.99 + 1.98 * k / (n - 1), color))
        self.set_color = glColor3f
        if self.blend_and_fog:
            self.enable_blend_and_fog()
            self.set_color = glColor4f
        self.counts = {"triangles": 2 * n, "vertices": 4 * n, "fragments": n * width * height}

    def enable_blend_and_fog(self):
        """Source-alpha blending of 75 % opaque quads and per-fragment linear fog over the
        eye distance (|z| from 0 to 0.99 here), so every fragment pays for both."""
        glEnable(GL_BLEND)
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        glEnable(GL_FOG)
        glFogi(GL_FOG_MODE, GL_LINEAR)
        glFogf(GL_FOG_START, 0.0)
        glFogf(GL_FOG_END, 1.5)
        glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.6, 1.0))

    def frame(self):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glBegin(GL_QUADS)
        for z, color in self.quads:
            self.set_color(*color)
            glVertex3f(0.0, 0.0, z)
            glVertex3f(1.0, 0.0, z)
            glVertex3f(1.0, 1.0, z)
            glVertex3f(0.0, 1.0, z)
        glEnd()


class FlatQuadsBlendFog(FlatQuads):
    """fill_flat with GL_BLEND (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) and GL_LINEAR fog."""
    blend_and_fog = True


def checker_gradient(n):
    """n x n RGBA: 32-texel checker modulating a red-in-x, green-in-y ramp; blue inverse."""
    y, x = np.mgrid[0:n, 0:n]
    odd = ((x // 32 + y // 32) % 2).astype(float)
    image = np.empty((n, n, 4), np.uint8)
    image[..., 0] = (255 * (0.3 + 0.7 * odd) * x / (n - 1)).astype(np.uint8)
    image[..., 1] = (255 * (0.3 + 0.7 * odd) * y / (n - 1)).astype(np.uint8)
    image[..., 2] = (255 * (1.0 - 0.7 * odd)).astype(np.uint8)
    image[..., 3] = 255
    return image


class TexturedQuads:
    """20 full-screen quads at 1024x768, each textured with a mipmapped 512x512 RGBA
    texture (GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE by a half-transparent colour), rotated
    by 7 degrees more than the last and minified 1.5x to 3x, blended over each other;
    depth test off."""
    size = (1024, 768)
    accum = False
    quad_count = 20
    texture_size = 512

    def __init__(self):
        self.counts = {}

    def setup(self, width, height):
        unit_square_ortho(width, height)
        glDisable(GL_DEPTH_TEST)
        glDisable(GL_LIGHTING)
        glClearColor(0.0, 0.0, 0.0, 1.0)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        for pname, value in ((GL_TEXTURE_WRAP_S, GL_REPEAT), (GL_TEXTURE_WRAP_T, GL_REPEAT),
                             (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
                             (GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)):
            glTexParameteri(GL_TEXTURE_2D, pname, value)
        n = self.texture_size
        gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, n, n, GL_RGBA, GL_UNSIGNED_BYTE,
                          checker_gradient(n))
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
        glEnable(GL_TEXTURE_2D)
        glEnable(GL_BLEND)
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        self.quads = []
        q = self.quad_count
        for k in range(q):
            turn = math.radians(7.0 * k)
            scale = (3.0 + 3.0 * k / (q - 1)) * (width / n) / 2.0   # 1.5 .. 3 texels per pixel
            c, s = math.cos(turn), math.sin(turn)
            texcoords = []
            for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
                su, sv = u * scale, v * scale * height / width
                texcoords.append((c * su - s * sv + 0.1 * k, s * su + c * sv))
            color = (0.6 + 0.4 * ((k * 37) % 10) / 9.0, 0.6 + 0.4 * ((k * 53) % 10) / 9.0,
                     1.0, 0.5)
            self.quads.append((texcoords, color))
        self.counts = {"triangles": 2 * q, "vertices": 4 * q, "fragments": q * width * height}

    def frame(self):
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_QUADS)
        for texcoords, color in self.quads:
            glColor4f(*color)
            for (s, t), (x, y) in zip(texcoords, ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))):
                glTexCoord2f(s, t)
                glVertex2f(x, y)
        glEnd()


class ClearBuffers:
    """glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) of a 1920x1080 framebuffer."""
    size = (1920, 1080)
    accum = False

    def __init__(self):
        self.counts = {}

    def setup(self, width, height):
        glViewport(0, 0, width, height)
        glClearColor(0.2, 0.3, 0.4, 1.0)
        glClearDepth(1.0)
        self.counts = {"fragments": width * height}

    def frame(self):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
