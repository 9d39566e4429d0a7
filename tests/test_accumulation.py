"""The accumulation buffer (§4.2.4): glAccum's five operations, clamping, scissor, masks.

The oracle is the arithmetic of the spec carried out in linear light: Mesa 22 (the
reference) decodes the colour buffer from sRGB when ACCUM/LOAD read it and encodes when
RETURN writes (engine/accumulation.py), so the expected bytes below are
encode(f(decode(c))) with the IEC 61966-2-1 formulas, computed here independently.
"""
import numpy as np
import pytest

import softgl
from softgl import GL
from softgl.engine import display_list, immediate


def srgb_decode(b):
    c = np.asarray(b, np.float64) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def srgb_encode(x):
    x = np.clip(np.asarray(x, np.float64), 0.0, 1.0)
    s = np.where(x <= 0.0031308, x * 12.92, 1.055 * x ** (1 / 2.4) - 0.055)
    return np.floor(s * 255.0 + 0.5).astype(int)


@pytest.fixture
def acc():
    immediate.reset()
    immediate.in_begin = False
    display_list.replaying = 0
    saved = softgl.ERROR_CHECKING
    softgl.ERROR_CHECKING = False
    softgl.offscreen(16, 8, double=True, accum=True)
    yield GL
    softgl.ERROR_CHECKING = saved


def fill(r, g, b, a=1.0):
    GL.glClearColor(r, g, b, a)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)


def pixel(x=0, y=0):
    data = GL.glReadPixels(x, y, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8)[:4].astype(int)


def image():
    data = GL.glReadPixels(0, 0, 16, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(8, 16, 4).astype(int)


def test_load_return_gives_every_level_back(acc):
    """LOAD 1 then RETURN 1 is the identity for all 256 levels of every channel."""
    for level in range(256):
        c = level / 255.0
        fill(c, c, c, c)
        GL.glAccum(GL.GL_LOAD, 1.0)
        fill(0, 0, 0, 0)
        GL.glAccum(GL.GL_RETURN, 1.0)
        assert list(pixel()) == [level] * 4, level


def test_jittered_average_of_n_passes(acc):
    """N passes of ACCUM 1/N average the passes (in linear light), as scene antialiasing."""
    levels = [0, 40, 90, 200, 255, 17, 128, 64]
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    for v in levels:
        fill(v / 255.0, 0.5, 1.0 - v / 255.0)
        GL.glAccum(GL.GL_ACCUM, 1.0 / len(levels))
    GL.glAccum(GL.GL_RETURN, 1.0)
    got = pixel()
    want_r = srgb_encode(np.mean(srgb_decode(levels)))
    want_b = srgb_encode(np.mean(srgb_decode([255 - v for v in levels])))
    assert abs(got[0] - want_r) <= 1 and abs(got[2] - want_b) <= 1
    assert abs(got[1] - 128) <= 1


@pytest.mark.parametrize("op,value", [("mult", 0.5), ("mult", 0.25), ("add", 0.1),
                                      ("add", -0.1), ("add", -0.5), ("accum", 0.5)])
def test_operations_against_the_formula(acc, op, value):
    rgb = np.array([153, 77, 26])
    fill(*(rgb / 255.0))
    GL.glAccum(GL.GL_LOAD, 1.0)
    lin = srgb_decode(rgb)
    if op == "mult":
        GL.glAccum(GL.GL_MULT, value)
        lin = lin * value
    elif op == "add":
        GL.glAccum(GL.GL_ADD, value)
        lin = lin + value
    else:
        GL.glAccum(GL.GL_ACCUM, value)
        lin = lin * (1 + value)
    GL.glAccum(GL.GL_RETURN, 1.0)
    assert np.abs(pixel()[:3] - srgb_encode(lin)).max() <= 1


def test_clear_accum_value_and_return_scale(acc):
    GL.glClearAccum(0.3, 0.5, -0.2, 1.0)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    GL.glAccum(GL.GL_RETURN, 1.0)
    assert list(pixel()[:3]) == list(srgb_encode([0.3, 0.5, 0.0]))
    GL.glAccum(GL.GL_RETURN, 2.0)          # value scales, result clamps to [0, 1]
    assert list(pixel()[:3]) == list(srgb_encode([0.6, 1.0, 0.0]))
    GL.glAccum(GL.GL_RETURN, -1.0)         # negative results clamp to 0
    assert list(pixel()[:3]) == [0, 0, srgb_encode(0.2)]


def test_values_saturate_at_plus_and_minus_one(acc):
    """Out of [-1, 1] the buffer saturates (Mesa's 16-bit integers would wrap around)."""
    fill(1, 1, 1)
    GL.glAccum(GL.GL_LOAD, 1.0)
    GL.glAccum(GL.GL_ACCUM, 1.0)           # 2.0 -> 1.0
    GL.glAccum(GL.GL_RETURN, 0.5)
    assert list(pixel()[:3]) == list(srgb_encode([0.5] * 3))
    GL.glAccum(GL.GL_ADD, -3.0)            # -> -1.0
    GL.glAccum(GL.GL_RETURN, -0.25)
    assert list(pixel()[:3]) == list(srgb_encode([0.25] * 3))
    GL.glAccum(GL.GL_MULT, 4.0)            # -1 * 4 -> -1
    GL.glAccum(GL.GL_RETURN, -1.0)
    assert list(pixel()[:3]) == [255, 255, 255]


def test_alpha_is_linear(acc):
    fill(0, 0, 0, 0.5)
    GL.glAccum(GL.GL_LOAD, 0.5)
    GL.glAccum(GL.GL_RETURN, 1.0)
    assert abs(pixel()[3] - 64) <= 1


def test_scissor_limits_every_operation(acc):
    fill(1, 1, 1)
    GL.glClearAccum(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(2, 1, 5, 3)
    GL.glAccum(GL.GL_LOAD, 1.0)            # only inside: 1.0
    GL.glDisable(GL.GL_SCISSOR_TEST)
    fill(0, 0, 0)
    GL.glAccum(GL.GL_RETURN, 1.0)
    img = image()
    inside = np.zeros((8, 16), bool)
    inside[1:4, 2:7] = True
    assert (img[inside][:, :3] == 255).all() and (img[~inside][:, :3] == 0).all()
    GL.glEnable(GL.GL_SCISSOR_TEST)        # RETURN and glClear(ACCUM) obey it too
    GL.glScissor(3, 2, 1, 1)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    fill(0.5, 0.5, 0.5)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(0, 0, 4, 8)
    GL.glAccum(GL.GL_RETURN, 1.0)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    img = image()
    assert list(img[2, 3, :3]) == [0, 0, 0]          # cleared accum, returned
    assert list(img[1, 2, :3]) == [255, 255, 255]    # accum 1.0, returned
    assert list(img[1, 5, :3]) == [128, 128, 128]    # outside the RETURN scissor


def test_return_obeys_color_mask_and_draw_buffers(acc):
    fill(0.2, 0.4, 0.6, 1.0)
    GL.glAccum(GL.GL_LOAD, 1.0)
    GL.glDrawBuffer(GL.GL_FRONT_AND_BACK)
    fill(1, 1, 1, 1)
    GL.glColorMask(True, False, True, False)
    GL.glAccum(GL.GL_RETURN, 1.0)
    GL.glColorMask(True, True, True, True)
    for buf in (GL.GL_FRONT, GL.GL_BACK):
        GL.glReadBuffer(buf)
        assert list(pixel()) == [51, 255, 153, 255]


def test_accum_reads_the_read_buffer(acc):
    GL.glDrawBuffer(GL.GL_FRONT)
    fill(1, 0, 0)
    GL.glDrawBuffer(GL.GL_BACK)
    fill(0, 0, 1)
    GL.glReadBuffer(GL.GL_FRONT)
    GL.glAccum(GL.GL_LOAD, 1.0)
    GL.glAccum(GL.GL_RETURN, 1.0)          # into the back buffer
    GL.glReadBuffer(GL.GL_BACK)
    assert list(pixel()[:3]) == [255, 0, 0]


def test_errors_and_buffer_bits(acc):
    assert GL.glGetIntegerv(GL.GL_ACCUM_RED_BITS) == 16
    GL.glAccum(GL.GL_ACCUM + 100, 1.0)
    assert GL.glGetError() == GL.GL_INVALID_ENUM
    fill(0.5, 0.5, 0.5)
    GL.glAccum(GL.GL_LOAD, float("nan"))   # NaN accumulates nothing, never crashes
    GL.glAccum(GL.GL_ADD, float("inf"))
    GL.glAccum(GL.GL_RETURN, float("nan"))
    assert GL.glGetError() == GL.GL_NO_ERROR
    softgl.offscreen(8, 8, accum=False)    # only a framebuffer asked for one has it
    assert GL.glGetIntegerv(GL.GL_ACCUM_RED_BITS) == 0
    GL.glAccum(GL.GL_LOAD, 1.0)
    assert GL.glGetError() == GL.GL_INVALID_OPERATION


def test_glut_accum_display_mode():
    from softgl import GLUT
    GLUT.reset()
    try:
        GLUT.glutInit()
        GLUT.glutInitDisplayMode(GLUT.GLUT_RGB | GLUT.GLUT_ACCUM)
        GLUT.glutInitWindowSize(8, 8)
        GLUT.glutCreateWindow(b"accum")
        assert GLUT.glutGet(GLUT.GLUT_WINDOW_ACCUM_RED_SIZE) == 16
        assert GL.glGetIntegerv(GL.GL_ACCUM_GREEN_BITS) == 16
        GLUT.glutInitDisplayMode(GLUT.GLUT_RGB)
        GLUT.glutCreateWindow(b"no accum")
        assert GLUT.glutGet(GLUT.GLUT_WINDOW_ACCUM_RED_SIZE) == 0
    finally:
        GLUT.reset()
