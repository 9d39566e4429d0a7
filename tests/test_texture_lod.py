"""Level of detail and mipmap level choice against §3.8.8-§3.8.9, computed in the test:

  ρ = max(sqrt((du/dx)² + (dv/dx)²), sqrt((du/dy)² + (dv/dy)²)),  u = w_base s, v = h_base t
  λ = log2 ρ + bias_texobj + bias_texunit, clamped to [TEXTURE_MIN_LOD, TEXTURE_MAX_LOD]
  λ <= c: magnification (c = 0.5 for MAG LINEAR with MIN NEAREST_MIPMAP_NEAREST or
  NEAREST_MIPMAP_LINEAR, else 0); the level(s) of texture_reference.mipmap_*.

Every mipmap level is one flat colour, so the level a pixel shows is read off its colour.
On a plane receding in perspective the derivatives are computed exactly from the
projection: s/w, t/w and 1/w are affine in window (x, y), so s = S(x, y) / Q(x, y) and
ds/dx = (S_x - s Q_x) / Q.  Pixels within 0.02 of a level boundary in λ are not compared.
"""
import math

import numpy as np
import pytest

import texture_reference as R
from conftest import pixel_ortho

N = 64
LEVEL_COLORS = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255],
                         [255, 255, 0, 255], [0, 255, 255, 255], [255, 0, 255, 255],
                         [128, 64, 32, 255]], np.uint8)


def read_rgba(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4).astype(int)


def mipmapped_texture(gl, size=64, level0=None):
    """A size x size texture with all levels; level k flat LEVEL_COLORS[k] (level 0 may be
    given instead)."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    k, s = 0, size
    while s >= 1:
        img = np.tile(LEVEL_COLORS[k], (s, s, 1))
        if k == 0 and level0 is not None:
            img = level0
        gl.glTexImage2D(gl.GL_TEXTURE_2D, k, gl.GL_RGBA, s, s, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, img)
        k, s = k + 1, s // 2
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return k - 1                                   # the last level


def filters(gl, minf, magf):
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, "GL_" + minf))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, "GL_" + magf))


# ----------------------------------------------------------------------------- perspective
FRUSTUM = (-0.5, 0.5, -0.5, 0.5, 1.0, 100.0)
PLANE = [(-3.0, -1.0, -1.2, 0.0, 0.0), (3.0, -1.0, -1.2, 1.5, 0.0),
         (3.0, -1.0, -90.0, 1.5, 22.2), (-3.0, -1.0, -90.0, 0.0, 22.2)]   # x, y, z, s, t


def frustum_matrix(l, r, b, t, n, f):
    return np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                     [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                     [0, 0, -1, 0]])


def draw_plane(gl):
    gl.glViewport(0, 0, N, N)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(*FRUSTUM)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    for x, y, z, s, t in PLANE:
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def plane_lambda(size):
    """(λ of every pixel centre, inside mask) for the plane with a size² base level."""
    return _plane(size)[0::3]


def plane_coordinates():
    """(s, t, inside mask) of every pixel centre on the plane."""
    lam, s, t, inside = _plane(1)
    return s, t, inside


def _plane(size):
    P = frustum_matrix(*FRUSTUM)
    win, vals = [], []
    for x, y, z, s, t in PLANE:
        c = P @ np.array([x, y, z, 1.0])
        win.append(((c[0] / c[3] + 1) * N / 2, (c[1] / c[3] + 1) * N / 2))
        vals.append((s / c[3], t / c[3], 1.0 / c[3]))
    win, vals = np.array(win), np.array(vals)
    A = np.column_stack([win[:3], np.ones(3)])
    coef = np.linalg.solve(A, vals[:3])             # columns: S, T, Q as a x + b y + c
    # the fourth vertex lies on the same planes (a planar quad)
    assert np.allclose(np.append(win[3], 1) @ coef, vals[3], rtol=1e-9)
    ys, xs = np.mgrid[0:N, 0:N] + 0.5
    p = np.stack([xs, ys, np.ones_like(xs)], -1)
    S, T, Q = (p @ coef).transpose(2, 0, 1)
    s, t = S / Q, T / Q
    dsdx = (coef[0, 0] - s * coef[0, 2]) / Q
    dsdy = (coef[1, 0] - s * coef[1, 2]) / Q
    dtdx = (coef[0, 1] - t * coef[0, 2]) / Q
    dtdy = (coef[1, 1] - t * coef[1, 2]) / Q
    rho = np.maximum(np.hypot(size * dsdx, size * dtdx), np.hypot(size * dsdy, size * dtdy))
    lam = np.log2(rho)
    # inside the quad, one pixel clear of its edges
    inside = np.ones((N, N), bool)
    for k in range(4):
        a, b = win[k], win[(k + 1) % 4]
        e = (b[0] - a[0]) * (ys - a[1]) - (b[1] - a[1]) * (xs - a[0])
        inside &= e / math.hypot(*(b - a)) > 1.0
    return lam, s, t, inside


def test_perspective_plane_nearest_mipmap_nearest_levels(gl):
    q = mipmapped_texture(gl)
    filters(gl, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    draw_plane(gl)
    got = read_rgba(gl)
    lam, inside = plane_lambda(64)
    near = np.abs((lam - 0.5) - np.round(lam - 0.5)) < 0.02
    ok = inside & ~near
    levels = set()
    for y, x in np.argwhere(ok):
        d = R.mipmap_nearest_level(lam[y, x], 0, q)
        levels.add(d)
        assert (got[y, x] == LEVEL_COLORS[d]).all(), (x, y, lam[y, x], got[y, x], d)
    assert ok.sum() > 1000 and levels >= {0, 1, 2, 3, 4}      # the plane spans the levels


def test_perspective_plane_trilinear_blend(gl):
    """LINEAR_MIPMAP_LINEAR: (1 - frac λ) C[floor λ] + frac λ C[floor λ + 1] per pixel."""
    q = mipmapped_texture(gl)
    filters(gl, "LINEAR_MIPMAP_LINEAR", "LINEAR")
    draw_plane(gl)
    got = read_rgba(gl)
    lam, inside = plane_lambda(64)
    compared = 0
    for y, x in np.argwhere(inside):
        lv = lam[y, x]
        if lv <= 0:
            want = LEVEL_COLORS[0]
        else:
            d1, d2, f = R.mipmap_linear_levels(lv, 0, q)
            want = (1 - f) * LEVEL_COLORS[d1] + f * LEVEL_COLORS[d2]
        assert np.abs(got[y, x] - R.unorm8(want / 255.0)).max() <= 1, (x, y, lv, got[y, x], want)
        compared += 1
    assert compared > 1000


# ----------------------------------------------------------------------------- uniform λ
def draw_uniform(gl, lam, size=64, s0=0.013, t0=0.029, base_size=None):
    """A window-filling quad whose texture coordinates advance 2^λ texels of the base level
    per pixel in x and y (ρ = 2^λ exactly)."""
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    span = 2.0 ** lam * N / (base_size or size)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
        gl.glTexCoord2f(s0 + span * x / N, t0 + span * y / N)
        gl.glVertex2f(x, y)
    gl.glEnd()
    return read_rgba(gl)


def assert_flat(img, color):
    assert (np.abs(img - np.asarray(color, float)).max(axis=-1) <= 1).all(), \
        (img[0, 0], img[N // 2, N // 2], color)


@pytest.mark.parametrize("lam", [-1.3, 0.2, 0.6, 1.2, 1.7, 2.49, 3.1, 4.7, 5.8, 7.5])
def test_nearest_mipmap_nearest_level_per_lambda(gl, lam):
    q = mipmapped_texture(gl)
    filters(gl, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    assert_flat(draw_uniform(gl, lam), LEVEL_COLORS[R.mipmap_nearest_level(lam, 0, q)])


@pytest.mark.parametrize("lam", [-0.5, 0.25, 1.6, 2.05, 3.9, 5.5, 6.3])
@pytest.mark.parametrize("minf", ["LINEAR_MIPMAP_LINEAR", "NEAREST_MIPMAP_LINEAR"])
def test_mipmap_linear_blend_weights(gl, lam, minf):
    q = mipmapped_texture(gl)
    filters(gl, minf, "NEAREST")
    if lam <= 0:
        want = LEVEL_COLORS[0]
    else:
        d1, d2, f = R.mipmap_linear_levels(lam, 0, q)
        want = (1 - f) * LEVEL_COLORS[d1] + f * LEVEL_COLORS[d2]
    assert_flat(draw_uniform(gl, lam), R.unorm8(want / 255.0))


@pytest.mark.parametrize("obj_bias,unit_bias", [(1.0, 0.0), (0.0, 1.0), (1.5, -0.5), (-1.0, 0.0),
                                                (2.0, 1.0), (0.0, -3.0), (20.0, 0.0)])
def test_lod_bias_of_object_and_unit_add(gl, obj_bias, unit_bias):
    """λ = log2 ρ + TEXTURE_LOD_BIAS (glTexParameter) + TEXTURE_LOD_BIAS (glTexEnv on
    TEXTURE_FILTER_CONTROL), the sum clamped to ±MAX_TEXTURE_LOD_BIAS."""
    q = mipmapped_texture(gl)
    filters(gl, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, obj_bias)
    gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, unit_bias)
    limit = float(gl.glGetFloatv(gl.GL_MAX_TEXTURE_LOD_BIAS))
    lam = 1.2 + min(max(obj_bias + unit_bias, -limit), limit)
    assert_flat(draw_uniform(gl, 1.2), LEVEL_COLORS[R.mipmap_nearest_level(lam, 0, q)])


@pytest.mark.parametrize("lam,min_lod,max_lod", [(0.1, 2.2, 1000), (5.2, -1000, 2.7),
                                                  (3.2, 1.0, 2.0), (-2.0, 1.1, 3.0)])
def test_min_and_max_lod_clamp_lambda(gl, lam, min_lod, max_lod):
    q = mipmapped_texture(gl)
    filters(gl, "NEAREST_MIPMAP_LINEAR", "NEAREST")
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_LOD, min_lod)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LOD, max_lod)
    clamped = R.lod(2.0 ** lam, 0.0, min_lod, max_lod)
    d1, d2, f = R.mipmap_linear_levels(clamped, 0, q)
    want = (1 - f) * LEVEL_COLORS[d1] + f * LEVEL_COLORS[d2]
    assert_flat(draw_uniform(gl, lam), R.unorm8(want / 255.0))


@pytest.mark.parametrize("lam", [-1.0, 0.8, 1.7, 3.5])
@pytest.mark.parametrize("minf", ["NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_LINEAR"])
def test_base_and_max_level(gl, lam, minf):
    """BASE_LEVEL 2, MAX_LEVEL 4: ρ is measured in texels of level 2 (16x16), levels come
    from 2..4 only (q = min(p, MAX_LEVEL))."""
    mipmapped_texture(gl)
    filters(gl, minf, "NEAREST")
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, 2)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 4)
    img = draw_uniform(gl, lam, base_size=16)
    if minf == "NEAREST_MIPMAP_NEAREST":
        want = LEVEL_COLORS[R.mipmap_nearest_level(lam, 2, 4)]
    elif lam <= 0:
        want = LEVEL_COLORS[2]
    else:
        d1, d2, f = R.mipmap_linear_levels(lam, 2, 4)
        want = R.unorm8(((1 - f) * LEVEL_COLORS[d1] + f * LEVEL_COLORS[d2]) / 255.0)
    assert_flat(img, want)


# ----------------------------------------------------------------------------- switch-over
@pytest.mark.parametrize("minf,magf,lam,expect", [
    # c = 0.5: λ = 0.3 magnifies with LINEAR at level 0
    ("NEAREST_MIPMAP_NEAREST", "LINEAR", 0.3, "linear0"),
    ("NEAREST_MIPMAP_LINEAR", "LINEAR", 0.3, "linear0"),
    # c = 0: λ = 0.3 minifies; NEAREST_MIPMAP_NEAREST takes level 0 with NEAREST
    ("NEAREST_MIPMAP_NEAREST", "NEAREST", 0.3, "nearest0"),
    ("LINEAR_MIPMAP_NEAREST", "LINEAR", 0.3, "linear0"),
    # NEAREST_MIPMAP_LINEAR with c = 0 blends level 0 (nearest) and level 1
    ("NEAREST_MIPMAP_LINEAR", "NEAREST", 0.3, "blend01"),
    # above c: minification, level 1
    ("NEAREST_MIPMAP_NEAREST", "LINEAR", 0.7, "level1"),
    # a non-mipmapped MIN filter against the MAG filter (c = 0)
    ("NEAREST", "LINEAR", -0.4, "linear0"),
    ("NEAREST", "LINEAR", 0.2, "nearest0"),
    ("LINEAR", "NEAREST", 0.2, "linear0"),
    ("LINEAR", "NEAREST", -0.2, "nearest0"),
])
def test_magnification_minification_switch_over(gl, minf, magf, lam, expect):
    size = 16
    level0 = np.random.default_rng(21).integers(0, 256, (size, size, 4), dtype=np.uint8)
    q = mipmapped_texture(gl, size, level0)
    filters(gl, minf, magf)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_REPEAT)
    img = draw_uniform(gl, lam, size=size)
    span = 2.0 ** lam * N / size
    s = 0.013 + span * (np.arange(N) + 0.5) / N
    t = 0.029 + span * (np.arange(N) + 0.5) / N
    S, T = np.meshgrid(s, t)
    tex = level0[None] / 255.0
    ok = np.ones((N, N), bool)
    if expect in ("nearest0", "blend01"):
        ok = (np.abs(S * size - np.round(S * size)) > 0.01) & (np.abs(T * size - np.round(T * size)) > 0.01)
    if expect == "linear0":
        want = R.sample(tex, (S, T), (R.REPEAT, R.REPEAT), R.LINEAR)
    elif expect == "nearest0":
        want = R.sample(tex, (S, T), (R.REPEAT, R.REPEAT), R.NEAREST)
    elif expect == "blend01":
        d1, d2, f = R.mipmap_linear_levels(lam, 0, q)
        assert (d1, d2) == (0, 1)
        want = (1 - f) * R.sample(tex, (S, T), (R.REPEAT, R.REPEAT), R.NEAREST) + \
            f * LEVEL_COLORS[1] / 255.0
    else:
        want = np.broadcast_to(LEVEL_COLORS[1] / 255.0, (N, N, 4))
    diff = np.abs(img - R.unorm8(want)).max(axis=-1)
    assert ok.mean() > 0.8
    assert (diff[ok] <= 1).all(), (np.argwhere((diff > 1) & ok)[:5], diff.max())


# each case lands on another level than a wrong ρ would: max(|a|, |c|) instead of the
# hypotenuse (first two), the derivatives of u along x and y combined (third), the width
# standing in for the height (first), and one more general case
@pytest.mark.parametrize("a,b,c,d", [(1.2, 0.3, 1.2, 0.2), (0.5, 2.2, 0.3, -2.1),
                                     (2.3, 2.3, 0.1, 0.1), (-3.1, 1.2, 0.7, -0.2)])
def test_rho_is_the_larger_footprint_axis_of_a_non_square_texture(gl, a, b, c, d):
    """A 32x8 texture (levels 32x8 ... 1x1, q = 5) under s = s0 + (a x + b y) / 32,
    t = t0 + (c x + d y) / 8 in texels per pixel: u_x = a, u_y = b, v_x = c, v_y = d and
    ρ = max(sqrt(a² + c²), sqrt(b² + d²)) (not a max of single derivatives)."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    w, h, k = 32, 8, 0
    while True:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, k, gl.GL_RGBA, w, h, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, np.tile(LEVEL_COLORS[k], (h, w, 1)))
        if w == h == 1:
            break
        w, h, k = max(w // 2, 1), max(h // 2, 1), k + 1
    assert k == 5
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    filters(gl, "NEAREST_MIPMAP_NEAREST", "NEAREST")
    pixel_ortho(gl)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
        gl.glTexCoord2f(0.1 + (a * x + b * y) / 32, 0.2 + (c * x + d * y) / 8)
        gl.glVertex2f(x, y)
    gl.glEnd()
    lam = math.log2(max(math.hypot(a, c), math.hypot(b, d)))
    assert abs((lam - 0.5) - round(lam - 0.5)) > 0.02          # clear of a level boundary
    assert_flat(read_rgba(gl), LEVEL_COLORS[R.mipmap_nearest_level(lam, 0, 5)])


def test_perspective_correct_texel_lookup(gl):
    """NEAREST on a random 64x64 level 0 (MIN and MAG NEAREST, one level): on the
    receding plane each pixel shows the texel at s = S/Q, t = T/Q (§3.8.8 with the
    perspective-correct coordinates of §3.5.1), not at affinely interpolated ones."""
    level0 = np.random.default_rng(22).integers(0, 256, (64, 64, 4), dtype=np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 64, 64, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, level0)
    filters(gl, "NEAREST", "NEAREST")
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    draw_plane(gl)
    got = read_rgba(gl)
    s, t, inside = plane_coordinates()
    u, v = (s % 1.0) * 64, (t % 1.0) * 64
    ok = inside & (np.abs(u - np.round(u)) > 0.02) & (np.abs(v - np.round(v)) > 0.02)
    want = level0[np.floor(v).astype(int) % 64, np.floor(u).astype(int) % 64]
    assert ok.sum() > 1000
    bad = np.argwhere(ok & (np.abs(got - want).max(axis=-1) > 1))
    assert bad.size == 0, bad[:5]
