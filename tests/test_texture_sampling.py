"""Texture sampling texel-exact against the GL 1.5 formulas (§3.8.7-§3.8.8), computed by
tests/texture_reference.py: every wrap mode with NEAREST and LINEAR on 1D, 2D and 3D
textures, the border colour and bordered images, cube map face selection (Table 3.19).

A screen-aligned quad under pixel_ortho with texture coordinates affine in x and y puts
pixel centre (x + 1/2, y + 1/2) at known (s, t); GL_REPLACE shows the filtered texel, which
must be within one unorm8 step of the formula.  Pixels whose NEAREST sample lies within
1/100 texel of a texel edge (a tie the spec leaves to the implementation's arithmetic) are
not compared; the ranges are chosen so that there are few.
"""
import numpy as np
import pytest

import texture_reference as R
from conftest import pixel_ortho

N = 64
WRAPS = ("REPEAT", "CLAMP", "CLAMP_TO_EDGE", "CLAMP_TO_BORDER", "MIRRORED_REPEAT")
BORDER = (0.2, 0.4, 0.6, 0.8)


def read_rgba(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4).astype(int)


def random_texels(shape, seed):
    return np.random.default_rng(seed).integers(0, 256, shape + (4,), dtype=np.uint8)


def setup_texture(gl, target, filt, wrap, border_color=BORDER):
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBindTexture(target, gl.glGenTextures(1))
    f = getattr(gl, "GL_" + filt)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, f)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, f)
    w = getattr(gl, "GL_" + wrap)
    for p in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_WRAP_R):
        gl.glTexParameteri(target, p, w)
    gl.glTexParameterfv(target, gl.GL_TEXTURE_BORDER_COLOR, border_color)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(target)


def draw_quad(gl, s_range, t_range, r=None):
    """The full-window quad with s affine in x over s_range, t in y over t_range."""
    (s0, s1), (t0, t1) = s_range, t_range
    gl.glBegin(gl.GL_QUADS)
    for x, y, s, t in ((0, 0, s0, t0), (N, 0, s1, t0), (N, N, s1, t1), (0, N, s0, t1)):
        if r is None:
            gl.glTexCoord2f(s, t)
        else:
            gl.glTexCoord3f(s, t, r(y))
        gl.glVertex2f(x, y)
    gl.glEnd()


def centres(lo, hi):
    """The coordinate at the 64 pixel centres of an axis that runs lo..hi over 0..64."""
    return lo + (np.arange(N) + 0.5) / N * (hi - lo)


def not_a_tie(c, n, wrap):
    """True where a NEAREST sample at coordinate c is clear of a texel edge."""
    w = R.wrap_coordinate(c, getattr(R, wrap), n)
    u = w * n
    clamped = (wrap == "CLAMP") & ((w <= 0) | (w >= 1))     # s clamped to 0 or 1: no tie
    return (np.abs(u - np.round(u)) > 0.01) | clamped


def check(got, want, ok, tolerance=1):
    """Every compared pixel within one unorm8 step of the formula."""
    want = R.unorm8(want)
    diff = np.abs(got - want).max(axis=-1)
    assert ok.mean() > 0.8
    bad = np.argwhere((diff > tolerance) & ok)
    assert bad.size == 0, (len(bad), bad[:5].tolist(),
                           [(got[tuple(b)].tolist(), want[tuple(b)].tolist()) for b in bad[:5]])


@pytest.mark.parametrize("filt", ["NEAREST", "LINEAR"])
@pytest.mark.parametrize("wrap", WRAPS)
def test_2d_wrap_and_filter(gl, wrap, filt):
    """A 4x3 RGBA texture (non-power-of-two height, as GL 2.0 allows) over s in -1.3..2.3,
    t in -0.9..2.1: the samples of the formula at every pixel centre."""
    w, h = 4, 3
    tex = random_texels((h, w), 11)
    setup_texture(gl, gl.GL_TEXTURE_2D, filt, wrap)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, w, h, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    tex)
    draw_quad(gl, (-1.3, 2.3), (-0.9, 2.1))
    s = centres(-1.3, 2.3)[None, :]
    t = centres(-0.9, 2.1)[:, None]
    want = R.sample(tex[None] / 255.0, (s, t), (getattr(R, wrap),) * 2, getattr(R, filt), BORDER)
    ok = np.ones((N, N), bool)
    if filt == "NEAREST":
        ok = not_a_tie(s, w, wrap) & not_a_tie(t, h, wrap)
    check(read_rgba(gl), want, ok)


@pytest.mark.parametrize("filt", ["NEAREST", "LINEAR"])
@pytest.mark.parametrize("wrap", WRAPS)
def test_1d_wrap_and_filter(gl, wrap, filt):
    w = 5
    tex = random_texels((w,), 12)
    setup_texture(gl, gl.GL_TEXTURE_1D, filt, wrap)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, w, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex)
    draw_quad(gl, (-2.1, 1.7), (0.3, 0.3))
    s = centres(-2.1, 1.7)
    want = R.sample(tex[None, None] / 255.0, (s,), (getattr(R, wrap),), getattr(R, filt), BORDER)
    ok = not_a_tie(s, w, wrap) if filt == "NEAREST" else np.ones(N, bool)
    got = read_rgba(gl)
    for row in (0, 31, 63):                     # t is ignored by a 1D texture
        check(got[row], want, ok)


@pytest.mark.parametrize("wrap", ["CLAMP", "CLAMP_TO_BORDER"])
def test_border_colour_far_outside(gl, wrap):
    """Far outside [0, 1] CLAMP_TO_BORDER gives the border colour alone; CLAMP with LINEAR
    clamps s and t to the edge, u - 1/2 = N - 1/2 and -1/2: half the edge texel, half the
    border colour per axis (a quarter texel at a corner)."""
    border = (0.1, 0.9, 0.3, 0.7)
    tex = random_texels((2, 2), 13)
    setup_texture(gl, gl.GL_TEXTURE_2D, "LINEAR", wrap, border)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex)
    draw_quad(gl, (3.0, 4.0), (-5.0, -4.0))
    got = read_rgba(gl)
    if wrap == "CLAMP_TO_BORDER":
        want = np.array(border)
    else:                                           # texel (1, 0): s clamped to 1, t to 0
        want = 0.25 * tex[0, 1] / 255.0 + 0.75 * np.array(border)
    assert np.abs(got - R.unorm8(want)).max() <= 1


@pytest.mark.parametrize("filt", ["NEAREST", "LINEAR"])
@pytest.mark.parametrize("wrap", ["CLAMP", "CLAMP_TO_BORDER", "CLAMP_TO_EDGE", "REPEAT"])
def test_bordered_image(gl, wrap, filt):
    """A 4x4 image with a one-texel border (6x6 texels given): CLAMP and CLAMP_TO_BORDER
    filter with the border texels (not the border colour), CLAMP_TO_EDGE and REPEAT never
    touch them (§3.8.7)."""
    full = random_texels((6, 6), 14)
    setup_texture(gl, gl.GL_TEXTURE_2D, filt, wrap, (1.0, 0.0, 1.0, 0.0))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 6, 6, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    full)
    draw_quad(gl, (-0.4, 1.35), (-0.3, 1.2))
    s = centres(-0.4, 1.35)[None, :]
    t = centres(-0.3, 1.2)[:, None]
    want = R.sample(full[None] / 255.0, (s, t), (getattr(R, wrap),) * 2, getattr(R, filt),
                    (1.0, 0.0, 1.0, 0.0), bordered=True)
    ok = np.ones((N, N), bool)
    if filt == "NEAREST":
        ok = not_a_tie(s, 4, wrap) & not_a_tie(t, 4, wrap)
    check(read_rgba(gl), want, ok)


@pytest.mark.parametrize("filt", ["NEAREST", "LINEAR"])
@pytest.mark.parametrize("wrap", ["REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER"])
def test_3d_sampling_in_r(gl, wrap, filt):
    """A 3x2x4 (w, h, d) texture: s along x, r along y, t fixed; NEAREST picks one slice,
    LINEAR blends two in r (trilinear)."""
    w, h, d = 3, 2, 4
    tex = random_texels((d, h, w), 15)
    setup_texture(gl, gl.GL_TEXTURE_3D, filt, wrap)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, w, h, d, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    tex)
    r0, r1 = -0.55, 1.45
    draw_quad(gl, (-0.35, 1.3), (0.3, 0.3), r=lambda y: r0 + (r1 - r0) * y / N)
    s = centres(-0.35, 1.3)[None, :]
    r = centres(r0, r1)[:, None]
    t = np.full((N, N), 0.3)
    want = R.sample(tex / 255.0, (s, t, r), (getattr(R, wrap),) * 3, getattr(R, filt), BORDER)
    ok = np.ones((N, N), bool)
    if filt == "NEAREST":
        ok = not_a_tie(s, w, wrap) & not_a_tie(r, d, wrap) & np.ones((N, N), bool)
    # three stages of 8-bit fixed-point lerps: llvmpipe (Mesa 22) too is off by 2 on two
    # pixels of exactly this REPEAT case, within 1 elsewhere
    check(read_rgba(gl), want, ok, tolerance=2 if filt == "LINEAR" else 1)


# Table 3.19: major axis -> face, (sc, tc, ma)
CUBE_TABLE = {
    "POSITIVE_X": (0, lambda x, y, z: (-z, -y, x)),
    "NEGATIVE_X": (0, lambda x, y, z: (z, -y, x)),
    "POSITIVE_Y": (1, lambda x, y, z: (x, z, y)),
    "NEGATIVE_Y": (1, lambda x, y, z: (x, -z, y)),
    "POSITIVE_Z": (2, lambda x, y, z: (x, -y, z)),
    "NEGATIVE_Z": (2, lambda x, y, z: (-x, -y, z)),
}
FACES = list(CUBE_TABLE)


def cube_expected(direction, faces_texels):
    """Face and texel of a direction by Table 3.19 and s = (sc/|ma| + 1)/2, NEAREST."""
    x, y, z = direction
    axis = int(np.argmax(np.abs(direction)))
    sign = "POSITIVE" if direction[axis] >= 0 else "NEGATIVE"
    name = sign + "_" + "XYZ"[axis]
    sc, tc, ma = CUBE_TABLE[name][1](x, y, z)
    s = (sc / abs(ma) + 1) / 2
    t = (tc / abs(ma) + 1) / 2
    tex = faces_texels[FACES.index(name)]
    n = tex.shape[0]
    i = min(int(np.floor(s * n)), n - 1)
    j = min(int(np.floor(t * n)), n - 1)
    return tex[j, i], (s * n, t * n)


def test_cube_map_face_selection(gl):
    """64 directions, each drawn as a constant texture coordinate over its own 8x8 block:
    the face of the major axis and the texel at (sc/|ma|, tc/|ma|) of Table 3.19 on 2x2
    faces of distinct colours (so a flipped sc or tc is seen too)."""
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
    faces = random_texels((6, 2, 2), 16)
    for k, name in enumerate(FACES):
        gl.glTexImage2D(getattr(gl, "GL_TEXTURE_CUBE_MAP_" + name), 0, gl.GL_RGBA, 2, 2, 0,
                        gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, faces[k])
    for p, v in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST),
                 (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE), (gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)):
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, p, v)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    rng = np.random.default_rng(17)
    dirs = []
    while len(dirs) < 64:
        d = rng.normal(size=3) * rng.choice([0.5, 3.0])
        a = np.sort(np.abs(d))
        _, (u, v) = cube_expected(d, faces)
        # clear of ties between axes and of texel edges
        if a[2] - a[1] > 0.05 * a[2] and abs(u - 1) > 0.05 and abs(v - 1) > 0.05:
            dirs.append(d)
    gl.glBegin(gl.GL_QUADS)
    for k, d in enumerate(dirs):
        x0, y0 = 8 * (k % 8), 8 * (k // 8)
        gl.glTexCoord3f(*d)
        for x, y in ((x0, y0), (x0 + 8, y0), (x0 + 8, y0 + 8), (x0, y0 + 8)):
            gl.glVertex2f(x, y)
    gl.glEnd()
    got = read_rgba(gl)
    for k, d in enumerate(dirs):
        want, _ = cube_expected(d, faces)
        px = got[8 * (k // 8) + 4, 8 * (k % 8) + 4]
        assert np.abs(px - want.astype(int)).max() <= 1, (d, px, want)
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_cube_map_coordinates_interpolated_across_faces(gl):
    """A quad whose texture coordinate sweeps from -X through +Z to +X: per pixel the
    direction (affine under the orthographic projection) selects face and texel."""
    pixel_ortho(gl)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
    faces = random_texels((6, 4, 4), 18)
    for k, name in enumerate(FACES):
        gl.glTexImage2D(getattr(gl, "GL_TEXTURE_CUBE_MAP_" + name), 0, gl.GL_RGBA, 4, 4, 0,
                        gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, faces[k])
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, p, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    corners = {(0, 0): (-1.0, -0.9, 0.37), (N, 0): (1.0, -0.9, 0.37),
               (N, N): (1.0, 0.8, 0.37), (0, N): (-1.0, 0.8, 0.37)}
    gl.glBegin(gl.GL_QUADS)
    for (x, y), d in corners.items():
        gl.glTexCoord3f(*d)
        gl.glVertex2f(x, y)
    gl.glEnd()
    got = read_rgba(gl)
    xs = centres(-1.0, 1.0)
    ys = centres(-0.9, 0.8)
    compared = 0
    for j in range(0, N, 3):
        for i in range(0, N, 3):
            d = np.array([xs[i], ys[j], 0.37])
            a = np.sort(np.abs(d))
            want, (u, v) = cube_expected(d, faces)
            if a[2] - a[1] < 0.01 or min(abs(u - np.round(u)), abs(v - np.round(v))) < 0.02:
                continue
            compared += 1
            assert np.abs(got[j, i] - want.astype(int)).max() <= 1, (d, got[j, i], want)
    assert compared > 300


def test_new_texture_objects_never_show_a_deleted_ones_texels(gl):
    """Texture objects created and deleted in turn (Python reuses their memory, so their
    id()s repeat): each draw shows its own texel and format, never a cached earlier one."""
    pixel_ortho(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    rng = np.random.default_rng(19)
    for k in range(12):
        fmt = ("RGBA", "LUMINANCE")[k % 2]
        texel = rng.integers(0, 256, 4, dtype=np.uint8)
        name = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, "GL_" + fmt), 1, 1, 0,
                        getattr(gl, "GL_" + fmt), gl.GL_UNSIGNED_BYTE,
                        texel if fmt == "RGBA" else texel[:1])
        draw_quad(gl, (0.2, 0.8), (0.2, 0.8))
        want = texel if fmt == "RGBA" else [texel[0]] * 3 + [255]
        assert (read_rgba(gl)[N // 2, N // 2] == want).all(), k
        gl.glDeleteTextures([name])
