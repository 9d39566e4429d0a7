"""Texture images (§3.8.1-§3.8.5): client formats and types converted to texels as §3.6.4
specifies (unsigned components c / (2^b - 1), packed types by the bit layouts of
Tables 3.11-3.13, FLOAT clamped), the pixel store unpack modes, glTexSubImage and
glCopyTexImage / glCopyTexSubImage contents, checked through glGetTexImage of an RGBA8
texture (one unorm8 step of tolerance for the conversion's rounding).
"""
import numpy as np
import pytest

from conftest import pixel_ortho

RNG = np.random.default_rng(51)

# type -> (numpy dtype, [(component, shift, bits), ...]) for the packed types
PACKED = {
    "UNSIGNED_BYTE_3_3_2": (np.uint8, [("R", 5, 3), ("G", 2, 3), ("B", 0, 2)]),
    "UNSIGNED_BYTE_2_3_3_REV": (np.uint8, [("R", 0, 3), ("G", 3, 3), ("B", 6, 2)]),
    "UNSIGNED_SHORT_5_6_5": (np.uint16, [("R", 11, 5), ("G", 5, 6), ("B", 0, 5)]),
    "UNSIGNED_SHORT_5_6_5_REV": (np.uint16, [("R", 0, 5), ("G", 5, 6), ("B", 11, 5)]),
    "UNSIGNED_SHORT_4_4_4_4": (np.uint16, [("R", 12, 4), ("G", 8, 4), ("B", 4, 4), ("A", 0, 4)]),
    "UNSIGNED_SHORT_4_4_4_4_REV": (np.uint16, [("R", 0, 4), ("G", 4, 4), ("B", 8, 4),
                                               ("A", 12, 4)]),
    "UNSIGNED_SHORT_5_5_5_1": (np.uint16, [("R", 11, 5), ("G", 6, 5), ("B", 1, 5), ("A", 0, 1)]),
    "UNSIGNED_SHORT_1_5_5_5_REV": (np.uint16, [("R", 0, 5), ("G", 5, 5), ("B", 10, 5),
                                               ("A", 15, 1)]),
    "UNSIGNED_INT_8_8_8_8": (np.uint32, [("R", 24, 8), ("G", 16, 8), ("B", 8, 8), ("A", 0, 8)]),
    "UNSIGNED_INT_8_8_8_8_REV": (np.uint32, [("R", 0, 8), ("G", 8, 8), ("B", 16, 8),
                                             ("A", 24, 8)]),
    "UNSIGNED_INT_10_10_10_2": (np.uint32, [("R", 22, 10), ("G", 12, 10), ("B", 2, 10),
                                            ("A", 0, 2)]),
    "UNSIGNED_INT_2_10_10_10_REV": (np.uint32, [("R", 0, 10), ("G", 10, 10), ("B", 20, 10),
                                                ("A", 30, 2)]),
}


def texture(gl):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)


def readback(gl, w, h, level=0):
    data = gl.glGetTexImage(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(h, w, 4).astype(int)


def close(got, want):
    return np.abs(got - np.asarray(want)).max() <= 1


@pytest.mark.parametrize("typ", sorted(PACKED))
@pytest.mark.parametrize("order", ["RGB", "BGR"])
def test_packed_types(gl, typ, order):
    dtype, fields = PACKED[typ]
    has_alpha = any(c == "A" for c, _, _ in fields)
    fmt = (order + "A") if has_alpha else order
    # a component named R in the layout is the format's first component (§3.6.4)
    names = dict(zip("RGBA", fmt))
    w, h = 3, 2
    vals = {c: RNG.integers(0, 1 << b, (h, w)) for c, _, b in fields}
    packed = np.zeros((h, w), np.uint64)
    for c, shift, bits in fields:
        packed |= vals[c].astype(np.uint64) << np.uint64(shift)
    texture(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, w, h, 0, getattr(gl, "GL_" + fmt),
                    getattr(gl, "GL_" + typ), packed.astype(dtype))
    assert gl.glGetError() == gl.GL_NO_ERROR
    want = np.zeros((h, w, 4))
    want[..., 3] = 255
    for c, _, bits in fields:
        want[..., "RGBA".index(names[c])] = np.floor(vals[c] / ((1 << bits) - 1) * 255 + 0.5)
    assert close(readback(gl, w, h), want)


@pytest.mark.parametrize("typ,dtype,bits", [("UNSIGNED_BYTE", np.uint8, 8),
                                            ("UNSIGNED_SHORT", np.uint16, 16),
                                            ("UNSIGNED_INT", np.uint32, 32)])
@pytest.mark.parametrize("fmt", ["RGBA", "BGRA", "RGB", "LUMINANCE", "LUMINANCE_ALPHA",
                                 "ALPHA", "RED", "GREEN", "BLUE"])
def test_unsigned_types_and_formats(gl, fmt, typ, dtype, bits):
    """c / (2^b - 1) per component; missing colour components 0 (R, G, B) and alpha 1;
    LUMINANCE L -> (L, L, L) (§3.6.4, Table 3.15's conversion to RGBA)."""
    n = {"RGBA": 4, "BGRA": 4, "RGB": 3, "LUMINANCE": 1, "LUMINANCE_ALPHA": 2}.get(fmt, 1)
    w, h = 2, 3
    raw = RNG.integers(0, 1 << bits, (h, w, n), dtype=np.uint64).astype(dtype)
    c = raw.astype(float) / ((1 << bits) - 1)
    rgba = np.zeros((h, w, 4))
    rgba[..., 3] = 1
    if fmt in ("RGBA", "RGB"):
        rgba[..., :n] = c
    elif fmt == "BGRA":
        rgba[..., [2, 1, 0, 3]] = c
    elif fmt == "LUMINANCE":
        rgba[..., :3] = c
    elif fmt == "LUMINANCE_ALPHA":
        rgba[..., :3] = c[..., :1]
        rgba[..., 3] = c[..., 1]
    else:
        rgba[..., "RGBA".index({"RED": "R", "GREEN": "G", "BLUE": "B", "ALPHA": "A"}[fmt])] = c[..., 0]
    texture(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, w, h, 0, getattr(gl, "GL_" + fmt),
                    getattr(gl, "GL_" + typ), raw)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert close(readback(gl, w, h), np.floor(rgba * 255 + 0.5))


def test_float_type_is_clamped(gl):
    vals = np.array([[-0.5, 0.25, 1.7, 0.5], [0.1, 0.9, 0.0, 1.0]], np.float32)
    texture(gl)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 1, 0, gl.GL_RGBA, gl.GL_FLOAT, vals)
    want = np.floor(np.clip(vals, 0, 1) * 255 + 0.5).reshape(1, 2, 4)
    assert close(readback(gl, 2, 1), want)


def test_unpack_row_length_skips_and_alignment(gl):
    """A 3x2 RGB sub-rectangle of a 5-pixel-wide client image: UNPACK_ROW_LENGTH 5,
    SKIP_PIXELS 1, SKIP_ROWS 2, alignment 4 (rows of 15 bytes padded to 16)."""
    full = RNG.integers(0, 256, (5, 16), dtype=np.uint8)          # 5 rows of 16 bytes
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 5)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    texture(gl)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    full.ravel())
    want = np.full((2, 3, 4), 255)
    for j in range(2):
        for i in range(3):
            want[j, i, :3] = full[2 + j, 3 * (1 + i):3 * (2 + i)]
    assert (readback(gl, 3, 2) == want).all()


def test_sub_image_replaces_only_its_region(gl):
    base = RNG.integers(0, 256, (4, 5, 4), dtype=np.uint8)
    patch = RNG.integers(0, 256, (2, 3, 4), dtype=np.uint8)
    texture(gl)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 5, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, base)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 1, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, patch)
    want = base.astype(int).copy()
    want[1:3, 2:5] = patch
    assert (readback(gl, 5, 4) == want).all()


def test_copy_tex_image_and_sub_image_from_the_framebuffer(gl):
    """glCopyTexImage2D reads the colour buffer rectangle (x, y) upwards into the level,
    row 0 at the bottom; glCopyTexSubImage2D overwrites a region of it."""
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    img = RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)
    img[..., 3] = 255
    gl.glRasterPos2i(10, 20)
    gl.glDrawPixels(8, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    texture(gl)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 11, 22, 4, 3, 0)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert (readback(gl, 4, 3) == img[2:5, 1:5]).all()
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 10, 20, 2, 2)
    want = img[2:5, 1:5].astype(int).copy()
    want[1:3, 1:3] = img[0:2, 0:2]
    assert (readback(gl, 4, 3) == want).all()
