"""Quadrics: gluSphere, gluCylinder, gluDisk, gluPartialDisk and the quadric state.

The tessellation is libGLU's (Mesa GLU 9.0, libutil/quad.c): the same primitives (QUAD_STRIP
bands, TRIANGLE_FAN caps, LINE_STRIP rings and meridians, POINTS), the same vertex order and
winding for GLU_OUTSIDE/GLU_INSIDE, normals and texture coordinates issued at the same
vertices, and the same numbers: libGLU keeps its sine/cosine tables and most intermediate values
in single precision (angles rounded to float, sin/cos evaluated in double from those floats,
products of floats in float), at most CACHE_SIZE-1 = 239 slices (and stacks for the sphere).
Each function below computes whole tables and bands with NumPy in exactly that precision and
issues them through the immediate-mode calls (glBegin / glNormal3f / glTexCoord2f /
glVertex3f / glEnd) in one loop, so that a GL receives the same call stream as from libGLU.

Where libGLU reads an uninitialised table (normals with GLU_FLAT and the GLU_POINT or
GLU_SILHOUETTE draw styles, the south-pole normal of a smooth sphere with more stacks than
slices) this module uses the properly computed value instead.
"""
import math

import numpy as np

from softgl.GLU import _gltokens as T
from softgl.GLU._backend import gl
from softgl.GLU.constants import (GLU_ERROR, GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_INVALID_ENUM,
                                  GLU_INVALID_VALUE, GLU_LINE, GLU_NONE, GLU_OUT_OF_MEMORY,
                                  GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH)

CACHE_SIZE = 240            # libGLU's table size: at most 239 slices
MAX_VERTICES = 1 << 24      # refuse absurd stacks/loops counts instead of hanging
_PI = 3.14159265358979323846
f32 = np.float32


class GLUQuadric:
    """Quadric state (PyOpenGL's GLUQuadric): draw style, normals, orientation, texturing."""

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.textureCoords = False
        self.orientation = GLU_OUTSIDE
        self.drawStyle = GLU_FILL
        self.errorCallback = None
        self.deleted = False

    def error(self, code):
        if self.errorCallback is not None:
            self.errorCallback(code)


GLUquadric = GLUQuadric
GLUquadricObj = GLUQuadric


def gluNewQuadric():
    """A new quadric with libGLU's defaults (GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture)."""
    return GLUQuadric()


def gluDeleteQuadric(quad):
    """Release a quadric (nothing to free in Python; marks it deleted)."""
    _check(quad).deleted = True


def _check(quad):
    if not isinstance(quad, GLUQuadric):
        raise TypeError("expected a GLUQuadric from gluNewQuadric(), got %r" % (quad,))
    return quad


def gluQuadricCallback(quad, which=GLU_ERROR, function=None):
    """Set the GLU_ERROR callback (called with the GLU error code) of a quadric."""
    _check(quad)
    if which != GLU_ERROR:
        raise ValueError("Don't have a registered callback type for %r" % (which,))
    if function is not None and not callable(function):
        raise TypeError("Require a callable callback, got: %r" % (function,))
    quad.errorCallback = function
    return function


def gluQuadricNormals(quad, normals):
    """GLU_NONE, GLU_FLAT or GLU_SMOOTH normals."""
    _check(quad)
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.normals = int(normals)


def gluQuadricTexture(quad, textureCoords):
    """Generate texture coordinates (GL_TRUE) or not."""
    _check(quad).textureCoords = bool(textureCoords)


def gluQuadricOrientation(quad, orientation):
    """GLU_OUTSIDE (normals point outwards) or GLU_INSIDE."""
    _check(quad)
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricDrawStyle(quad, drawStyle):
    """GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT."""
    _check(quad)
    if drawStyle not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.drawStyle = int(drawStyle)


# ---------------------------------------------------------------------------------------------
# Precision helpers: C's float/double mix spelled out.

def _sin(x):
    x = float(x)
    return math.sin(x) if math.isfinite(x) else math.nan


def _cos(x):
    x = float(x)
    return math.cos(x) if math.isfinite(x) else math.nan


def _f(x):
    """Round a double to float, as C does when storing into a GLfloat."""
    return f32(x)


def _ratio(k, n):
    """C's `(float) k / n` for int arrays/scalars k and int n (float division)."""
    return np.asarray(k, dtype=np.float64).astype(f32) / f32(n)


def _plus_half(x):
    """C's `floatexpr + 0.5` passed to a float parameter: added in double, rounded to float."""
    return (np.asarray(x, dtype=f32).astype(np.float64) + 0.5).astype(f32)


class _Prim:
    """One glBegin/glEnd block: vertices, optional per-vertex normals (with a mask of where
    libGLU issues glNormal) and texture coordinates, and a normal issued before glBegin."""
    __slots__ = ("mode", "v", "n", "nmask", "t", "pre_normal")

    def __init__(self, mode, v, n=None, nmask=None, t=None, pre_normal=None):
        self.mode, self.v, self.n, self.nmask, self.t, self.pre_normal = mode, v, n, nmask, t, pre_normal


def emit(prims):
    """Issue primitives through the GL immediate-mode calls, in libGLU's call order."""
    glBegin, glEnd = gl.glBegin, gl.glEnd
    glVertex3f, glNormal3f, glTexCoord2f = gl.glVertex3f, gl.glNormal3f, gl.glTexCoord2f
    for p in prims:
        if p.pre_normal is not None:
            glNormal3f(*[float(c) for c in p.pre_normal])
        glBegin(p.mode)
        vs = np.asarray(p.v, dtype=f32).tolist()
        ns = np.asarray(p.n, dtype=f32).tolist() if p.n is not None else None
        ts = np.asarray(p.t, dtype=f32).tolist() if p.t is not None else None
        if ns is None and ts is None:
            for v in vs:
                glVertex3f(*v)
        else:
            mask = p.nmask.tolist() if (ns is not None and p.nmask is not None) else None
            for k, v in enumerate(vs):
                if ns is not None and (mask is None or mask[k]):
                    glNormal3f(*ns[k])
                if ts is not None:
                    glTexCoord2f(*ts[k])
                glVertex3f(*v)
        glEnd()


def _interleave(a, b):
    """Rows a0, b0, a1, b1, ... (a QUAD_STRIP from two rings)."""
    out = np.empty((a.shape[0] * 2,) + a.shape[1:], dtype=a.dtype)
    out[0::2] = a
    out[1::2] = b
    return out


def _stack3(x, y, z):
    n = max(np.size(x), np.size(y), np.size(z))
    out = np.empty((n, 3), dtype=f32)
    out[:, 0], out[:, 1], out[:, 2] = x, y, z
    return out


def _stack2(s, t):
    n = max(np.size(s), np.size(t))
    out = np.empty((n, 2), dtype=f32)
    out[:, 0], out[:, 1] = s, t
    return out


def _too_big(quad, count):
    if count > MAX_VERTICES:
        quad.error(GLU_OUT_OF_MEMORY)
        return True
    return False


def _int(x):
    return int(x)


# ---------------------------------------------------------------------------------------------
# Cylinder

def cylinder_primitives(quad, baseRadius, topRadius, height, slices, stacks):
    """The primitives gluCylinder issues (list of _Prim), or None after an error."""
    slices, stacks = _int(slices), _int(stacks)
    baseRadius, topRadius, height = float(baseRadius), float(topRadius), float(height)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or baseRadius < 0.0 or topRadius < 0.0 or height < 0.0:
        quad.error(GLU_INVALID_VALUE)
        return None
    if _too_big(quad, 2 * (stacks + 1) * (slices + 1)):
        return None
    deltaRadius = _f(baseRadius - topRadius)
    length = _f(math.sqrt(float(deltaRadius * deltaRadius) + height * height))
    if length == 0.0:
        quad.error(GLU_INVALID_VALUE)
        return None
    normals, style, outside = quad.normals, quad.drawStyle, quad.orientation == GLU_OUTSIDE
    zNormal = deltaRadius / length
    xyNormalRatio = float(_f(height / float(length)))
    sign = 1.0 if outside else -1.0

    angles = [float(_f(2 * _PI * i / slices)) for i in range(slices)]
    sinC = np.array([_sin(a) for a in angles] + [0.0], dtype=f32)
    cosC = np.array([_cos(a) for a in angles] + [0.0], dtype=f32)
    sin2 = np.array([sign * xyNormalRatio * _sin(a) for a in angles] + [0.0], dtype=f32)
    cos2 = np.array([sign * xyNormalRatio * _cos(a) for a in angles] + [0.0], dtype=f32)
    angles3 = [float(_f(2 * _PI * (i - 0.5) / slices)) for i in range(slices)]
    sin3 = np.array([sign * xyNormalRatio * _sin(a) for a in angles3] + [0.0], dtype=f32)
    cos3 = np.array([sign * xyNormalRatio * _cos(a) for a in angles3] + [0.0], dtype=f32)
    for c in (sinC, cosC, sin2, cos2, sin3, cos3):
        c[slices] = c[0]

    i = np.arange(slices + 1)
    tex_s = f32(1) - _ratio(i, slices)                       # 1 - (float) i / slices
    tex = quad.textureCoords

    def ring(j):
        z = _f(j * height / stacks)
        r = _f(baseRadius - float(deltaRadius * _ratio(j, stacks)))
        return _stack3(r * sinC, r * cosC, z), _ratio(j, stacks)

    if normals == GLU_FLAT:
        ring_normals = _stack3(sin3, cos3, zNormal)
    elif normals == GLU_SMOOTH:
        ring_normals = _stack3(sin2, cos2, zNormal)
    else:
        ring_normals = None

    prims = []
    if style == GLU_FILL:
        for j in range(stacks):
            (low, tlow), (high, thigh) = ring(j), ring(j + 1)
            first, second = (low, high) if outside else (high, low)
            tfirst, tsecond = (tlow, thigh) if outside else (thigh, tlow)
            v = _interleave(first, second)
            t = _interleave(_stack2(tex_s, tfirst), _stack2(tex_s, tsecond)) if tex else None
            n = nmask = None
            if ring_normals is not None:
                n = np.repeat(ring_normals, 2, axis=0)
                nmask = np.tile([True, False], slices + 1)
            prims.append(_Prim(T.GL_QUAD_STRIP, v, n, nmask, t))
    elif style == GLU_POINT:
        verts, texs, norms = [], [], []
        for k in range(slices):
            for j in range(stacks + 1):
                z = _f(j * height / stacks)
                r = _f(baseRadius - float(deltaRadius * _ratio(j, stacks)))
                verts.append((r * sinC[k], r * cosC[k], z))
                texs.append((tex_s[k], _ratio(j, stacks)))
        v = np.array(verts, dtype=f32)
        t = np.array(texs, dtype=f32) if tex else None
        n = nmask = None
        if normals != GLU_NONE:
            n = np.repeat(_stack3(sin2[:slices], cos2[:slices], zNormal), stacks + 1, axis=0)
            nmask = np.tile([True] + [False] * stacks, slices)
        prims.append(_Prim(T.GL_POINTS, v, n, nmask, t))
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        rings += [0, stacks]
        for j in rings:
            v, tj = ring(j)
            t = _stack2(tex_s, tj) if tex else None
            prims.append(_Prim(T.GL_LINE_STRIP, v, ring_normals, None, t))
        js = np.arange(stacks + 1)
        zs = (js * height / stacks).astype(f32)
        rs = (baseRadius - (deltaRadius * _ratio(js, stacks)).astype(np.float64)).astype(f32)
        for k in range(slices):
            v = _stack3(rs * sinC[k], rs * cosC[k], zs)
            t = _stack2(tex_s[k], _ratio(js, stacks)) if tex else None
            pre = (sin2[k], cos2[k], 0.0) if normals != GLU_NONE else None
            prims.append(_Prim(T.GL_LINE_STRIP, v, None, None, t, pre_normal=pre))
    return prims


def gluCylinder(quad, baseRadius, topRadius, height, slices, stacks):
    """A cylinder (or cone) along +z from z=0 (baseRadius) to z=height (topRadius)."""
    prims = cylinder_primitives(_check(quad), baseRadius, topRadius, height, slices, stacks)
    if prims:
        emit(prims)


# ---------------------------------------------------------------------------------------------
# Disks

def partial_disk_primitives(quad, innerRadius, outerRadius, slices, loops, startAngle, sweepAngle):
    """The primitives gluPartialDisk issues (list of _Prim), or None after an error."""
    slices, loops = _int(slices), _int(loops)
    innerRadius, outerRadius = float(innerRadius), float(outerRadius)
    startAngle, sweepAngle = float(startAngle), float(sweepAngle)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if (slices < 2 or loops < 1 or outerRadius <= 0.0 or innerRadius < 0.0
            or innerRadius > outerRadius):
        quad.error(GLU_INVALID_VALUE)
        return None
    if _too_big(quad, 2 * (loops + 1) * (slices + 2)):
        return None
    # libGLU's clamping, including its mapping of sweeps below -360 to +360
    if sweepAngle < -360.0:
        sweepAngle = 360.0
    if sweepAngle > 360.0:
        sweepAngle = 360.0
    if sweepAngle < 0:
        startAngle += sweepAngle
        sweepAngle = -sweepAngle
    slices2 = slices if sweepAngle == 360.0 else slices + 1
    deltaRadius = _f(outerRadius - innerRadius)
    angleOffset = float(_f(startAngle / 180.0 * _PI))
    angles = [float(_f(angleOffset + ((_PI * sweepAngle) / 180.0) * i / slices))
              for i in range(slices + 1)]
    sinC = np.array([_sin(a) for a in angles], dtype=f32)
    cosC = np.array([_cos(a) for a in angles], dtype=f32)
    if sweepAngle == 360.0:
        sinC[slices], cosC[slices] = sinC[0], cosC[0]

    outside, tex, style = quad.orientation == GLU_OUTSIDE, quad.textureCoords, quad.drawStyle
    pre = None
    if quad.normals in (GLU_FLAT, GLU_SMOOTH):
        pre = (0.0, 0.0, 1.0) if outside else (0.0, 0.0, -1.0)

    def radius(j):                      # outerRadius - deltaRadius * ((float) j / loops)
        return (outerRadius - (deltaRadius * _ratio(j, loops)).astype(np.float64)).astype(f32)

    def texr(r):                        # radius / outerRadius / 2, stored in a float
        return (np.asarray(r, dtype=f32).astype(np.float64) / outerRadius / 2).astype(f32)

    def ring(r, idx=slice(None)):
        r = f32(r)
        v = _stack3(r * sinC[idx], r * cosC[idx], 0.0)
        tr = texr(r)
        t = _stack2(_plus_half(tr * sinC[idx]), _plus_half(tr * cosC[idx])) if tex else None
        return v, t

    prims = []
    if style == GLU_FILL:
        if innerRadius == 0.0:
            finish = loops - 1
            rlow = radius(loops - 1)
            order = slice(None, None, -1) if outside else slice(None)
            v, t = ring(rlow, order)
            v = np.vstack([np.zeros((1, 3), f32), v])
            if tex:
                t = np.vstack([np.array([[0.5, 0.5]], f32), t])
            prims.append(_Prim(T.GL_TRIANGLE_FAN, v, None, None, t))
        else:
            finish = loops
        for j in range(finish):
            low, high = ring(radius(j)), ring(radius(j + 1))
            first, second = (low, high) if outside else (high, low)
            v = _interleave(first[0], second[0])
            t = _interleave(first[1], second[1]) if tex else None
            prims.append(_Prim(T.GL_QUAD_STRIP, v, None, None, t))
    elif style == GLU_POINT:
        js = np.arange(loops + 1)
        rs = radius(js)
        trs = texr(rs)
        vs, ts = [], []
        for i in range(slices2):
            vs.append(_stack3(rs * sinC[i], rs * cosC[i], 0.0))
            ts.append(_stack2(_plus_half(trs * sinC[i]), _plus_half(trs * cosC[i])))
        prims.append(_Prim(T.GL_POINTS, np.vstack(vs), None, None, np.vstack(ts) if tex else None))
    elif style == GLU_LINE:
        if innerRadius == outerRadius:
            v = _stack3((innerRadius * sinC.astype(np.float64)).astype(f32),
                        (innerRadius * cosC.astype(np.float64)).astype(f32), 0.0)
            t = _stack2(_plus_half(sinC / f32(2)), _plus_half(cosC / f32(2))) if tex else None
            prims.append(_Prim(T.GL_LINE_STRIP, v, None, None, t))
        else:
            for j in range(loops + 1):
                v, t = ring(radius(j))
                prims.append(_Prim(T.GL_LINE_STRIP, v, None, None, t))
            js = np.arange(loops + 1)
            rs = radius(js)
            trs = texr(rs)
            for i in range(slices2):
                v = _stack3(rs * sinC[i], rs * cosC[i], 0.0)
                t = _stack2(_plus_half(trs * sinC[i]), _plus_half(trs * cosC[i])) if tex else None
                prims.append(_Prim(T.GL_LINE_STRIP, v, None, None, t))
    elif style == GLU_SILHOUETTE:
        if sweepAngle < 360.0:
            js = np.arange(loops + 1)
            rs = radius(js)
            trs = texr(rs)
            for i in (0, slices):
                v = _stack3(rs * sinC[i], rs * cosC[i], 0.0)
                t = _stack2(_plus_half(trs * sinC[i]), _plus_half(trs * cosC[i])) if tex else None
                prims.append(_Prim(T.GL_LINE_STRIP, v, None, None, t))
        for j in (0, loops):
            v, t = ring(radius(j))
            prims.append(_Prim(T.GL_LINE_STRIP, v, None, None, t))
            if innerRadius == outerRadius:
                break
    if prims and pre is not None:
        prims[0].pre_normal = pre
    return prims


def gluPartialDisk(quad, innerRadius, outerRadius, slices, loops, startAngle, sweepAngle):
    """A disk sector in the z=0 plane; angles in degrees, clockwise from +y."""
    prims = partial_disk_primitives(_check(quad), innerRadius, outerRadius, slices, loops,
                                    startAngle, sweepAngle)
    if prims:
        emit(prims)


def gluDisk(quad, innerRadius, outerRadius, slices, loops):
    """A disk (annulus when innerRadius > 0) in the z=0 plane."""
    gluPartialDisk(quad, innerRadius, outerRadius, slices, loops, 0.0, 360.0)


# ---------------------------------------------------------------------------------------------
# Sphere

def sphere_primitives(quad, radius, slices, stacks):
    """The primitives gluSphere issues (list of _Prim), or None after an error."""
    slices, stacks, radius = _int(slices), _int(stacks), float(radius)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if stacks >= CACHE_SIZE:
        stacks = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        quad.error(GLU_INVALID_VALUE)
        return None
    normals, style, tex = quad.normals, quad.drawStyle, quad.textureCoords
    outside = quad.orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0

    a1 = [float(_f(2 * _PI * i / slices)) for i in range(slices)]
    sin1a = np.array([_sin(a) for a in a1] + [0.0], dtype=f32)
    cos1a = np.array([_cos(a) for a in a1] + [0.0], dtype=f32)
    b1 = [float(_f(_PI * j / stacks)) for j in range(stacks + 1)]
    sin2b = np.array([sign * _sin(a) for a in b1], dtype=f32)
    cos2b = np.array([sign * _cos(a) for a in b1], dtype=f32)
    sin1b = np.array([radius * _sin(a) for a in b1], dtype=f32)
    cos1b = np.array([radius * _cos(a) for a in b1], dtype=f32)
    sin1b[0] = 0.0                  # make sure it comes to a point
    sin1b[stacks] = 0.0
    a3 = [float(_f(2 * _PI * (i - 0.5) / slices)) for i in range(slices)]
    sin3a = np.array([_sin(a) for a in a3] + [0.0], dtype=f32)
    cos3a = np.array([_cos(a) for a in a3] + [0.0], dtype=f32)
    b3 = [float(_f(_PI * (j - 0.5) / stacks)) for j in range(stacks + 1)]
    sin3b = np.array([sign * _sin(a) for a in b3], dtype=f32)
    cos3b = np.array([sign * _cos(a) for a in b3], dtype=f32)
    for c in (sin1a, cos1a, sin3a, cos3a):
        c[slices] = c[0]
    sin2a, cos2a = sin1a, cos1a

    i_all = np.arange(slices + 1)
    tex_s = f32(1) - _ratio(i_all, slices)

    def tex_t(j):                                   # 1 - (float) j / stacks
        return f32(1) - _ratio(j, stacks)

    prims = []
    if style == GLU_FILL:
        if not tex:
            start, finish = 1, stacks - 1
            # north cap (+z), then south cap, as triangle fans around the poles
            for north in (True, False):
                if north:
                    s2, zc, apex = sin1b[1], cos1b[1], radius
                    if normals == GLU_FLAT:
                        s3, c3 = sin3b[1], cos3b[1]
                    else:
                        s3, c3 = sin2b[1], cos2b[1]
                    pole = 0
                    reverse = outside
                else:
                    s2, zc, apex = sin1b[stacks - 1], cos1b[stacks - 1], -radius
                    if normals == GLU_FLAT:
                        s3, c3 = sin3b[stacks], cos3b[stacks]
                    else:
                        s3, c3 = sin2b[stacks - 1], cos2b[stacks - 1]
                    pole = stacks
                    reverse = not outside
                pre = None
                if normals == GLU_SMOOTH:
                    # libGLU indexes the slice table with the stack index here
                    sa = sin2a[pole] if pole <= slices else f32(0)
                    ca = cos2a[pole] if pole <= slices else f32(0)
                    pre = (sa * sin2b[pole], ca * sin2b[pole], cos2b[pole])
                idx = i_all[::-1] if reverse else i_all
                ring = _stack3(s2 * sin1a[idx], s2 * cos1a[idx], zc)
                v = np.vstack([np.array([[0.0, 0.0, apex]], dtype=f32), ring])
                n = nmask = None
                if normals == GLU_SMOOTH:
                    n = np.vstack([np.zeros((1, 3), f32),
                                   _stack3(sin2a[idx] * s3, cos2a[idx] * s3, c3)])
                    nmask = np.array([False] + [True] * (slices + 1))
                elif normals == GLU_FLAT:
                    if reverse:     # i runs slices..0; no normal at i == slices, face i+1 after
                        k = np.minimum(idx + 1, slices)
                        nmask = np.array([False] + [bool(ii != slices) for ii in idx])
                    else:
                        k = idx
                        nmask = np.array([False] + [True] * (slices + 1))
                    n = np.vstack([np.zeros((1, 3), f32),
                                   _stack3(sin3a[k] * s3, cos3a[k] * s3, c3)])
                prims.append(_Prim(T.GL_TRIANGLE_FAN, v, n, nmask, None, pre_normal=pre))
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            zlow, zhigh = cos1b[j], cos1b[j + 1]
            s1, s2 = sin1b[j], sin1b[j + 1]
            low = _stack3(s1 * sin1a, s1 * cos1a, zlow)
            high = _stack3(s2 * sin1a, s2 * cos1a, zhigh)
            tlow = _stack2(tex_s, tex_t(j))
            thigh = _stack2(tex_s, tex_t(j + 1))
            if outside:
                v, t = _interleave(high, low), _interleave(thigh, tlow)
            else:
                v, t = _interleave(low, high), _interleave(tlow, thigh)
            n = nmask = None
            if normals == GLU_SMOOTH:
                if outside:
                    s3, c3, s4, c4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
                else:
                    s3, c3, s4, c4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
                n = _interleave(_stack3(sin2a * s3, cos2a * s3, c3),
                                _stack3(sin2a * s4, cos2a * s4, c4))
            elif normals == GLU_FLAT:
                s4, c4 = sin3b[j + 1], cos3b[j + 1]
                second = _stack3(sin3a * s4, cos3a * s4, c4)
                n = _interleave(second, second)
                nmask = np.tile([False, True], slices + 1)
            prims.append(_Prim(T.GL_QUAD_STRIP, v, n, nmask, t if tex else None))
    elif style == GLU_POINT:
        vs, ns, ts = [], [], []
        ii = np.arange(slices)
        for j in range(stacks + 1):
            s1, c1 = sin1b[j], cos1b[j]
            vs.append(_stack3(s1 * sin1a[:slices], s1 * cos1a[:slices], c1))
            ns.append(_stack3(sin2a[:slices] * sin2b[j], cos2a[:slices] * sin2b[j], cos2b[j]))
            ts.append(_stack2(tex_s[ii], tex_t(j)))
        prims.append(_Prim(T.GL_POINTS, np.vstack(vs),
                           np.vstack(ns) if normals != GLU_NONE else None, None,
                           np.vstack(ts) if tex else None))
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            s1, c1, s2, c2 = sin1b[j], cos1b[j], sin2b[j], cos2b[j]
            v = _stack3(s1 * sin1a, s1 * cos1a, c1)
            if normals == GLU_FLAT:
                n = _stack3(sin3a * s2, cos3a * s2, c2)
            elif normals == GLU_SMOOTH:
                n = _stack3(sin2a * s2, cos2a * s2, c2)
            else:
                n = None
            t = _stack2(tex_s, tex_t(j)) if tex else None
            prims.append(_Prim(T.GL_LINE_STRIP, v, n, None, t))
        js = np.arange(stacks + 1)
        for i in range(slices):
            s1, c1, s2, c2 = sin1a[i], cos1a[i], sin2a[i], cos2a[i]
            v = _stack3(s1 * sin1b, c1 * sin1b, cos1b)
            if normals == GLU_FLAT:
                n = _stack3(s2 * sin3b, c2 * sin3b, cos3b)
            elif normals == GLU_SMOOTH:
                n = _stack3(s2 * sin2b, c2 * sin2b, cos2b)
            else:
                n = None
            t = _stack2(tex_s[i], tex_t(js)) if tex else None
            prims.append(_Prim(T.GL_LINE_STRIP, v, n, None, t))
    return prims


def gluSphere(quad, radius, slices, stacks):
    """A sphere around the origin: `slices` around z, `stacks` from +z to -z."""
    prims = sphere_primitives(_check(quad), radius, slices, stacks)
    if prims:
        emit(prims)
