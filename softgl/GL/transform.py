"""Coordinate transformations (§2.11): matrices, matrix stacks, viewport, depth range,
client clip planes."""
import math

import numpy as np

from softgl.engine import context as _cx
from softgl.engine import matrices as M
from softgl.engine import state as S
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, command, fail, touch,
                                values)

__all__ = ["glMatrixMode", "glLoadIdentity", "glLoadMatrixf", "glLoadMatrixd", "glMultMatrixf",
           "glMultMatrixd", "glLoadTransposeMatrixf", "glLoadTransposeMatrixd",
           "glMultTransposeMatrixf", "glMultTransposeMatrixd", "glTranslatef", "glTranslated",
           "glRotatef", "glRotated", "glScalef", "glScaled", "glOrtho", "glFrustum",
           "glPushMatrix", "glPopMatrix", "glViewport", "glDepthRange", "glClipPlane",
           "glGetClipPlane", "glActiveTexture", "glClientActiveTexture", "glActiveTextureARB",
           "glClientActiveTextureARB", "glLoadMatrix", "glMultMatrix", "glTranslate",
           "glRotate", "glScale", "glDepthRangef"]

_MODES = (C.GL_MODELVIEW, C.GL_PROJECTION, C.GL_TEXTURE, C.GL_COLOR)


def _matrix_arg(m, op):
    a = values(m, dtype=np.float64)
    if a.size != 16:
        raise ValueError("%s needs 16 values, got %d" % (op, a.size))
    return a


def _finite(*vals):
    return all(math.isfinite(v) for v in vals)


@command()
def glMatrixMode(mode):
    ctx = _cx.get()
    if int(mode) not in _MODES:
        fail(GL_INVALID_ENUM, glMatrixMode, (mode,))
        return
    ctx.state.matrix_mode = int(mode)


@command()
def glLoadIdentity():
    _cx.get().matrix_stack().load(np.identity(4))


@command()
def glLoadMatrixf(m):
    _cx.get().matrix_stack().load(M.from_gl(_matrix_arg(m, "glLoadMatrix")))


@command()
def glMultMatrixf(m):
    _cx.get().matrix_stack().multiply(M.from_gl(_matrix_arg(m, "glMultMatrix")))


@command()
def glLoadTransposeMatrixf(m):
    _cx.get().matrix_stack().load(_matrix_arg(m, "glLoadTransposeMatrix").reshape(4, 4).copy())


@command()
def glMultTransposeMatrixf(m):
    _cx.get().matrix_stack().multiply(_matrix_arg(m, "glMultTransposeMatrix").reshape(4, 4).copy())


glLoadMatrixd = glLoadMatrixf
glMultMatrixd = glMultMatrixf
glLoadTransposeMatrixd = glLoadTransposeMatrixf
glMultTransposeMatrixd = glMultTransposeMatrixf
glLoadMatrix = glLoadMatrixf
glMultMatrix = glMultMatrixf


@command()
def glTranslatef(x, y, z):
    _cx.get().matrix_stack().multiply(M.translation(float(x), float(y), float(z)))


@command()
def glRotatef(angle, x, y, z):
    _cx.get().matrix_stack().multiply(M.rotation(float(angle), float(x), float(y), float(z)))


@command()
def glScalef(x, y, z):
    _cx.get().matrix_stack().multiply(M.scaling(float(x), float(y), float(z)))


glTranslated = glTranslate = glTranslatef
glRotated = glRotate = glRotatef
glScaled = glScale = glScalef


@command()
def glOrtho(left, right, bottom, top, near, far):
    l, r, b, t, n, f = map(float, (left, right, bottom, top, near, far))
    if l == r or b == t or n == f:
        fail(GL_INVALID_VALUE, glOrtho, (left, right, bottom, top, near, far))
        return
    _cx.get().matrix_stack().multiply(M.ortho(l, r, b, t, n, f))


@command()
def glFrustum(left, right, bottom, top, near, far):
    l, r, b, t, n, f = map(float, (left, right, bottom, top, near, far))
    if n <= 0 or f <= 0 or l == r or b == t or n == f:
        fail(GL_INVALID_VALUE, glFrustum, (left, right, bottom, top, near, far))
        return
    _cx.get().matrix_stack().multiply(M.frustum(l, r, b, t, n, f))


@command()
def glPushMatrix():
    ctx = _cx.get()
    if not ctx.matrix_stack().push():
        fail(GL_STACK_OVERFLOW, glPushMatrix, ())


@command()
def glPopMatrix():
    ctx = _cx.get()
    if not ctx.matrix_stack().pop():
        fail(GL_STACK_UNDERFLOW, glPopMatrix, ())


@command()
def glViewport(x, y, width, height):
    ctx = _cx.get()
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        fail(GL_INVALID_VALUE, glViewport, (x, y, width, height))
        return
    # silently clamped to the implementation's maximum (§2.11.1)
    width = min(width, S.MAX_VIEWPORT_DIMS[0])
    height = min(height, S.MAX_VIEWPORT_DIMS[1])
    bound = 2 * S.MAX_VIEWPORT_DIMS[0]
    x = max(-bound, min(bound, x))
    y = max(-bound, min(bound, y))
    ctx.state.viewport = [x, y, width, height]
    touch(ctx)


@command()
def glDepthRange(near, far):
    ctx = _cx.get()
    ctx.state.depth_range = [min(1.0, max(0.0, float(near))), min(1.0, max(0.0, float(far)))]
    touch(ctx)


glDepthRangef = glDepthRange


@command()
def glClipPlane(plane, equation):
    ctx = _cx.get()
    i = int(plane) - C.GL_CLIP_PLANE0
    if not 0 <= i < S.MAX_CLIP_PLANES:
        fail(GL_INVALID_ENUM, glClipPlane, (plane, equation))
        return
    eq = values(equation, 4)[:4]
    # stored in eye coordinates: p_eye = p (M)^-1 with M the current modelview matrix
    try:
        inv = np.linalg.inv(ctx.modelview.top)
    except np.linalg.LinAlgError:
        inv = np.linalg.pinv(ctx.modelview.top)
    ctx.state.clip_planes[i] = [float(v) for v in eq @ inv]
    touch(ctx)


@command(compiled=False)
def glGetClipPlane(plane):
    ctx = _cx.get()
    i = int(plane) - C.GL_CLIP_PLANE0
    if not 0 <= i < S.MAX_CLIP_PLANES:
        fail(GL_INVALID_ENUM, glGetClipPlane, (plane,))
        return None
    return np.array(ctx.state.clip_planes[i], np.float64)


@command()
def glActiveTexture(texture):
    ctx = _cx.get()
    u = int(texture) - C.GL_TEXTURE0
    if not 0 <= u < S.MAX_TEXTURE_UNITS:
        fail(GL_INVALID_ENUM, glActiveTexture, (texture,))
        return
    ctx.state.active_texture = u


@command(compiled=False)
def glClientActiveTexture(texture):
    ctx = _cx.get()
    u = int(texture) - C.GL_TEXTURE0
    if not 0 <= u < S.MAX_TEXTURE_UNITS:
        fail(GL_INVALID_ENUM, glClientActiveTexture, (texture,))
        return
    ctx.state.client_active_texture = u


glActiveTextureARB = glActiveTexture
glClientActiveTextureARB = glClientActiveTexture
