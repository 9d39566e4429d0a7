"""Texturing errors as Mesa gives them.  Every expected code below was observed on Mesa 22
(llvmpipe, GL 4.5 compatibility profile, driven through PyOpenGL on an EGL pbuffer) for
the same call; the tests need neither Mesa nor PyOpenGL.  Limits that differ between
implementations (MAX_TEXTURE_SIZE: 16384 on llvmpipe) are queried, not assumed.

A failing call must also leave the state alone (§2.5): the image or parameter it would
have set is unchanged.
"""
import math

import numpy as np
import pytest

from softgl import GLU

IMG = np.zeros(64 * 64 * 4, np.uint8)


def err(gl):
    return gl.glGetError()


def name(gl, code):
    return {gl.GL_NO_ERROR: "NO_ERROR", gl.GL_INVALID_ENUM: "INVALID_ENUM",
            gl.GL_INVALID_VALUE: "INVALID_VALUE",
            gl.GL_INVALID_OPERATION: "INVALID_OPERATION"}.get(code, hex(code))


def max_level(gl, pname="GL_MAX_TEXTURE_SIZE"):
    return int(math.log2(int(gl.glGetIntegerv(getattr(gl, pname)))))


def T2(gl, level=0, internal="GL_RGBA", w=4, h=4, border=0, fmt="GL_RGBA",
       typ="GL_UNSIGNED_BYTE", target="GL_TEXTURE_2D", pixels=IMG):
    def v(x):
        return getattr(gl, x) if isinstance(x, str) else x
    return lambda: gl.glTexImage2D(v(target), level, v(internal), w, h, border, v(fmt), v(typ),
                                   pixels)


# (label, call factory, expected error name) -- all observed on Mesa 22
TEX_IMAGE_CASES = [
    ("level -1", lambda gl: T2(gl, level=-1), "INVALID_VALUE"),
    ("level log2(max) + 1", lambda gl: T2(gl, level=max_level(gl) + 1, w=1, h=1), "INVALID_VALUE"),
    ("level log2(max), 1x1", lambda gl: T2(gl, level=max_level(gl), w=1, h=1), "NO_ERROR"),
    ("level log2(max), 2x2", lambda gl: T2(gl, level=max_level(gl), w=2, h=2), "INVALID_VALUE"),
    ("border 2", lambda gl: T2(gl, border=2), "INVALID_VALUE"),
    ("border -1", lambda gl: T2(gl, border=-1), "INVALID_VALUE"),
    ("border 1, width 1", lambda gl: T2(gl, border=1, w=1), "INVALID_VALUE"),
    ("border 1, width 3", lambda gl: T2(gl, border=1, w=3), "NO_ERROR"),
    ("width -1", lambda gl: T2(gl, w=-1), "INVALID_VALUE"),
    ("height -1", lambda gl: T2(gl, h=-1), "INVALID_VALUE"),
    ("width max + 1", lambda gl: T2(gl, w=2 ** max_level(gl) + 1, h=1, pixels=None),
     "INVALID_VALUE"),
    ("width 2 max", lambda gl: T2(gl, w=2 ** (max_level(gl) + 1), h=1, pixels=None),
     "INVALID_VALUE"),
    ("level 1, width max", lambda gl: T2(gl, level=1, w=2 ** max_level(gl), h=1, pixels=None),
     "INVALID_VALUE"),
    ("width 0", lambda gl: T2(gl, w=0, h=0), "NO_ERROR"),
    ("non-power-of-two 3x5", lambda gl: T2(gl, w=3, h=5), "NO_ERROR"),
    ("internal format 0", lambda gl: T2(gl, internal=0), "INVALID_VALUE"),
    ("internal format 5", lambda gl: T2(gl, internal=5), "INVALID_VALUE"),
    ("internal format 0x1234", lambda gl: T2(gl, internal=0x1234), "INVALID_VALUE"),
    ("internal format GL_UNSIGNED_BYTE", lambda gl: T2(gl, internal="GL_UNSIGNED_BYTE"),
     "INVALID_VALUE"),
    ("internal format 3", lambda gl: T2(gl, internal=3), "NO_ERROR"),
    ("format 0x1234", lambda gl: T2(gl, fmt=0x1234), "INVALID_ENUM"),
    ("format GL_RGBA8", lambda gl: T2(gl, fmt="GL_RGBA8"), "INVALID_ENUM"),
    ("format GL_INTENSITY", lambda gl: T2(gl, fmt="GL_INTENSITY"), "INVALID_ENUM"),
    ("format GL_STENCIL_INDEX", lambda gl: T2(gl, fmt="GL_STENCIL_INDEX"), "INVALID_OPERATION"),
    ("type GL_RGBA", lambda gl: T2(gl, typ="GL_RGBA"), "INVALID_ENUM"),
    ("type 0x1234", lambda gl: T2(gl, typ=0x1234), "INVALID_ENUM"),
    ("type GL_BITMAP", lambda gl: T2(gl, typ="GL_BITMAP"), "INVALID_ENUM"),
    ("RGB with 4_4_4_4", lambda gl: T2(gl, fmt="GL_RGB", typ="GL_UNSIGNED_SHORT_4_4_4_4"),
     "INVALID_OPERATION"),
    ("RGBA with 5_6_5", lambda gl: T2(gl, typ="GL_UNSIGNED_SHORT_5_6_5"), "INVALID_OPERATION"),
    ("LUMINANCE with 3_3_2", lambda gl: T2(gl, fmt="GL_LUMINANCE", typ="GL_UNSIGNED_BYTE_3_3_2"),
     "INVALID_OPERATION"),
    ("RGB with 3_3_2", lambda gl: T2(gl, fmt="GL_RGB", typ="GL_UNSIGNED_BYTE_3_3_2"), "NO_ERROR"),
    ("depth internal, RGBA data", lambda gl: T2(gl, internal="GL_DEPTH_COMPONENT"),
     "INVALID_OPERATION"),
    ("RGBA internal, depth data", lambda gl: T2(gl, fmt="GL_DEPTH_COMPONENT", typ="GL_FLOAT"),
     "INVALID_OPERATION"),
    ("target GL_TEXTURE_1D", lambda gl: T2(gl, target="GL_TEXTURE_1D"), "INVALID_ENUM"),
    ("target GL_TEXTURE_CUBE_MAP", lambda gl: T2(gl, target="GL_TEXTURE_CUBE_MAP"),
     "INVALID_ENUM"),
    ("cube face 4x2", lambda gl: T2(gl, target="GL_TEXTURE_CUBE_MAP_POSITIVE_X", h=2),
     "INVALID_VALUE"),
    ("1D level -1", lambda gl: lambda: gl.glTexImage1D(
        gl.GL_TEXTURE_1D, -1, gl.GL_RGBA, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG),
     "INVALID_VALUE"),
    ("1D border 2", lambda gl: lambda: gl.glTexImage1D(
        gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 4, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG),
     "INVALID_VALUE"),
    ("1D internal format 0", lambda gl: lambda: gl.glTexImage1D(
        gl.GL_TEXTURE_1D, 0, 0, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG), "INVALID_VALUE"),
    ("1D width -1", lambda gl: lambda: gl.glTexImage1D(
        gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, -1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG),
     "INVALID_VALUE"),
    ("1D width max + 1", lambda gl: lambda: gl.glTexImage1D(
        gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2 ** max_level(gl) + 1, 0, gl.GL_RGBA,
        gl.GL_UNSIGNED_BYTE, None), "INVALID_VALUE"),
    ("3D depth -1", lambda gl: lambda: gl.glTexImage3D(
        gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 4, 4, -1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG),
     "INVALID_VALUE"),
    ("3D depth max + 1", lambda gl: lambda: gl.glTexImage3D(
        gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 1, 1, 2 ** max_level(gl, "GL_MAX_3D_TEXTURE_SIZE") + 1,
        0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None), "INVALID_VALUE"),
    ("3D level log2(max) + 1", lambda gl: lambda: gl.glTexImage3D(
        gl.GL_TEXTURE_3D, max_level(gl, "GL_MAX_3D_TEXTURE_SIZE") + 1, gl.GL_RGBA, 1, 1, 1, 0,
        gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG), "INVALID_VALUE"),
]


@pytest.mark.parametrize("label,factory,expected", TEX_IMAGE_CASES, ids=[c[0] for c in TEX_IMAGE_CASES])
def test_tex_image_errors(gl, label, factory, expected):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
    gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
    # a defined 2x2 level 0 that a failing call must leave alone
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 2, 2, 0, gl.GL_LUMINANCE,
                    gl.GL_UNSIGNED_BYTE, np.full(4, 7, np.uint8))
    assert err(gl) == gl.GL_NO_ERROR
    factory(gl)()
    assert name(gl, err(gl)) == expected
    if expected != "NO_ERROR" and label.startswith(("level -1", "border", "width", "height",
                                                     "internal", "format", "type", "RGB",
                                                     "LUMINANCE", "depth", "RGBA")):
        assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH) == 2
        assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_INTERNAL_FORMAT) \
            == gl.GL_LUMINANCE


def S2(gl, level=0, x=0, y=0, w=1, h=1, fmt="GL_RGBA", typ="GL_UNSIGNED_BYTE"):
    def v(a):
        return getattr(gl, a) if isinstance(a, str) else a
    return lambda: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, level, x, y, w, h, v(fmt), v(typ), IMG)


SUB_IMAGE_CASES = [
    ("inside", lambda gl: S2(gl, x=1, y=1, w=2, h=2), "NO_ERROR"),
    ("x + w > width", lambda gl: S2(gl, x=3, w=2, h=2), "INVALID_VALUE"),
    ("y + h > height", lambda gl: S2(gl, y=3, w=2, h=2), "INVALID_VALUE"),
    ("x -1", lambda gl: S2(gl, x=-1, w=2, h=2), "INVALID_VALUE"),
    ("width -1", lambda gl: S2(gl, w=-1, h=2), "INVALID_VALUE"),
    ("empty at the far edge", lambda gl: S2(gl, x=4, y=4, w=0, h=0), "NO_ERROR"),
    ("undefined level 1", lambda gl: S2(gl, level=1), "INVALID_OPERATION"),
    ("level -1", lambda gl: S2(gl, level=-1), "INVALID_VALUE"),
    ("format 0x1234", lambda gl: S2(gl, fmt=0x1234), "INVALID_ENUM"),
    ("RGB with 4_4_4_4", lambda gl: S2(gl, fmt="GL_RGB", typ="GL_UNSIGNED_SHORT_4_4_4_4"),
     "INVALID_OPERATION"),
    ("depth data into RGBA", lambda gl: S2(gl, fmt="GL_DEPTH_COMPONENT", typ="GL_FLOAT"),
     "INVALID_OPERATION"),
    ("1D texture without image", lambda gl: lambda: gl.glTexSubImage1D(
        gl.GL_TEXTURE_1D, 0, 0, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG), "INVALID_OPERATION"),
    ("copy sub outside", lambda gl: lambda: gl.glCopyTexSubImage2D(
        gl.GL_TEXTURE_2D, 0, 3, 3, 0, 0, 2, 2), "INVALID_VALUE"),
    ("copy border 2", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 4, 4, 2), "INVALID_VALUE"),
    ("copy width -1", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, -1, 4, 0), "INVALID_VALUE"),
    ("copy level -1", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, -1, gl.GL_RGBA, 0, 0, 4, 4, 0), "INVALID_VALUE"),
    ("copy internal format 0x1234", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0), "INVALID_ENUM"),
    ("copy internal format 5", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, 5, 0, 0, 4, 4, 0), "INVALID_ENUM"),
    ("copy internal format 3", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, 3, 0, 0, 4, 4, 0), "INVALID_ENUM"),
    ("copy internal format 0", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 0), "INVALID_ENUM"),
    ("copy 1D internal format 0x1234", lambda gl: lambda: gl.glCopyTexImage1D(
        gl.GL_TEXTURE_1D, 0, 0x1234, 0, 0, 4, 0), "INVALID_ENUM"),
    # the order: border before the internal format, the internal format before the width
    ("copy border 2 and bad format", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 2), "INVALID_VALUE"),
    ("copy width -1 and bad format", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, 0x1234, 0, 0, -1, 4, 0), "INVALID_ENUM"),
    ("copy bad target and bad format", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_1D, 0, 0x1234, 0, 0, 4, 4, 0), "INVALID_ENUM"),
    ("copy internal format RGB", lambda gl: lambda: gl.glCopyTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, 0, 4, 4, 0), "NO_ERROR"),
]


@pytest.mark.parametrize("label,factory,expected", SUB_IMAGE_CASES, ids=[c[0] for c in SUB_IMAGE_CASES])
def test_sub_image_and_copy_errors(gl, label, factory, expected):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
    texels = np.arange(64, dtype=np.uint8)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    texels)
    assert err(gl) == gl.GL_NO_ERROR
    factory(gl)()
    assert name(gl, err(gl)) == expected
    if expected != "NO_ERROR" and not label.startswith("copy "):
        back = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA,
                                              gl.GL_UNSIGNED_BYTE), np.uint8)
        assert (back == texels).all()                  # the image is untouched


def P(gl, pname, value, target="GL_TEXTURE_2D", func="glTexParameteri"):
    def v(a):
        return getattr(gl, a) if isinstance(a, str) else a
    return lambda: getattr(gl, func)(v(target), v(pname), v(value))


PARAM_CASES = [
    ("bad pname", lambda gl: P(gl, 0x1234, "GL_LINEAR"), "INVALID_ENUM"),
    ("bad target", lambda gl: P(gl, "GL_TEXTURE_MIN_FILTER", "GL_LINEAR", target=0x1234),
     "INVALID_ENUM"),
    ("MIN_FILTER REPEAT", lambda gl: P(gl, "GL_TEXTURE_MIN_FILTER", "GL_REPEAT"), "INVALID_ENUM"),
    ("MAG_FILTER LINEAR_MIPMAP_LINEAR",
     lambda gl: P(gl, "GL_TEXTURE_MAG_FILTER", "GL_LINEAR_MIPMAP_LINEAR"), "INVALID_ENUM"),
    ("WRAP_S LINEAR", lambda gl: P(gl, "GL_TEXTURE_WRAP_S", "GL_LINEAR"), "INVALID_ENUM"),
    ("WRAP_R 0", lambda gl: P(gl, "GL_TEXTURE_WRAP_R", 0), "INVALID_ENUM"),
    ("WRAP_S 10497.5 (float)", lambda gl: P(gl, "GL_TEXTURE_WRAP_S", 10497.5,
                                            func="glTexParameterf"), "INVALID_ENUM"),
    ("COMPARE_MODE LINEAR", lambda gl: P(gl, "GL_TEXTURE_COMPARE_MODE", "GL_LINEAR"),
     "INVALID_ENUM"),
    ("BORDER_COLOR through glTexParameteri", lambda gl: P(gl, "GL_TEXTURE_BORDER_COLOR", 0),
     "INVALID_ENUM"),
    ("BASE_LEVEL -1", lambda gl: P(gl, "GL_TEXTURE_BASE_LEVEL", -1), "INVALID_VALUE"),
    ("MAX_LEVEL -1", lambda gl: P(gl, "GL_TEXTURE_MAX_LEVEL", -1), "INVALID_VALUE"),
    ("MAX_ANISOTROPY 0.5", lambda gl: P(gl, 0x84FE, 0.5, func="glTexParameterf"),
     "INVALID_VALUE"),
    ("MIN_LOD -5", lambda gl: P(gl, "GL_TEXTURE_MIN_LOD", -5.0, func="glTexParameterf"),
     "NO_ERROR"),
    ("PRIORITY 2", lambda gl: P(gl, "GL_TEXTURE_PRIORITY", 2.0, func="glTexParameterf"),
     "NO_ERROR"),
]


@pytest.mark.parametrize("label,factory,expected", PARAM_CASES, ids=[c[0] for c in PARAM_CASES])
def test_tex_parameter_errors(gl, label, factory, expected):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    before = {p: gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, p) for p in (
        gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER, gl.GL_TEXTURE_WRAP_S,
        gl.GL_TEXTURE_WRAP_R, gl.GL_TEXTURE_BASE_LEVEL, gl.GL_TEXTURE_MAX_LEVEL)}
    factory(gl)()
    assert name(gl, err(gl)) == expected
    if expected != "NO_ERROR":
        for p, v in before.items():
            assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, p) == v


def test_bind_texture_errors(gl):
    a, b = gl.glGenTextures(2)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    assert err(gl) == gl.GL_NO_ERROR
    for target in (gl.GL_TEXTURE_3D, gl.GL_TEXTURE_1D, gl.GL_TEXTURE_CUBE_MAP):
        gl.glBindTexture(target, a)                       # a is a 2D texture now
        assert name(gl, err(gl)) == "INVALID_OPERATION"
    gl.glBindTexture(gl.GL_TEXTURE_1D, b)
    assert err(gl) == gl.GL_NO_ERROR
    gl.glBindTexture(gl.GL_TEXTURE_2D, b)
    assert name(gl, err(gl)) == "INVALID_OPERATION"
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == a   # the failed bind changed nothing
    gl.glBindTexture(0x1234, b)
    assert name(gl, err(gl)) == "INVALID_ENUM"
    gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 77)                   # an unused name becomes a texture
    assert err(gl) == gl.GL_NO_ERROR
    assert gl.glIsTexture(77)


def test_gen_and_delete_negative_count(gl):
    gl.glGenTextures(-1)
    assert name(gl, err(gl)) == "INVALID_VALUE"
    gl.glDeleteTextures(-1, [])
    assert name(gl, err(gl)) == "INVALID_VALUE"


def E(gl, target, pname, value, func="glTexEnvi"):
    def v(a):
        return getattr(gl, a) if isinstance(a, str) else a
    return lambda: getattr(gl, func)(v(target), v(pname), v(value))


ENV_CASES = [
    ("mode LINEAR", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_LINEAR"),
     "INVALID_ENUM"),
    ("bad target", lambda gl: E(gl, 0x1234, "GL_TEXTURE_ENV_MODE", "GL_MODULATE"),
     "INVALID_ENUM"),
    ("bad pname", lambda gl: E(gl, "GL_TEXTURE_ENV", 0x1234, "GL_MODULATE"), "INVALID_ENUM"),
    ("RGB_SCALE 3", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_RGB_SCALE", 3.0, "glTexEnvf"),
     "INVALID_VALUE"),
    ("ALPHA_SCALE 0.5", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_ALPHA_SCALE", 0.5, "glTexEnvf"),
     "INVALID_VALUE"),
    ("COMBINE_ALPHA DOT3_RGB", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_COMBINE_ALPHA",
                                            "GL_DOT3_RGB"), "INVALID_ENUM"),
    ("COMBINE_RGB DECAL", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_DECAL"),
     "INVALID_ENUM"),
    ("SOURCE0_RGB LINEAR", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_SOURCE0_RGB", "GL_LINEAR"),
     "INVALID_ENUM"),
    ("OPERAND0_ALPHA SRC_COLOR", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_OPERAND0_ALPHA",
                                              "GL_SRC_COLOR"), "INVALID_ENUM"),
    ("OPERAND0_RGB ONE", lambda gl: E(gl, "GL_TEXTURE_ENV", "GL_OPERAND0_RGB", "GL_ONE"),
     "INVALID_ENUM"),
    ("FILTER_CONTROL LOD_BIAS", lambda gl: E(gl, "GL_TEXTURE_FILTER_CONTROL",
                                             "GL_TEXTURE_LOD_BIAS", 1.0, "glTexEnvf"), "NO_ERROR"),
    ("FILTER_CONTROL ENV_MODE", lambda gl: E(gl, "GL_TEXTURE_FILTER_CONTROL",
                                             "GL_TEXTURE_ENV_MODE", 1.0, "glTexEnvf"),
     "INVALID_ENUM"),
    ("gen SPHERE_MAP on R", lambda gl: E(gl, "GL_R", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP",
                                         "glTexGeni"), "INVALID_ENUM"),
    ("gen NORMAL_MAP on Q", lambda gl: E(gl, "GL_Q", "GL_TEXTURE_GEN_MODE", "GL_NORMAL_MAP",
                                         "glTexGeni"), "INVALID_ENUM"),
    ("gen REFLECTION_MAP on R", lambda gl: E(gl, "GL_R", "GL_TEXTURE_GEN_MODE",
                                             "GL_REFLECTION_MAP", "glTexGeni"), "NO_ERROR"),
    ("gen bad coordinate", lambda gl: E(gl, 0x1234, "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR",
                                        "glTexGeni"), "INVALID_ENUM"),
    ("gen mode LINEAR", lambda gl: E(gl, "GL_S", "GL_TEXTURE_GEN_MODE", "GL_LINEAR",
                                     "glTexGeni"), "INVALID_ENUM"),
    ("gen bad pname", lambda gl: E(gl, "GL_S", 0x1234, "GL_OBJECT_LINEAR", "glTexGeni"),
     "INVALID_ENUM"),
]


@pytest.mark.parametrize("label,factory,expected", ENV_CASES, ids=[c[0] for c in ENV_CASES])
def test_tex_env_and_gen_errors(gl, label, factory, expected):
    factory(gl)()
    assert name(gl, err(gl)) == expected
    if expected != "NO_ERROR":
        assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE
        assert gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE) == gl.GL_EYE_LINEAR


def test_level_parameter_query_errors(gl):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, -1, gl.GL_TEXTURE_WIDTH)
    assert name(gl, err(gl)) == "INVALID_VALUE"
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, 0x1234)
    assert name(gl, err(gl)) == "INVALID_ENUM"
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, 0x1234)
    assert name(gl, err(gl)) == "INVALID_ENUM"


# ----------------------------------------------------------------------------- GLU
def levels(gl):
    out = []
    for lv in range(8):
        w = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, lv, gl.GL_TEXTURE_WIDTH))
        h = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, lv, gl.GL_TEXTURE_HEIGHT))
        if w == 0:
            break
        out.append((w, h))
    return out


def test_build2d_mipmaps_levels_and_box_filter(gl):
    """4x4 RGB: levels 4x4, 2x2, 1x1 (as on Mesa), each texel the rounded mean
    (a + b + c + d + 2) // 4 of the 2x2 block above it (libGLU's box filter)."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    img = np.arange(4 * 4 * 3, dtype=np.uint8)
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 4, 4, gl.GL_RGB,
                                 gl.GL_UNSIGNED_BYTE, img) == 0
    assert err(gl) == gl.GL_NO_ERROR
    assert levels(gl) == [(4, 4), (2, 2), (1, 1)]
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    level = img.reshape(4, 4, 3).astype(int)
    for lv in (1, 2):
        level = (level[0::2, 0::2] + level[1::2, 0::2] + level[0::2, 1::2] + level[1::2, 1::2]
                 + 2) // 4
        back = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, lv, gl.GL_RGB,
                                              gl.GL_UNSIGNED_BYTE), np.uint8)
        assert back.tolist() == level.reshape(-1).tolist()
    assert level.reshape(-1).tolist() == [23, 24, 25]        # Mesa's level 2 of this image


def test_build2d_mipmaps_non_power_of_two_and_errors(gl):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    img = np.arange(5 * 3 * 4, dtype=np.uint8)
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, 5, 3, gl.GL_RGBA,
                                 gl.GL_UNSIGNED_BYTE, img) == 0
    assert levels(gl) == [(4, 4), (2, 2), (1, 1)]           # as Mesa's libGLU scales 5x3
    small = np.zeros(48, np.uint8)
    # return codes observed on Mesa 22's libGLU; no GL error from these
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 0, 4, gl.GL_RGB,
                                 gl.GL_UNSIGNED_BYTE, small) == GLU.GLU_INVALID_VALUE == 100901
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 4, 4, 0x1234,
                                 gl.GL_UNSIGNED_BYTE, small) == GLU.GLU_INVALID_ENUM == 100900
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 4, 4, gl.GL_RGB, 0x1234,
                                 small) == GLU.GLU_INVALID_ENUM
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 4, 4, gl.GL_RGBA,
                                 gl.GL_UNSIGNED_SHORT_5_6_5, small) == \
        GLU.GLU_INVALID_OPERATION == 100904
    assert err(gl) == gl.GL_NO_ERROR
    # a bad internal format reaches glTexImage2D: GLU returns 0, GL records INVALID_VALUE
    assert GLU.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, 0x1234, 4, 4, gl.GL_RGB,
                                 gl.GL_UNSIGNED_BYTE, small) == 0
    assert name(gl, err(gl)) == "INVALID_VALUE"
