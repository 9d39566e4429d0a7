"""softgl.textures.load_texture: image files to texture objects (round trips through PNG)."""
import numpy as np
import pytest
from PIL import Image

import softgl
from softgl import textures
from softgl.GL import *


@pytest.fixture
def ctx():
    return softgl.offscreen(8, 8)


def level(target, lv, fmt, comps):
    w = glGetTexLevelParameteriv(target, lv, GL_TEXTURE_WIDTH)
    h = glGetTexLevelParameteriv(target, lv, GL_TEXTURE_HEIGHT)
    data = glGetTexImage(target, lv, fmt, GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(h, w, comps)


def test_rgb_round_trip_bottom_up(ctx, tmp_path):
    # 5x3 RGB: not a multiple of 4 bytes per row, so the unpack alignment matters
    rgb = np.random.default_rng(0).integers(0, 256, (3, 5, 3), dtype=np.uint8)
    path = tmp_path / "img.png"
    Image.fromarray(rgb).save(path)
    alignment = glGetIntegerv(GL_UNPACK_ALIGNMENT)
    name = textures.load_texture(path, mipmaps=False)
    assert glIsTexture(name)
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == name
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == alignment         # restored
    assert np.array_equal(level(GL_TEXTURE_2D, 0, GL_RGB, 3), rgb[::-1])  # row 0 = bottom
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_LINEAR
    # flip=False keeps the file's order
    other = textures.load_texture(path, mipmaps=False, flip=False)
    assert other != name
    assert np.array_equal(level(GL_TEXTURE_2D, 0, GL_RGB, 3), rgb)


def test_rgba_mipmaps_into_given_texture(ctx, tmp_path):
    rgba = np.zeros((8, 4, 4), np.uint8)
    rgba[..., 0] = 200
    rgba[..., 3] = np.arange(4)[None, :] * 60
    path = tmp_path / "leaf.png"
    Image.fromarray(rgba, "RGBA").save(path)
    name = int(glGenTextures(1))
    assert textures.load_texture(str(path), texture=name, wrap=GL_CLAMP_TO_EDGE) == name
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGBA
    assert np.array_equal(level(GL_TEXTURE_2D, 0, GL_RGBA, 4), rgba[::-1])
    # the chain 4x8 -> 2x4 -> 1x2 -> 1x1: its last level is the mean (box filter)
    top = level(GL_TEXTURE_2D, 3, GL_RGBA, 4)
    assert top.shape == (1, 1, 4)
    assert abs(int(top[0, 0, 3]) - rgba[..., 3].mean()) <= 1
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_LINEAR_MIPMAP_LINEAR
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T) == GL_CLAMP_TO_EDGE


def test_grey_and_palette_images(ctx, tmp_path):
    grey = np.arange(16, dtype=np.uint8).reshape(4, 4) * 16
    Image.fromarray(grey, "L").save(tmp_path / "g.png")
    textures.load_texture(tmp_path / "g.png", mipmaps=False)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_LUMINANCE
    assert np.array_equal(level(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1)[..., 0], grey[::-1])
    pal = Image.fromarray(grey, "L").convert("P")
    pal.save(tmp_path / "p.png")
    textures.load_texture(tmp_path / "p.png", mipmaps=False)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGB
    got = level(GL_TEXTURE_2D, 0, GL_RGB, 3)
    assert np.array_equal(got[..., 1], grey[::-1])


def test_1d_texture_takes_the_top_row(ctx, tmp_path):
    rgb = np.random.default_rng(2).integers(0, 256, (2, 8, 3), dtype=np.uint8)
    Image.fromarray(rgb).save(tmp_path / "film.png")
    textures.load_texture(tmp_path / "film.png", target=GL_TEXTURE_1D, mipmaps=False)
    data = np.frombuffer(glGetTexImage(GL_TEXTURE_1D, 0, GL_RGB, GL_UNSIGNED_BYTE), np.uint8)
    assert np.array_equal(data.reshape(8, 3), rgb[0])


def test_clear_errors(ctx, tmp_path):
    with pytest.raises(FileNotFoundError, match="not found"):
        textures.load_texture(tmp_path / "missing.png")
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"this is not an image")
    with pytest.raises(ValueError, match="cannot read texture image"):
        textures.load_texture(bad)
    with pytest.raises(IsADirectoryError):
        textures.load_texture(tmp_path)
    with pytest.raises(ValueError):
        textures.load_texture(bad, target=GL_TEXTURE_3D)
