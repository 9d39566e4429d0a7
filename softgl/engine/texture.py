"""Texturing (§3.8): sampling of the enabled units and the texture environment, per span.

The kernels see all texture images of a draw as one flat array of RGBA8 texels
(`tex_images`, uint8 memory read as uint32 words), described per texture unit by a row of
`tex_desc` (int64, layout D_* below) and `tex_params` (float32, layout P_*), which
engine/texture_units.py packs.  Each mipmap level (and cube face) is stored with a ring of
padding texels around it, one before and two after on each axis: the pads hold what the
wrap mode puts there (the wrapped texels for REPEAT, the edge for CLAMP_TO_EDGE and
MIRRORED_REPEAT, the border colour or border texels for CLAMP and CLAMP_TO_BORDER), so
that after clamping the texel indices to [-1, size] no filter needs a special case.

Per span the stage runs as passes over structure-of-arrays rows, so that everything but
the texel fetches vectorizes:
  coordinates (s/q, t/q, r/q; cube face selection) -> level of detail λ (§3.8.8, from the
  exact window-space derivatives of the perspective-correct coordinates, or once per span
  when they are affine) -> level and filter choice per fragment -> for each level: wrapped
  texel indices and weights per axis, texel addresses, fetch, (bi/tri)linear filter ->
  texture environment (§3.8.13), every mode expressed as GL_COMBINE (the classic modes are
  translated at pack time, following Table 3.22).
Anisotropic filtering (EXT_texture_filter_anisotropic) takes N = min(ceil(Pmax / Pmin),
max anisotropy) mipmapped samples along the major axis of the pixel's footprint, at the
level of Pmax / N.
"""
import numpy as np
from numba import njit

from softgl.engine import fragment_state as F

_JIT = dict(cache=True, error_model="numpy", nogil=True)

# ---- tex_desc (int64) layout
D_ENABLED = 0
D_TARGET = 1            # T_1D, T_2D, T_3D, T_CUBE
D_BASE = 2              # base format code of teximage (depth textures: as their depth mode)
D_MIN = 3               # FILTER_*
D_MAG = 4
D_WRAP_S, D_WRAP_T, D_WRAP_R = 5, 6, 7
D_LEVEL_BASE = 8
D_LEVEL_Q = 9
D_SLOT = 10             # varying slot of (s, t, r, q)
D_DEPTH = 11            # 1: texels are float32 depth values
D_COMPARE = 12          # 1: TEXTURE_COMPARE_MODE is COMPARE_R_TO_TEXTURE
D_COMPARE_FUNC = 13     # fragment_state.FUNC_*
D_DEPTH_MODE = 14       # 0 LUMINANCE, 1 INTENSITY, 2 ALPHA
D_COMB_RGB = 15
D_COMB_A = 16
D_SRC_RGB = 17          # 3 entries
D_OP_RGB = 20           # 3 entries
D_SRC_A = 23            # 3 entries
D_OP_A = 26             # 3 entries
D_FAST_ENV = 29         # ENV_GENERIC, ENV_MODULATE, ENV_REPLACE
D_NEED_LAMBDA = 30
D_USES_PRIMARY = 31
D_ANISO = 32
D_LEVELS = 48           # per (face * MAX_LEVELS + level): origin, width, height, depth
MAX_LEVELS = 16
LEVEL_ENTRY = 4
DESC_SIZE = D_LEVELS + 6 * MAX_LEVELS * LEVEL_ENTRY

# ---- tex_params (float32) layout
P_BIAS = 0              # texture object + unit LOD bias, clamped to MAX_TEXTURE_LOD_BIAS
P_MIN_LOD = 1
P_MAX_LOD = 2
P_C = 3                 # magnification / minification switch-over point
P_ENV_COLOR = 4         # 4 values
P_RGB_SCALE = 8
P_ALPHA_SCALE = 9
P_MAX_ANISO = 10
PARAM_SIZE = 16

T_1D, T_2D, T_3D, T_CUBE = 1, 2, 3, 4
FILTER_NEAREST, FILTER_LINEAR = 0, 1
FILTER_NEAREST_MIPMAP_NEAREST, FILTER_LINEAR_MIPMAP_NEAREST = 2, 3
FILTER_NEAREST_MIPMAP_LINEAR, FILTER_LINEAR_MIPMAP_LINEAR = 4, 5
WRAP_REPEAT, WRAP_CLAMP, WRAP_CLAMP_TO_EDGE, WRAP_CLAMP_TO_BORDER, WRAP_MIRRORED_REPEAT = range(5)
COMB_REPLACE, COMB_MODULATE, COMB_ADD, COMB_ADD_SIGNED, COMB_INTERPOLATE = 0, 1, 2, 3, 4
COMB_SUBTRACT, COMB_DOT3_RGB, COMB_DOT3_RGBA = 5, 6, 7
SRC_TEXTURE, SRC_CONSTANT, SRC_PRIMARY, SRC_PREVIOUS, SRC_TEXTURE0 = 0, 1, 2, 3, 4
OP_COLOR, OP_ONE_MINUS_COLOR, OP_ALPHA, OP_ONE_MINUS_ALPHA = 0, 1, 2, 3
ENV_GENERIC, ENV_MODULATE, ENV_REPLACE = 0, 1, 2

# Scratch rows.  The kernels index these 2-D arrays directly (fs[row, i]) instead of
# taking row views: every array view costs Numba a reference-count update, which adds up
# to microseconds per span in code this size.
# float32 scratch (NF, chunk)
F_S, F_T, F_R = 0, 1, 2              # coordinates being sampled
F_S0, F_T0, F_R0 = 3, 4, 5           # the fragment's own coordinates (anisotropic centre)
F_LAM, F_FRAC, F_LIN, F_WGT = 6, 7, 8, 9
F_WS, F_WT, F_WR = 10, 11, 12        # filter weights per axis
F_DX = 13                            # d(s, t, r)/dx: 3 rows
F_DY = 16                            # d(s, t, r)/dy: 3 rows
F_AX = 19                            # anisotropic major axis in (s, t, r): 3 rows
F_LW = 22                            # weight of the level being sampled
F_REF = 23                           # depth comparison reference r
NF = 24
# int32 scratch (NI, chunk)
I_FACE, I_L1, I_L2, I_N, I_BITS = 0, 1, 2, 3, 4
I_W, I_H, I_D, I_ORG = 5, 6, 7, 8
I_ADDR, I_ROW, I_SLICE = 9, 10, 11
NI = 12
# float32 environment scratch (NE, chunk)
E_ARG = 0                            # 3 arguments x (r, g, b, a)
E_CONST = 12
E_CUR = 16                           # the chunk's running colour
E_PRIM = 20                          # the primary colour (before unit 0)
NE = 24

COORD_LIMIT = np.float32(8388608.0)  # 2^23: larger coordinates carry no fraction anyway
INV255 = np.float32(1.0 / 255.0)
LN2_INV = np.float32(1.4426950408889634)
CHUNK = 1024                         # fragments per pass (spans are at most this long)


@njit(inline="always", **_JIT)
def _sane(v):
    """NaN -> 0, huge -> +-2^23, so that index conversions stay defined."""
    if not (v > -COORD_LIMIT):
        v = -COORD_LIMIT if v < 0 else np.float32(0.0)
    if not (v < COORD_LIMIT):
        v = COORD_LIMIT
    return v


@njit(**_JIT)
def fast_log2(n, fs, src, dst, iscr):
    """fs[dst] = log2(fs[src]) for positive values to ~1e-5, vectorizable (exponent plus a
    series for the mantissa); zero or NaN gives -200."""
    xb = fs[src].view(np.int32)
    mb = iscr[I_BITS]
    for i in range(n):
        b = xb[i]
        mb[i] = (b & 0x007FFFFF) | 0x3F800000
        fs[dst, i] = np.float32(((b >> 23) & 255) - 127)
    m = mb.view(np.float32)
    for i in range(n):
        mm = m[i]
        t = (mm - np.float32(1.0)) / (mm + np.float32(1.0))
        t2 = t * t
        ln = np.float32(2.0) * t * (np.float32(1.0) + t2 * (np.float32(1.0 / 3.0) + t2 * (
            np.float32(0.2) + t2 * np.float32(1.0 / 7.0))))
        v = fs[dst, i] + ln * LN2_INV
        if not (fs[src, i] > np.float32(1e-30)):
            v = np.float32(-200.0)
        fs[dst, i] = v


# ----------------------------------------------------------------------------- coordinates
@njit(**_JIT)
def _coordinates(n, off, var, slot, divide, fs):
    """s, t, r of fragments off .. off+n-1 (divided by q when divide), sanitized."""
    o = np.uintp(off)
    if divide:
        for i in range(n):
            j = o + np.uintp(i)
            iq = np.float32(1.0) / var[slot + 3, j]
            fs[F_S, i] = _sane(var[slot, j] * iq)
            fs[F_T, i] = _sane(var[slot + 1, j] * iq)
            fs[F_R, i] = _sane(var[slot + 2, j] * iq)
    else:
        for i in range(n):
            j = o + np.uintp(i)
            fs[F_S, i] = _sane(var[slot, j])
            fs[F_T, i] = _sane(var[slot + 1, j])
            fs[F_R, i] = _sane(var[slot + 2, j])


@njit(**_JIT)
def _derivatives(n, off, planes, slot, denom, fs):
    """Window-space derivatives of the coordinates c = P_c / P_denom (planes linear in x, y):
    dc/dx = (P_c,x - c P_denom,x) / P_denom, likewise in y; exact, per fragment."""
    q0 = planes[denom, 0]
    qx = planes[denom, 1]
    fqx = np.float32(qx)
    fqy = np.float32(planes[denom, 2])
    for c in range(3):
        px = np.float32(planes[slot + c, 1])
        py = np.float32(planes[slot + c, 2])
        for i in range(n):
            inv = np.float32(1.0) / np.float32(q0 + qx * (off + i))
            co = fs[F_S + c, i]
            fs[F_DX + c, i] = (px - co * fqx) * inv
            fs[F_DY + c, i] = (py - co * fqy) * inv


@njit(**_JIT)
def _cube_faces(n, fs, iscr, with_derivs):
    """Cube map face selection (§3.8.6, Table 3.19): the face index, the face coordinates
    (s, t) = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2) in place of S, T, and with_derivs
    the derivatives of the face coordinates in place of those of (s, t, r)."""
    for i in range(n):
        rx, ry, rz = fs[F_S, i], fs[F_T, i], fs[F_R, i]
        ax, ay, az = abs(rx), abs(ry), abs(rz)
        # sc = a*x + b*y + c*z etc. as signed selections of the major axis table
        if ax >= ay and ax >= az:
            f = 0 if rx >= 0 else 1
            sg = np.float32(1.0) if rx >= 0 else np.float32(-1.0)
            # +X: sc = -rz, tc = -ry ; -X: sc = +rz, tc = -ry ; ma = rx
            sc, tc, ma = -sg * rz, -ry, ax
            ks, kt, km = (2, -sg), (1, np.float32(-1.0)), (0, sg)
        elif ay >= az:
            f = 2 if ry >= 0 else 3
            sg = np.float32(1.0) if ry >= 0 else np.float32(-1.0)
            # +Y: sc = rx, tc = rz ; -Y: sc = rx, tc = -rz ; ma = ry
            sc, tc, ma = rx, sg * rz, ay
            ks, kt, km = (0, np.float32(1.0)), (2, sg), (1, sg)
        else:
            f = 4 if rz >= 0 else 5
            sg = np.float32(1.0) if rz >= 0 else np.float32(-1.0)
            # +Z: sc = rx, tc = -ry ; -Z: sc = -rx, tc = -ry ; ma = rz
            sc, tc, ma = sg * rx, -ry, az
            ks, kt, km = (0, sg), (1, np.float32(-1.0)), (2, sg)
        iscr[I_FACE, i] = f
        inv = np.float32(1.0) / ma if ma > np.float32(0.0) else np.float32(0.0)
        s_ = sc * inv
        t_ = tc * inv
        fs[F_S, i] = np.float32(0.5) * (s_ + np.float32(1.0))
        fs[F_T, i] = np.float32(0.5) * (t_ + np.float32(1.0))
        if with_derivs:
            h = np.float32(0.5) * inv
            for dr in (F_DX, F_DY):
                dsc = ks[1] * fs[dr + ks[0], i]
                dtc = kt[1] * fs[dr + kt[0], i]
                dma = km[1] * fs[dr + km[0], i]
                fs[dr, i] = h * (dsc - s_ * dma)
                fs[dr + 1, i] = h * (dtc - t_ * dma)
                fs[dr + 2, i] = np.float32(0.0)


@njit(**_JIT)
def _rho(n, fs, iscr, wb, hb, db, aniso, max_aniso):
    """ρ² per fragment (into F_FRAC, §3.8.8) from the derivative rows; with anisotropy
    N = min(ceil(Pmax / Pmin), max) samples (I_N), ρ² = (Pmax / N)² and the major axis in
    coordinate space (F_AX..)."""
    for i in range(n):
        ux, uy = fs[F_DX, i] * wb, fs[F_DY, i] * wb
        vx, vy = fs[F_DX + 1, i] * hb, fs[F_DY + 1, i] * hb
        wx, wy = fs[F_DX + 2, i] * db, fs[F_DY + 2, i] * db
        px = ux * ux + vx * vx + wx * wx
        py = uy * uy + vy * vy + wy * wy
        big = max(px, py)
        if aniso:
            small = min(px, py)
            ratio = np.sqrt(big / small) if small > np.float32(0.0) else np.float32(1e9)
            nn = min(np.ceil(ratio), np.float32(max_aniso))
            if not (nn >= np.float32(1.0)):
                nn = np.float32(1.0)
            iscr[I_N, i] = np.int32(nn)
            big = big / (nn * nn)
            major = F_DX if px >= py else F_DY
            for c in range(3):
                fs[F_AX + c, i] = fs[major + c, i]
        fs[F_FRAC, i] = big


# ----------------------------------------------------------------------------- levels
@njit(inline="always", **_JIT)
def _select(lam, minf, magf, c, base, q):
    """Level(s) and filter for one λ (§3.8.8, §3.8.9): (d1, d2, frac, linear)."""
    if lam <= c:
        return base, base, np.float32(0.0), np.float32(1.0 if magf == FILTER_LINEAR else 0.0)
    if minf == FILTER_NEAREST:
        return base, base, np.float32(0.0), np.float32(0.0)
    if minf == FILTER_LINEAR:
        return base, base, np.float32(0.0), np.float32(1.0)
    lin = np.float32(1.0) if (minf == FILTER_LINEAR_MIPMAP_NEAREST
                              or minf == FILTER_LINEAR_MIPMAP_LINEAR) else np.float32(0.0)
    if minf <= FILTER_LINEAR_MIPMAP_NEAREST:
        if lam <= np.float32(0.5):
            d = base
        elif base + lam <= q + np.float32(0.5):
            d = base + np.int64(np.ceil(lam + np.float32(0.5))) - 1
        else:
            d = q
        return d, d, np.float32(0.0), lin
    if base + lam >= q:
        return q, q, np.float32(0.0), lin
    fl = np.floor(lam)
    d1 = base + np.int64(fl)
    return d1, d1 + 1, np.float32(lam - fl), lin


@njit(**_JIT)
def _select_levels(n, fs, iscr, minf, magf, c, base, q):
    for i in range(n):
        a, b, f, li = _select(fs[F_LAM, i], minf, magf, c, base, q)
        iscr[I_L1, i] = a
        iscr[I_L2, i] = b
        fs[F_FRAC, i] = f
        fs[F_LIN, i] = li


@njit(inline="always", **_JIT)
def _lod(rho2, bias, lo, hi):
    """λ from ρ²: log2 ρ + bias, clamped to [MIN_LOD, MAX_LOD]."""
    if not (rho2 > 1e-30):
        rho2 = 1e-30
    lam = 0.5 * np.log2(rho2) + bias
    return min(max(lam, lo), hi)


# ----------------------------------------------------------------------------- sampling
@njit(inline="always", **_JIT)
def _wrap(c, N, lin, rep, mir, bord):
    """Texel index (the lower linear tap, or the nearest texel) and upper-tap weight along
    one axis of size N under a wrap mode (§3.8.7), by selects only so the loop vectorizes:
    REPEAT takes frac(c), MIRRORED_REPEAT mirror(c) then clamps as CLAMP_TO_EDGE, CLAMP
    and CLAMP_TO_EDGE clamp c to [0, 1] (their pads differ), CLAMP_TO_BORDER to
    [-1/2N, 1 + 1/2N].  The result lies in [-1, N]."""
    half = np.float32(0.5)
    one = np.float32(1.0)
    fN = np.float32(N)
    fl = np.floor(c)
    f = c - fl
    odd = fl - np.float32(2.0) * np.floor(fl * half)
    cm = f + odd * (one - f - f)
    cc = f if rep else (cm if mir else c)
    lo = -half / fN if bord else np.float32(0.0)
    cc = min(max(cc, lo), one - lo)
    u = cc * fN - half * lin
    fu = np.floor(u)
    # (int32 throughout: Numba widens int32 sums to 64 bits, which halves the vector width)
    i32 = np.int32
    k = i32(fu)
    w = (u - fu) * lin
    k = i32(k + i32(N)) if (rep and k < 0) else k
    kmin = i32(-1) if (bord or lin > half) else i32(0)
    kmax = i32(N) if bord else i32(N - 1)
    return i32(min(max(k, kmin), kmax)), w


@njit(inline="always", **_JIT)
def _address(s, t, W, H, org, li, modes, has_t):
    """One fragment's filter footprint in a padded level of W x H texels at org: the
    address of its first corner, the row stride, and the upper-tap weights along s and t.
    Without a t axis (has_t 0) t adds index 0 and weight 0; it is computed all the same,
    as a branch would keep the loop from vectorizing."""
    i0, ws = _wrap(s, W, li, modes[0], modes[1], modes[2])
    j0, wt = _wrap(t, H, li, modes[3], modes[4], modes[5])
    i32 = np.int32
    row = i32(W + i32(3))
    return i32(i32(org + i0) + i32(i32(j0 * has_t) * row)), row, ws, wt * np.float32(has_t)


@njit(inline="always", **_JIT)
def _address_3d(s, t, r, W, H, D, org, li, modes):
    """_address in a level of depth D, with the slice stride and the weight along r."""
    a, row, ws, wt = _address(s, t, W, H, org, li, modes, np.int32(1))
    k0, wr = _wrap(r, D, li, modes[6], modes[7], modes[8])
    sl = np.int32(np.int32(H + np.int32(3)) * row)
    return np.int32(a + np.int32(k0 * sl)), row, sl, ws, wt, wr


@njit(**_JIT)
def _texel_addresses(n, desc, u, fs, iscr, lev_row, uniform, level_value, lin_value):
    """Per fragment: the wrapped texel indices and weights along each axis of its level
    (and cube face), as the address of the first filter corner with the row and slice
    strides of the padded level (I_ADDR, I_ROW, I_SLICE) and the weights F_WS.. .
    uniform: every fragment samples level level_value with filter lin_value (the level's
    size is then a constant of the loop, which keeps it short)."""
    tgt = desc[u, D_TARGET]
    cube = tgt == T_CUBE
    has_t = np.int32(0 if tgt == T_1D else 1)
    three_d = tgt == T_3D
    ms, mt, mr = desc[u, D_WRAP_S], desc[u, D_WRAP_T], desc[u, D_WRAP_R]
    modes = (ms == WRAP_REPEAT, ms == WRAP_MIRRORED_REPEAT, ms == WRAP_CLAMP_TO_BORDER,
             mt == WRAP_REPEAT, mt == WRAP_MIRRORED_REPEAT, mt == WRAP_CLAMP_TO_BORDER,
             mr == WRAP_REPEAT, mr == WRAP_MIRRORED_REPEAT, mr == WRAP_CLAMP_TO_BORDER)
    S, T, R = fs[F_S], fs[F_T], fs[F_R]
    A, ROW, SL = iscr[I_ADDR], iscr[I_ROW], iscr[I_SLICE]
    WS, WT, WR = fs[F_WS], fs[F_WT], fs[F_WR]
    if uniform and not cube:
        e = D_LEVELS + level_value * LEVEL_ENTRY
        org = np.int32(desc[u, e])
        W = max(np.int32(desc[u, e + 1]), np.int32(1))
        H = max(np.int32(desc[u, e + 2]), np.int32(1))
        D = max(np.int32(desc[u, e + 3]), np.int32(1))
        if three_d:
            for i in range(n):
                A[i], ROW[i], SL[i], WS[i], WT[i], WR[i] = _address_3d(S[i], T[i], R[i], W, H, D,
                                                                       org, lin_value, modes)
        else:
            for i in range(n):
                A[i], ROW[i], WS[i], WT[i] = _address(S[i], T[i], W, H, org, lin_value, modes,
                                                      has_t)
        return
    # the level of each fragment first (a gather from desc), so that the wrap loop vectorizes
    ORG, LW, LH, LD = iscr[I_ORG], iscr[I_W], iscr[I_H], iscr[I_D]
    for i in range(n):
        f = iscr[I_FACE, i] if cube else 0
        lev = level_value if uniform else iscr[lev_row, i]      # (uniform: a cube map)
        e = D_LEVELS + (f * MAX_LEVELS + lev) * LEVEL_ENTRY
        ORG[i] = np.int32(desc[u, e])
        LW[i] = max(np.int32(desc[u, e + 1]), np.int32(1))
        LH[i] = max(np.int32(desc[u, e + 2]), np.int32(1))
        LD[i] = max(np.int32(desc[u, e + 3]), np.int32(1))
    LIN = fs[F_LIN]
    if uniform:
        for i in range(n):
            LIN[i] = lin_value
    if three_d:
        for i in range(n):
            A[i], ROW[i], SL[i], WS[i], WT[i], WR[i] = _address_3d(S[i], T[i], R[i], LW[i], LH[i],
                                                                   LD[i], ORG[i], LIN[i], modes)
    else:
        for i in range(n):
            A[i], ROW[i], WS[i], WT[i] = _address(S[i], T[i], LW[i], LH[i], ORG[i], LIN[i], modes,
                                                  has_t)


@njit(**_JIT)
def _fetch_corners(n, texels, iscr, ncorner, tx):
    """The one gather pass: tx[k, i] = corner k of fragment i's filter footprint."""
    one = np.uintp(1)
    for i in range(n):
        a = np.uintp(iscr[I_ADDR, i])
        tx[0, i] = texels[a]
        if ncorner > 1:
            tx[1, i] = texels[a + one]
            if ncorner > 2:
                r = np.uintp(iscr[I_ROW, i])
                tx[2, i] = texels[a + r]
                tx[3, i] = texels[a + r + one]
                if ncorner > 4:
                    b = a + np.uintp(iscr[I_SLICE, i])
                    tx[4, i] = texels[b]
                    tx[5, i] = texels[b + one]
                    tx[6, i] = texels[b + r]
                    tx[7, i] = texels[b + r + one]


@njit(inline="always", **_JIT)
def _lerp2(a, b, w):
    """Two texels' channels lerped in 16-bit lanes (SWAR): a, b hold two 8-bit channels
    at bits 0 and 16 (mask 0x00FF00FF), w the weight of b in 0..256.  Rounded (+128 per
    lane before the shift; a lane peaks at 255 * 256 + 128 < 2^16): truncating here biased
    every LINEAR sample low, by up to 3 steps after the two stages of a bilinear filter."""
    u = np.uint32
    # (every intermediate truncated to 32 bits: Numba widens uint32 products to 64 bits,
    # and the loops vectorize at half the width then)
    t = u(u(u(a * u(u(256) - w)) + u(b * w)) + u(0x00800080))
    return u(u(t >> u(8)) & u(0x00FF00FF))


@njit(inline="always", **_JIT)
def _bilerp(t0, t1, t2, t3, wx, wy):
    """Bilinear blend of four RGBA8 texels with 8-bit weights: (R | B << 16, G | A << 16)."""
    m = np.uint32(0x00FF00FF)
    e = np.uint32(8)
    rb = _lerp2(_lerp2(t0 & m, t1 & m, wx), _lerp2(t2 & m, t3 & m, wx), wy)
    ga = _lerp2(_lerp2((t0 >> e) & m, (t1 >> e) & m, wx),
                _lerp2((t2 >> e) & m, (t3 >> e) & m, wx), wy)
    return rb, ga


@njit(inline="always", **_JIT)
def _weight8(w):
    """A filter weight in [0, 1] as 0..256 fixed point (llvmpipe filters RGBA8 likewise).
    (Through int32: AVX2 converts floats to signed 32-bit lanes only, and unsigned
    conversions made the whole loop run in 64-bit lanes.)"""
    return np.uint32(np.int32(w * np.float32(256.0) + np.float32(0.5)))


@njit(inline="always", **_JIT)
def _accumulated(rb, ga, k, p0, p1, p2, p3, first):
    """The four channels of a filtered texel (R | B << 16, G | A << 16) times the weight k,
    added to the previous sums p0..p3 (unless first: nothing sampled yet).  (Values in and
    out: the loops load and store themselves, which lets LLVM vectorize them.)"""
    m8 = np.uint32(255)
    s16 = np.uint32(16)
    zero = np.float32(0.0)
    # (through int32: AVX2 converts signed 32-bit lanes only)
    c0 = np.float32(np.int32(rb & m8)) * k
    c1 = np.float32(np.int32(ga & m8)) * k
    c2 = np.float32(np.int32((rb >> s16) & m8)) * k
    c3 = np.float32(np.int32((ga >> s16) & m8)) * k
    return (c0 + (zero if first else p0), c1 + (zero if first else p1),
            c2 + (zero if first else p2), c3 + (zero if first else p3))


@njit(inline="always", **_JIT)
def _weight(lw_i, lw_row, k0):
    """The weight of a sample times 1/255: lw_i (per fragment) if lw_row, else k0."""
    return lw_i * INV255 if lw_row else k0


@njit(**_JIT)
def _accumulate_color(n, tx, ncorner, fs, res, u, lw_row, lw, first):
    """Filter the fetched RGBA8 corners with the axis weights (8-bit fixed point, two
    channels per 32-bit word); res[u] += weight * value, where the weight is F_LW per
    fragment if lw_row, else lw; first: res[u] = weight * value (nothing sampled yet).
    (Each loop loads and stores in its own body, which lets LLVM vectorize it.)"""
    m = np.uint32(0x00FF00FF)
    e = np.uint32(8)
    r0, r1, r2, r3 = res[u, 0], res[u, 1], res[u, 2], res[u, 3]
    lws = fs[F_LW]
    ws, wt, wr = fs[F_WS], fs[F_WT], fs[F_WR]
    k0 = lw * INV255
    if ncorner == 1:
        for i in range(n):
            t0 = tx[0, i]
            wk = _weight(lws[i], lw_row, k0)
            r0[i], r1[i], r2[i], r3[i] = _accumulated(t0 & m, (t0 >> e) & m, wk, r0[i], r1[i],
                                                      r2[i], r3[i], first)
    elif ncorner == 2:
        for i in range(n):
            t0 = tx[0, i]
            t1 = tx[1, i]
            wx = _weight8(ws[i])
            rb, ga = _lerp2(t0 & m, t1 & m, wx), _lerp2((t0 >> e) & m, (t1 >> e) & m, wx)
            wk = _weight(lws[i], lw_row, k0)
            r0[i], r1[i], r2[i], r3[i] = _accumulated(rb, ga, wk, r0[i], r1[i], r2[i], r3[i],
                                                      first)
    elif ncorner == 4:
        for i in range(n):
            rb, ga = _bilerp(tx[0, i], tx[1, i], tx[2, i], tx[3, i], _weight8(ws[i]),
                             _weight8(wt[i]))
            wk = _weight(lws[i], lw_row, k0)
            r0[i], r1[i], r2[i], r3[i] = _accumulated(rb, ga, wk, r0[i], r1[i], r2[i], r3[i],
                                                      first)
    else:
        for i in range(n):
            wx = _weight8(ws[i])
            wy = _weight8(wt[i])
            rb1, ga1 = _bilerp(tx[0, i], tx[1, i], tx[2, i], tx[3, i], wx, wy)
            rb2, ga2 = _bilerp(tx[4, i], tx[5, i], tx[6, i], tx[7, i], wx, wy)
            wz = _weight8(wr[i])
            rb, ga = _lerp2(rb1, rb2, wz), _lerp2(ga1, ga2, wz)
            wk = _weight(lws[i], lw_row, k0)
            r0[i], r1[i], r2[i], r3[i] = _accumulated(rb, ga, wk, r0[i], r1[i], r2[i], r3[i],
                                                      first)

@njit(inline="always", **_JIT)
def _compare(func, r, dt):
    """Depth texture comparison (§3.8.14): 1 when r <func> D_t passes."""
    if func == F.FUNC_LEQUAL:
        ok = r <= dt
    elif func == F.FUNC_GEQUAL:
        ok = r >= dt
    elif func == F.FUNC_LESS:
        ok = r < dt
    elif func == F.FUNC_GREATER:
        ok = r > dt
    elif func == F.FUNC_EQUAL:
        ok = r == dt
    elif func == F.FUNC_NOTEQUAL:
        ok = r != dt
    elif func == F.FUNC_ALWAYS:
        ok = True
    else:
        ok = False
    return np.float32(1.0) if ok else np.float32(0.0)


@njit(**_JIT)
def _accumulate_depth(n, tx, ncorner, fs, res, u, compare, func):
    """Depth textures: each corner's depth (or the result of comparing r with it) is
    filtered with the axis weights; res[u, 0] += F_LW * value."""
    txf = tx.view(np.float32)
    one = np.float32(1.0)
    for i in range(n):
        r = fs[F_REF, i]
        ws, wt, wr = fs[F_WS, i], fs[F_WT, i], fs[F_WR, i]
        v = np.float32(0.0)
        for k in range(ncorner):
            dt = txf[k, i]
            val = _compare(func, r, dt) if compare else dt
            wk = one
            if ncorner > 1:
                wk = ws if k & 1 else one - ws
            if ncorner > 2:
                wk *= wt if k & 2 else one - wt
            if ncorner > 4:
                wk *= wr if k & 4 else one - wr
            v += wk * val
        res[u, 0, i] += v * fs[F_LW, i]


@njit(**_JIT)
def _sample_at(n, texels, desc, u, fs, iscr, tx, res, uniform, ul1, ul2, ufrac, ulin, first):
    """Sample the level(s) of each fragment at F_S/F_T/F_R; res[u] += F_WGT * value.
    uniform: every fragment takes levels ul1, ul2 with weights 1 - ufrac, ufrac and the
    filter ulin, and F_WGT is 1 (the rows F_FRAC, F_LIN, I_L1, I_L2 are not read);
    first: res[u] holds nothing yet (colour textures; depth ones add to zeros)."""
    tgt = desc[u, D_TARGET]
    dims = 1 if tgt == T_1D else (3 if tgt == T_3D else 2)
    if uniform:
        any_linear = ulin > 0.5
        two = ufrac > 0.0
    else:
        any_linear = False
        two = False
        for i in range(n):
            if fs[F_LIN, i] > 0.5:
                any_linear = True
            if fs[F_FRAC, i] > 0.0:
                two = True
    ncorner = (1 << dims) if any_linear else 1
    depth = desc[u, D_DEPTH] != 0
    for level in range(2 if two else 1):
        lw = ufrac if level else np.float32(1.0) - ufrac
        if not uniform:
            for i in range(n):
                f = fs[F_FRAC, i]
                fs[F_LW, i] = fs[F_WGT, i] * (f if level else np.float32(1.0) - f)
        elif depth:
            for i in range(n):
                fs[F_LW, i] = lw
        _texel_addresses(n, desc, u, fs, iscr, I_L2 if level else I_L1, uniform,
                         ul2 if level else ul1, ulin)
        _fetch_corners(n, texels, iscr, ncorner, tx)
        if depth:
            _accumulate_depth(n, tx, ncorner, fs, res, u, desc[u, D_COMPARE] != 0,
                              desc[u, D_COMPARE_FUNC])
        else:
            _accumulate_color(n, tx, ncorner, fs, res, u, not uniform, lw,
                              first and level == 0)


@njit(**_JIT)
def sample_unit(n, off, var, planes, texels, desc, par, u, res, fs, iscr, tx):
    """The filtered texel of unit u for the n fragments off.. of the span: res[u] (4, n)
    float32 RGBA, canonical (depth textures: the value in res[u, 0])."""
    K = planes.shape[0] - 1
    tgt = desc[u, D_TARGET]
    slot = desc[u, D_SLOT]
    cube = tgt == T_CUBE
    dims = 1 if tgt == T_1D else (3 if tgt == T_3D else 2)
    has_planes = planes[K, 0] != 0.0 or planes[K, 1] != 0.0 or planes[K, 2] != 0.0
    q_is_one = (has_planes and planes[slot + 3, 0] == planes[K, 0]
                and planes[slot + 3, 1] == planes[K, 1] and planes[slot + 3, 2] == planes[K, 2])
    _coordinates(n, off, var, slot, not (q_is_one or cube), fs)
    if desc[u, D_DEPTH] and desc[u, D_COMPARE]:
        # the reference value r, before cube or wrap processing, clamped to [0, 1]
        for i in range(n):
            fs[F_REF, i] = min(max(fs[F_R, i], np.float32(0.0)), np.float32(1.0))
    eb = D_LEVELS + desc[u, D_LEVEL_BASE] * LEVEL_ENTRY
    wb = np.float32(max(desc[u, eb + 1], 1))
    hb = np.float32(max(desc[u, eb + 2], 1)) if dims >= 2 else np.float32(0.0)
    db = np.float32(max(desc[u, eb + 3], 1)) if dims == 3 else np.float32(0.0)
    bias, lo, hi = par[u, P_BIAS], par[u, P_MIN_LOD], par[u, P_MAX_LOD]
    need = desc[u, D_NEED_LAMBDA] != 0
    aniso = desc[u, D_ANISO] != 0 and need and has_planes
    denom = K if cube else slot + 3
    affine = has_planes and planes[denom, 1] == 0.0 and planes[denom, 2] == 0.0 and not cube
    per_fragment = need and has_planes and (not affine or aniso or cube)
    if per_fragment:
        _derivatives(n, off, planes, slot, denom, fs)
    if cube:
        _cube_faces(n, fs, iscr, per_fragment)
    lam_u = np.float32(0.0)
    if per_fragment:
        _rho(n, fs, iscr, wb, hb, db, aniso, par[u, P_MAX_ANISO])
        fast_log2(n, fs, F_FRAC, F_LAM, iscr)
        for i in range(n):
            fs[F_LAM, i] = min(max(np.float32(0.5) * fs[F_LAM, i] + bias, lo), hi)
    elif need and has_planes:
        # affine coordinates: the same derivatives over the span, one λ
        q0 = planes[denom, 0] + planes[denom, 1] * off
        ux = planes[slot, 1] / q0 * wb
        uy = planes[slot, 2] / q0 * wb
        vx = planes[slot + 1, 1] / q0 * hb
        vy = planes[slot + 1, 2] / q0 * hb
        wx = planes[slot + 2, 1] / q0 * db
        wy = planes[slot + 2, 2] / q0 * db
        lam_u = np.float32(_lod(max(ux * ux + vx * vx + wx * wx, uy * uy + vy * vy + wy * wy),
                                bias, lo, hi))
    elif need:
        # no derivatives (points, lines, pixel rectangles): λ = 0, then bias and clamps
        lam_u = np.float32(min(max(bias, lo), hi))
    minf, magf, c = desc[u, D_MIN], desc[u, D_MAG], par[u, P_C]
    base, q = desc[u, D_LEVEL_BASE], desc[u, D_LEVEL_Q]
    ul1, ul2, ufrac, ulin = _select(lam_u, minf, magf, c, base, q)
    if per_fragment:
        _select_levels(n, fs, iscr, minf, magf, c, base, q)
    if desc[u, D_DEPTH]:
        for i in range(n):
            res[u, 0, i] = np.float32(0.0)
    nmax = 1
    if aniso:
        for i in range(n):
            nmax = max(nmax, iscr[I_N, i])
        for k in range(3):
            for i in range(n):
                fs[F_S0 + k, i] = fs[F_S + k, i]
    for k in range(nmax):
        if aniso:
            # sample k of N at (k + 1) / (N + 1) - 1/2 along the major axis
            for i in range(n):
                nn = iscr[I_N, i]
                off_k = np.float32(k + 1) / np.float32(nn + 1) - np.float32(0.5)
                fs[F_WGT, i] = np.float32(1.0) / np.float32(nn) if k < nn else np.float32(0.0)
                for a in range(3):
                    fs[F_S + a, i] = _sane(fs[F_S0 + a, i] + off_k * fs[F_AX + a, i])
        elif per_fragment:
            for i in range(n):
                fs[F_WGT, i] = np.float32(1.0)
        _sample_at(n, texels, desc, u, fs, iscr, tx, res, not per_fragment, ul1, ul2, ufrac,
                   ulin, k == 0)


# ----------------------------------------------------------------------------- environment
@njit(**_JIT)
def _depth_to_rgba(n, res, u, mode):
    """A filtered depth value (res[u, 0]) as LUMINANCE, INTENSITY or ALPHA."""
    for i in range(n):
        x = res[u, 0, i]
        if mode == 0:
            res[u, 1, i] = x
            res[u, 2, i] = x
            res[u, 3, i] = np.float32(1.0)
        elif mode == 1:
            res[u, 1, i] = x
            res[u, 2, i] = x
            res[u, 3, i] = x
        else:
            res[u, 3, i] = x
            res[u, 0, i] = np.float32(0.0)
            res[u, 1, i] = np.float32(0.0)
            res[u, 2, i] = np.float32(0.0)


@njit(**_JIT)
def _operand(n, src, u, channel, op, res, env, dst):
    """env[dst] = one channel of a combine argument (Table 3.23): the source's channel,
    1 - it, its alpha or 1 - alpha.  Sources TEXTURE / TEXTUREn read res, the others env."""
    ch = channel if (op == OP_COLOR or op == OP_ONE_MINUS_COLOR) else 3
    inv = op == OP_ONE_MINUS_COLOR or op == OP_ONE_MINUS_ALPHA
    one = np.float32(1.0)
    if src == SRC_TEXTURE or src >= SRC_TEXTURE0:
        t = u if src == SRC_TEXTURE else src - SRC_TEXTURE0
        for i in range(n):
            v = res[t, ch, i]
            env[dst, i] = one - v if inv else v
    else:
        row = (E_CONST if src == SRC_CONSTANT else (E_PRIM if src == SRC_PRIMARY else E_CUR)) + ch
        for i in range(n):
            v = env[row, i]
            env[dst, i] = one - v if inv else v


@njit(**_JIT)
def _combine_op(n, op, env, c, scale, dst):
    """One channel of the combine function (Table 3.24) of env args, scaled, clamped."""
    one = np.float32(1.0)
    zero = np.float32(0.0)
    a0, a1, a2 = E_ARG + c, E_ARG + 4 + c, E_ARG + 8 + c
    for i in range(n):
        x, y, z = env[a0, i], env[a1, i], env[a2, i]
        if op == COMB_REPLACE:
            v = x
        elif op == COMB_MODULATE:
            v = x * y
        elif op == COMB_ADD:
            v = x + y
        elif op == COMB_ADD_SIGNED:
            v = x + y - np.float32(0.5)
        elif op == COMB_INTERPOLATE:
            v = x * z + y * (one - z)
        else:
            v = x - y
        env[dst, i] = min(max(v * scale, zero), one)


@njit(**_JIT)
def combine_unit(n, off, u, rgba, res, desc, par, env):
    """Apply unit u's texture environment to the running colour of fragments off.. :
    in place on rgba for the fast modes, else through env's E_CUR rows."""
    o = np.uintp(off)
    fast = desc[u, D_FAST_ENV]
    if fast == ENV_MODULATE:
        for c in range(4):
            for i in range(n):
                j = o + np.uintp(i)
                rgba[c, j] = rgba[c, j] * res[u, c, i]
        return
    if fast == ENV_REPLACE:
        for c in range(4):
            for i in range(n):
                rgba[c, o + np.uintp(i)] = res[u, c, i]
        return
    for c in range(4):
        v = par[u, P_ENV_COLOR + c]
        for i in range(n):
            env[E_CUR + c, i] = rgba[c, o + np.uintp(i)]
            env[E_CONST + c, i] = v
    # arguments: rows E_ARG.. : arg0 (r, g, b, a), arg1, arg2
    for k in range(3):
        for c in range(3):
            _operand(n, desc[u, D_SRC_RGB + k], u, c, desc[u, D_OP_RGB + k], res, env,
                     E_ARG + 4 * k + c)
        _operand(n, desc[u, D_SRC_A + k], u, 3, desc[u, D_OP_A + k], res, env, E_ARG + 4 * k + 3)
    op_rgb = desc[u, D_COMB_RGB]
    rgb_scale = np.float32(par[u, P_RGB_SCALE])
    alpha_scale = np.float32(par[u, P_ALPHA_SCALE])
    if op_rgb == COMB_DOT3_RGB or op_rgb == COMB_DOT3_RGBA:
        h = np.float32(0.5)
        for i in range(n):
            dot = np.float32(4.0) * ((env[0, i] - h) * (env[4, i] - h)
                                     + (env[1, i] - h) * (env[5, i] - h)
                                     + (env[2, i] - h) * (env[6, i] - h))
            v = min(max(dot * rgb_scale, np.float32(0.0)), np.float32(1.0))
            env[E_CUR, i] = v
            env[E_CUR + 1, i] = v
            env[E_CUR + 2, i] = v
            if op_rgb == COMB_DOT3_RGBA:
                env[E_CUR + 3, i] = v
    else:
        for c in range(3):
            _combine_op(n, op_rgb, env, c, rgb_scale, E_CUR + c)
    if op_rgb != COMB_DOT3_RGBA:
        _combine_op(n, desc[u, D_COMB_A], env, 3, alpha_scale, E_CUR + 3)
    for c in range(4):
        for i in range(n):
            rgba[c, o + np.uintp(i)] = env[E_CUR + c, i]


@njit(**_JIT)
def apply_units(n, x0, y, rgba, var, planes, mask, fsi, fsf, tex_images, tex_desc, tex_params):
    """Combine each enabled unit's filtered texel with the fragment colours rgba (4, n),
    in unit order (§3.8.13: unit 0's result is unit 1's PREVIOUS, ...), CHUNK fragments
    at a time."""
    units = fsi[F.TEXTURE_UNITS_ON]
    if units == 0 or n <= 0:
        return
    texels = tex_images.view(np.uint32)
    nu = tex_desc.shape[0]
    ch = min(n, CHUNK)
    res = np.empty((nu, 4, ch), np.float32)
    fs = np.empty((NF, ch), np.float32)
    iscr = np.empty((NI, ch), np.int32)
    tx = np.empty((8, ch), np.uint32)
    generic = False
    need_primary = False
    for u in range(nu):
        if (units >> u) & 1:
            if tex_desc[u, D_FAST_ENV] == ENV_GENERIC:
                generic = True
            if tex_desc[u, D_USES_PRIMARY]:
                need_primary = True
    env = np.empty((NE if generic else 1, ch), np.float32)
    for off in range(0, n, ch):
        m = min(ch, n - off)
        for u in range(nu):
            if (units >> u) & 1:
                sample_unit(m, off, var, planes, texels, tex_desc, tex_params, u, res, fs,
                            iscr, tx)
                if tex_desc[u, D_DEPTH]:
                    _depth_to_rgba(m, res, u, tex_desc[u, D_DEPTH_MODE])
        if need_primary:
            for c in range(4):
                for i in range(m):
                    env[E_PRIM + c, i] = rgba[c, np.uintp(off) + np.uintp(i)]
        for u in range(nu):
            if (units >> u) & 1:
                combine_unit(m, off, u, rgba, res, tex_desc, tex_params, env)
