"""Procedural solid textures (softgl.textures, §6.3) against their formulas."""
import numpy as np
import pytest

from softgl import textures as T

LIGHT = np.array(T.WOOD_LIGHT)
DARK = np.array(T.WOOD_DARK)


def test_wood_rings_repeat_every_one_over_rings():
    # exact cylinders around the z axis: the colour depends on r = |(x, y)| only, with
    # period 1 / rings; light on the rings r = m / rings, darkest half-way between
    rings = 5.0
    opts = dict(rings=rings, axis=(0, 0, 1), center=(0, 0, 0), wobble=0.0, sharpness=1.0)
    rng = np.random.default_rng(3)
    p = rng.uniform(-0.6, 0.6, (200, 3))
    r = np.hypot(p[:, 0], p[:, 1])
    direction = p[:, :2] / r[:, None]
    shifted = p.copy()
    shifted[:, :2] += direction / rings                     # one ring further out
    assert np.allclose(T.wood_at(p, **opts), T.wood_at(shifted, **opts), atol=1e-9)
    m = np.arange(1, 4)
    on_ring = np.stack([m / rings, np.zeros(3), np.full(3, 0.3)], axis=1)
    between = np.stack([np.zeros(3), (m + 0.5) / rings, np.full(3, -0.2)], axis=1)
    assert np.allclose(T.wood_at(on_ring, **opts), LIGHT)
    assert np.allclose(T.wood_at(between, **opts), DARK)
    # the profile in between: g = (1 - cos(2 pi rings r)) / 2
    quarter = np.array([[0.25 / rings, 0.0, 0.0]])
    assert np.allclose(T.wood_at(quarter, **opts), LIGHT + 0.5 * (DARK - LIGHT))


def test_wood_is_constant_along_a_tilted_off_centre_axis():
    axis = np.array([0.2, -0.1, 1.0])
    centre = np.array([0.15, -0.2, 0.0])
    opts = dict(rings=4.0, axis=axis, center=centre, wobble=0.0)
    p = np.random.default_rng(0).uniform(-1, 1, (100, 3))
    along = p + 0.37 * axis / np.linalg.norm(axis)
    assert np.allclose(T.wood_at(p, **opts), T.wood_at(along, **opts))
    # the rings are centred on the axis: the point on it is light wood
    assert np.allclose(T.wood_at(centre[None], **opts), LIGHT)


def test_wood_texture_samples_texel_centres():
    size = (4, 6, 8)
    tex = T.wood(size, rings=3.0, wobble=0.2, seed=5)
    assert tex.shape == (4, 6, 8, 3) and tex.dtype == np.uint8 and tex.flags.c_contiguous
    k, j, i = 2, 3, 5
    point = [2 * (i + 0.5) / 8 - 1, 2 * (j + 0.5) / 6 - 1, 2 * (k + 0.5) / 4 - 1]
    rgb = T.wood_at(np.array([point]), rings=3.0, wobble=0.2, seed=5)[0]
    assert np.array_equal(tex[k, j, i], np.floor(rgb * 255 + 0.5).astype(np.uint8))
    # the noise makes the rings wobble, deterministically per seed
    plain = T.wood(16, wobble=0.0)
    assert not np.array_equal(T.wood(16, wobble=0.5), plain)
    assert np.array_equal(T.wood(16, seed=2), T.wood(16, seed=2))
    assert not np.array_equal(T.wood(16, seed=2), T.wood(16, seed=3))


def test_noise_is_smooth_bounded_and_periodic():
    p = np.random.default_rng(1).uniform(-5, 5, (500, 3))
    v = T.noise(p, 1.0, seed=4)
    assert np.all(np.abs(v) <= 1.0)
    # lattice points take the table's values; the lattice repeats every LATTICE cells
    assert np.allclose(T.noise(p + T.LATTICE, 1.0, seed=4), v)
    eps = 1e-6
    dv = T.noise(p + [eps, 0, 0], 1.0, seed=4) - v
    assert np.abs(dv).max() < 1e-5                       # continuous (Lipschitz)


def test_checker_parity():
    tex = T.checker((2, 4, 6), cells=2, a=(1, 1, 1), b=(0, 0, 0))
    k, j, i = np.meshgrid(np.arange(2), np.arange(4), np.arange(6), indexing="ij")
    parity = ((k * 2) // 2 + (j * 2) // 4 + (i * 2) // 6) % 2
    assert np.array_equal(tex[..., 0] == 255, parity == 0)


def test_marble_range_and_veins():
    tex = T.marble(16)
    assert tex.shape == (16, 16, 16, 3)
    # v = 1 (sin = 1): base colour; v = 0: vein colour
    opts = dict(veins=1.0, direction=(1, 0, 0), turbulence=0.0)
    assert np.allclose(T.marble_at(np.array([[0.5, 0, 0]]), **opts), T.MARBLE_BASE)
    assert np.allclose(T.marble_at(np.array([[-0.5, 0, 0]]), **opts), T.MARBLE_VEIN)


def test_bad_arguments_and_hostile_points():
    with pytest.raises(ValueError):
        T.wood(0)
    with pytest.raises(ValueError):
        T.wood(4, axis=(0, 0, 0))
    with pytest.raises(ValueError):
        T.wood(4, rings=float("nan"))
    with pytest.raises(ValueError):
        T.wood_at(np.zeros((3, 2)))
    with pytest.raises(ValueError):
        T.wood(4, light=(1, 2))
    out = T.wood_at(np.array([[np.nan, np.inf, -1e300], [1e300, 0, 0]]))
    assert np.isfinite(out).all()


def test_wood_array_is_ready_for_glteximage3d_with_object_linear_texgen():
    # a 16x8 window whose pixel centres are the texel centres of slice k = 2: with
    # OBJECT_LINEAR planes s = (x + 1) / 2, t = (y + 1) / 2, r = (z + 1) / 2 and
    # GL_NEAREST, the image is that slice (rows bottom-up, as the array's j)
    import softgl
    from softgl.GL import (GL_CLAMP_TO_EDGE, GL_NEAREST, GL_OBJECT_LINEAR, GL_OBJECT_PLANE,
                           GL_QUADS, GL_R, GL_REPLACE, GL_RGB, GL_S, GL_T, GL_TEXTURE_3D,
                           GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_TEXTURE_GEN_MODE,
                           GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
                           GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_WRAP_R,
                           GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_UNPACK_ALIGNMENT,
                           GL_UNSIGNED_BYTE, glBegin, glBindTexture, glEnable, glEnd,
                           glGenTextures, glPixelStorei, glReadPixels, glTexEnvi, glTexGenfv,
                           glTexGeni, glTexImage3D, glTexParameteri, glVertex3f)
    d, h, w = 4, 8, 16
    tex = T.wood((d, h, w), rings=2.0, seed=1)
    softgl.offscreen(w, h)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glBindTexture(GL_TEXTURE_3D, glGenTextures(1))
    for p in (GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER):
        glTexParameteri(GL_TEXTURE_3D, p, GL_NEAREST)
    for p in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
        glTexParameteri(GL_TEXTURE_3D, p, GL_CLAMP_TO_EDGE)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, w, h, d, 0, GL_RGB, GL_UNSIGNED_BYTE, tex)
    glEnable(GL_TEXTURE_3D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    for coord, cap, plane in ((GL_S, GL_TEXTURE_GEN_S, [0.5, 0, 0, 0.5]),
                              (GL_T, GL_TEXTURE_GEN_T, [0, 0.5, 0, 0.5]),
                              (GL_R, GL_TEXTURE_GEN_R, [0, 0, 0.5, 0.5])):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glTexGenfv(coord, GL_OBJECT_PLANE, plane)
        glEnable(cap)
    z = 2 * (2 + 0.5) / d - 1
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex3f(x, y, z)
    glEnd()
    img = np.frombuffer(glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE), np.uint8)
    assert np.array_equal(img.reshape(h, w, 3), tex[2])
