"""Rasterization state (§3.3-§3.5): points, lines, polygons, shading, polygon offset and
stipple."""
import numpy as np

from softgl.engine import context as _cx
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_VALUE, command, fail, touch,
                                values)

__all__ = ["glPointSize", "glLineWidth", "glLineStipple", "glPolygonMode", "glCullFace",
           "glFrontFace", "glShadeModel", "glPolygonOffset", "glPolygonStipple",
           "glGetPolygonStipple", "glPointParameterf", "glPointParameteri",
           "glPointParameterfv", "glPointParameteriv", "glPointParameterfARB",
           "glPointParameterfvARB"]


@command()
def glPointSize(size):
    ctx = _cx.get()
    size = float(size)
    if not size > 0.0:
        fail(GL_INVALID_VALUE, glPointSize, (size,))
        return
    ctx.state.point_size = size
    touch(ctx)


@command()
def glLineWidth(width):
    ctx = _cx.get()
    width = float(width)
    if not width > 0.0:
        fail(GL_INVALID_VALUE, glLineWidth, (width,))
        return
    ctx.state.line_width = width
    touch(ctx)


@command()
def glLineStipple(factor, pattern):
    ctx = _cx.get()
    ctx.state.line_stipple_repeat = max(1, min(256, int(factor)))
    ctx.state.line_stipple_pattern = int(pattern) & 0xFFFF
    touch(ctx)


@command()
def glPolygonMode(face, mode):
    ctx = _cx.get()
    face, mode = int(face), int(mode)
    if face not in (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK) or \
            mode not in (C.GL_POINT, C.GL_LINE, C.GL_FILL):
        fail(GL_INVALID_ENUM, glPolygonMode, (face, mode))
        return
    pm = list(ctx.state.polygon_mode)
    if face in (C.GL_FRONT, C.GL_FRONT_AND_BACK):
        pm[0] = mode
    if face in (C.GL_BACK, C.GL_FRONT_AND_BACK):
        pm[1] = mode
    ctx.state.polygon_mode = pm
    touch(ctx)


@command()
def glCullFace(mode):
    ctx = _cx.get()
    if int(mode) not in (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK):
        fail(GL_INVALID_ENUM, glCullFace, (mode,))
        return
    ctx.state.cull_face_mode = int(mode)
    touch(ctx)


@command()
def glFrontFace(mode):
    ctx = _cx.get()
    if int(mode) not in (C.GL_CW, C.GL_CCW):
        fail(GL_INVALID_ENUM, glFrontFace, (mode,))
        return
    ctx.state.front_face = int(mode)
    touch(ctx)


@command()
def glShadeModel(mode):
    ctx = _cx.get()
    if int(mode) not in (C.GL_FLAT, C.GL_SMOOTH):
        fail(GL_INVALID_ENUM, glShadeModel, (mode,))
        return
    ctx.state.shade_model = int(mode)
    touch(ctx)


@command()
def glPolygonOffset(factor, units):
    ctx = _cx.get()
    ctx.state.polygon_offset_factor = float(factor)
    ctx.state.polygon_offset_units = float(units)
    touch(ctx)


@command()
def glPolygonStipple(mask):
    """The 32x32 stipple pattern, unpacked with the current glPixelStore unpack modes."""
    ctx = _cx.get()
    from softgl.engine import pixels
    bits = pixels.unpack_bitmap(ctx.state.unpack, 32, 32, mask)
    ctx.state.polygon_stipple = np.packbits(bits, axis=1).reshape(-1).tobytes()
    touch(ctx)


@command(compiled=False)
def glGetPolygonStipple():
    """The pattern as 128 bytes (rows bottom to top, most significant bit first)."""
    return _cx.get().state.polygon_stipple


_POINT_PARAMS = (C.GL_POINT_SIZE_MIN, C.GL_POINT_SIZE_MAX, C.GL_POINT_FADE_THRESHOLD_SIZE,
                 C.GL_POINT_DISTANCE_ATTENUATION, C.GL_POINT_SPRITE_COORD_ORIGIN)


@command()
def glPointParameterfv(pname, params):
    ctx = _cx.get()
    pname = int(pname)
    st = ctx.state
    v = values(params)
    if pname == C.GL_POINT_DISTANCE_ATTENUATION:
        st.point_distance_attenuation = [float(x) for x in v[:3]]
    elif pname in (C.GL_POINT_SIZE_MIN, C.GL_POINT_SIZE_MAX, C.GL_POINT_FADE_THRESHOLD_SIZE):
        if v[0] < 0:
            fail(GL_INVALID_VALUE, glPointParameterfv, (pname, params))
            return
        attr = {C.GL_POINT_SIZE_MIN: "point_size_min", C.GL_POINT_SIZE_MAX: "point_size_max",
                C.GL_POINT_FADE_THRESHOLD_SIZE: "point_fade_threshold"}[pname]
        setattr(st, attr, float(v[0]))
    elif pname == C.GL_POINT_SPRITE_COORD_ORIGIN:
        if int(v[0]) not in (C.GL_LOWER_LEFT, C.GL_UPPER_LEFT):
            fail(GL_INVALID_VALUE, glPointParameterfv, (pname, params))
            return
        st.point_sprite_origin = int(v[0])
    else:
        fail(GL_INVALID_ENUM, glPointParameterfv, (pname, params))
        return
    touch(ctx)


def glPointParameterf(pname, param):
    if int(pname) == C.GL_POINT_DISTANCE_ATTENUATION:
        _cx.fail(_cx.get(), GL_INVALID_ENUM, glPointParameterf, (pname, param))
        return
    glPointParameterfv(pname, [param])


glPointParameteri = glPointParameterf
glPointParameteriv = glPointParameterfv
glPointParameterfARB = glPointParameterf
glPointParameterfvARB = glPointParameterfv
