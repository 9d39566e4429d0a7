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

# rows of the float32 scratch
F_S, F_T, F_R = 0, 1, 2              # coordinates being sampled
F_S0, F_T0, F_R0 = 3, 4, 5           # the fragment's coordinates (anisotropic centre)
F_LAM, F_FRAC, F_LIN, F_WGT = 6, 7, 8, 9
F_WS, F_WT, F_WR = 10, 11, 12        # filter weights per axis
F_AX, F_AY, F_AZ = 13, 14, 15        # anisotropic: major-axis step in (s, t, r)
F_TMP = 16                           # 3 rows
F_REF = 19                           # depth comparison reference r
NF = 20
NF_ENV = 16                          # combine: 3 args x 4 channels + the constant colour
# rows of the int32 scratch
I_FACE, I_L1, I_L2, I_LEV = 0, 1, 2, 3
I_W, I_H, I_D, I_ORG = 4, 5, 6, 7
I_I0, I_J0, I_K0, I_N = 8, 9, 10, 11
I_ADDR = 12                          # 8 rows
NI = 20

COORD_LIMIT = np.float32(8388608.0)  # 2^23: larger coordinates carry no fraction anyway
INV255 = np.float32(1.0 / 255.0)
LN2_INV = np.float32(1.4426950408889634)


@njit(inline="always", **_JIT)
def _sane(v):
    """NaN -> 0, huge -> +-2^23, so that index conversions stay defined."""
    if not (v > -COORD_LIMIT):
        v = -COORD_LIMIT if v < 0 else np.float32(0.0)
    if not (v < COORD_LIMIT):
        v = COORD_LIMIT
    return v


@njit(**_JIT)
def fast_log2(n, x, out, bits_row):
    """out[i] = log2(x[i]) for x > 0 to ~1e-5, vectorizable (exponent + series of the
    mantissa); x <= 0 or NaN gives a very negative value.  bits_row: int32 scratch."""
    xb = x.view(np.int32)
    for i in range(n):
        b = xb[i]
        e = ((b >> 23) & 255) - 127
        bits_row[i] = (b & 0x007FFFFF) | 0x3F800000
        out[i] = np.float32(e)
    m = bits_row.view(np.float32)
    for i in range(n):
        mm = m[i]
        t = (mm - np.float32(1.0)) / (mm + np.float32(1.0))
        t2 = t * t
        ln = np.float32(2.0) * t * (np.float32(1.0) + t2 * (np.float32(1.0 / 3.0) + t2 * (
            np.float32(0.2) + t2 * np.float32(1.0 / 7.0))))
        v = out[i] + ln * LN2_INV
        if not (x[i] > np.float32(1e-30)):
            v = np.float32(-200.0)
        out[i] = v


# ----------------------------------------------------------------------------- coordinates
@njit(**_JIT)
def _coordinates(n, var, slot, divide, dims, S, T, R):
    """s, t, r of the fragments (divided by q when divide), sanitized."""
    vs = var[slot]
    vt = var[slot + 1]
    vr = var[slot + 2]
    vq = var[slot + 3]
    if divide:
        for i in range(n):
            iq = np.float32(1.0) / vq[i]
            S[i] = _sane(vs[i] * iq)
            T[i] = _sane(vt[i] * iq)
            R[i] = _sane(vr[i] * iq)
    else:
        for i in range(n):
            S[i] = _sane(vs[i])
            T[i] = _sane(vt[i])
            R[i] = _sane(vr[i])


@njit(**_JIT)
def _cube_faces(n, S, T, R, face, ms, mt, dsx, dtx, drx, dsy, dty, dry, with_derivs):
    """Cube map face selection (§3.8.6, Table 3.19): face index, face coordinates in S, T;
    with_derivs: the derivatives of the face coordinates overwrite ds*, dt* (x and y)."""
    for i in range(n):
        rx, ry, rz = S[i], T[i], R[i]
        ax, ay, az = abs(rx), abs(ry), abs(rz)
        if ax >= ay and ax >= az:
            if rx >= 0:
                f, sc, tc, ma = 0, -rz, -ry, ax
                dscx, dtcx, dmx = -drx[i], -dtx[i], dsx[i]
                dscy, dtcy, dmy = -dry[i], -dty[i], dsy[i]
            else:
                f, sc, tc, ma = 1, rz, -ry, ax
                dscx, dtcx, dmx = drx[i], -dtx[i], -dsx[i]
                dscy, dtcy, dmy = dry[i], -dty[i], -dsy[i]
        elif ay >= az:
            if ry >= 0:
                f, sc, tc, ma = 2, rx, rz, ay
                dscx, dtcx, dmx = dsx[i], drx[i], dtx[i]
                dscy, dtcy, dmy = dsy[i], dry[i], dty[i]
            else:
                f, sc, tc, ma = 3, rx, -rz, ay
                dscx, dtcx, dmx = dsx[i], -drx[i], -dtx[i]
                dscy, dtcy, dmy = dsy[i], -dry[i], -dty[i]
        else:
            if rz >= 0:
                f, sc, tc, ma = 4, rx, -ry, az
                dscx, dtcx, dmx = dsx[i], -dtx[i], drx[i]
                dscy, dtcy, dmy = dsy[i], -dty[i], dry[i]
            else:
                f, sc, tc, ma = 5, -rx, -ry, az
                dscx, dtcx, dmx = -dsx[i], -dtx[i], -drx[i]
                dscy, dtcy, dmy = -dsy[i], -dty[i], -dry[i]
        face[i] = f
        if ma > np.float32(0.0):
            inv = np.float32(1.0) / ma
        else:
            inv = np.float32(0.0)
        s_ = sc * inv
        t_ = tc * inv
        ms[i] = np.float32(0.5) * (s_ + np.float32(1.0))
        mt[i] = np.float32(0.5) * (t_ + np.float32(1.0))
        if with_derivs:
            h = np.float32(0.5) * inv
            dsx[i] = h * (dscx - s_ * dmx)
            dtx[i] = h * (dtcx - t_ * dmx)
            dsy[i] = h * (dscy - s_ * dmy)
            dty[i] = h * (dtcy - t_ * dmy)
            drx[i] = np.float32(0.0)
            dry[i] = np.float32(0.0)


@njit(**_JIT)
def _derivatives(n, var, planes, slot, denom, coords, dx, dy, ncoord):
    """Window-space derivatives of coords[c] = P_c / P_denom (both planes linear in x, y):
    d/dx = (P_c,x - coord * P_denom,x) / P_denom, the same in y (exact, per fragment)."""
    q0 = planes[denom, 0]
    qx = planes[denom, 1]
    qy = planes[denom, 2]
    for c in range(ncoord):
        px = np.float32(planes[slot + c, 1])
        py = np.float32(planes[slot + c, 2])
        fqx = np.float32(qx)
        fqy = np.float32(qy)
        co = coords[c]
        ox = dx[c]
        oy = dy[c]
        for i in range(n):
            qv = np.float32(q0 + qx * i)
            inv = np.float32(1.0) / qv
            ox[i] = (px - co[i] * fqx) * inv
            oy[i] = (py - co[i] * fqy) * inv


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
def _select_levels(n, lam, d, p, l1, l2, frac, lin):
    minf, magf = d[D_MIN], d[D_MAG]
    c = p[P_C]
    base, q = d[D_LEVEL_BASE], d[D_LEVEL_Q]
    for i in range(n):
        a, b, f, li = _select(lam[i], minf, magf, c, base, q)
        l1[i] = a
        l2[i] = b
        frac[i] = f
        lin[i] = li


@njit(inline="always", **_JIT)
def _lod(rho2, p):
    """λ from ρ²: log2 ρ + bias, clamped to [MIN_LOD, MAX_LOD]."""
    if not (rho2 > 1e-30):
        rho2 = 1e-30
    lam = 0.5 * np.log2(rho2) + p[P_BIAS]
    return min(max(lam, p[P_MIN_LOD]), p[P_MAX_LOD])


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
    k = np.int32(fu)
    w = (u - fu) * lin
    if rep and k < 0:
        k = k + np.int32(N)
    kmin = np.int32(-1) if (bord or lin > half) else np.int32(0)
    kmax = np.int32(N) if bord else np.int32(N - 1)
    return min(max(k, kmin), kmax), w


@njit(**_JIT)
def _texel_addresses(n, d, fs, iscr, lev, uniform_level, level_value):
    """Per fragment: the size and origin of its level (and cube face), the wrapped texel
    indices and weights along each axis, and the address of the first filter corner plus
    the row and slice strides of the padded level."""
    tgt = d[D_TARGET]
    cube = tgt == T_CUBE
    dims = 1 if tgt == T_1D else (3 if tgt == T_3D else 2)
    face = iscr[I_FACE]
    a0, rs, ss = iscr[I_ADDR], iscr[I_ADDR + 1], iscr[I_ADDR + 2]
    S, T, R, lin = fs[F_S], fs[F_T], fs[F_R], fs[F_LIN]
    ws, wt, wr = fs[F_WS], fs[F_WT], fs[F_WR]
    modes = (d[D_WRAP_S], d[D_WRAP_T], d[D_WRAP_R])
    rep_s, mir_s, bord_s = (modes[0] == WRAP_REPEAT, modes[0] == WRAP_MIRRORED_REPEAT,
                            modes[0] == WRAP_CLAMP_TO_BORDER)
    rep_t, mir_t, bord_t = (modes[1] == WRAP_REPEAT, modes[1] == WRAP_MIRRORED_REPEAT,
                            modes[1] == WRAP_CLAMP_TO_BORDER)
    rep_r, mir_r, bord_r = (modes[2] == WRAP_REPEAT, modes[2] == WRAP_MIRRORED_REPEAT,
                            modes[2] == WRAP_CLAMP_TO_BORDER)
    fixed = uniform_level and not cube
    ef = D_LEVELS + level_value * LEVEL_ENTRY
    zero = np.float32(0.0)
    for i in range(n):
        e = ef if fixed else D_LEVELS + ((face[i] if cube else 0) * MAX_LEVELS
                                         + lev[i]) * LEVEL_ENTRY
        org = np.int32(d[e])
        W = max(np.int32(d[e + 1]), np.int32(1))
        H = max(np.int32(d[e + 2]), np.int32(1))
        D = max(np.int32(d[e + 3]), np.int32(1))
        li = lin[i]
        i0, w0 = _wrap(S[i], W, li, rep_s, mir_s, bord_s)
        j0, w1 = np.int32(0), zero
        k0, w2 = np.int32(0), zero
        if dims >= 2:
            j0, w1 = _wrap(T[i], H, li, rep_t, mir_t, bord_t)
        if dims == 3:
            k0, w2 = _wrap(R[i], D, li, rep_r, mir_r, bord_r)
        row = W + np.int32(3)
        sl = (H + np.int32(3)) * row
        a0[i] = org + k0 * sl + j0 * row + i0
        rs[i] = row
        ss[i] = sl
        ws[i] = w0
        wt[i] = w1
        wr[i] = w2


@njit(**_JIT)
def _fetch_corners(n, texels, iscr, ncorner, tx):
    """The one gather pass: tx[k * n + i] = corner k of fragment i's filter footprint."""
    a0, rs, ss = iscr[I_ADDR], iscr[I_ADDR + 1], iscr[I_ADDR + 2]
    for i in range(n):
        a = np.uintp(a0[i])
        tx[i] = texels[a]
        if ncorner > 1:
            one = np.uintp(1)
            tx[n + i] = texels[a + one]
            if ncorner > 2:
                r = np.uintp(rs[i])
                tx[2 * n + i] = texels[a + r]
                tx[3 * n + i] = texels[a + r + one]
                if ncorner > 4:
                    b = a + np.uintp(ss[i])
                    tx[4 * n + i] = texels[b]
                    tx[5 * n + i] = texels[b + one]
                    tx[6 * n + i] = texels[b + r]
                    tx[7 * n + i] = texels[b + r + one]


@njit(inline="always", **_JIT)
def _channel(t, sh):
    return np.float32((t >> sh) & np.uint32(255))


@njit(**_JIT)
def _accumulate_color(n, tx, ncorner, ws, wt, wr, weight, out, first):
    """Filter the fetched RGBA8 corners with the axis weights; out (+)= weight * value."""
    o0, o1, o2, o3 = out[0], out[1], out[2], out[3]
    s0, s1, s2, s3 = np.uint32(0), np.uint32(8), np.uint32(16), np.uint32(24)
    for i in range(n):
        t0 = tx[i]
        r = _channel(t0, s0)
        g = _channel(t0, s1)
        b = _channel(t0, s2)
        a = _channel(t0, s3)
        if ncorner > 1:
            t1 = tx[n + i]
            x = ws[i]
            r += x * (_channel(t1, s0) - r)
            g += x * (_channel(t1, s1) - g)
            b += x * (_channel(t1, s2) - b)
            a += x * (_channel(t1, s3) - a)
            if ncorner > 2:
                t2 = tx[2 * n + i]
                t3 = tx[3 * n + i]
                r2 = _channel(t2, s0)
                g2 = _channel(t2, s1)
                b2 = _channel(t2, s2)
                a2 = _channel(t2, s3)
                r2 += x * (_channel(t3, s0) - r2)
                g2 += x * (_channel(t3, s1) - g2)
                b2 += x * (_channel(t3, s2) - b2)
                a2 += x * (_channel(t3, s3) - a2)
                y = wt[i]
                r += y * (r2 - r)
                g += y * (g2 - g)
                b += y * (b2 - b)
                a += y * (a2 - a)
                if ncorner > 4:
                    t4, t5 = tx[4 * n + i], tx[5 * n + i]
                    t6, t7 = tx[6 * n + i], tx[7 * n + i]
                    r4 = _channel(t4, s0)
                    g4 = _channel(t4, s1)
                    b4 = _channel(t4, s2)
                    a4 = _channel(t4, s3)
                    r4 += x * (_channel(t5, s0) - r4)
                    g4 += x * (_channel(t5, s1) - g4)
                    b4 += x * (_channel(t5, s2) - b4)
                    a4 += x * (_channel(t5, s3) - a4)
                    r6 = _channel(t6, s0)
                    g6 = _channel(t6, s1)
                    b6 = _channel(t6, s2)
                    a6 = _channel(t6, s3)
                    r6 += x * (_channel(t7, s0) - r6)
                    g6 += x * (_channel(t7, s1) - g6)
                    b6 += x * (_channel(t7, s2) - b6)
                    a6 += x * (_channel(t7, s3) - a6)
                    r4 += y * (r6 - r4)
                    g4 += y * (g6 - g4)
                    b4 += y * (b6 - b4)
                    a4 += y * (a6 - a4)
                    z = wr[i]
                    r += z * (r4 - r)
                    g += z * (g4 - g)
                    b += z * (b4 - b)
                    a += z * (a4 - a)
        k = weight[i] * INV255
        if first:
            o0[i] = r * k
            o1[i] = g * k
            o2[i] = b * k
            o3[i] = a * k
        else:
            o0[i] += r * k
            o1[i] += g * k
            o2[i] += b * k
            o3[i] += a * k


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
def _accumulate_depth(n, tx, ncorner, ws, wt, wr, weight, out, first, compare, func, R):
    """Depth textures: each corner's depth (or the result of comparing r with it) is
    filtered; the value goes to out[0] (the depth mode spreads it in _depth_to_rgba)."""
    txf = tx.view(np.float32)
    o = out[0]
    for i in range(n):
        r = R[i]
        v = np.float32(0.0)
        wsum = np.float32(0.0)
        for k in range(ncorner):
            dt = txf[k * n + i]
            val = _compare(func, r, dt) if compare else dt
            wk = ws[i] if k & 1 else np.float32(1.0) - ws[i]
            if ncorner > 2:
                wk *= wt[i] if k & 2 else np.float32(1.0) - wt[i]
            if ncorner > 4:
                wk *= wr[i] if k & 4 else np.float32(1.0) - wr[i]
            if ncorner == 1:
                wk = np.float32(1.0)
            v += wk * val
            wsum += wk
        v *= weight[i]
        o[i] = v if first else o[i] + v


@njit(**_JIT)
def _sample_at(n, texels, d, fs, iscr, tx, out, first, uniform, ul1, ul2, ufrac, ulin):
    """Sample the level(s) of each fragment at F_S/F_T/F_R; out (+)= F_WGT * value."""
    tgt = d[D_TARGET]
    dims = 1 if tgt == T_1D else (3 if tgt == T_3D else 2)
    wgt = fs[F_WGT]
    frac = fs[F_FRAC]
    lw = fs[F_TMP]
    if uniform:
        any_linear = ulin > 0.5
        two = ufrac > 0.0
    else:
        lin = fs[F_LIN]
        any_linear = False
        two = False
        for i in range(n):
            if lin[i] > 0.5:
                any_linear = True
            if frac[i] > 0.0:
                two = True
    ncorner = (1 << dims) if any_linear else 1
    depth = d[D_DEPTH] != 0
    for level in range(2 if two else 1):
        if level == 0:
            for i in range(n):
                lw[i] = wgt[i] * (np.float32(1.0) - frac[i])
        else:
            for i in range(n):
                lw[i] = wgt[i] * frac[i]
        _texel_addresses(n, d, fs, iscr, iscr[I_L1 if level == 0 else I_L2], uniform,
                         ul1 if level == 0 else ul2)
        _fetch_corners(n, texels, iscr, ncorner, tx)
        if depth:
            _accumulate_depth(n, tx, ncorner, fs[F_WS], fs[F_WT], fs[F_WR], lw, out,
                              first and level == 0, d[D_COMPARE] != 0, d[D_COMPARE_FUNC],
                              fs[F_REF])
        else:
            _accumulate_color(n, tx, ncorner, fs[F_WS], fs[F_WT], fs[F_WR], lw, out,
                              first and level == 0)


@njit(**_JIT)
def _rho(n, fs, iscr, dims, wb, hb, db, aniso, max_aniso):
    """ρ² per fragment (into F_FRAC) from the derivative rows (d/dx in TMP.., d/dy in
    AX..); with anisotropy N = min(ceil(Pmax / Pmin), max) samples (I_N), ρ² = (Pmax/N)²
    and the major axis in coordinate space (S0, T0, R0)."""
    dx0, dx1, dx2 = fs[F_TMP], fs[F_TMP + 1], fs[F_TMP + 2]
    dy0, dy1, dy2 = fs[F_AX], fs[F_AY], fs[F_AZ]
    rho2 = fs[F_FRAC]
    count = iscr[I_N]
    ax, ay, az = fs[F_S0], fs[F_T0], fs[F_R0]
    for i in range(n):
        ux, uy = dx0[i] * wb, dy0[i] * wb
        vx, vy = dx1[i] * hb, dy1[i] * hb
        wx, wy = dx2[i] * db, dy2[i] * db
        px = ux * ux + vx * vx + wx * wx
        py = uy * uy + vy * vy + wy * wy
        big = max(px, py)
        if aniso:
            small = min(px, py)
            ratio = np.sqrt(big / small) if small > np.float32(0.0) else np.float32(1e9)
            nn = min(np.ceil(ratio), np.float32(max_aniso))
            if not (nn >= np.float32(1.0)):
                nn = np.float32(1.0)
            count[i] = np.int32(nn)
            big = big / (nn * nn)
            if px >= py:
                ax[i], ay[i], az[i] = dx0[i], dx1[i], dx2[i]
            else:
                ax[i], ay[i], az[i] = dy0[i], dy1[i], dy2[i]
        rho2[i] = big


@njit(**_JIT)
def sample_unit(n, var, planes, texels, d, p, out, fs, iscr, tx):
    """The filtered texel of one unit for n fragments: out (4, n) float32 RGBA, canonical
    (or depth values in out[0] for depth textures)."""
    K = planes.shape[0] - 1
    tgt = d[D_TARGET]
    slot = d[D_SLOT]
    cube = tgt == T_CUBE
    dims = 1 if tgt == T_1D else (3 if tgt == T_3D else 2)
    S, T, R = fs[F_S], fs[F_T], fs[F_R]
    has_planes = planes[K, 0] != 0.0 or planes[K, 1] != 0.0 or planes[K, 2] != 0.0
    q_is_one = (has_planes and planes[slot + 3, 0] == planes[K, 0]
                and planes[slot + 3, 1] == planes[K, 1] and planes[slot + 3, 2] == planes[K, 2])
    _coordinates(n, var, slot, not (q_is_one or cube), dims, S, T, R)
    if d[D_DEPTH] and d[D_COMPARE]:
        # the reference value r, before any cube or wrap processing, clamped to [0, 1]
        rr = fs[F_REF]
        for i in range(n):
            rr[i] = min(max(R[i], np.float32(0.0)), np.float32(1.0))
    eb = D_LEVELS + d[D_LEVEL_BASE] * LEVEL_ENTRY
    wb = np.float32(max(d[eb + 1], 1))
    hb = np.float32(max(d[eb + 2], 1)) if dims >= 2 else np.float32(0.0)
    db = np.float32(max(d[eb + 3], 1)) if dims == 3 else np.float32(0.0)
    need = d[D_NEED_LAMBDA] != 0
    aniso = d[D_ANISO] != 0 and need and has_planes
    denom = K if cube else slot + 3
    affine = has_planes and planes[denom, 1] == 0.0 and planes[denom, 2] == 0.0 and not cube
    per_fragment = need and has_planes and (not affine or aniso or cube)
    dx = fs[F_TMP:F_TMP + 3]
    dy = fs[F_AX:F_AX + 3]
    if per_fragment:
        # exact derivatives of the perspective-correct coordinates, per fragment
        _derivatives(n, var, planes, slot, denom, fs[F_S:F_S + 3], dx, dy, 3)
    elif cube:
        for c in range(3):
            for i in range(n):
                dx[c, i] = np.float32(0.0)
                dy[c, i] = np.float32(0.0)
    if cube:
        _cube_faces(n, S, T, R, iscr[I_FACE], S, T, dx[0], dx[1], dx[2], dy[0], dy[1], dy[2],
                    per_fragment)
    lam_u = np.float32(0.0)
    if per_fragment:
        _rho(n, fs, iscr, dims, wb, hb, db, aniso, p[P_MAX_ANISO])
        lam = fs[F_LAM]
        fast_log2(n, fs[F_FRAC], lam, iscr[I_LEV])
        bias, lo, hi = p[P_BIAS], p[P_MIN_LOD], p[P_MAX_LOD]
        for i in range(n):
            lam[i] = min(max(np.float32(0.5) * lam[i] + bias, lo), hi)
    elif need and has_planes:
        # affine coordinates: the same derivatives over the span, one λ
        q0 = planes[denom, 0]
        ux = planes[slot, 1] / q0 * wb
        uy = planes[slot, 2] / q0 * wb
        vx = planes[slot + 1, 1] / q0 * hb
        vy = planes[slot + 1, 2] / q0 * hb
        wx = planes[slot + 2, 1] / q0 * db
        wy = planes[slot + 2, 2] / q0 * db
        lam_u = np.float32(_lod(max(ux * ux + vx * vx + wx * wx, uy * uy + vy * vy + wy * wy), p))
    elif need:
        # no derivatives (points, lines, pixel rectangles): λ = 0, then bias and clamps
        lam_u = np.float32(min(max(p[P_BIAS], p[P_MIN_LOD]), p[P_MAX_LOD]))
    l1, l2, frac, lin = iscr[I_L1], iscr[I_L2], fs[F_FRAC], fs[F_LIN]
    ul1, ul2, ufrac, ulin = _select(lam_u, d[D_MIN], d[D_MAG], p[P_C], d[D_LEVEL_BASE],
                                    d[D_LEVEL_Q])
    if per_fragment:
        _select_levels(n, fs[F_LAM], d, p, l1, l2, frac, lin)
    else:
        for i in range(n):
            l1[i] = ul1
            l2[i] = ul2
            frac[i] = ufrac
            lin[i] = ulin
    wgt = fs[F_WGT]
    nsamp = iscr[I_N]
    nmax = 1
    if aniso:
        for i in range(n):
            nmax = max(nmax, nsamp[i])
        s0, t0, r0 = S.copy(), T.copy(), R.copy()
    else:
        s0, t0, r0 = S, T, R
    for k in range(nmax):
        # anisotropic: sample k of N at (k + 1) / (N + 1) - 1/2 of the major axis
        for i in range(n):
            if aniso:
                nn = nsamp[i]
                if k < nn:
                    off = np.float32(k + 1) / np.float32(nn + 1) - np.float32(0.5)
                    wgt[i] = np.float32(1.0) / np.float32(nn)
                else:
                    off = np.float32(0.0)
                    wgt[i] = np.float32(0.0)
                S[i] = _sane(s0[i] + off * fs[F_S0, i])
                T[i] = _sane(t0[i] + off * fs[F_T0, i])
                R[i] = _sane(r0[i] + off * fs[F_R0, i])
            else:
                wgt[i] = np.float32(1.0)
        _sample_at(n, texels, d, fs, iscr, tx, out, k == 0, not per_fragment, ul1, ul2,
                   ufrac, ulin)


# ----------------------------------------------------------------------------- environment
@njit(**_JIT)
def _depth_to_rgba(n, out, mode):
    """A filtered depth value (out[0]) as LUMINANCE, INTENSITY or ALPHA (DEPTH_TEXTURE_MODE)."""
    v = out[0]
    for i in range(n):
        x = v[i]
        if mode == 0:
            out[1, i] = x
            out[2, i] = x
            out[3, i] = np.float32(1.0)
        elif mode == 1:
            out[1, i] = x
            out[2, i] = x
            out[3, i] = x
        else:
            out[3, i] = x
            out[0, i] = np.float32(0.0)
            out[1, i] = np.float32(0.0)
            out[2, i] = np.float32(0.0)


@njit(**_JIT)
def _operand(n, src, channel, op, dst):
    """dst = one channel of a combine argument: the source channel, 1 - it, its alpha..."""
    if op == OP_COLOR:
        s = src[channel]
        for i in range(n):
            dst[i] = s[i]
    elif op == OP_ONE_MINUS_COLOR:
        s = src[channel]
        for i in range(n):
            dst[i] = np.float32(1.0) - s[i]
    elif op == OP_ALPHA:
        s = src[3]
        for i in range(n):
            dst[i] = s[i]
    else:
        s = src[3]
        for i in range(n):
            dst[i] = np.float32(1.0) - s[i]


@njit(**_JIT)
def _source(code, u, rgba, prim, res, const):
    if code == SRC_TEXTURE:
        return res[u]
    if code == SRC_CONSTANT:
        return const
    if code == SRC_PRIMARY:
        return prim
    if code == SRC_PREVIOUS:
        return rgba
    return res[code - SRC_TEXTURE0]


@njit(**_JIT)
def _combine_op(n, op, a0, a1, a2, scale, out):
    """One channel of the combine function (Table 3.24), scaled and clamped."""
    one = np.float32(1.0)
    zero = np.float32(0.0)
    if op == COMB_REPLACE:
        for i in range(n):
            out[i] = min(max(a0[i] * scale, zero), one)
    elif op == COMB_MODULATE:
        for i in range(n):
            out[i] = min(max(a0[i] * a1[i] * scale, zero), one)
    elif op == COMB_ADD:
        for i in range(n):
            out[i] = min(max((a0[i] + a1[i]) * scale, zero), one)
    elif op == COMB_ADD_SIGNED:
        for i in range(n):
            out[i] = min(max((a0[i] + a1[i] - np.float32(0.5)) * scale, zero), one)
    elif op == COMB_INTERPOLATE:
        for i in range(n):
            out[i] = min(max((a0[i] * a2[i] + a1[i] * (one - a2[i])) * scale, zero), one)
    elif op == COMB_SUBTRACT:
        for i in range(n):
            out[i] = min(max((a0[i] - a1[i]) * scale, zero), one)


@njit(**_JIT)
def combine_unit(n, u, rgba, prim, res, d, p, env):
    """Apply unit u's texture environment to the running colour rgba (in place)."""
    t = res[u]
    fast = d[D_FAST_ENV]
    if fast == ENV_MODULATE or fast == ENV_REPLACE:
        mod = fast == ENV_MODULATE
        for c in range(4):
            rc = rgba[c]
            tc = t[c]
            for i in range(n):
                rc[i] = rc[i] * tc[i] if mod else tc[i]
        return
    const = env[12:16]
    for c in range(4):
        v = p[P_ENV_COLOR + c]
        cc = const[c]
        for i in range(n):
            cc[i] = v
    # arguments: env rows 0..3 arg0 (r, g, b, a), 4..7 arg1, 8..11 arg2
    for k in range(6):
        arg = k // 2
        alpha = k & 1
        src = _source(d[(D_SRC_A if alpha else D_SRC_RGB) + arg], u, rgba, prim, res, const)
        op = d[(D_OP_A if alpha else D_OP_RGB) + arg]
        for c in range(3 if not alpha else 1):
            ch = 3 if alpha else c
            _operand(n, src, ch, op, env[4 * arg + ch])
    op_rgb = d[D_COMB_RGB]
    dot3 = op_rgb == COMB_DOT3_RGB or op_rgb == COMB_DOT3_RGBA
    if dot3:
        one = np.float32(1.0)
        zero = np.float32(0.0)
        h = np.float32(0.5)
        sc = np.float32(p[P_RGB_SCALE])
        for i in range(n):
            dot = np.float32(4.0) * ((env[0, i] - h) * (env[4, i] - h)
                                     + (env[1, i] - h) * (env[5, i] - h)
                                     + (env[2, i] - h) * (env[6, i] - h))
            v = min(max(dot * sc, zero), one)
            rgba[0, i] = v
            rgba[1, i] = v
            rgba[2, i] = v
            if op_rgb == COMB_DOT3_RGBA:
                rgba[3, i] = v
    for c in range(3 if dot3 else 0, 4):
        if c == 3 and op_rgb == COMB_DOT3_RGBA:
            break
        alpha = c == 3
        _combine_op(n, d[D_COMB_A] if alpha else op_rgb, env[c], env[4 + c], env[8 + c],
                    np.float32(p[P_ALPHA_SCALE] if alpha else p[P_RGB_SCALE]), rgba[c])


@njit(**_JIT)
def apply_units(n, x0, y, rgba, var, planes, mask, fsi, fsf, tex_images, tex_desc, tex_params):
    """Combine each enabled unit's filtered texel with the fragment colours rgba (4, n),
    in unit order (§3.8.13: unit 0's result is unit 1's PREVIOUS, ...)."""
    units = fsi[F.TEXTURE_UNITS_ON]
    if units == 0 or n <= 0:
        return
    texels = tex_images.view(np.uint32)
    nu = tex_desc.shape[0]
    res = np.empty((nu, 4, n), np.float32)
    fs = np.empty((NF, n), np.float32)
    iscr = np.empty((NI, n), np.int32)
    tx = np.empty(8 * n, np.uint32)
    need_primary = False
    for u in range(nu):
        if (units >> u) & 1:
            d = tex_desc[u]
            sample_unit(n, var, planes, texels, d, tex_params[u], res[u], fs, iscr, tx)
            if d[D_DEPTH]:
                _depth_to_rgba(n, res[u], d[D_DEPTH_MODE])
            if d[D_USES_PRIMARY]:
                need_primary = True
    prim = np.empty((4, n if need_primary else 1), np.float32)
    if need_primary:
        for c in range(4):
            for i in range(n):
                prim[c, i] = rgba[c, i]
    env = fs[:NF_ENV]
    for u in range(nu):
        if (units >> u) & 1:
            combine_unit(n, u, rgba, prim, res, tex_desc[u], tex_params[u], env)
