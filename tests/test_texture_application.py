"""Which texture a unit applies and at which coordinates: completeness (§3.8.10; an
incomplete texture leaves the unit as if disabled), target precedence (§3.8.15: cube map >
3D > 2D > 1D), projective coordinates (s/q, t/q interpolated perspective-correctly), and
filtering inside mipmap levels > 0 with random texels (levels addressed and wrapped
individually), against the formulas of tests/texture_reference.py.
"""
import numpy as np
import pytest

import texture_reference as R
from conftest import pixel_ortho

N = 64
CF = (0.2, 0.4, 0.6, 0.8)


def read_rgba(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4).astype(int)


def quad(gl, coords=lambda x, y: (x / N, y / N)):
    pixel_ortho(gl)
    gl.glColor4f(*CF)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
        c = tuple(coords(x, y))
        gl.glTexCoord4f(*(c + (0.0,) * (3 - len(c)) + (1.0,)))
        gl.glVertex2f(x, y)
    gl.glEnd()
    return read_rgba(gl)


def flat_texture(gl, target, value, nearest=True):
    gl.glBindTexture(target, gl.glGenTextures(1))
    v = np.full(4, value, np.uint8)
    if target == gl.GL_TEXTURE_1D:
        gl.glTexImage1D(target, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.tile(v, 2))
    elif target == gl.GL_TEXTURE_2D:
        gl.glTexImage2D(target, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.tile(v, 4))
    elif target == gl.GL_TEXTURE_3D:
        gl.glTexImage3D(target, 0, gl.GL_RGBA, 2, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        np.tile(v, 8))
    else:
        for f in range(6):
            gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.GL_RGBA, 2, 2, 0,
                            gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.tile(v, 4))
    if nearest:
        gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(target)


def modulated(value):
    return np.floor(np.array(CF) * value + 0.5)


def test_incomplete_texture_leaves_the_unit_disabled(gl):
    """The default MIN_FILTER needs mipmaps: with level 0 only the texture is incomplete
    and the fragment keeps its colour (as on Mesa 22); NEAREST makes it complete."""
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    flat_texture(gl, gl.GL_TEXTURE_2D, 100, nearest=False)
    assert np.abs(quad(gl)[N // 2, N // 2] - np.floor(np.array(CF) * 255 + 0.5)).max() <= 1
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    assert np.abs(quad(gl)[N // 2, N // 2] - modulated(100)).max() <= 1
    # a level of the wrong size (level 1 must be 1x1 for a 2x2 base) stays incomplete
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    np.zeros(16, np.uint8))
    assert np.abs(quad(gl)[N // 2, N // 2] - np.floor(np.array(CF) * 255 + 0.5)).max() <= 1
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    np.full(4, 100, np.uint8))
    assert np.abs(quad(gl)[N // 2, N // 2] - modulated(100)).max() <= 1


def test_target_precedence(gl):
    """Enabling 1D, 2D, 3D and the cube map in turn on one unit: the highest enabled
    target is applied (values observed on Mesa 22 for 1D+2D: the 2D texture)."""
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    values = {gl.GL_TEXTURE_1D: 50, gl.GL_TEXTURE_2D: 100, gl.GL_TEXTURE_3D: 150,
              gl.GL_TEXTURE_CUBE_MAP: 250}
    for target, v in values.items():
        flat_texture(gl, target, v)
        got = quad(gl, lambda x, y: (x / N - 0.5, y / N - 0.5, 0.7))
        assert np.abs(got[N // 2, N // 2] - modulated(v)).max() <= 1, target
    for target in (gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_2D):
        gl.glDisable(target)
        lower = {gl.GL_TEXTURE_CUBE_MAP: gl.GL_TEXTURE_3D, gl.GL_TEXTURE_3D: gl.GL_TEXTURE_2D,
                 gl.GL_TEXTURE_2D: gl.GL_TEXTURE_1D}[target]
        got = quad(gl, lambda x, y: (x / N - 0.5, y / N - 0.5, 0.7))
        assert np.abs(got[N // 2, N // 2] - modulated(values[lower])).max() <= 1


def test_projective_coordinates_divide_by_q(gl):
    """Vertex coordinates (s q, t q, 0, q) with q varying 1..4 over the quad: each pixel
    samples at (Σ b_i s_i q_i) / (Σ b_i q_i) for its barycentric b (orthographic, w = 1)
    -- the projective texture lookup of a slide projector."""
    tex = np.random.default_rng(61).integers(0, 256, (8, 8, 4), dtype=np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex)
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    pixel_ortho(gl)
    # one triangle so that the interpolation is barycentric without ambiguity
    verts = [((0, 0), (0.05, 0.1), 1.0), ((64, 0), (0.9, 0.05), 4.0), ((0, 64), (0.1, 0.95), 2.5)]
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), (s, t), q in verts:
        gl.glTexCoord4f(s * q, t * q, 0.0, q)
        gl.glVertex2f(x, y)
    gl.glEnd()
    got = read_rgba(gl)
    ys, xs = np.mgrid[0:N, 0:N] + 0.5
    b1, b2 = xs / 64, ys / 64
    b0 = 1 - b1 - b2
    bs = (b0, b1, b2)
    sq = sum(b * st[0] * q for b, (_, st, q) in zip(bs, verts))
    tq = sum(b * st[1] * q for b, (_, st, q) in zip(bs, verts))
    qq = sum(b * q for b, (_, _, q) in zip(bs, verts))
    u, v = sq / qq * 8, tq / qq * 8
    ok = (b0 > 0.02) & (np.abs(u - np.round(u)) > 0.02) & (np.abs(v - np.round(v)) > 0.02)
    want = tex[np.clip(np.floor(v).astype(int), 0, 7), np.clip(np.floor(u).astype(int), 0, 7)]
    assert ok.sum() > 1000
    assert (np.abs(got - want).max(axis=-1)[ok] <= 1).all()
    # the affine interpolation of s and t alone would be visibly different
    affine_u = sum(b * st[0] for b, (_, st, _) in zip(bs, verts)) * 8
    assert (np.floor(affine_u) != np.floor(u))[ok].mean() > 0.2


@pytest.mark.parametrize("minf,lam", [("LINEAR_MIPMAP_NEAREST", 1.2), ("LINEAR_MIPMAP_NEAREST", 2.7),
                                      ("LINEAR_MIPMAP_LINEAR", 1.35), ("NEAREST_MIPMAP_NEAREST", 2.2)])
@pytest.mark.parametrize("wrap", ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT"])
def test_filtering_inside_mipmap_levels(gl, minf, lam, wrap):
    """Random texels on every level of a 32x16 texture, a uniform λ: the level(s) of
    §3.8.8 filtered with their own sizes and wrap (u = s w_d at level d)."""
    rng = np.random.default_rng(62)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    levels, w, h = [], 32, 16
    while True:
        img = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, len(levels), gl.GL_RGBA, w, h, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, img)
        levels.append(img)
        if w == h == 1:
            break
        w, h = max(w // 2, 1), max(h // 2, 1)
    q = len(levels) - 1
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, "GL_" + minf))
    for p in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, getattr(gl, "GL_" + wrap))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    # 2^λ base texels per pixel along x (s) and along y (t): ρ = 2^λ
    ds, dt = 2.0 ** lam / 32, 2.0 ** lam / 16
    s0, t0 = -0.37, -0.61
    got = quad(gl, lambda x, y: (s0 + ds * x, t0 + dt * y))
    s = s0 + ds * (np.arange(N) + 0.5)
    t = t0 + dt * (np.arange(N) + 0.5)
    S, T = np.meshgrid(s, t)
    filt = R.NEAREST if minf.startswith("NEAREST") else R.LINEAR
    wraps = (getattr(R, wrap),) * 2

    def level_sample(d):
        return R.sample(levels[d][None] / 255.0, (S, T), wraps, filt)

    ok = np.ones((N, N), bool)
    if minf.endswith("MIPMAP_LINEAR"):
        d1, d2, f = R.mipmap_linear_levels(lam, 0, q)
        want = (1 - f) * level_sample(d1) + f * level_sample(d2)
    else:
        d = R.mipmap_nearest_level(lam, 0, q)
        want = level_sample(d)
        if filt == R.NEAREST:
            hd, wd = levels[d].shape[:2]
            for c, n in ((S, wd), (T, hd)):
                u = R.wrap_coordinate(c, getattr(R, wrap), n) * n
                ok &= np.abs(u - np.round(u)) > 0.01
    diff = np.abs(got - R.unorm8(want)).max(axis=-1)
    assert ok.mean() > 0.8
    assert (diff[ok] <= 1).all(), (np.argwhere((diff > 1) & ok)[:5], diff.max())
