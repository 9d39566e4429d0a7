"""softgl.GLU image scaling and mipmaps against libGLU's results and hand-computed filters."""
from pathlib import Path

import numpy as np
import pytest

import softgl.GLU as G
from softgl.GLU import _gltokens as T
from softgl.GLU import mipmap
from softgl.GLU._backend import RecordingGL

DATA = Path(__file__).parent / "data" / "glu_libglu_images.npz"
STATE = {T.GL_UNPACK_ALIGNMENT: 4, T.GL_PACK_ALIGNMENT: 4}


@pytest.fixture
def rec():
    r = RecordingGL(STATE)
    previous = G.use_gl(r)
    yield r
    G.use_gl(previous)


def group_bytes(fmt, typ):
    return int(mipmap.bytes_per_element(typ) * mipmap.elements_per_group(fmt, typ))


def uploads(calls, name="glTexImage2D"):
    return [a for n, a in calls if n == name]


def tight(payload, w, h, group, alignment=4):
    raw = np.frombuffer(payload, np.uint8)
    row = w * group
    stride = row + (-row) % alignment
    return np.concatenate([raw[i * stride:i * stride + row] for i in range(h)])


def test_build2d_levels_identical_to_libglu(rec):
    """Levels libGLU 9.0 built on Mesa (read back with glGetTexImage, lossless formats),
    stored by tools/check_glu_vs_libglu.py."""
    data = np.load(DATA)
    cases = sorted(int(k.split("_")[-1]) for k in data.files if k.startswith("mip_meta_"))
    assert len(cases) > 60
    for c in cases:
        one_d, internal, w, h, fmt, typ = (int(x) for x in data["mip_meta_%d" % c])
        assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, internal, w, h, fmt, typ,
                                   data["mip_in_%d" % c]) == 0
        ups = uploads(rec.take())
        k = 0
        while "mip_out_%d_%d" % (c, k) in data.files:
            _, level, _, lw, lh, _, f, t, payload = ups[k]
            assert level == k
            got = tight(payload, lw, lh, group_bytes(fmt, typ))
            assert np.array_equal(got, data["mip_out_%d_%d" % (c, k)]), (c, k, w, h, fmt, typ)
            k += 1
        assert k == len(ups)


def test_scale_image_identical_to_libglu(rec):
    data = np.load(DATA)
    cases = sorted(int(k.split("_")[-1]) for k in data.files if k.startswith("scale_meta_"))
    assert len(cases) >= 50
    for c in cases:
        fmt, w, h, typ, wo, ho, typeout, size = (int(x) for x in data["scale_meta_%d" % c])
        out = bytearray(size)
        assert G.gluScaleImage(fmt, w, h, typ, data["scale_in_%d" % c], wo, ho, typeout, out) == 0
        assert bytes(out) == data["scale_out_%d" % c].tobytes(), c


def test_nearest_power_is_libglus():
    assert [mipmap.nearest_power(v) for v in (1, 2, 3, 4, 5, 6, 7, 8, 12, 13, 100, 192)] == \
        [1, 2, 4, 4, 4, 8, 8, 8, 16, 16, 128, 256]


def test_power_of_two_levels_are_rounded_2x2_means(rec):
    rng = np.random.default_rng(5)
    img = rng.integers(0, 256, (8, 4), dtype=np.uint8)
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, T.GL_LUMINANCE, 4, 8, T.GL_LUMINANCE,
                               T.GL_UNSIGNED_BYTE, img) == 0
    ups = uploads(rec.take())
    assert [(a[1], a[3], a[4]) for a in ups] == [(0, 4, 8), (1, 2, 4), (2, 1, 2), (3, 1, 1)]
    level = img.astype(int)
    assert np.array_equal(tight(ups[0][8], 4, 8, 1), img.reshape(-1))
    for k, (w, h) in enumerate([(2, 4), (1, 2)], start=1):
        if level.shape[1] >= 2:
            s = level[0::2, 0::2] + level[0::2, 1::2] + level[1::2, 0::2] + level[1::2, 1::2]
            level = (s + 2) // 4
        assert np.array_equal(tight(ups[k][8], w, h, 1), level.reshape(-1).astype(np.uint8))
    # 1 x 2 -> 1 x 1 averages the two, truncating
    assert tight(ups[3][8], 1, 1, 1)[0] == (level[0, 0] + level[1, 0]) // 2


def test_scale_image_box_filter_by_hand(rec):
    # 4 -> 2 pixels in one row: libGLU's working image is 16 bit (x * 257), box of 2
    src = np.array([0, 100, 200, 255], np.uint8)
    out = G.gluScaleImage(T.GL_LUMINANCE, 4, 1, T.GL_UNSIGNED_BYTE, src, 2, 1, T.GL_UNSIGNED_BYTE)
    expect = [int(((a * 257 + b * 257) + 0.5) / 2) >> 8 for a, b in ((0, 100), (200, 255))]
    assert list(out[:2]) == expect


def test_non_power_of_two_scaled_then_halved(rec):
    rec.state[T.GL_UNPACK_ALIGNMENT] = 1          # rows of 21 bytes, not padded
    img = np.full((5, 7, 3), 77, np.uint8)
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, T.GL_RGB, 7, 5, T.GL_RGB, T.GL_UNSIGNED_BYTE, img) == 0
    ups = uploads(rec.take())
    assert [(a[3], a[4]) for a in ups] == [(8, 4), (4, 2), (2, 1), (1, 1)]
    for a in ups:       # a constant image stays constant through the box filters
        assert set(tight(a[8], a[3], a[4], 3, alignment=1).tolist()) == {77}


def test_float_and_packed_types(rec):
    img = np.linspace(0, 1, 4 * 4 * 4, dtype=np.float32)
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, T.GL_RGBA, 4, 4, T.GL_RGBA, T.GL_FLOAT, img) == 0
    ups = uploads(rec.take())
    lvl1 = np.frombuffer(ups[1][8], np.float32).reshape(2, 2, 4)
    src = img.reshape(4, 4, 4)
    assert np.allclose(lvl1, (src[0::2, 0::2] + src[0::2, 1::2] + src[1::2, 0::2] + src[1::2, 1::2]) / 4)
    px = np.array([0xF800, 0x07E0, 0x001F, 0xFFFF], np.uint16)          # 2x2 of 5-6-5
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, T.GL_RGB, 2, 2, T.GL_RGB,
                               T.GL_UNSIGNED_SHORT_5_6_5, px) == 0
    top = np.frombuffer(uploads(rec.take())[1][8], np.uint16)[0]
    r, g, b = top >> 11, (top >> 5) & 63, top & 31
    assert (r, g, b) == (round(31 * 0.5), round(63 * 0.5), round(31 * 0.5))


def test_error_codes(rec):
    img = np.zeros(64, np.uint8)
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, 3, 0, 4, T.GL_RGB, T.GL_UNSIGNED_BYTE, img) \
        == G.GLU_INVALID_VALUE
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, 3, 4, 4, 0x1234, T.GL_UNSIGNED_BYTE, img) \
        == G.GLU_INVALID_ENUM
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, 3, 4, 4, T.GL_STENCIL_INDEX, T.GL_UNSIGNED_BYTE,
                               img) == G.GLU_INVALID_ENUM
    assert G.gluBuild2DMipmaps(T.GL_TEXTURE_2D, 4, 4, 4, T.GL_RGBA, T.GL_UNSIGNED_SHORT_5_6_5,
                               img) == G.GLU_INVALID_OPERATION
    assert G.gluBuild2DMipmapLevels(T.GL_TEXTURE_2D, 3, 4, 4, T.GL_RGB, T.GL_UNSIGNED_BYTE,
                                    0, 1, 3, img) == G.GLU_INVALID_VALUE     # maxLevel > 2
    assert G.gluScaleImage(T.GL_RGB, -1, 2, T.GL_UNSIGNED_BYTE, img, 2, 2, T.GL_UNSIGNED_BYTE,
                           bytearray(64)) == G.GLU_INVALID_VALUE
    assert G.gluBuild1DMipmaps(T.GL_TEXTURE_1D, 3, 0, T.GL_RGB, T.GL_UNSIGNED_BYTE, img) \
        == G.GLU_INVALID_VALUE
    assert [n for n, a in rec.take() if n.startswith("glTexImage")] == []


def test_levels_subset_and_1d_and_3d(rec):
    img = np.arange(8 * 8, dtype=np.uint8)
    assert G.gluBuild2DMipmapLevels(T.GL_TEXTURE_2D, 1, 8, 8, T.GL_LUMINANCE, T.GL_UNSIGNED_BYTE,
                                    0, 1, 2, img) == 0
    assert [a[1] for a in uploads(rec.take())] == [1, 2]
    assert G.gluBuild1DMipmaps(T.GL_TEXTURE_1D, 1, 5, T.GL_LUMINANCE, T.GL_UNSIGNED_BYTE,
                               img[:5]) == 0
    assert [(a[1], a[3]) for a in uploads(rec.take(), "glTexImage1D")] == [(0, 4), (1, 2), (2, 1)]
    rec.state[T.GL_UNPACK_ALIGNMENT] = 1
    vol = np.full(6 * 5 * 3, 9, np.uint8)
    assert G.gluBuild3DMipmaps(T.GL_TEXTURE_3D, 1, 6, 5, 3, T.GL_LUMINANCE, T.GL_UNSIGNED_BYTE,
                               vol) == 0
    ups = uploads(rec.take(), "glTexImage3D")
    assert [(a[3], a[4], a[5]) for a in ups] == [(8, 4, 4), (4, 2, 2), (2, 1, 1), (1, 1, 1)]
    assert all(set(np.frombuffer(a[9], np.uint8).tolist()) == {9} for a in ups)
