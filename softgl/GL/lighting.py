"""Lighting state (§2.14.2-§2.14.3): glLight, glLightModel, glMaterial, glColorMaterial and
their queries.  Light positions and spot directions are stored in eye coordinates, as
transformed by the modelview matrix at the time of the call."""
import numpy as np

from softgl.constant import IntConstant
from softgl.engine import context as _cx
from softgl.engine import display_list as _dl
from softgl.engine import immediate as _im
from softgl.engine import lighting as _lighting
from softgl.engine import state as S
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_VALUE, command, fail, norm_int,
                                touch, values)

__all__ = ["glLightf", "glLighti", "glLightfv", "glLightiv", "glLightModelf", "glLightModeli",
           "glLightModelfv", "glLightModeliv", "glMaterialf", "glMateriali", "glMaterialfv",
           "glMaterialiv", "glColorMaterial", "glGetLightfv", "glGetLightiv",
           "glGetMaterialfv", "glGetMaterialiv", "glLight", "glMaterial", "glLightModel",
           "SOFTGL_PHONG_SHADING"]

# softgl extension: glEnable(SOFTGL_PHONG_SHADING) lights every fragment (engine/phong.py)
SOFTGL_PHONG_SHADING = IntConstant("SOFTGL_PHONG_SHADING", S.SOFTGL_PHONG_SHADING)

_LIGHT_VECTORS = {C.GL_AMBIENT: "ambient", C.GL_DIFFUSE: "diffuse", C.GL_SPECULAR: "specular",
                  C.GL_POSITION: "position", C.GL_SPOT_DIRECTION: "spot_direction"}
_LIGHT_SCALARS = {C.GL_SPOT_EXPONENT: "spot_exponent", C.GL_SPOT_CUTOFF: "spot_cutoff",
                  C.GL_CONSTANT_ATTENUATION: "constant_attenuation",
                  C.GL_LINEAR_ATTENUATION: "linear_attenuation",
                  C.GL_QUADRATIC_ATTENUATION: "quadratic_attenuation"}
_COLOR_PARAMS = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_EMISSION)


def _light_index(light):
    i = int(light) - C.GL_LIGHT0
    return i if 0 <= i < S.MAX_LIGHTS else None


def _set_light(op, light, pname, v, integer):
    ctx = _cx.get()
    i = _light_index(light)
    pname = int(pname)
    if i is None or (pname not in _LIGHT_VECTORS and pname not in _LIGHT_SCALARS):
        fail(GL_INVALID_ENUM, op, (light, pname))
        return
    L = ctx.state.lights[i]
    if pname in _LIGHT_SCALARS:
        x = float(v[0])
        if pname == C.GL_SPOT_EXPONENT and not 0.0 <= x <= 128.0:
            fail(GL_INVALID_VALUE, op, (light, pname, x))
            return
        if pname == C.GL_SPOT_CUTOFF and not (0.0 <= x <= 90.0 or x == 180.0):
            fail(GL_INVALID_VALUE, op, (light, pname, x))
            return
        if pname in (C.GL_CONSTANT_ATTENUATION, C.GL_LINEAR_ATTENUATION,
                     C.GL_QUADRATIC_ATTENUATION) and x < 0.0:
            fail(GL_INVALID_VALUE, op, (light, pname, x))
            return
        setattr(L, _LIGHT_SCALARS[pname], x)
    elif pname in _COLOR_PARAMS:
        setattr(L, _LIGHT_VECTORS[pname], [norm_int(c) if integer else float(c) for c in v[:4]])
    elif pname == C.GL_POSITION:
        p = np.asarray([float(c) for c in v[:4]])
        L.position = [float(c) for c in ctx.modelview.top @ p]
    else:
        d = np.asarray([float(c) for c in v[:3]])
        L.spot_direction = [float(c) for c in ctx.modelview.top[:3, :3] @ d]
    touch(ctx)


@command()
def glLightf(light, pname, param):
    if int(pname) in _LIGHT_VECTORS:
        fail(GL_INVALID_ENUM, glLightf, (light, pname, param))
        return
    _set_light(glLightf, light, pname, [param], False)


@command()
def glLighti(light, pname, param):
    if int(pname) in _LIGHT_VECTORS:
        fail(GL_INVALID_ENUM, glLighti, (light, pname, param))
        return
    _set_light(glLighti, light, pname, [param], False)


@command()
def glLightfv(light, pname, params):
    _set_light(glLightfv, light, pname, values(params), False)


@command()
def glLightiv(light, pname, params):
    _set_light(glLightiv, light, pname, values(params), True)


def glLight(light, pname, params):
    """PyOpenGL's untyped glLight."""
    if hasattr(params, "__len__"):
        glLightfv(light, pname, params)
    else:
        glLightf(light, pname, params)


def _set_light_model(op, pname, v, integer):
    ctx = _cx.get()
    st = ctx.state
    pname = int(pname)
    if pname == C.GL_LIGHT_MODEL_AMBIENT:
        if len(v) < 4:
            fail(GL_INVALID_ENUM, op, (pname,))
            return
        st.light_model_ambient = [norm_int(c) if integer else float(c) for c in v[:4]]
    elif pname == C.GL_LIGHT_MODEL_LOCAL_VIEWER:
        st.light_model_local_viewer = bool(v[0])
    elif pname == C.GL_LIGHT_MODEL_TWO_SIDE:
        st.light_model_two_side = bool(v[0])
    elif pname == C.GL_LIGHT_MODEL_COLOR_CONTROL:
        if int(v[0]) not in (C.GL_SINGLE_COLOR, C.GL_SEPARATE_SPECULAR_COLOR):
            fail(GL_INVALID_ENUM, op, (pname, v[0]))
            return
        st.light_model_color_control = int(v[0])
    else:
        fail(GL_INVALID_ENUM, op, (pname,))
        return
    touch(ctx)


@command()
def glLightModelf(pname, param):
    if int(pname) == C.GL_LIGHT_MODEL_AMBIENT:
        fail(GL_INVALID_ENUM, glLightModelf, (pname, param))
        return
    _set_light_model(glLightModelf, pname, [param], False)


@command()
def glLightModeli(pname, param):
    if int(pname) == C.GL_LIGHT_MODEL_AMBIENT:
        fail(GL_INVALID_ENUM, glLightModeli, (pname, param))
        return
    _set_light_model(glLightModeli, pname, [param], False)


@command()
def glLightModelfv(pname, params):
    _set_light_model(glLightModelfv, pname, list(values(params)), False)


@command()
def glLightModeliv(pname, params):
    _set_light_model(glLightModeliv, pname, list(values(params)), True)


def glLightModel(pname, params):
    if hasattr(params, "__len__"):
        glLightModelfv(pname, params)
    else:
        glLightModelf(pname, params)


_MATERIAL_PARAMS = {C.GL_AMBIENT: "ambient", C.GL_DIFFUSE: "diffuse",
                    C.GL_SPECULAR: "specular", C.GL_EMISSION: "emission",
                    C.GL_SHININESS: "shininess", C.GL_AMBIENT_AND_DIFFUSE: None,
                    C.GL_COLOR_INDEXES: "color_indexes"}
_FACES = {C.GL_FRONT: (0,), C.GL_BACK: (1,), C.GL_FRONT_AND_BACK: (0, 1)}


def apply_material(state, face, pname, v):
    """Set material parameter pname of the faces (validated values)."""
    _lighting.apply_material(state, face, pname, v)


def _set_material(op, args, face, pname, v, integer):
    # Outside glBegin/glEnd a display list records the call itself; inside, the
    # primitive carries the change (immediate.material_in_begin), so that the change
    # applies from the next vertex on, also when the list is executed.
    if not _im.in_begin:
        rec = _dl.recording()
        if rec is not None:
            rec.record_call(op, args)
            if not rec.execute:
                return
    face, pname = int(face), int(pname)
    if face not in _FACES or pname not in _MATERIAL_PARAMS:
        fail(GL_INVALID_ENUM, op, (face, pname))
        return
    if pname == C.GL_SHININESS:
        vals = [float(v[0])]
        if not 0.0 <= vals[0] <= 128.0:
            fail(GL_INVALID_VALUE, op, (face, pname, vals[0]))
            return
    elif pname == C.GL_COLOR_INDEXES:
        vals = [float(c) for c in v[:3]]
    else:
        vals = [norm_int(c) if integer else float(c) for c in v[:4]]
    if _im.in_begin:
        # allowed inside glBegin/glEnd (§2.14.2): lights the following vertices, and is
        # the current material after the primitive (immediate.update_current)
        _im.material_in_begin(face, pname, vals)
        return
    ctx = _cx.get()
    apply_material(ctx.state, face, pname, vals)
    touch(ctx)


@command(compiled=False, in_begin=True)
def glMaterialf(face, pname, param):
    if int(pname) != C.GL_SHININESS:
        fail(GL_INVALID_ENUM, glMaterialf, (face, pname, param))
        return
    _set_material(glMaterialf, (face, pname, param), face, pname, [param], False)


@command(compiled=False, in_begin=True)
def glMateriali(face, pname, param):
    if int(pname) != C.GL_SHININESS:
        fail(GL_INVALID_ENUM, glMateriali, (face, pname, param))
        return
    _set_material(glMateriali, (face, pname, param), face, pname, [param], False)


@command(compiled=False, in_begin=True)
def glMaterialfv(face, pname, params):
    _set_material(glMaterialfv, (face, pname, params), face, pname, values(params), False)


@command(compiled=False, in_begin=True)
def glMaterialiv(face, pname, params):
    _set_material(glMaterialiv, (face, pname, params), face, pname, values(params), True)


def glMaterial(face, pname, params):
    if hasattr(params, "__len__"):
        glMaterialfv(face, pname, params)
    else:
        glMaterialf(face, pname, params)


@command()
def glColorMaterial(face, mode):
    ctx = _cx.get()
    face, mode = int(face), int(mode)
    if face not in _FACES or mode not in (C.GL_EMISSION, C.GL_AMBIENT, C.GL_DIFFUSE,
                                          C.GL_SPECULAR, C.GL_AMBIENT_AND_DIFFUSE):
        fail(GL_INVALID_ENUM, glColorMaterial, (face, mode))
        return
    st = ctx.state
    # while enabled, the tracked parameters follow the current colour: the old ones keep
    # it, the new ones take it at once (§2.14.3)
    _lighting.track_color_material(st, st.current_color)
    st.color_material_face = face
    st.color_material_parameter = mode
    _lighting.track_color_material(st, st.current_color)
    touch(ctx)


def _get_light(op, light, pname, dtype):
    ctx = _cx.get()
    i = _light_index(light)
    pname = int(pname)
    if i is None or (pname not in _LIGHT_VECTORS and pname not in _LIGHT_SCALARS):
        fail(GL_INVALID_ENUM, op, (light, pname))
        return None
    L = ctx.state.lights[i]
    if pname in _LIGHT_SCALARS:
        return np.asarray(getattr(L, _LIGHT_SCALARS[pname]), np.float64).astype(dtype)[()]
    v = np.asarray(getattr(L, _LIGHT_VECTORS[pname]), np.float64)
    if dtype == np.int32 and pname in _COLOR_PARAMS:
        return np.array([int(c * 2147483647.0) for c in v], np.int32)
    return np.round(v).astype(dtype) if dtype == np.int32 else v.astype(dtype)


@command(compiled=False)
def glGetLightfv(light, pname):
    return _get_light(glGetLightfv, light, pname, np.float32)


@command(compiled=False)
def glGetLightiv(light, pname):
    return _get_light(glGetLightiv, light, pname, np.int32)


def _get_material(op, face, pname, dtype):
    ctx = _cx.get()
    face, pname = int(face), int(pname)
    if face not in (C.GL_FRONT, C.GL_BACK) or pname not in _MATERIAL_PARAMS or \
            pname == C.GL_AMBIENT_AND_DIFFUSE:
        fail(GL_INVALID_ENUM, op, (face, pname))
        return None
    st = ctx.state
    m = st.materials[0 if face == C.GL_FRONT else 1]
    v = np.asarray(getattr(m, _MATERIAL_PARAMS[pname]), np.float64)
    if _tracks_color(st, face, pname):
        v = np.asarray(st.current_color, np.float64)
    if dtype == np.int32 and pname in _COLOR_PARAMS:
        return np.array([int(c * 2147483647.0) for c in v], np.int32)
    out = np.round(v).astype(dtype) if dtype == np.int32 else v.astype(dtype)
    return out[()] if out.ndim == 0 else out


def _tracks_color(state, face, pname):
    """Whether GL_COLOR_MATERIAL makes parameter pname of face follow the current colour."""
    if not state.enabled[C.GL_COLOR_MATERIAL] or pname == C.GL_SHININESS or \
            pname == C.GL_COLOR_INDEXES:
        return False
    faces = _FACES[state.color_material_face]
    tracked = state.color_material_parameter
    params = (C.GL_AMBIENT, C.GL_DIFFUSE) if tracked == C.GL_AMBIENT_AND_DIFFUSE else (tracked,)
    return (0 if face == C.GL_FRONT else 1) in faces and pname in params


@command(compiled=False)
def glGetMaterialfv(face, pname):
    return _get_material(glGetMaterialfv, face, pname, np.float32)


@command(compiled=False)
def glGetMaterialiv(face, pname):
    return _get_material(glGetMaterialiv, face, pname, np.int32)
