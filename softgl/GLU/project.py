"""Viewing and projection: gluPerspective, gluLookAt, gluOrtho2D, gluPickMatrix, gluProject,
gluUnProject, gluUnProject4.

The matrices are computed the way libGLU (Mesa GLU 9.0, libutil/project.c) computes them and
handed to GL with the same calls, in the same precision: gluPerspective builds a double matrix
for glMultMatrixd; gluLookAt works in single precision (float vectors, glMultMatrixf, then
glTranslated); gluPickMatrix uses glTranslatef/glScalef. Same arithmetic in the same order
gives the same bits, which is what makes pictures agree pixel for pixel with libGLU.
"""
import math

import numpy as np

from softgl.GLU import _gltokens as T
from softgl.GLU._backend import gl

_f32 = np.float32
_PI = 3.14159265358979323846


def _f(x):
    """A double rounded to single precision, as a C float parameter receives it."""
    return float(_f32(x))


def gluOrtho2D(left, right, bottom, top):
    """A 2D orthographic projection: glOrtho(left, right, bottom, top, -1, 1)."""
    gl.glOrtho(float(left), float(right), float(bottom), float(top), -1.0, 1.0)


def perspective_matrix(fovy, aspect, zNear, zFar):
    """The column-major 16 doubles gluPerspective multiplies onto the current matrix, or None
    when libGLU does nothing (zNear == zFar, fovy a multiple of 360 degrees, aspect == 0)."""
    fovy, aspect, zNear, zFar = float(fovy), float(aspect), float(zNear), float(zFar)
    radians = fovy / 2 * _PI / 180
    deltaZ = zFar - zNear
    sine = math.sin(radians)
    if deltaZ == 0 or sine == 0 or aspect == 0:
        return None
    cotangent = math.cos(radians) / sine
    m = [0.0] * 16
    m[0] = cotangent / aspect
    m[5] = cotangent
    m[10] = -(zFar + zNear) / deltaZ
    m[11] = -1.0
    m[14] = -2 * zNear * zFar / deltaZ
    return m


def gluPerspective(fovy, aspect, zNear, zFar):
    """Multiply the current matrix by a perspective projection (fovy in degrees)."""
    m = perspective_matrix(fovy, aspect, zNear, zFar)
    if m is not None:
        gl.glMultMatrixd(m)


def _normalize(v):
    r = _f32(math.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])))
    if r == 0.0:
        return v
    return np.array([v[0] / r, v[1] / r, v[2] / r], dtype=np.float32)


def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1],
                     a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]], dtype=np.float32)


def look_at_matrix(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz):
    """The column-major 16 floats (float32 array) gluLookAt passes to glMultMatrixf, before
    its glTranslated(-eye)."""
    forward = np.array([float(centerx) - float(eyex), float(centery) - float(eyey),
                        float(centerz) - float(eyez)], dtype=np.float32)
    up = np.array([upx, upy, upz], dtype=np.float64).astype(np.float32)
    with np.errstate(all="ignore"):
        forward = _normalize(forward)
        side = _normalize(_cross(forward, up))
        up = _cross(side, forward)
    m = np.eye(4, dtype=np.float32)
    m[0, 0:3] = side[0], up[0], -forward[0]
    m[1, 0:3] = side[1], up[1], -forward[1]
    m[2, 0:3] = side[2], up[2], -forward[2]
    return m.reshape(16)


def gluLookAt(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz):
    """Multiply the current matrix by a viewing transform looking from eye to center."""
    m = look_at_matrix(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz)
    gl.glMultMatrixf([float(x) for x in m])
    gl.glTranslated(-float(eyex), -float(eyey), -float(eyez))


def _viewport4(viewport):
    v = np.asarray(viewport).reshape(-1)
    if v.size != 4:
        raise ValueError("viewport needs 4 integers, got %d values" % v.size)
    return [int(x) for x in v]


def gluPickMatrix(x, y, deltax, deltay, viewport):
    """Restrict drawing to a deltax x deltay pick region centred at window point (x, y)."""
    x, y, deltax, deltay = float(x), float(y), float(deltax), float(deltay)
    vp = _viewport4(viewport)
    if not (deltax > 0 and deltay > 0):
        return
    gl.glTranslatef(_f((vp[2] - 2 * (x - vp[0])) / deltax),
                    _f((vp[3] - 2 * (y - vp[1])) / deltay), 0.0)
    gl.glScalef(_f(vp[2] / deltax), _f(vp[3] / deltay), 1.0)


def _matrix16(m, name):
    a = np.asarray(m, dtype=np.float64).reshape(-1)
    if a.size != 16:
        raise ValueError("%s needs 16 values, got %d" % (name, a.size))
    return [float(v) for v in a]


def _mult_matrix_vec(m, v):
    """out[i] = sum_k v[k] * m[4k + i] (column-major matrix times column vector)."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i] for i in range(4)]


def _mult_matrices(a, b):
    """The column-major product b*a (libGLU's __gluMultMatricesd(a, b) in its own indexing)."""
    return [a[i * 4 + 0] * b[0 * 4 + j] + a[i * 4 + 1] * b[1 * 4 + j]
            + a[i * 4 + 2] * b[2 * 4 + j] + a[i * 4 + 3] * b[3 * 4 + j]
            for i in range(4) for j in range(4)]


def _invert(m):
    """Inverse of a 4x4 (flat, any consistent layout) by cofactors, or None if singular."""
    def det3(r0, r1, r2, c0, c1, c2):
        def e(r, c):
            return m[r * 4 + c]
        return (e(r0, c0) * (e(r1, c1) * e(r2, c2) - e(r1, c2) * e(r2, c1))
                - e(r0, c1) * (e(r1, c0) * e(r2, c2) - e(r1, c2) * e(r2, c0))
                + e(r0, c2) * (e(r1, c0) * e(r2, c1) - e(r1, c1) * e(r2, c0)))
    cof = [0.0] * 16
    for r in range(4):
        rows = [i for i in range(4) if i != r]
        for c in range(4):
            cols = [j for j in range(4) if j != c]
            sign = -1.0 if (r + c) % 2 else 1.0
            cof[c * 4 + r] = sign * det3(*rows, *cols)     # transposed: the adjugate
    det = m[0] * cof[0] + m[1] * cof[4] + m[2] * cof[8] + m[3] * cof[12]
    if det == 0 or not math.isfinite(det):
        return None
    inv_det = 1.0 / det
    return [v * inv_det for v in cof]


def _current(model, proj, view):
    if model is None:
        model = gl.glGetDoublev(T.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = gl.glGetDoublev(T.GL_PROJECTION_MATRIX)
    if view is None:
        view = gl.glGetIntegerv(T.GL_VIEWPORT)
    return _matrix16(model, "model matrix"), _matrix16(proj, "projection matrix"), _viewport4(view)


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Object coordinates -> window coordinates (winX, winY, winZ).

    Omitted matrices/viewport are read from the current GL state (as PyOpenGL does).
    Raises ValueError("Projection failed!") when the clip w is 0, as PyOpenGL does.
    """
    model, proj, view = _current(model, proj, view)
    v = _mult_matrix_vec(proj, _mult_matrix_vec(model, [float(objX), float(objY), float(objZ), 1.0]))
    if v[3] == 0.0:
        raise ValueError("Projection failed!")
    x, y, z = v[0] / v[3], v[1] / v[3], v[2] / v[3]
    x, y, z = x * 0.5 + 0.5, y * 0.5 + 0.5, z * 0.5 + 0.5
    return x * view[2] + view[0], y * view[3] + view[1], z


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Window coordinates -> object coordinates (objX, objY, objZ); inverse of gluProject."""
    model, proj, view = _current(model, proj, view)
    final = _invert(_mult_matrices(model, proj))
    if final is None:
        raise ValueError("Projection failed!")
    v = [(float(winX) - view[0]) / view[2] if view[2] else math.nan,
         (float(winY) - view[1]) / view[3] if view[3] else math.nan, float(winZ), 1.0]
    v = [v[0] * 2 - 1, v[1] * 2 - 1, v[2] * 2 - 1, 1.0]
    out = _mult_matrix_vec(final, v)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0, far=1.0):
    """Like gluUnProject with a clip-space w and depth range; returns (objX, objY, objZ, objW)."""
    model, proj, view = _current(model, proj, view)
    final = _invert(_mult_matrices(model, proj))
    if final is None:
        raise ValueError("Projection failed!")
    near, far = float(near), float(far)
    v = [(float(winX) - view[0]) / view[2] if view[2] else math.nan,
         (float(winY) - view[1]) / view[3] if view[3] else math.nan,
         (float(winZ) - near) / (far - near) if far != near else math.nan, float(clipW)]
    v = [v[0] * 2 - 1, v[1] * 2 - 1, v[2] * 2 - 1, v[3]]
    out = _mult_matrix_vec(final, v)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out[0], out[1], out[2], out[3]
