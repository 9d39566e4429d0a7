"""The accumulation buffer (§4.2.4): glAccum's five operations and glClear of the buffer.

The buffer holds 16-bit signed normalized values per channel (value = stored / 32767, range
[-1, 1]), as Mesa's accumulation renderbuffer does, so GL_ACCUM_*_BITS are 16 and images
agree with Mesa's to the last bit in range.  Where Mesa's 16-bit integers wrap around on
overflow (the spec leaves out-of-range results undefined), softgl saturates at -1 and +1.

    ACCUM  a += value * c        c: the colour buffer selected by glReadBuffer
    LOAD   a  = value * c
    ADD    a += value
    MULT   a *= value
    RETURN every draw buffer = clamp(value * a, 0, 1), through the colour write mask

All five act only inside the scissor box (when enabled).

Mesa 22 (the reference, llvmpipe and softpipe alike) treats the window's colour buffer as
sRGB-encoded in glAccum: red, green and blue are decoded to linear light when ACCUM and LOAD
read them and encoded again when RETURN writes them (alpha stays linear).  The buffer thus
averages in linear light — jittered antialiasing and motion blur come out gamma-correct —
and glClearAccum(0.3, ...) followed by RETURN gives 0.584, not 0.3.  softgl does the same
(LINEAR_LIGHT) so that programs look as on Mesa; a LOAD followed by a RETURN still gives the
colour back unchanged.
"""
import functools
import math

import numpy as np
from numba import njit, prange

from softgl.GL import constants as C

SNORM_MAX = 32767                  # the stored value of +1.0
ACCUM_BITS = 16
LINEAR_LIGHT = True                # decode/encode sRGB at the colour buffer, as Mesa 22
_JIT = dict(cache=True, error_model="numpy", nogil=True)
_PAR = dict(cache=True, error_model="numpy", parallel=True)
# below this |value * 32767| the integer tables are exact (larger values saturate anyway
# but are left to the float kernel, as are NaN and infinities)
_TABLE_LIMIT = 2.0 ** 40


def _srgb_decode_table():
    """Linear light of each 8-bit sRGB code (IEC 61966-2-1)."""
    c = np.arange(256) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _srgb_encode(x):
    x = np.clip(x, 0.0, 1.0)
    return np.where(x <= 0.0031308, x * 12.92, 1.055 * x ** (1 / 2.4) - 0.055)


# 8-bit code -> accumulation units per channel (alpha linear), and the inverse on a fine
# grid of accumulation values: RETURN looks the byte up by the clamped value in buffer units
_IDENTITY = np.arange(256) / 255.0
DECODE = np.stack([_srgb_decode_table()] * 3 + [_IDENTITY]).astype(np.float64)   # (4, 256)
ENCODE = np.floor(_srgb_encode(np.arange(SNORM_MAX + 1) / SNORM_MAX) * 255.0
                  + 0.5).astype(np.uint8)                                       # (32768,)
LINEAR = np.stack([_IDENTITY] * 4).astype(np.float64)
_NO_ENCODE = np.zeros(1, np.uint8)


def allocate(height, width):
    """A cleared accumulation buffer of (height, width, 4) int16."""
    return np.zeros((height, width, 4), np.int16)


@njit(inline="always", **_JIT)
def _saturate(v):
    """A real number of buffer units rounded to nearest and clamped to [-32767, 32767]."""
    if not (v == v):              # NaN (from a NaN value argument) accumulates nothing
        return 0
    if v >= SNORM_MAX:
        return SNORM_MAX
    if v <= -SNORM_MAX:
        return -SNORM_MAX
    return np.int64(np.floor(v + 0.5))


@njit(**_JIT)
def _accumulate(acc, color, x0, y0, x1, y1, scale, load, decode):
    """a = (load ? 0 : a) + scale * decode[c][colour byte], scale = value * 32767.
    The general case (any scale, NaN and infinities included)."""
    for y in range(y0, y1):
        for x in range(x0, x1):
            for c in range(4):
                v = scale * decode[c, color[y, x, c]]
                if not load:
                    v += acc[y, x, c]
                acc[y, x, c] = _saturate(v)


@njit(**_PAR)
def _accumulate_table(acc, color, x0, y0, x1, y1, table, load):
    """The same with the addend per channel and colour byte precomputed as a whole number
    of buffer units, table[c, byte] = round(scale * decode[c, byte]): since a is a whole
    number, round(a + t) = a + round(t), so only integer additions and clamps remain."""
    for y in prange(y0, y1):
        for x in range(x0, x1):
            for c in range(4):
                v = table[c, color[y, x, c]]
                if not load:
                    v += acc[y, x, c]
                acc[y, x, c] = min(max(v, -SNORM_MAX), SNORM_MAX)


def _addend_table(scale, decode):
    """round(scale * decode) as int64 (4, 256), rounding half up as _saturate does."""
    return np.floor(scale * decode + 0.5).astype(np.int64)


@njit(**_JIT)
def _scale_bias(acc, x0, y0, x1, y1, mult, add):
    for y in range(y0, y1):
        for x in range(x0, x1):
            for c in range(4):
                acc[y, x, c] = _saturate(acc[y, x, c] * mult + add)


@njit(**_JIT)
def _return(acc, colors, bufs, x0, y0, x1, y1, value, writemask, has_alpha, encode):
    """Colour bytes from value * a clamped to [0, 1]: alpha (and, without encode, every
    channel) rounded to 8 bits, red, green, blue through the encode table otherwise."""
    srgb = encode.shape[0] > 1
    for y in range(y0, y1):
        for x in range(x0, x1):
            for c in range(4):
                if not writemask[c]:
                    continue
                if c == 3 and not has_alpha:
                    v = 255
                else:
                    f = acc[y, x, c] * value          # in buffer units, 32767 = 1.0
                    if not (f > 0.0):
                        f = 0.0
                    elif f > SNORM_MAX:
                        f = SNORM_MAX
                    if srgb and c < 3:
                        v = encode[np.int64(f + 0.5)]
                    else:
                        v = np.int64(f * (255.0 / SNORM_MAX) + 0.5)
                for k in range(bufs.shape[0]):
                    colors[bufs[k], y, x, c] = v


@njit(**_PAR)
def _return_table(acc, out, x0, y0, x1, y1, table, writemask):
    """RETURN into one colour buffer out (H, W, 4) by lookup: table[c, a + 32768] is the
    byte _return computes for the stored value a in channel c (see _return_bytes)."""
    all_channels = writemask[0] and writemask[1] and writemask[2] and writemask[3]
    for y in prange(y0, y1):
        if all_channels:
            for x in range(x0, x1):
                out[y, x, 0] = table[0, np.int64(acc[y, x, 0]) + 32768]
                out[y, x, 1] = table[1, np.int64(acc[y, x, 1]) + 32768]
                out[y, x, 2] = table[2, np.int64(acc[y, x, 2]) + 32768]
                out[y, x, 3] = table[3, np.int64(acc[y, x, 3]) + 32768]
        else:
            for x in range(x0, x1):
                for c in range(4):
                    if writemask[c]:
                        out[y, x, c] = table[c, np.int64(acc[y, x, c]) + 32768]


@functools.lru_cache(maxsize=8)
def _return_bytes(value, has_alpha, linear_light):
    """For every stored value a in [-32768, 32767] the byte RETURN writes, per channel: the
    arithmetic of _return, vectorised ((4, 65536) uint8; cached, never written to)."""
    encode = ENCODE if linear_light else _NO_ENCODE
    stored = np.arange(-32768, 32768, dtype=np.float64)
    f = stored * value                                    # in buffer units, 32767 = 1.0
    f = np.where(f > 0.0, np.minimum(f, float(SNORM_MAX)), 0.0)   # NaN -> 0 as in _return
    linear = np.floor(f * (255.0 / SNORM_MAX) + 0.5).astype(np.uint8)
    table = np.empty((4, 65536), np.uint8)
    rgb = encode[np.floor(f + 0.5).astype(np.int64)] if encode.shape[0] > 1 else linear
    table[0] = table[1] = table[2] = rgb
    table[3] = linear if has_alpha else 255
    return table


def clear(fb, rect, value):
    """glClear(GL_ACCUM_BUFFER_BIT) inside rect = (x0, y0, x1, y1) to the RGBA value."""
    x0, y0, x1, y1 = rect
    stored = [int(np.floor(min(1.0, max(-1.0, float(c))) * SNORM_MAX + 0.5)) for c in value]
    fb.accum[y0:y1, x0:x1] = np.array(stored, np.int16)


def accum(ctx, op, value):
    """glAccum(op, value) on the current framebuffer (op already validated)."""
    from softgl.engine.pipeline import scissor_rect
    fb = ctx.framebuffer
    st = ctx.state
    x0, y0, x1, y1 = scissor_rect(ctx)
    if x1 <= x0 or y1 <= y0:
        return
    value = float(value)
    if op in (C.GL_ACCUM, C.GL_LOAD):
        bufs = fb.buffers_of(st.read_buffer) or []
        if not bufs:
            return
        scale = value * SNORM_MAX
        decode = DECODE if LINEAR_LIGHT else LINEAR
        if math.isfinite(scale) and abs(scale) < _TABLE_LIMIT:
            _accumulate_table(fb.accum, fb.colors[bufs[0]], x0, y0, x1, y1,
                              _addend_table(scale, decode), op == C.GL_LOAD)
        else:
            _accumulate(fb.accum, fb.colors[bufs[0]], x0, y0, x1, y1, scale,
                        op == C.GL_LOAD, decode)
    elif op == C.GL_MULT:
        _scale_bias(fb.accum, x0, y0, x1, y1, value, 0.0)
    elif op == C.GL_ADD:
        _scale_bias(fb.accum, x0, y0, x1, y1, 1.0, value * SNORM_MAX)
    elif op == C.GL_RETURN:
        bufs = fb.buffers_of(st.draw_buffer) or []
        if not bufs:
            return
        encode = ENCODE if LINEAR_LIGHT else _NO_ENCODE
        writemask = np.array(st.color_writemask, np.bool_)
        if math.isfinite(value) and abs(value) < _TABLE_LIMIT:
            table = _return_bytes(value, bool(fb.has_alpha), bool(LINEAR_LIGHT))
            for b in bufs:
                _return_table(fb.accum, fb.colors[b], x0, y0, x1, y1, table, writemask)
        else:
            _return(fb.accum, fb.colors, np.array(bufs, np.int64), x0, y0, x1, y1, value,
                    writemask, fb.has_alpha, encode)


def values(fb):
    """The accumulation buffer as float32 RGBA in [-1, 1], (H, W, 4), row 0 at the bottom."""
    return fb.accum[:fb.height, :fb.width].astype(np.float32) / np.float32(SNORM_MAX)
