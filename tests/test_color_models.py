"""Colour model conversions (§5.2) against colorsys and the notes' matrices."""
import colorsys

import numpy as np
import pytest

from softgl.color import (MODELS, RGB_FROM_YIQ, RGB_FROM_YUV, YIQ_FROM_RGB, YUV_FROM_RGB,
                          convert, luminance)


def sample_rgb(n=500, seed=0):
    rng = np.random.default_rng(seed)
    corners = np.array([[r, g, b] for r in (0, 1) for g in (0, 1) for b in (0, 1)], float)
    greys = np.repeat(np.linspace(0, 1, 5)[:, None], 3, axis=1)
    ties = np.array([[0.5, 0.5, 0.2], [0.2, 0.5, 0.5], [0.5, 0.2, 0.5], [1, 1e-12, 0]])
    return np.concatenate([rng.uniform(0, 1, (n, 3)), corners, greys, ties])


@pytest.mark.parametrize("model", MODELS)
def test_round_trip_through_every_model(model):
    rgb = sample_rgb()
    back = convert(convert(rgb, "rgb", model), model, "rgb")
    assert np.allclose(back, rgb, atol=1e-6)


@pytest.mark.parametrize("src", MODELS)
@pytest.mark.parametrize("dst", MODELS)
def test_round_trip_between_any_two_models(src, dst):
    rgb = sample_rgb(60, seed=4)
    start = convert(rgb, "rgb", src)
    back = convert(convert(start, src, dst), dst, src)
    if src in ("hsv", "hls"):
        # hue is undefined for greys and wraps at 0 = 1: compare the colours themselves
        back, start = convert(back, src, "rgb"), convert(start, src, "rgb")
    assert np.allclose(back, start, atol=1e-6)


def test_hsv_and_hls_agree_with_colorsys():
    rgb = sample_rgb()
    hsv = convert(rgb, "rgb", "hsv")
    hls = convert(rgb, "rgb", "hls")
    assert np.allclose(hsv, [colorsys.rgb_to_hsv(*c) for c in rgb], atol=1e-12)
    assert np.allclose(hls, [colorsys.rgb_to_hls(*c) for c in rgb], atol=1e-12)
    assert np.allclose(convert(hsv, "hsv", "rgb"), [colorsys.hsv_to_rgb(*c) for c in hsv], atol=1e-12)
    assert np.allclose(convert(hls, "hls", "rgb"), [colorsys.hls_to_rgb(*c) for c in hls], atol=1e-12)
    assert np.all((hsv[:, 0] >= 0) & (hsv[:, 0] < 1))


def test_yiq_close_to_colorsys():
    rgb = sample_rgb()
    yiq = convert(rgb, "rgb", "yiq")
    # colorsys uses Y = .30 R + .59 G + .11 B and unrounded difference formulas
    assert np.allclose(yiq, [colorsys.rgb_to_yiq(*c) for c in rgb], atol=0.01)


def test_matrices_of_the_notes():
    printed_rgb_from_yiq = [[1, 0.956, 0.621], [1, -0.272, -0.647], [1, -1.105, 1.702]]
    printed_yuv = [[0.299, 0.587, 0.114], [-0.147, -0.289, 0.437], [0.615, -0.515, -0.100]]
    printed_rgb_from_yuv = [[1, 0, 1.14], [1, -0.394, -0.581], [1, 2.028, 0]]
    assert np.allclose(RGB_FROM_YIQ, printed_rgb_from_yiq, atol=0.004)
    assert np.allclose(np.round(YUV_FROM_RGB, 3), printed_yuv, atol=1e-9)
    assert np.allclose(RGB_FROM_YUV, printed_rgb_from_yuv, atol=0.001)
    # white has luminance 1 and no chrominance
    assert np.allclose(YIQ_FROM_RGB @ [1, 1, 1], [1, 0, 0], atol=1e-12)
    assert np.allclose(YUV_FROM_RGB @ [1, 1, 1], [1, 0, 0], atol=1e-12)
    # U = 0.493 (B - Y), V = 0.877 (R - Y)
    rgb = sample_rgb(20)
    y = luminance(rgb)
    yuv = convert(rgb, "rgb", "yuv")
    assert np.allclose(yuv[:, 1], 0.493 * (rgb[:, 2] - y)) and np.allclose(yuv[:, 2], 0.877 * (rgb[:, 0] - y))


def test_cmy_and_cmyk():
    assert np.allclose(convert([0.2, 0.4, 0.6], "rgb", "cmy"), [0.8, 0.6, 0.4])
    cmyk = convert([0.2, 0.4, 0.6], "rgb", "cmyk")
    assert np.allclose(cmyk, [0.4, 0.2, 0.0, 0.4])       # K = min(C, M, Y), C_K = C - K
    assert np.allclose(convert([0, 0, 0], "rgb", "cmyk"), [0, 0, 0, 1])
    assert np.allclose(convert([0.1, 0.2, 0.3, 0.5], "cmyk", "cmy"), [0.6, 0.7, 0.8])


def test_known_hues_and_white_point():
    hsv = convert(np.eye(3), "rgb", "hsv")
    assert np.allclose(hsv[:, 0], [0, 1 / 3, 2 / 3]) and np.allclose(hsv[:, 1:], 1)
    xyy = convert([1, 1, 1], "rgb", "xyy")
    assert np.allclose(xyy, [0.3127, 0.3290, 1.0], atol=1e-12)
    xyy_c = convert([1, 1, 1], "rgb", "xyy", white="C")
    assert np.allclose(xyy_c, [0.31006, 0.31616, 1.0], atol=1e-12)
    assert np.allclose(convert([0, 0, 0], "rgb", "xyy")[:2], [0.3127, 0.3290])


def test_shapes_and_errors():
    rgb = np.random.default_rng(1).uniform(0, 1, (4, 5, 3))
    assert convert(rgb, "rgb", "cmyk").shape == (4, 5, 4)
    assert convert(rgb, "RGB", "HSV").shape == (4, 5, 3)
    with pytest.raises(ValueError):
        convert(rgb, "rgb", "lab")
    with pytest.raises(ValueError):
        convert([1, 2], "rgb", "hsv")
    with pytest.raises(ValueError):
        convert([1, 2, 3], "cmyk", "rgb")
    with pytest.raises(ValueError):
        convert([1, 1, 1], "rgb", "xyz", white="D50")
    out = convert([np.nan, 0.5, 0.5], "rgb", "hsv")       # NaN flows through, no crash
    assert out.shape == (3,)
