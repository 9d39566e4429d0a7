"""Per-fragment operations of §4.1 against the spec's formulas, for every kind of fragment.

- the order of §4.5: scissor -> alpha test -> stencil test -> depth test -> blending ->
  dithering -> logic op -> masks; a fragment rejected by one test leaves the later
  buffers alone (an alpha-rejected fragment touches neither stencil nor depth, a
  stencil-rejected one not the depth buffer), for triangles, lines, points, glDrawPixels
  and glBitmap fragments alike;
- every stencil op including the wrap variants, value and write masks;
- every blend factor and equation on random colours against the formula in unorm8
  arithmetic as llvmpipe evaluates it (source, destination, constant colour and factors
  as bytes, each product x y / 255 rounded as t + (t >> 8) + 128 >> 8, t = x y, the two
  products added or subtracted with saturation: llvmpipe's bytes exactly, measured over
  random buffers for nine settings), and within two levels of the real-valued formula
  (the source and each product round on their own);
- all sixteen logic ops against Python's bitwise operators; dithering is on by default and
  the identity on RGBA8 buffers.
"""
import numpy as np
import pytest

from conftest import pixel_ortho

N = 64
KINDS = ("triangles", "lines", "points", "drawpixels", "bitmap")


def depth_to_eye(d):
    """Object z that lands at window depth d under pixel_ortho (glOrtho near -1, far 1)."""
    return 1.0 - 2.0 * d


def draw_region(gl, kind, x0, y0, x1, y1, color, depth):
    """Fragments of one kind covering exactly the pixels [x0, x1) x [y0, y1)."""
    z = depth_to_eye(depth)
    gl.glColor4f(*color)
    if kind == "triangles":
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            gl.glVertex3f(x, y, z)
        gl.glEnd()
    elif kind == "lines":
        gl.glBegin(gl.GL_LINES)
        for y in range(y0, y1):
            gl.glVertex3f(x0, y + 0.5, z)
            gl.glVertex3f(x1, y + 0.5, z)
        gl.glEnd()
    elif kind == "points":
        gl.glBegin(gl.GL_POINTS)
        for y in range(y0, y1):
            for x in range(x0, x1):
                gl.glVertex3f(x + 0.5, y + 0.5, z)
        gl.glEnd()
    elif kind == "drawpixels":
        gl.glRasterPos3f(x0, y0, z)
        img = np.tile(np.asarray(color, np.float32), ((y1 - y0) * (x1 - x0), 1))
        gl.glDrawPixels(x1 - x0, y1 - y0, gl.GL_RGBA, gl.GL_FLOAT, img)
    elif kind == "bitmap":
        gl.glRasterPos3f(x0, y0, z)            # the raster colour is the current colour
        w = x1 - x0
        row = (w + 7) // 8
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        bits = np.full(row * (y1 - y0), 0xFF, np.uint8)
        gl.glBitmap(w, y1 - y0, 0, 0, 0, 0, bits)
    else:
        raise ValueError(kind)


def read_color(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4).astype(int)


def read_depth(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT)
    return np.frombuffer(data, np.uint32).reshape(N, N) >> 8


def read_stencil(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N).astype(int)


def write_stencil(gl, values):
    gl.glWindowPos2i(0, 0) if hasattr(gl, "glWindowPos2i") else gl.glRasterPos2i(0, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glDrawPixels(N, N, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(values, np.uint8))


def write_colors(gl, rgba_bytes):
    gl.glRasterPos2i(0, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glDrawPixels(N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(rgba_bytes, np.uint8))


def setup(gl):
    pixel_ortho(gl)
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(0.5)
    gl.glClearStencil(7)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


REGION = (8, 10, 24, 20)        # x0, y0, x1, y1


def region_mask():
    m = np.zeros((N, N), bool)
    x0, y0, x1, y1 = REGION
    m[y0:y1, x0:x1] = True
    return m


# ------------------------------------------------------------------ the order of §4.5
@pytest.mark.parametrize("kind", KINDS)
def test_alpha_rejected_fragments_touch_neither_stencil_nor_depth(gl, kind):
    setup(gl)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 42, 0xFF)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    draw_region(gl, kind, *REGION, (1, 1, 1, 0.25), 0.2)
    assert (read_stencil(gl) == 7).all()
    assert (np.abs(read_depth(gl) - (1 << 23)) <= 1).all()
    assert (read_color(gl) == 0).all()
    # the same fragments with alpha 0.75 pass and do both
    draw_region(gl, kind, *REGION, (1, 1, 1, 0.75), 0.2)
    m = region_mask()
    assert (read_stencil(gl)[m] == 42).all() and (read_stencil(gl)[~m] == 7).all()
    assert (np.abs(read_depth(gl)[m] - round(0.2 * (1 << 24))) <= 2).all()
    assert (read_color(gl)[m][:, :3] == 255).all()


@pytest.mark.parametrize("kind", KINDS)
def test_stencil_rejected_fragments_leave_depth_alone(gl, kind):
    setup(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_NEVER, 0, 0xFF)
    gl.glStencilOp(gl.GL_INCR, gl.GL_ZERO, gl.GL_ZERO)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    draw_region(gl, kind, *REGION, (1, 0, 0, 1), 0.9)
    m = region_mask()
    assert (read_stencil(gl)[m] == 8).all() and (read_stencil(gl)[~m] == 7).all()  # sfail op
    assert (np.abs(read_depth(gl) - (1 << 23)) <= 1).all()
    assert (read_color(gl) == 0).all()


@pytest.mark.parametrize("kind", KINDS)
def test_depth_rejected_fragments_run_the_zfail_op(gl, kind):
    setup(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 7, 0xFF)
    gl.glStencilOp(gl.GL_ZERO, gl.GL_INCR, gl.GL_REPLACE)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    draw_region(gl, kind, *REGION, (0, 1, 0, 1), 0.75)      # behind the cleared 0.5
    m = region_mask()
    assert (read_stencil(gl)[m] == 8).all()
    assert (read_color(gl) == 0).all()
    draw_region(gl, kind, *REGION, (0, 1, 0, 1), 0.25)      # in front: zpass, stencil fails now
    assert (read_stencil(gl)[m] == 0).all()                 # EQUAL 7 fails on 8: sfail ZERO
    assert (read_color(gl) == 0).all()


@pytest.mark.parametrize("kind", KINDS)
def test_scissored_fragments_reach_no_stage(gl, kind):
    setup(gl)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(12, 0, 4, N)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    draw_region(gl, kind, *REGION, (1, 1, 0, 1), 0.5)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    m = region_mask()
    m[:, :12] = False
    m[:, 16:] = False
    s = read_stencil(gl)
    assert (s[m] == 1).all() and (s[~m] == 7).all()
    c = read_color(gl)
    assert (c[m][:, :3] == (255, 255, 0)).all() and (c[~m] == 0).all()


@pytest.mark.parametrize("kind", ("triangles", "drawpixels"))
def test_depth_buffer_untouched_with_the_test_disabled_or_masked(gl, kind):
    setup(gl)
    gl.glDepthMask(True)
    draw_region(gl, kind, *REGION, (1, 1, 1, 1), 0.1)     # GL_DEPTH_TEST off: no depth write
    assert (np.abs(read_depth(gl) - (1 << 23)) <= 1).all()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthMask(False)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    draw_region(gl, kind, *REGION, (1, 1, 1, 1), 0.1)     # the test runs, nothing written
    assert (np.abs(read_depth(gl) - (1 << 23)) <= 1).all()
    assert (read_color(gl)[region_mask()][:, :3] == 255).all()
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    draw_region(gl, kind, *REGION, (1, 1, 1, 1), 0.9)     # fails against 0.5
    assert (read_color(gl) == 0).all()


def test_masks_apply_last(gl):
    setup(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColorMask(True, False, True, False)
    draw_region(gl, "triangles", *REGION, (0.5, 0.5, 0.5, 0.5), 0.5)
    draw_region(gl, "triangles", *REGION, (0.25, 0.25, 0.25, 0.25), 0.5)
    px = read_color(gl)[15, 15]
    assert abs(px[0] - 191) <= 1 and px[1] == 0 and abs(px[2] - 191) <= 1 and px[3] == 0
    gl.glColorMask(True, True, True, True)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilMask(0x0F)
    gl.glStencilFunc(gl.GL_ALWAYS, 0xA5, 0xFF)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    draw_region(gl, "triangles", *REGION, (1, 1, 1, 1), 0.5)
    assert read_stencil(gl)[15, 15] == (7 & 0xF0) | (0xA5 & 0x0F)


# ------------------------------------------------------------------ stencil
STENCIL_OPS = ("KEEP", "ZERO", "REPLACE", "INCR", "DECR", "INVERT", "INCR_WRAP", "DECR_WRAP")


def stencil_op(name, s, ref):
    s = np.asarray(s, np.int64)
    return {"KEEP": s, "ZERO": np.zeros_like(s), "REPLACE": np.full_like(s, ref),
            "INCR": np.minimum(s + 1, 255), "DECR": np.maximum(s - 1, 0), "INVERT": 255 - s,
            "INCR_WRAP": (s + 1) % 256, "DECR_WRAP": (s - 1) % 256}[name]


@pytest.mark.parametrize("op", STENCIL_OPS)
def test_every_stencil_op_on_each_path(gl, op):
    """Each op as sfail, zfail and zpass op, over all 256 stencil values, with masks."""
    rng = np.random.default_rng(STENCIL_OPS.index(op))
    glop = getattr(gl, "GL_" + op)
    values = np.arange(N * N) % 256
    rng.shuffle(values)
    values = values.reshape(N, N)
    ref, vmask, wmask = 0x5C, 0xF3, 0xBE
    for path in ("sfail", "zfail", "zpass"):
        setup(gl)
        gl.glClearStencil(0)
        write_stencil(gl, values)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glStencilMask(wmask)
        gl.glStencilFunc(gl.GL_LESS, ref, vmask)     # passes where (ref & vm) < (s & vm)
        ops = [gl.GL_KEEP] * 3
        ops[("sfail", "zfail", "zpass").index(path)] = glop
        gl.glStencilOp(*ops)
        gl.glDepthFunc(gl.GL_LESS if path == "zpass" else gl.GL_GREATER)
        draw_region(gl, "triangles", 0, 0, N, N, (1, 1, 1, 1), 0.25)
        gl.glStencilMask(0xFF)
        passes = (ref & vmask) < (values & vmask)
        applies = ~passes if path == "sfail" else passes
        new = stencil_op(op, values, ref)
        want = np.where(applies, (values & ~wmask & 0xFF) | (new & wmask), values)
        assert (read_stencil(gl) == want).all(), path
        c = read_color(gl)
        assert ((c[..., 0] == 255) == (passes if path == "zpass" else False)).all()


@pytest.mark.parametrize("func", ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL",
                                  "GEQUAL", "ALWAYS"))
def test_stencil_functions_with_value_mask(gl, func):
    values = (np.arange(N * N) % 256).reshape(N, N)
    setup(gl)
    write_stencil(gl, values)
    gl.glEnable(gl.GL_STENCIL_TEST)
    ref, vmask = 0x93, 0x3C
    gl.glStencilFunc(getattr(gl, "GL_" + func), ref, vmask)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    draw_region(gl, "triangles", 0, 0, N, N, (1, 1, 1, 1), 0.25)
    a, b = ref & vmask, values & vmask
    want = {"NEVER": np.zeros_like(b, bool), "LESS": a < b, "EQUAL": a == b, "LEQUAL": a <= b,
            "GREATER": a > b, "NOTEQUAL": a != b, "GEQUAL": a >= b,
            "ALWAYS": np.ones_like(b, bool)}[func]
    assert ((read_color(gl)[..., 0] == 255) == want).all()


def test_stencil_reference_is_clamped_and_clear_is_masked(gl):
    setup(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1000, 0xFF)          # clamped to 255
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    draw_region(gl, "triangles", 0, 0, 4, 4, (1, 1, 1, 1), 0.25)
    assert read_stencil(gl)[1, 1] == 255
    gl.glStencilMask(0x0F)
    gl.glClearStencil(0x00)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    assert read_stencil(gl)[1, 1] == 0xF0 and read_stencil(gl)[30, 30] == 0


# ------------------------------------------------------------------ blending
FACTORS = ("ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR",
           "ONE_MINUS_DST_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA",
           "ONE_MINUS_DST_ALPHA", "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR",
           "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA", "SRC_ALPHA_SATURATE")
EQUATIONS = ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX")


def factor(name, s, d, c, one_value=1.0):
    """(..., 4) blend factors of the spec's Table 4.2."""
    one = np.ones_like(s) * one_value
    sa, da, ca = s[..., 3:4], d[..., 3:4], c[..., 3:4]
    if name == "SRC_ALPHA_SATURATE":
        f = np.minimum(sa, one_value - da) * np.ones_like(s)
        f[..., 3] = one_value
        return f
    ones = np.ones_like(s)
    table = {"ZERO": 0 * one, "ONE": one, "SRC_COLOR": s, "ONE_MINUS_SRC_COLOR": one_value - s,
             "DST_COLOR": d, "ONE_MINUS_DST_COLOR": one_value - d, "SRC_ALPHA": sa * ones,
             "ONE_MINUS_SRC_ALPHA": (one_value - sa) * ones, "DST_ALPHA": da * ones,
             "ONE_MINUS_DST_ALPHA": (one_value - da) * ones, "CONSTANT_COLOR": c * ones,
             "ONE_MINUS_CONSTANT_COLOR": (one_value - c) * ones, "CONSTANT_ALPHA": ca * ones,
             "ONE_MINUS_CONSTANT_ALPHA": (one_value - ca) * ones}
    return table[name]


def blend_formula(eq, s, d, fs, fd):
    out = {"FUNC_ADD": s * fs + d * fd, "FUNC_SUBTRACT": s * fs - d * fd,
           "FUNC_REVERSE_SUBTRACT": d * fd - s * fs, "MIN": np.minimum(s, d),
           "MAX": np.maximum(s, d)}[eq]
    return np.floor(np.clip(out, 0, 1) * 255 + 0.5)


def unorm8(c):
    """Float colours to bytes as llvmpipe converts them (float32 c * 255, nearest even)."""
    return np.rint(np.clip(c.astype(np.float32), 0, 1) * np.float32(255)).astype(np.int64)


def mul_unorm8(x, y):
    t = x * y
    return (t + (t >> 8) + 128) >> 8


def blend_formula_unorm8(eq, s, d, fs, fd):
    a, b = mul_unorm8(s, fs), mul_unorm8(d, fd)
    out = {"FUNC_ADD": a + b, "FUNC_SUBTRACT": a - b, "FUNC_REVERSE_SUBTRACT": b - a,
           "MIN": np.minimum(s, d), "MAX": np.maximum(s, d)}[eq]
    return np.clip(out, 0, 255)


def blend_case(gl, src_rgb, dst_rgb, src_a, dst_a, eq_rgb, eq_a, seed):
    """(largest difference from the unorm8 formula, from the real-valued formula)."""
    rng = np.random.default_rng(seed)
    dst8 = rng.integers(0, 256, (N, N, 4))
    src = rng.random((N, N, 4)).astype(np.float32)
    const = rng.random(4).astype(np.float32)
    setup(gl)
    write_colors(gl, dst8)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendColor(*const)
    gl.glBlendFuncSeparate(*(getattr(gl, "GL_" + f) for f in (src_rgb, dst_rgb, src_a, dst_a)))
    gl.glBlendEquationSeparate(getattr(gl, "GL_" + eq_rgb), getattr(gl, "GL_" + eq_a))
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(N, N, gl.GL_RGBA, gl.GL_FLOAT, src)
    got = read_color(gl)
    diffs = []
    for exact in (True, False):
        if exact:
            s, d, c = unorm8(src), dst8, np.broadcast_to(unorm8(const), src.shape)
            formula, one = blend_formula_unorm8, 255
        else:
            s, d = src.astype(np.float64), dst8 / 255.0
            c = np.broadcast_to(const.astype(np.float64), s.shape)
            formula, one = blend_formula, 1.0
        want = np.empty((N, N, 4))
        want[..., :3] = formula(eq_rgb, s, d, factor(src_rgb, s, d, c, one),
                                factor(dst_rgb, s, d, c, one))[..., :3]
        want[..., 3] = formula(eq_a, s, d, factor(src_a, s, d, c, one),
                               factor(dst_a, s, d, c, one))[..., 3]
        diffs.append(np.abs(got - want).max())
    return tuple(diffs)


@pytest.mark.parametrize("name", FACTORS)
def test_each_source_factor(gl, name):
    exact, real = blend_case(gl, name, "ONE_MINUS_SRC_ALPHA", name, "ONE", "FUNC_ADD",
                             "FUNC_ADD", FACTORS.index(name))
    assert exact == 0 and real <= 2


@pytest.mark.parametrize("name", FACTORS)
def test_each_destination_factor(gl, name):
    exact, real = blend_case(gl, "SRC_ALPHA", name, "ONE", name, "FUNC_ADD", "FUNC_ADD",
                             100 + FACTORS.index(name))
    assert exact == 0 and real <= 2


@pytest.mark.parametrize("eq", EQUATIONS)
def test_each_equation(gl, eq):
    exact, real = blend_case(gl, "SRC_COLOR", "ONE_MINUS_DST_COLOR", "DST_ALPHA",
                             "CONSTANT_ALPHA", eq, EQUATIONS[(EQUATIONS.index(eq) + 2) % 5],
                             200 + EQUATIONS.index(eq))
    assert exact == 0 and real <= 2


def test_blend_func_sets_both_and_src_alpha_over(gl):
    """The common 'over' operator through glBlendFunc/glBlendEquation, on a quad."""
    setup(gl)
    gl.glClearColor(0.2, 0.4, 0.6, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBlendEquation(gl.GL_FUNC_ADD)
    draw_region(gl, "triangles", *REGION, (1.0, 0.0, 0.5, 0.3), 0.5)
    px = read_color(gl)[12, 12]
    d = np.array([51, 102, 153, 255]) / 255.0
    want = np.floor(np.clip(np.array([1, 0, 0.5, 0.3]) * 0.3 + d * 0.7, 0, 1) * 255 + 0.5)
    assert np.abs(px - want).max() <= 1


def test_no_alpha_buffer_reads_destination_alpha_as_one(gl):
    import softgl
    softgl.offscreen(N, N, double=False, alpha=False)
    setup(gl)
    gl.glClearColor(0.5, 0.5, 0.5, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE_MINUS_DST_ALPHA, gl.GL_DST_ALPHA)
    draw_region(gl, "triangles", *REGION, (1.0, 1.0, 1.0, 1.0), 0.5)
    assert list(read_color(gl)[12, 12]) == [128, 128, 128, 255]
    gl.glBlendFunc(gl.GL_SRC_ALPHA_SATURATE, gl.GL_ZERO)      # min(As, 1 - 1) = 0
    draw_region(gl, "triangles", *REGION, (1.0, 1.0, 1.0, 1.0), 0.5)
    assert list(read_color(gl)[12, 12]) == [0, 0, 0, 255]


def test_invalid_blend_arguments(gl):
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBlendFunc(0x1234, gl.GL_ONE)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glBlendEquation(gl.GL_ONE)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert gl.glGetIntegerv(gl.GL_BLEND_SRC) == gl.GL_SRC_ALPHA
    assert gl.glGetIntegerv(gl.GL_BLEND_EQUATION) == gl.GL_FUNC_ADD


# ------------------------------------------------------------------ logic ops, dither
LOGIC_OPS = {
    "CLEAR": lambda s, d: 0 * s, "AND": lambda s, d: s & d,
    "AND_REVERSE": lambda s, d: s & ~d, "COPY": lambda s, d: s,
    "AND_INVERTED": lambda s, d: ~s & d, "NOOP": lambda s, d: d,
    "XOR": lambda s, d: s ^ d, "OR": lambda s, d: s | d, "NOR": lambda s, d: ~(s | d),
    "EQUIV": lambda s, d: ~(s ^ d), "INVERT": lambda s, d: ~d,
    "OR_REVERSE": lambda s, d: s | ~d, "COPY_INVERTED": lambda s, d: ~s,
    "OR_INVERTED": lambda s, d: ~s | d, "NAND": lambda s, d: ~(s & d),
    "SET": lambda s, d: 0 * s + 255,
}


@pytest.mark.parametrize("op", sorted(LOGIC_OPS))
def test_logic_ops(gl, op):
    rng = np.random.default_rng(len(op))
    dst = rng.integers(0, 256, (N, N, 4))
    src = rng.integers(0, 256, (N, N, 4))
    setup(gl)
    write_colors(gl, dst)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glEnable(gl.GL_BLEND)                  # the logic op takes precedence (§4.1.8)
    gl.glLogicOp(getattr(gl, "GL_" + op))
    write_colors(gl, src)
    assert (read_color(gl) == (LOGIC_OPS[op](src, dst) & 0xFF)).all()


def test_dither_on_by_default_and_identity_on_rgba8(gl):
    assert gl.glIsEnabled(gl.GL_DITHER)
    setup(gl)

    def gradient():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor4f(0.0, 0.1, 0.3, 0.0)
        gl.glVertex2f(0, 0)
        gl.glColor4f(1.0, 0.2, 0.35, 1.0)
        gl.glVertex2f(N, 0)
        gl.glColor4f(0.5, 0.9, 0.31, 0.5)
        gl.glVertex2f(N, N)
        gl.glColor4f(0.2, 0.0, 0.33, 0.2)
        gl.glVertex2f(0, N)
        gl.glEnd()
        return read_color(gl)

    on = gradient()
    gl.glDisable(gl.GL_DITHER)
    off = gradient()
    assert (on == off).all()
