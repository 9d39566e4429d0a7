"""The last per-fragment operations of §4.1: blending, dithering, logic op, colour mask, write.

Fragment colours arrive as float32 RGBA in [0, 1] (clamped by the caller); the colour
buffers are RGBA8.  Conversion to 8 bits rounds to nearest even in float32, as llvmpipe's
unorm conversion does.
Blending is done as llvmpipe does it for an 8-bit buffer, in unorm8 integers: the source
colour is converted to 8 bits first, every factor is an 8-bit value, each product x y / 255
is t = x y, (t + (t >> 8) + 128) >> 8, and the two products are added or subtracted with
saturation.  (Measured on llvmpipe with glDrawPixels and GL_POINTS over random buffer
contents: the same bytes for every pixel of nine factor/equation settings, where blending
in float and rounding once differs in a quarter of the channels.)
Dithering (GL_DITHER) is the identity here: Mesa's gallium drivers do not dither 8-bit
buffers either, and the images must stay comparable with theirs.
"""
import numpy as np
from numba import njit

from softgl.GL import constants as C
from softgl.engine import fragment_state as F

_JIT = dict(cache=True, error_model="numpy", nogil=True)
_SRC_ALPHA = F.BLEND_FACTORS[C.GL_SRC_ALPHA]
_ONE_MINUS_SRC_ALPHA = F.BLEND_FACTORS[C.GL_ONE_MINUS_SRC_ALPHA]
_FUNC_ADD = F.BLEND_EQUATIONS[C.GL_FUNC_ADD]


@njit(inline="always", **_JIT)
def to_unorm8(c):
    """[0, 1] float -> 0..255 as llvmpipe converts: c * 255 in float32, rounded to nearest
    even (so 0.3 -> 76.5 -> 76); the value is clamped first."""
    v = np.float32(c)
    v = v if v > 0.0 else np.float32(0.0)          # NaN -> 0 as well
    v = v if v < 1.0 else np.float32(1.0)
    # an int32 result: a float32 -> int32 conversion vectorises, one to int64 does not
    return np.int32(np.rint(v * np.float32(255.0)))


# Numba types integer arithmetic on int32 as int64; the explicit int32 casts below let LLVM
# keep 8 lanes per AVX2 vector (64-bit lanes have no vector multiply there).
I32 = np.int32


@njit(inline="always", **_JIT)
def pack_rgba8(r, g, b, a):
    """Four unorm8 values as the little-endian uint32 (here int32) of one RGBA8 pixel."""
    return I32(I32(I32(r & 0xFF) | I32(I32(g & 0xFF) << 8))
               | I32(I32(I32(b & 0xFF) << 16) | I32(I32(a & 0xFF) << 24)))


@njit(inline="always", **_JIT)
def mul_unorm8(x, y):
    """x y / 255 for 8-bit x, y, llvmpipe's rounding: t + (t >> 8) + 128, shifted by 8."""
    t = I32(I32(x) * I32(y))
    return I32(I32(I32(t + I32(t >> 8)) + 128) >> 8)


@njit(inline="always", **_JIT)
def blend_factor(code, channel, s, d, c):
    """The 8-bit blend factor `code` (fragment_state.BLEND_FACTORS) for one channel (0..3);
    s, d, c: the source, destination and constant colours as 4 unorm8 values each."""
    if code == 0:
        return 0
    if code == 1:
        return 255
    if code == 2:
        return s[channel]
    if code == 3:
        return 255 - s[channel]
    if code == 4:
        return d[channel]
    if code == 5:
        return 255 - d[channel]
    if code == 6:
        return s[3]
    if code == 7:
        return 255 - s[3]
    if code == 8:
        return d[3]
    if code == 9:
        return 255 - d[3]
    if code == 10:
        return c[channel]
    if code == 11:
        return 255 - c[channel]
    if code == 12:
        return c[3]
    if code == 13:
        return 255 - c[3]
    # GL_SRC_ALPHA_SATURATE: min(As, 1 - Ad) for RGB, 1 for alpha
    if channel == 3:
        return 255
    return min(s[3], 255 - d[3])


@njit(inline="always", **_JIT)
def blend_equation(eq, s, fs, d, fd):
    """One channel of the blend equation on unorm8 values, saturated to 0..255."""
    if eq == 3:
        return min(s, d)
    if eq == 4:
        return max(s, d)
    a = mul_unorm8(s, fs)
    b = mul_unorm8(d, fd)
    v = a + b if eq == 0 else (a - b if eq == 1 else b - a)
    return min(255, max(0, v))


@njit(inline="always", **_JIT)
def logic_op(op, s, d):
    """The sixteen logic operations of Table 4.3 on 8-bit values (op = token - GL_CLEAR)."""
    s = np.int64(s)          # one signed type for every branch (uint8 ~ would widen)
    d = np.int64(d)
    if op == 0:
        r = 0
    elif op == 1:
        r = s & d
    elif op == 2:
        r = s & ~d
    elif op == 3:
        r = s
    elif op == 4:
        r = ~s & d
    elif op == 5:
        r = d
    elif op == 6:
        r = s ^ d
    elif op == 7:
        r = s | d
    elif op == 8:
        r = ~(s | d)
    elif op == 9:
        r = ~(s ^ d)
    elif op == 10:
        r = ~d
    elif op == 11:
        r = s | ~d
    elif op == 12:
        r = ~s
    elif op == 13:
        r = ~s | d
    elif op == 14:
        r = ~(s & d)
    else:
        r = 0xFF
    return r & 0xFF


@njit(**_JIT)
def write_simple(row32, x0, n, rgba, mask, force_alpha):
    """Write fragments straight into a colour row (no blend, logic op or mask).  Written
    without branches (a select keeps a dead fragment's pixel), so LLVM vectorises it."""
    run = row32[x0:x0 + n]
    for i in range(n):
        a = 255 if force_alpha else to_unorm8(rgba[3, i])
        p = pack_rgba8(to_unorm8(rgba[0, i]), to_unorm8(rgba[1, i]), to_unorm8(rgba[2, i]), a)
        run[i] = p if mask[i] != 0 else run[i]


@njit(**_JIT)
def write_constant(row32, x0, n, packed, mask):
    """Write one packed colour to every live fragment of the span."""
    run = row32[x0:x0 + n]
    for i in range(n):
        run[i] = packed if mask[i] != 0 else run[i]


@njit(**_JIT)
def blend_logic_write(row, row32, x0, n, rgba, mask, fsi, fsf):
    """Blend or logic op against the buffer row (row: (W, 4) uint8, row32: the same pixels
    as uint32), then masked write."""
    if is_over_blend(fsi):
        blend_over(row32, x0, n, rgba, mask, fsi[F.ALPHA_BITS] == 0)
    else:
        blend_logic_write_general(row, x0, n, rgba, mask, fsi, fsf)


@njit(inline="always", **_JIT)
def is_over_blend(fsi):
    """True for the usual transparency setting: glBlendFunc(GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA) with GL_FUNC_ADD, no logic op, all channels written."""
    return (fsi[F.BLEND] != 0 and fsi[F.LOGIC_OP] == 0 and fsi[F.COLOR_WRITE_MASK] == 15
            and fsi[F.BLEND_SRC_RGB] == _SRC_ALPHA and fsi[F.BLEND_SRC_A] == _SRC_ALPHA
            and fsi[F.BLEND_DST_RGB] == _ONE_MINUS_SRC_ALPHA
            and fsi[F.BLEND_DST_A] == _ONE_MINUS_SRC_ALPHA
            and fsi[F.BLEND_EQ_RGB] == _FUNC_ADD and fsi[F.BLEND_EQ_A] == _FUNC_ADD)


U32 = np.uint32
_LOW_BYTES = U32(0x00FF00FF)     # channels 0 and 2 of a packed pixel, one per 16-bit half


@njit(inline="always", **_JIT)
def mul_unorm8_pair(pair, y):
    """mul_unorm8 of two 8-bit values at once: pair holds them in the low bytes of its
    16-bit halves (x0 | x1 << 16), the result likewise.  No half carries into the other:
    x y <= 65025, and with (t >> 8) and 128 added at most 65407."""
    t = U32(pair * U32(y))
    t = U32(U32(t + U32(U32(t >> 8) & _LOW_BYTES)) + U32(0x00800080))
    return U32(U32(t >> 8) & _LOW_BYTES)


@njit(inline="always", **_JIT)
def over_pixel(d, r, g, b, sa, force_alpha):
    """One pixel of the over-blend (is_over_blend): the packed destination d and the unorm8
    source colour r, g, b, sa -> the packed uint32 result, blend_logic_write_general's
    integer arithmetic without branches, two channels per 32-bit lane (red with blue,
    green with alpha).  The sum needs no saturation: x sa / 255 + y (255 - sa) / 255 in
    this rounding never exceeds 255 (checked for every x, y, sa in
    tests/test_blend_fast_path.py), so no half carries into the next."""
    fd = U32(255 - sa)
    dst = U32(d)
    rb = U32(mul_unorm8_pair(U32(U32(r) | U32(U32(b) << 16)), sa)
             + mul_unorm8_pair(U32(dst & _LOW_BYTES), fd))
    ga = U32(mul_unorm8_pair(U32(U32(g) | U32(U32(sa) << 16)), sa)
             + mul_unorm8_pair(U32(U32(dst >> 8) & _LOW_BYTES), fd))
    p = U32(rb | U32(ga << 8))
    return U32(p | U32(0xFF000000)) if force_alpha else p


_HIGH_BYTES = U32(0xFF00FF00)    # channels 1 and 3


@njit(inline="always", **_JIT)
def over_constant_terms(r, g, b, sa):
    """over_pixel for one source colour (unorm8 r, g, b, sa) at many pixels, the part that
    does not depend on the pixel: (255 - sa, then for each pair of channels the rounding
    constant 128 plus the source term shifted into the high byte of its half).  See
    over_constant."""
    src_rb = mul_unorm8_pair(U32(U32(r) | U32(U32(b) << 16)), sa)
    src_ga = mul_unorm8_pair(U32(U32(g) | U32(U32(sa) << 16)), sa)
    return (U32(255 - sa), U32(U32(0x00800080) + U32(src_rb << 8)),
            U32(U32(0x00800080) + U32(src_ga << 8)))


@njit(inline="always", **_JIT)
def over_constant(d, fd, k_rb, k_ga):
    """over_pixel(d, r, g, b, sa, False) with over_constant_terms(r, g, b, sa) = fd, k_rb,
    k_ga, in fewer operations: the source term is added before the final shift instead
    of after it.  Exact, since a half t + (t >> 8) + 128 = 256 q + s (s < 256) plus
    256 src stays below 65536 because q + src, the blended channel, is at most 255 (the
    bound over_pixel relies on too)."""
    t = U32(U32(d & _LOW_BYTES) * fd)
    rb = U32(U32(U32(U32(t + U32(U32(t >> 8) & _LOW_BYTES)) + k_rb) >> 8) & _LOW_BYTES)
    u = U32(U32(U32(d >> 8) & _LOW_BYTES) * fd)
    ga = U32(U32(U32(u + U32(U32(u >> 8) & _LOW_BYTES)) + k_ga) & _HIGH_BYTES)
    return U32(rb | ga)


@njit(**_JIT)
def blend_over(row32, x0, n, rgba, mask, force_alpha):
    """blend_logic_write_general for is_over_blend, as a loop that LLVM vectorises."""
    run = row32[x0:x0 + n]
    for i in range(n):
        d = run[i]
        p = np.uint32(over_pixel(d, to_unorm8(rgba[0, i]), to_unorm8(rgba[1, i]),
                                 to_unorm8(rgba[2, i]), to_unorm8(rgba[3, i]), force_alpha))
        run[i] = p if mask[i] != 0 else d


@njit(**_JIT)
def blend_logic_write_general(row, x0, n, rgba, mask, fsi, fsf):
    """Blend or logic op against the buffer row (H, 4 uint8), then masked write: every
    factor, equation, logic op and write mask."""
    wmask = fsi[F.COLOR_WRITE_MASK]
    force_alpha = fsi[F.ALPHA_BITS] == 0
    blend = fsi[F.BLEND] != 0
    logic = fsi[F.LOGIC_OP] != 0
    op = fsi[F.LOGIC_OP_MODE]
    src_rgb, dst_rgb = fsi[F.BLEND_SRC_RGB], fsi[F.BLEND_DST_RGB]
    src_a, dst_a = fsi[F.BLEND_SRC_A], fsi[F.BLEND_DST_A]
    eq_rgb, eq_a = fsi[F.BLEND_EQ_RGB], fsi[F.BLEND_EQ_A]
    # colours as tuples of four int32 (no per-span allocation)
    const = (to_unorm8(fsf[F.BLEND_COLOR]), to_unorm8(fsf[F.BLEND_COLOR + 1]),
             to_unorm8(fsf[F.BLEND_COLOR + 2]), to_unorm8(fsf[F.BLEND_COLOR + 3]))
    for i in range(n):
        if not mask[i]:
            continue
        x = x0 + i
        src = (to_unorm8(rgba[0, i]), to_unorm8(rgba[1, i]), to_unorm8(rgba[2, i]),
               to_unorm8(rgba[3, i]))
        # no alpha bits: the destination alpha reads as 1
        dst = (np.int32(row[x, 0]), np.int32(row[x, 1]), np.int32(row[x, 2]),
               np.int32(255) if force_alpha else np.int32(row[x, 3]))
        for c in range(4):
            if not wmask & (1 << c):
                continue
            if force_alpha and c == 3:
                v = 255
            elif logic:
                v = logic_op(op, src[c], dst[c])
            elif blend:
                sf, df, eq = (src_rgb, dst_rgb, eq_rgb) if c < 3 else (src_a, dst_a, eq_a)
                v = blend_equation(eq, src[c], blend_factor(sf, c, src, dst, const), dst[c],
                                   blend_factor(df, c, src, dst, const))
            else:
                v = src[c]
            row[x, c] = v
