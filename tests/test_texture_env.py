"""The texture environment (§3.8.13) against the spec's tables, computed in the test:
every classic mode for every base internal format (Tables 3.22 and 3.23 of GL 1.5),
GL_COMBINE's functions (Table 3.24), sources and operands (Table 3.25) including the
TEXTUREn crossbar, RGB_SCALE / ALPHA_SCALE, and chains of 2-4 texture units.

Colours are multiples of 1/255 so that texels, the primary colour and the result are
exact; the result is compared within one unorm8 step.
"""
import numpy as np
import pytest

from conftest import pixel_ortho

N = 64
CF = np.array([200, 100, 50, 180]) / 255.0          # fragment (primary) colour
CC = np.array([30, 160, 240, 90]) / 255.0           # TEXTURE_ENV_COLOR
TEX_RGB = np.array([80, 220, 140]) / 255.0
TEX_A = 120 / 255.0
TEX_L = 170 / 255.0
TEX_I = 60 / 255.0
FORMATS = ("ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY", "RGB", "RGBA")


def read_rgba(gl, x=N // 2, y=N // 2):
    data = gl.glReadPixels(x, y, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).astype(int)


def unorm8(v):
    return np.floor(np.clip(np.asarray(v, float), 0, 1) * 255 + 0.5)


def texture_1x1(gl, base, unit=0, rgb=TEX_RGB, a=TEX_A, lum=TEX_L, inten=TEX_I):
    """A 1x1 texture of a base internal format on a unit, from the client format that
    carries its components (INTENSITY from a LUMINANCE image)."""
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    data = {"ALPHA": ("ALPHA", [a]), "LUMINANCE": ("LUMINANCE", [lum]),
            "LUMINANCE_ALPHA": ("LUMINANCE_ALPHA", [lum, a]), "INTENSITY": ("LUMINANCE", [inten]),
            "RGB": ("RGB", list(rgb)), "RGBA": ("RGBA", list(rgb) + [a])}[base]
    px = np.round(np.array(data[1]) * 255).astype(np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, "GL_" + base), 1, 1, 0,
                    getattr(gl, "GL_" + data[0]), gl.GL_UNSIGNED_BYTE, px)
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)


def draw(gl, color=CF):
    pixel_ortho(gl)
    gl.glColor4f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def classic(mode, base, cf=CF, cc=CC):
    """(Cv, Av) of Tables 3.22 / 3.23, from the texture's own components."""
    c, a = cf[:3], cf[3]
    ct, at, lt, it = TEX_RGB, TEX_A, TEX_L, TEX_I
    if mode == "REPLACE":
        return {"ALPHA": (c, at), "LUMINANCE": ([lt] * 3, a), "LUMINANCE_ALPHA": ([lt] * 3, at),
                "INTENSITY": ([it] * 3, it), "RGB": (ct, a), "RGBA": (ct, at)}[base]
    if mode == "MODULATE":
        return {"ALPHA": (c, a * at), "LUMINANCE": (c * lt, a), "LUMINANCE_ALPHA": (c * lt, a * at),
                "INTENSITY": (c * it, a * it), "RGB": (c * ct, a), "RGBA": (c * ct, a * at)}[base]
    if mode == "DECAL":
        return {"RGB": (ct, a), "RGBA": (c * (1 - at) + ct * at, a)}[base]
    if mode == "BLEND":
        cl = cc[:3]
        return {"ALPHA": (c, a * at),
                "LUMINANCE": (c * (1 - lt) + cl * lt, a),
                "LUMINANCE_ALPHA": (c * (1 - lt) + cl * lt, a * at),
                "INTENSITY": (c * (1 - it) + cl * it, a * (1 - it) + cc[3] * it),
                "RGB": (c * (1 - ct) + cl * ct, a),
                "RGBA": (c * (1 - ct) + cl * ct, a * at)}[base]
    if mode == "ADD":
        return {"ALPHA": (c, a * at), "LUMINANCE": (c + lt, a), "LUMINANCE_ALPHA": (c + lt, a * at),
                "INTENSITY": (c + it, a + it), "RGB": (c + ct, a), "RGBA": (c + ct, a * at)}[base]
    raise ValueError(mode)


CASES = [(m, f) for m in ("REPLACE", "MODULATE", "BLEND", "ADD") for f in FORMATS] + \
        [("DECAL", "RGB"), ("DECAL", "RGBA")]       # DECAL is undefined for the others


@pytest.mark.parametrize("mode,base", CASES)
def test_classic_modes_per_base_format(gl, mode, base):
    texture_1x1(gl, base)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, "GL_" + mode))
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, list(CC))
    draw(gl)
    cv, av = classic(mode, base)
    want = unorm8(list(np.asarray(cv, float)) + [av])
    got = read_rgba(gl)
    assert np.abs(got - want).max() <= 1, (got, want)
    assert gl.glGetError() == gl.GL_NO_ERROR


# ----------------------------------------------------------------------------- GL_COMBINE
T0 = (np.array([90, 30, 250]) / 255.0, 200 / 255.0)   # unit 0's texel
T1 = (np.array([10, 140, 230]) / 255.0, 70 / 255.0)   # unit 1's texel


def operand(src, op, rgb_args, alpha):
    """One argument of Table 3.25: (r, g, b) for an RGB operand, a scalar for alpha."""
    c, a = src
    if op == "SRC_COLOR":
        return np.asarray(c, float)
    if op == "ONE_MINUS_SRC_COLOR":
        return 1 - np.asarray(c, float)
    v = a if op == "SRC_ALPHA" else 1 - a
    return v if alpha else np.full(3, v)


def combine(func, args):
    a0, a1, a2 = (list(args) + [0, 0, 0])[:3]
    if func == "REPLACE":
        return a0
    if func == "MODULATE":
        return a0 * a1
    if func == "ADD":
        return a0 + a1
    if func == "ADD_SIGNED":
        return a0 + a1 - 0.5
    if func == "INTERPOLATE":
        return a0 * a2 + a1 * (1 - a2)
    if func == "SUBTRACT":
        return a0 - a1
    if func in ("DOT3_RGB", "DOT3_RGBA"):
        return np.full(3, 4 * np.sum((a0 - 0.5) * (a1 - 0.5)))
    raise ValueError(func)


def combine_expected(rgb_func, a_func, srgb, orgb, sa, oa, rgb_scale, a_scale, sources):
    args = [operand(sources[s], o, True, False) for s, o in zip(srgb, orgb)]
    rgb = np.clip(combine(rgb_func, args) * rgb_scale, 0, 1)
    if rgb_func == "DOT3_RGBA":
        return np.append(rgb, rgb[0])
    args = [operand(sources[s], o, False, True) for s, o in zip(sa, oa)]
    alpha = np.clip(combine(a_func, args) * a_scale, 0, 1)
    return np.append(rgb, alpha)


COMBINE_CASES = [
    ("REPLACE", "REPLACE", ["TEXTURE"], ["SRC_COLOR"], ["TEXTURE"], ["SRC_ALPHA"], 1, 1),
    ("REPLACE", "REPLACE", ["CONSTANT"], ["ONE_MINUS_SRC_COLOR"], ["PRIMARY_COLOR"],
     ["ONE_MINUS_SRC_ALPHA"], 1, 1),
    ("REPLACE", "REPLACE", ["PREVIOUS"], ["SRC_ALPHA"], ["TEXTURE0"], ["SRC_ALPHA"], 2, 1),
    ("MODULATE", "MODULATE", ["TEXTURE", "PREVIOUS"], ["SRC_COLOR", "SRC_COLOR"],
     ["TEXTURE0", "CONSTANT"], ["SRC_ALPHA", "SRC_ALPHA"], 1, 1),
    ("MODULATE", "MODULATE", ["TEXTURE0", "TEXTURE1"], ["ONE_MINUS_SRC_COLOR", "SRC_ALPHA"],
     ["PRIMARY_COLOR", "TEXTURE1"], ["SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"], 4, 2),
    ("ADD", "ADD", ["PRIMARY_COLOR", "TEXTURE0"], ["SRC_COLOR", "SRC_COLOR"],
     ["TEXTURE", "PREVIOUS"], ["SRC_ALPHA", "SRC_ALPHA"], 1, 1),
    ("ADD", "ADD", ["TEXTURE", "CONSTANT"], ["ONE_MINUS_SRC_ALPHA", "SRC_COLOR"],
     ["CONSTANT", "CONSTANT"], ["SRC_ALPHA", "SRC_ALPHA"], 2, 4),
    ("ADD_SIGNED", "ADD_SIGNED", ["TEXTURE", "CONSTANT"], ["SRC_COLOR", "SRC_ALPHA"],
     ["TEXTURE", "PRIMARY_COLOR"], ["SRC_ALPHA", "SRC_ALPHA"], 1, 1),
    ("ADD_SIGNED", "ADD_SIGNED", ["PREVIOUS", "TEXTURE0"], ["SRC_COLOR", "ONE_MINUS_SRC_COLOR"],
     ["PREVIOUS", "TEXTURE"], ["SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"], 2, 2),
    ("INTERPOLATE", "INTERPOLATE", ["TEXTURE", "PREVIOUS", "CONSTANT"],
     ["SRC_COLOR", "SRC_COLOR", "SRC_ALPHA"], ["TEXTURE", "PRIMARY_COLOR", "TEXTURE0"],
     ["SRC_ALPHA", "SRC_ALPHA", "SRC_ALPHA"], 1, 1),
    ("INTERPOLATE", "INTERPOLATE", ["CONSTANT", "TEXTURE0", "TEXTURE"],
     ["SRC_COLOR", "SRC_COLOR", "ONE_MINUS_SRC_COLOR"], ["CONSTANT", "PREVIOUS", "TEXTURE"],
     ["ONE_MINUS_SRC_ALPHA", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"], 1, 1),
    ("SUBTRACT", "SUBTRACT", ["TEXTURE", "PREVIOUS"], ["SRC_COLOR", "SRC_COLOR"],
     ["CONSTANT", "TEXTURE"], ["SRC_ALPHA", "SRC_ALPHA"], 4, 1),
    ("SUBTRACT", "SUBTRACT", ["PRIMARY_COLOR", "TEXTURE0"], ["SRC_COLOR", "SRC_COLOR"],
     ["TEXTURE0", "PRIMARY_COLOR"], ["SRC_ALPHA", "SRC_ALPHA"], 1, 2),
    ("DOT3_RGB", "REPLACE", ["TEXTURE", "CONSTANT"], ["SRC_COLOR", "SRC_COLOR"],
     ["PRIMARY_COLOR"], ["SRC_ALPHA"], 1, 1),
    ("DOT3_RGB", "MODULATE", ["TEXTURE0", "PRIMARY_COLOR"], ["SRC_COLOR", "ONE_MINUS_SRC_COLOR"],
     ["TEXTURE", "CONSTANT"], ["SRC_ALPHA", "SRC_ALPHA"], 2, 1),
    ("DOT3_RGBA", "REPLACE", ["TEXTURE", "PRIMARY_COLOR"], ["SRC_COLOR", "SRC_COLOR"],
     ["CONSTANT"], ["SRC_ALPHA"], 1, 4),
    ("DOT3_RGBA", "REPLACE", ["CONSTANT", "TEXTURE0"], ["SRC_COLOR", "SRC_COLOR"],
     ["TEXTURE"], ["SRC_ALPHA"], 4, 1),
]


def set_combine(gl, rgb_func, a_func, srgb, orgb, sa, oa, rgb_scale, a_scale):
    E = gl.GL_TEXTURE_ENV
    gl.glTexEnvi(E, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    gl.glTexEnvi(E, gl.GL_COMBINE_RGB, getattr(gl, "GL_" + rgb_func))
    gl.glTexEnvi(E, gl.GL_COMBINE_ALPHA, getattr(gl, "GL_" + a_func))
    for k, (s, o) in enumerate(zip(srgb, orgb)):
        gl.glTexEnvi(E, getattr(gl, "GL_SOURCE%d_RGB" % k), getattr(gl, "GL_" + s))
        gl.glTexEnvi(E, getattr(gl, "GL_OPERAND%d_RGB" % k), getattr(gl, "GL_" + o))
    for k, (s, o) in enumerate(zip(sa, oa)):
        gl.glTexEnvi(E, getattr(gl, "GL_SOURCE%d_ALPHA" % k), getattr(gl, "GL_" + s))
        gl.glTexEnvi(E, getattr(gl, "GL_OPERAND%d_ALPHA" % k), getattr(gl, "GL_" + o))
    gl.glTexEnvf(E, gl.GL_RGB_SCALE, rgb_scale)
    gl.glTexEnvf(E, gl.GL_ALPHA_SCALE, a_scale)
    gl.glTexEnvfv(E, gl.GL_TEXTURE_ENV_COLOR, list(CC))


@pytest.mark.parametrize("case", COMBINE_CASES, ids=lambda c: "%s-%s-%s" % (c[0], c[2][0], c[6]))
def test_combine_on_second_unit(gl, case):
    """Unit 0: RGBA texel T0 in MODULATE; unit 1: T1 with GL_COMBINE.  Unit 1's PREVIOUS
    is unit 0's result, TEXTURE0 unit 0's texel (the crossbar), TEXTURE and TEXTURE1
    its own."""
    texture_1x1(gl, "RGBA", 0, T0[0], T0[1])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    texture_1x1(gl, "RGBA", 1, T1[0], T1[1])
    set_combine(gl, *case)
    draw(gl)
    prev = (CF[:3] * T0[0], CF[3] * T0[1])
    sources = {"TEXTURE": T1, "TEXTURE1": T1, "TEXTURE0": T0, "CONSTANT": (CC[:3], CC[3]),
               "PRIMARY_COLOR": (CF[:3], CF[3]), "PREVIOUS": prev}
    want = unorm8(combine_expected(*case, sources))
    got = read_rgba(gl)
    assert np.abs(got - want).max() <= 1, (got, want)
    assert gl.glGetError() == gl.GL_NO_ERROR


@pytest.mark.parametrize("case", COMBINE_CASES[::2], ids=lambda c: "%s-%s" % (c[0], c[2][0]))
def test_combine_on_first_unit_previous_is_primary(gl, case):
    """On unit 0 PREVIOUS is the primary colour; TEXTURE1 (enabled) reads unit 1's texel."""
    texture_1x1(gl, "RGBA", 1, T1[0], T1[1])
    texture_1x1(gl, "RGBA", 0, T0[0], T0[1])
    set_combine(gl, *case)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    # unit 1 passes unit 0's result through (COMBINE, REPLACE with PREVIOUS)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_REPLACE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, gl.GL_REPLACE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_PREVIOUS)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_ALPHA, gl.GL_PREVIOUS)
    draw(gl)
    sources = {"TEXTURE": T0, "TEXTURE0": T0, "TEXTURE1": T1, "CONSTANT": (CC[:3], CC[3]),
               "PRIMARY_COLOR": (CF[:3], CF[3]), "PREVIOUS": (CF[:3], CF[3])}
    want = unorm8(combine_expected(*case, sources))
    got = read_rgba(gl)
    assert np.abs(got - want).max() <= 1, (got, want)


def test_combine_referencing_a_disabled_unit_is_as_if_disabled(gl):
    """§3.8.13: an environment naming TEXTUREn of a disabled unit leaves the fragment as
    if texturing were off on this unit (unit 0's result passes)."""
    texture_1x1(gl, "RGBA", 0, T0[0], T0[1])
    set_combine(gl, "MODULATE", "MODULATE", ["TEXTURE", "TEXTURE2"], ["SRC_COLOR", "SRC_COLOR"],
                ["TEXTURE", "TEXTURE2"], ["SRC_ALPHA", "SRC_ALPHA"], 1, 1)
    draw(gl)
    assert np.abs(read_rgba(gl) - unorm8(CF)).max() <= 1


def test_four_units_chain_in_order(gl):
    """MODULATE (RGBA) -> ADD (LUMINANCE) -> DECAL (RGBA) -> BLEND (INTENSITY): each unit
    combines the previous one's result (§3.8.13), each with its own 2x2 texture and
    coordinates from glMultiTexCoord picking a different texel."""
    assert int(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_UNITS)) >= 4
    rng = np.random.default_rng(31)
    texels = [rng.integers(0, 256, (2, 2, 4), dtype=np.uint8) for _ in range(4)]
    fmts = [("RGBA", "RGBA"), ("LUMINANCE", "LUMINANCE"), ("RGBA", "RGBA"),
            ("INTENSITY", "LUMINANCE")]
    modes = ["MODULATE", "ADD", "DECAL", "BLEND"]
    env_colour = [0.2, 0.6, 1.0, 0.4]
    picks = [(0, 0), (1, 0), (0, 1), (1, 1)]        # texel (i, j) each unit samples
    for u in range(4):
        gl.glActiveTexture(gl.GL_TEXTURE0 + u)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        internal, fmt = fmts[u]
        comps = {"RGBA": slice(0, 4), "LUMINANCE": slice(0, 1)}[fmt]
        data = np.ascontiguousarray(texels[u][:, :, comps])
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, "GL_" + internal), 2, 2, 0,
                        getattr(gl, "GL_" + fmt), gl.GL_UNSIGNED_BYTE, data)
        for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, "GL_" + modes[u]))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, env_colour)
        gl.glEnable(gl.GL_TEXTURE_2D)
    pixel_ortho(gl)
    gl.glColor4f(*CF)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
        for u, (i, j) in enumerate(picks):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, (i + 0.4) / 2, (j + 0.6) / 2)
        gl.glVertex2f(x, y)
    gl.glEnd()
    t = [texels[u][j, i] / 255.0 for u, (i, j) in enumerate(picks)]
    c, a = CF[:3], CF[3]
    c, a = c * t[0][:3], a * t[0][3]                           # MODULATE, RGBA
    c, a = np.minimum(c + t[1][0], 1), a                       # ADD, LUMINANCE
    c, a = c * (1 - t[2][3]) + t[2][:3] * t[2][3], a           # DECAL, RGBA
    it = t[3][0]                                               # BLEND, INTENSITY
    c, a = c * (1 - it) + np.array(env_colour[:3]) * it, a * (1 - it) + env_colour[3] * it
    want = unorm8(np.append(c, a))
    got = read_rgba(gl)
    assert np.abs(got - want).max() <= 1, (got, want)
    # unit 1 disabled: unit 2 combines unit 0's result directly
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
        for u, (i, j) in enumerate(picks):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, (i + 0.4) / 2, (j + 0.6) / 2)
        gl.glVertex2f(x, y)
    gl.glEnd()
    c, a = CF[:3] * t[0][:3], CF[3] * t[0][3]
    c = c * (1 - t[2][3]) + t[2][:3] * t[2][3]
    c, a = c * (1 - it) + np.array(env_colour[:3]) * it, a * (1 - it) + env_colour[3] * it
    got = read_rgba(gl)
    assert np.abs(got - unorm8(np.append(c, a))).max() <= 1


# Table 3.21: the texture source colour (Cs, As) a combiner sees per base format
CANONICAL = {"ALPHA": ([0, 0, 0], TEX_A), "LUMINANCE": ([TEX_L] * 3, 1.0),
             "LUMINANCE_ALPHA": ([TEX_L] * 3, TEX_A), "INTENSITY": ([TEX_I] * 3, TEX_I),
             "RGB": (list(TEX_RGB), 1.0), "RGBA": (list(TEX_RGB), TEX_A)}


@pytest.mark.parametrize("base", FORMATS)
def test_combine_texture_source_per_base_format(gl, base):
    """GL_COMBINE sees a texture as Table 3.21 maps it: REPLACE of TEXTURE for RGB and
    alpha, and ADD of the primary colour for both (so a missing component shows)."""
    texture_1x1(gl, base)
    set_combine(gl, "REPLACE", "REPLACE", ["TEXTURE"], ["SRC_COLOR"], ["TEXTURE"],
                ["SRC_ALPHA"], 1, 1)
    draw(gl, (0.0, 0.0, 0.0, 0.0))
    cs, as_ = CANONICAL[base]
    assert np.abs(read_rgba(gl) - unorm8(list(cs) + [as_])).max() <= 1
    set_combine(gl, "SUBTRACT", "SUBTRACT", ["PRIMARY_COLOR", "TEXTURE"], ["SRC_COLOR"] * 2,
                ["PRIMARY_COLOR", "TEXTURE"], ["SRC_ALPHA"] * 2, 1, 1)
    draw(gl, (1.0, 1.0, 1.0, 1.0))
    assert np.abs(read_rgba(gl) - unorm8([1 - c for c in cs] + [1 - as_])).max() <= 1
