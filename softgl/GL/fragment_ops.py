"""Per-fragment operation state (§3.10, §4.1, §4.2.2): scissor, alpha, stencil, depth,
blending, logic op, write masks, fog, sample coverage."""
from softgl.engine import context as _cx
from softgl.engine import fragment_state as F
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_VALUE, command, fail, norm_int,
                                touch, values)

__all__ = ["glScissor", "glAlphaFunc", "glStencilFunc", "glStencilOp", "glStencilMask",
           "glDepthFunc", "glDepthMask", "glBlendFunc", "glBlendFuncSeparate",
           "glBlendEquation", "glBlendEquationSeparate", "glBlendColor", "glLogicOp",
           "glColorMask", "glIndexMask", "glFogf", "glFogi", "glFogfv", "glFogiv",
           "glSampleCoverage", "glBlendEquationEXT", "glBlendColorEXT",
           "glBlendFuncSeparateEXT", "glFog"]

_FUNCS = range(C.GL_NEVER, C.GL_ALWAYS + 1)
_LOGIC_OPS = range(C.GL_CLEAR, C.GL_SET + 1)


@command()
def glScissor(x, y, width, height):
    ctx = _cx.get()
    if int(width) < 0 or int(height) < 0:
        fail(GL_INVALID_VALUE, glScissor, (x, y, width, height))
        return
    ctx.state.scissor_box = [int(x), int(y), int(width), int(height)]
    touch(ctx)


@command()
def glAlphaFunc(func, ref):
    ctx = _cx.get()
    if int(func) not in _FUNCS:
        fail(GL_INVALID_ENUM, glAlphaFunc, (func, ref))
        return
    ctx.state.alpha_func = int(func)
    ctx.state.alpha_ref = min(1.0, max(0.0, float(ref)))
    touch(ctx)


@command()
def glStencilFunc(func, ref, mask):
    ctx = _cx.get()
    if int(func) not in _FUNCS:
        fail(GL_INVALID_ENUM, glStencilFunc, (func, ref, mask))
        return
    st = ctx.state
    st.stencil_func = int(func)
    st.stencil_ref = int(ref)
    st.stencil_value_mask = int(mask) & 0xFFFFFFFF
    touch(ctx)


@command()
def glStencilOp(sfail, dpfail, dppass):
    ctx = _cx.get()
    ops = (int(sfail), int(dpfail), int(dppass))
    if any(o not in F.STENCIL_OPS for o in ops):
        fail(GL_INVALID_ENUM, glStencilOp, ops)
        return
    st = ctx.state
    st.stencil_fail, st.stencil_pass_depth_fail, st.stencil_pass_depth_pass = ops
    touch(ctx)


@command()
def glStencilMask(mask):
    ctx = _cx.get()
    ctx.state.stencil_writemask = int(mask) & 0xFFFFFFFF
    touch(ctx)


@command()
def glDepthFunc(func):
    ctx = _cx.get()
    if int(func) not in _FUNCS:
        fail(GL_INVALID_ENUM, glDepthFunc, (func,))
        return
    ctx.state.depth_func = int(func)
    touch(ctx)


@command()
def glDepthMask(flag):
    ctx = _cx.get()
    ctx.state.depth_writemask = bool(flag)
    touch(ctx)


def _blend_ok(*factors):
    return all(int(f) in F.BLEND_FACTORS for f in factors)


@command()
def glBlendFunc(sfactor, dfactor):
    ctx = _cx.get()
    if not _blend_ok(sfactor, dfactor):
        fail(GL_INVALID_ENUM, glBlendFunc, (sfactor, dfactor))
        return
    st = ctx.state
    st.blend_src_rgb = st.blend_src_alpha = int(sfactor)
    st.blend_dst_rgb = st.blend_dst_alpha = int(dfactor)
    touch(ctx)


@command()
def glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha):
    ctx = _cx.get()
    if not _blend_ok(src_rgb, dst_rgb, src_alpha, dst_alpha):
        fail(GL_INVALID_ENUM, glBlendFuncSeparate, (src_rgb, dst_rgb, src_alpha, dst_alpha))
        return
    st = ctx.state
    st.blend_src_rgb, st.blend_dst_rgb = int(src_rgb), int(dst_rgb)
    st.blend_src_alpha, st.blend_dst_alpha = int(src_alpha), int(dst_alpha)
    touch(ctx)


@command()
def glBlendEquation(mode):
    ctx = _cx.get()
    if int(mode) not in F.BLEND_EQUATIONS:
        fail(GL_INVALID_ENUM, glBlendEquation, (mode,))
        return
    ctx.state.blend_equation_rgb = ctx.state.blend_equation_alpha = int(mode)
    touch(ctx)


@command()
def glBlendEquationSeparate(mode_rgb, mode_alpha):
    ctx = _cx.get()
    if int(mode_rgb) not in F.BLEND_EQUATIONS or int(mode_alpha) not in F.BLEND_EQUATIONS:
        fail(GL_INVALID_ENUM, glBlendEquationSeparate, (mode_rgb, mode_alpha))
        return
    ctx.state.blend_equation_rgb = int(mode_rgb)
    ctx.state.blend_equation_alpha = int(mode_alpha)
    touch(ctx)


@command()
def glBlendColor(red, green, blue, alpha):
    ctx = _cx.get()
    ctx.state.blend_color = [float(red), float(green), float(blue), float(alpha)]
    touch(ctx)


glBlendEquationEXT = glBlendEquation
glBlendColorEXT = glBlendColor
glBlendFuncSeparateEXT = glBlendFuncSeparate


@command()
def glLogicOp(opcode):
    ctx = _cx.get()
    if int(opcode) not in _LOGIC_OPS:
        fail(GL_INVALID_ENUM, glLogicOp, (opcode,))
        return
    ctx.state.logic_op_mode = int(opcode)
    touch(ctx)


@command()
def glColorMask(red, green, blue, alpha):
    ctx = _cx.get()
    ctx.state.color_writemask = [bool(red), bool(green), bool(blue), bool(alpha)]
    touch(ctx)


@command()
def glIndexMask(mask):
    _cx.get().state.index_writemask = int(mask) & 0xFFFFFFFF


_FOG_MODES = (C.GL_LINEAR, C.GL_EXP, C.GL_EXP2)


def _fog(op, pname, params, integer):
    ctx = _cx.get()
    st = ctx.state
    pname = int(pname)
    v = values(params)
    if v.size == 0:
        fail(GL_INVALID_VALUE, op, (pname, params))
        return
    p = float(v[0])
    if pname == C.GL_FOG_MODE:
        if int(p) not in _FOG_MODES:
            fail(GL_INVALID_ENUM, op, (pname, params))
            return
        st.fog_mode = int(p)
    elif pname == C.GL_FOG_DENSITY:
        if p < 0:
            fail(GL_INVALID_VALUE, op, (pname, params))
            return
        st.fog_density = p
    elif pname == C.GL_FOG_START:
        st.fog_start = p
    elif pname == C.GL_FOG_END:
        st.fog_end = p
    elif pname == C.GL_FOG_INDEX:
        st.fog_index = p
    elif pname == C.GL_FOG_COORD_SRC:
        if int(p) not in (C.GL_FOG_COORD, C.GL_FRAGMENT_DEPTH):
            fail(GL_INVALID_ENUM, op, (pname, params))
            return
        st.fog_coord_src = int(p)
    elif pname == C.GL_FOG_COLOR and v.size >= 4:
        # integer colours map the integer range linearly onto [-1, 1] (§2.14, Table 2.9)
        st.fog_color = [norm_int(float(c)) if integer else float(c) for c in v[:4]]
    else:
        fail(GL_INVALID_ENUM, op, (pname, params))
        return
    touch(ctx)


@command()
def glFogf(pname, param):
    if int(pname) == C.GL_FOG_COLOR:
        fail(GL_INVALID_ENUM, glFogf, (pname, param))
        return
    _fog(glFogf, pname, [param], False)


@command()
def glFogi(pname, param):
    if int(pname) == C.GL_FOG_COLOR:
        fail(GL_INVALID_ENUM, glFogi, (pname, param))
        return
    _fog(glFogi, pname, [param], True)


@command()
def glFogfv(pname, params):
    _fog(glFogfv, pname, params, False)


@command()
def glFogiv(pname, params):
    _fog(glFogiv, pname, params, True)


def glFog(pname, params):
    """PyOpenGL's untyped glFog: a scalar or a sequence."""
    if hasattr(params, "__len__"):
        glFogfv(pname, params)
    else:
        glFogf(pname, params)


@command()
def glSampleCoverage(value, invert):
    ctx = _cx.get()
    ctx.state.sample_coverage_value = min(1.0, max(0.0, float(value)))
    ctx.state.sample_coverage_invert = bool(invert)
