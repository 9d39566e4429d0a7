"""The last per-fragment operations of §4.1: blending, dithering, logic op, colour mask, write.

Fragment colours arrive as float32 RGBA in [0, 1] (clamped by the caller); the colour
buffers are RGBA8.  Conversion to 8 bits rounds to nearest even in float32, as llvmpipe's
unorm conversion does.
Dithering (GL_DITHER) is the identity here: Mesa's gallium drivers do not dither 8-bit
buffers either, and the images must stay comparable with theirs.
"""
import numpy as np
from numba import njit

from softgl.GL import constants as C
from softgl.engine import fragment_state as F

_JIT = dict(cache=True, error_model="numpy", nogil=True)
_BYTE_TO_FLOAT = np.arange(256) / 255.0          # exactly byte / 255.0 in float64
_SRC_ALPHA = F.BLEND_FACTORS[C.GL_SRC_ALPHA]
_ONE_MINUS_SRC_ALPHA = F.BLEND_FACTORS[C.GL_ONE_MINUS_SRC_ALPHA]
_FUNC_ADD = F.BLEND_EQUATIONS[C.GL_FUNC_ADD]


@njit(inline="always", **_JIT)
def to_unorm8(c):
    """[0, 1] float -> 0..255 as llvmpipe converts: c * 255 in float32, rounded to nearest
    even (so 0.3 -> 76.5 -> 76); the value is clamped first."""
    if c <= 0.0:
        return 0
    if c >= 1.0:
        return 255
    return int(np.rint(np.float32(c) * np.float32(255.0)))


@njit(inline="always", **_JIT)
def pack_rgba8(r, g, b, a):
    """Four unorm8 values as the little-endian uint32 of one RGBA8 pixel."""
    return (r & 0xFF) | ((g & 0xFF) << 8) | ((b & 0xFF) << 16) | ((a & 0xFF) << 24)


@njit(inline="always", **_JIT)
def blend_factor(code, channel, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca):
    """The blend factor `code` (fragment_state.BLEND_FACTORS) for one channel (0..3)."""
    s = sr if channel == 0 else (sg if channel == 1 else (sb if channel == 2 else sa))
    d = dr if channel == 0 else (dg if channel == 1 else (db if channel == 2 else da))
    c = cr if channel == 0 else (cg if channel == 1 else (cb if channel == 2 else ca))
    if code == 0:
        return 0.0
    if code == 1:
        return 1.0
    if code == 2:
        return s
    if code == 3:
        return 1.0 - s
    if code == 4:
        return d
    if code == 5:
        return 1.0 - d
    if code == 6:
        return sa
    if code == 7:
        return 1.0 - sa
    if code == 8:
        return da
    if code == 9:
        return 1.0 - da
    if code == 10:
        return c
    if code == 11:
        return 1.0 - c
    if code == 12:
        return ca
    if code == 13:
        return 1.0 - ca
    # GL_SRC_ALPHA_SATURATE: min(As, 1 - Ad) for RGB, 1 for alpha
    if channel == 3:
        return 1.0
    return min(sa, 1.0 - da)


@njit(inline="always", **_JIT)
def blend_equation(eq, s, fs, d, fd):
    if eq == 0:
        v = s * fs + d * fd
    elif eq == 1:
        v = s * fs - d * fd
    elif eq == 2:
        v = d * fd - s * fs
    elif eq == 3:
        v = min(s, d)
    else:
        v = max(s, d)
    return min(1.0, max(0.0, v))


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
    """Write fragments straight into a colour row (no blend, logic op or mask)."""
    for i in range(n):
        if mask[i]:
            a = 255 if force_alpha else to_unorm8(rgba[3, i])
            row32[x0 + i] = pack_rgba8(to_unorm8(rgba[0, i]), to_unorm8(rgba[1, i]),
                                       to_unorm8(rgba[2, i]), a)


@njit(**_JIT)
def write_constant(row32, x0, n, packed, mask):
    """Write one packed colour to every live fragment of the span."""
    for i in range(n):
        if mask[i]:
            row32[x0 + i] = packed


@njit(**_JIT)
def blend_logic_write(row, x0, n, rgba, mask, fsi, fsf):
    """Blend or logic op against the buffer row (H, 4 uint8), then masked write."""
    if (fsi[F.BLEND] != 0 and fsi[F.LOGIC_OP] == 0 and fsi[F.COLOR_WRITE_MASK] == 15
            and fsi[F.BLEND_SRC_RGB] == _SRC_ALPHA and fsi[F.BLEND_SRC_A] == _SRC_ALPHA
            and fsi[F.BLEND_DST_RGB] == _ONE_MINUS_SRC_ALPHA
            and fsi[F.BLEND_DST_A] == _ONE_MINUS_SRC_ALPHA
            and fsi[F.BLEND_EQ_RGB] == _FUNC_ADD and fsi[F.BLEND_EQ_A] == _FUNC_ADD):
        blend_over(row, x0, n, rgba, mask, fsi[F.ALPHA_BITS] == 0)
    else:
        blend_logic_write_general(row, x0, n, rgba, mask, fsi, fsf)


@njit(**_JIT)
def blend_over(row, x0, n, rgba, mask, force_alpha):
    """blend_logic_write_general for the usual transparency setting, glBlendFunc(GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA) with GL_FUNC_ADD, no logic op, all channels written: the same
    arithmetic in the same types (factors in float64, as blend_factor returns them; the
    buffer's bytes / 255.0 looked up), without the per-fragment dispatch over factors and
    equations."""
    for i in range(n):
        if not mask[i]:
            continue
        x = x0 + i
        sr, sg, sb, sa = rgba[0, i], rgba[1, i], rgba[2, i], rgba[3, i]
        fs = np.float64(sa)
        fd = 1.0 - sa
        dr = _BYTE_TO_FLOAT[row[x, 0]]
        dg = _BYTE_TO_FLOAT[row[x, 1]]
        db = _BYTE_TO_FLOAT[row[x, 2]]
        row[x, 0] = to_unorm8(min(1.0, max(0.0, sr * fs + dr * fd)))
        row[x, 1] = to_unorm8(min(1.0, max(0.0, sg * fs + dg * fd)))
        row[x, 2] = to_unorm8(min(1.0, max(0.0, sb * fs + db * fd)))
        if force_alpha:
            row[x, 3] = 255
        else:
            da = _BYTE_TO_FLOAT[row[x, 3]]
            row[x, 3] = to_unorm8(min(1.0, max(0.0, sa * fs + da * fd)))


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
    cr, cg, cb, ca = fsf[F.BLEND_COLOR], fsf[F.BLEND_COLOR + 1], fsf[F.BLEND_COLOR + 2], fsf[F.BLEND_COLOR + 3]
    for i in range(n):
        if not mask[i]:
            continue
        x = x0 + i
        sr, sg, sb, sa = rgba[0, i], rgba[1, i], rgba[2, i], rgba[3, i]
        if force_alpha:
            sa_w = 1.0
        else:
            sa_w = sa
        out = (to_unorm8(sr), to_unorm8(sg), to_unorm8(sb), to_unorm8(sa_w))
        if logic:
            out = (logic_op(op, out[0], row[x, 0]), logic_op(op, out[1], row[x, 1]),
                   logic_op(op, out[2], row[x, 2]), logic_op(op, out[3], row[x, 3]))
        elif blend:
            dr = row[x, 0] / 255.0
            dg = row[x, 1] / 255.0
            db = row[x, 2] / 255.0
            da = 1.0 if force_alpha else row[x, 3] / 255.0
            r = blend_equation(eq_rgb, sr, blend_factor(src_rgb, 0, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca),
                               dr, blend_factor(dst_rgb, 0, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca))
            g = blend_equation(eq_rgb, sg, blend_factor(src_rgb, 1, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca),
                               dg, blend_factor(dst_rgb, 1, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca))
            b = blend_equation(eq_rgb, sb, blend_factor(src_rgb, 2, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca),
                               db, blend_factor(dst_rgb, 2, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca))
            a = blend_equation(eq_a, sa, blend_factor(src_a, 3, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca),
                               da, blend_factor(dst_a, 3, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca))
            out = (to_unorm8(r), to_unorm8(g), to_unorm8(b), 255 if force_alpha else to_unorm8(a))
        if wmask & 1:
            row[x, 0] = out[0]
        if wmask & 2:
            row[x, 1] = out[1]
        if wmask & 4:
            row[x, 2] = out[2]
        if wmask & 8:
            row[x, 3] = 255 if force_alpha else out[3]
