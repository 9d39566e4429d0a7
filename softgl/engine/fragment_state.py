"""The per-fragment state packed into two small arrays for the compiled kernels.

The compiled rasterizers cannot read Python objects, so before a draw the state that the
fragment stages need is packed into an int32 array (`fsi`) and a float32 array (`fsf`),
indexed by the constants below.  Kernels branch on these values once per span, so one
compiled kernel serves every state combination.
"""
import numpy as np

from softgl.GL import constants as C

# ---- integer state (fsi)
SCISSOR_X0, SCISSOR_Y0, SCISSOR_X1, SCISSOR_Y1 = 0, 1, 2, 3     # half-open pixel rectangle
DEPTH_TEST, DEPTH_FUNC, DEPTH_WRITE = 4, 5, 6
STENCIL_TEST, STENCIL_FUNC, STENCIL_REF, STENCIL_VALUE_MASK, STENCIL_WRITE_MASK = 7, 8, 9, 10, 11
STENCIL_FAIL, STENCIL_ZFAIL, STENCIL_ZPASS = 12, 13, 14
ALPHA_TEST, ALPHA_FUNC = 15, 16
BLEND, BLEND_SRC_RGB, BLEND_DST_RGB, BLEND_SRC_A, BLEND_DST_A = 17, 18, 19, 20, 21
BLEND_EQ_RGB, BLEND_EQ_A = 22, 23
LOGIC_OP, LOGIC_OP_MODE = 24, 25
COLOR_WRITE_MASK = 26          # bit 0 red ... bit 3 alpha
DITHER = 27
SIMPLE_WRITE = 28              # no alpha test, stencil, blend, logic op; full colour mask
HAS_STENCIL_BUFFER, HAS_DEPTH_BUFFER = 29, 30
FOG, FOG_MODE, FOG_SLOT = 31, 32, 33             # FOG_SLOT: varying slot of the fog coordinate
TEXTURE_UNITS_ON = 34          # bit u set: unit u is enabled (texture stage)
COLOR_SUM, SECONDARY_SLOT = 35, 36               # separate specular / secondary colour
POLYGON_STIPPLE = 37
COVERAGE = 38                  # antialiasing coverage multiplies alpha
ALPHA_BITS = 39                # 0 when the colour buffers have no alpha
ANY_COLOR_WRITE = 40           # 0 when colour writes are off entirely
TEX_SLOT0 = 41                 # varying slot of unit 0's (s, t, r, q); unit u at TEX_SLOT0 + u
# per-fragment Phong shading (engine/phong.py): first varying slot (0: off), lights, mode
# bits and colour-material bits (front | back << 4) of engine/lighting.py
PHONG_SLOT, PHONG_LIGHTS, PHONG_MODE, PHONG_COLOR_MATERIAL = 56, 57, 58, 59
# occlusion queries (engine/queries.py): index in fsi of the per-row sample counters, 0: off
SAMPLE_COUNTER = 60
# bump mapping (engine/bump.py): index in fsf of the bump map's block, 0: off
BUMP_MAP = 61
FSI_SIZE = 64

# ---- float state (fsf)
ALPHA_REF = 0
BLEND_COLOR = 1                # 4 values
FOG_COLOR = 5                  # 4 values
FOG_DENSITY, FOG_START, FOG_END = 9, 10, 11
LIGHTING_BASE = 64             # Phong shading: lights and materials (engine/phong.py)
FSF_SIZE = 384

# GL comparison functions in the order of their token values (GL_NEVER = 0x200 ... GL_ALWAYS)
FUNC_NEVER, FUNC_LESS, FUNC_EQUAL, FUNC_LEQUAL = 0, 1, 2, 3
FUNC_GREATER, FUNC_NOTEQUAL, FUNC_GEQUAL, FUNC_ALWAYS = 4, 5, 6, 7

STENCIL_OPS = {C.GL_KEEP: 0, C.GL_ZERO: 1, C.GL_REPLACE: 2, C.GL_INCR: 3, C.GL_DECR: 4,
               C.GL_INVERT: 5, C.GL_INCR_WRAP: 6, C.GL_DECR_WRAP: 7}

BLEND_FACTORS = {C.GL_ZERO: 0, C.GL_ONE: 1, C.GL_SRC_COLOR: 2, C.GL_ONE_MINUS_SRC_COLOR: 3,
                 C.GL_DST_COLOR: 4, C.GL_ONE_MINUS_DST_COLOR: 5, C.GL_SRC_ALPHA: 6,
                 C.GL_ONE_MINUS_SRC_ALPHA: 7, C.GL_DST_ALPHA: 8, C.GL_ONE_MINUS_DST_ALPHA: 9,
                 C.GL_CONSTANT_COLOR: 10, C.GL_ONE_MINUS_CONSTANT_COLOR: 11,
                 C.GL_CONSTANT_ALPHA: 12, C.GL_ONE_MINUS_CONSTANT_ALPHA: 13,
                 C.GL_SRC_ALPHA_SATURATE: 14}

BLEND_EQUATIONS = {C.GL_FUNC_ADD: 0, C.GL_FUNC_SUBTRACT: 1, C.GL_FUNC_REVERSE_SUBTRACT: 2,
                   C.GL_MIN: 3, C.GL_MAX: 4}

FOG_MODES = {C.GL_LINEAR: 0, C.GL_EXP: 1, C.GL_EXP2: 2}


def pack(ctx, scissor_rect, varying_layout):
    """fsi, fsf for the current state of ctx.

    scissor_rect: (x0, y0, x1, y1) half-open, already intersected with the framebuffer.
    varying_layout: the VaryingLayout of the batch being drawn (slots of fog, textures)."""
    st = ctx.state
    fb = ctx.framebuffer
    en = st.enabled
    fsi = np.zeros(FSI_SIZE, np.int32)
    fsf = np.zeros(FSF_SIZE, np.float32)
    fsi[SCISSOR_X0:SCISSOR_Y1 + 1] = scissor_rect
    depth_on = en[C.GL_DEPTH_TEST] and fb.has_depth
    fsi[DEPTH_TEST] = depth_on
    fsi[DEPTH_FUNC] = st.depth_func - C.GL_NEVER
    fsi[DEPTH_WRITE] = depth_on and st.depth_writemask
    stencil_on = en[C.GL_STENCIL_TEST] and fb.has_stencil
    fsi[STENCIL_TEST] = stencil_on
    fsi[STENCIL_FUNC] = st.stencil_func - C.GL_NEVER
    fsi[STENCIL_REF] = max(0, min(255, st.stencil_ref))
    fsi[STENCIL_VALUE_MASK] = st.stencil_value_mask & 0xFF
    fsi[STENCIL_WRITE_MASK] = st.stencil_writemask & 0xFF
    fsi[STENCIL_FAIL] = STENCIL_OPS[st.stencil_fail]
    fsi[STENCIL_ZFAIL] = STENCIL_OPS[st.stencil_pass_depth_fail]
    fsi[STENCIL_ZPASS] = STENCIL_OPS[st.stencil_pass_depth_pass]
    fsi[ALPHA_TEST] = en[C.GL_ALPHA_TEST]
    fsi[ALPHA_FUNC] = st.alpha_func - C.GL_NEVER
    fsf[ALPHA_REF] = min(1.0, max(0.0, st.alpha_ref))
    logic_on = en[C.GL_COLOR_LOGIC_OP]
    blend_on = en[C.GL_BLEND] and not logic_on          # logic op takes precedence (§4.1.8)
    fsi[BLEND] = blend_on
    fsi[BLEND_SRC_RGB] = BLEND_FACTORS[st.blend_src_rgb]
    fsi[BLEND_DST_RGB] = BLEND_FACTORS[st.blend_dst_rgb]
    fsi[BLEND_SRC_A] = BLEND_FACTORS[st.blend_src_alpha]
    fsi[BLEND_DST_A] = BLEND_FACTORS[st.blend_dst_alpha]
    fsi[BLEND_EQ_RGB] = BLEND_EQUATIONS[st.blend_equation_rgb]
    fsi[BLEND_EQ_A] = BLEND_EQUATIONS[st.blend_equation_alpha]
    fsf[BLEND_COLOR:BLEND_COLOR + 4] = [min(1.0, max(0.0, c)) for c in st.blend_color]
    fsi[LOGIC_OP] = logic_on
    fsi[LOGIC_OP_MODE] = st.logic_op_mode - C.GL_CLEAR
    mask = sum(1 << i for i, m in enumerate(st.color_writemask) if m)
    fsi[COLOR_WRITE_MASK] = mask
    fsi[ANY_COLOR_WRITE] = mask != 0
    fsi[DITHER] = en[C.GL_DITHER]
    fsi[HAS_STENCIL_BUFFER] = fb.has_stencil
    fsi[HAS_DEPTH_BUFFER] = fb.has_depth
    fsi[ALPHA_BITS] = 8 if fb.has_alpha else 0
    fsi[FOG] = en[C.GL_FOG] and varying_layout.fog >= 0
    fsi[FOG_MODE] = FOG_MODES.get(st.fog_mode, 1)
    fsi[FOG_SLOT] = varying_layout.fog
    fsf[FOG_COLOR:FOG_COLOR + 4] = [min(1.0, max(0.0, c)) for c in st.fog_color]
    fsf[FOG_DENSITY] = st.fog_density
    fsf[FOG_START] = st.fog_start
    fsf[FOG_END] = st.fog_end
    fsi[COLOR_SUM] = varying_layout.secondary >= 0
    fsi[SECONDARY_SLOT] = varying_layout.secondary
    fsi[POLYGON_STIPPLE] = 0
    units = 0
    for u, slot in enumerate(varying_layout.tex):
        if slot >= 0:
            units |= 1 << u
            fsi[TEX_SLOT0 + u] = slot
    fsi[TEXTURE_UNITS_ON] = units
    if getattr(varying_layout, "phong", -1) >= 0:
        from softgl.engine import phong
        phong.pack(ctx, varying_layout, fsi, fsf)
    fsi[SIMPLE_WRITE] = (not fsi[ALPHA_TEST] and not stencil_on and not blend_on
                         and not logic_on and mask == 15)
    return fsi, fsf
