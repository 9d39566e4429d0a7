"""Intensity levels, dynamic range and gamma lookup tables (§5.1.1)."""
import math

import numpy as np
import pytest

from softgl.color import (apply_lut, dynamic_range, gamma_decode, gamma_encode, gamma_lut,
                          intensity_levels, intensity_ratio, level_lut, levels_for_ratio,
                          srgb_decode, srgb_encode)


def test_example_5_1():
    assert np.allclose(intensity_levels(3, 1 / 8), [1 / 8, 1 / 4, 1 / 2, 1])


def test_256_levels_with_dynamic_range_50():
    assert dynamic_range(0.02) == pytest.approx(50)
    assert intensity_ratio(255, 0.02) == pytest.approx(1.0154595, abs=1e-7)
    levels = intensity_levels(255, 0.02)
    assert levels[0] == pytest.approx(0.02) and levels[-1] == 1.0
    assert levels[1] == pytest.approx(0.0203, abs=1e-4) and levels[254] == pytest.approx(0.9848, abs=1e-4)
    assert np.allclose(levels[1:] / levels[:-1], intensity_ratio(255, 0.02))


@pytest.mark.parametrize("medium_range,levels", [(1000, 700), (50, 400), (200, 530), (100, 465)])
def test_table_5_1_levels_at_ratio_1_01(medium_range, levels):
    assert levels_for_ratio(medium_range, 1.01) == pytest.approx(levels, rel=0.02)


def test_gamma_lut_linearises_the_display():
    lut = gamma_lut(2.2)
    assert lut.dtype == np.uint8 and lut[0] == 0 and lut[-1] == 255 and np.all(np.diff(lut.astype(int)) >= 0)
    shown = (lut / 255.0) ** 2.2                       # what the display emits
    assert np.allclose(shown, np.arange(256) / 255, atol=0.012)
    assert gamma_lut(2.2, 1024, 4096).dtype == np.uint16


def test_level_lut_shows_the_geometric_levels():
    lut = level_lut(4, 0.05, gamma=2.0)
    shown = (lut / 255.0) ** 2.0
    assert np.allclose(shown, intensity_levels(4, 0.05), rtol=0.03)


def test_transfer_functions_round_trip():
    x = np.linspace(0, 1, 101)
    assert np.allclose(srgb_decode(srgb_encode(x)), x)
    assert np.allclose(gamma_decode(gamma_encode(x, 2.4), 2.4), x)
    assert srgb_encode(0.0031308) == pytest.approx(0.0404499, abs=1e-6)


def test_apply_lut_and_errors():
    lut = gamma_lut(2.2)
    img = np.array([[0, 128], [255, 64]], np.uint8)
    assert np.array_equal(apply_lut(img, lut), lut[img])
    with pytest.raises(TypeError):
        apply_lut(img.astype(float), lut)
    with pytest.raises(ValueError):
        apply_lut(np.array([300]), lut)
    with pytest.raises(ValueError):
        intensity_levels(3, 0.0)
    with pytest.raises(ValueError):
        intensity_levels(0, 0.5)
    with pytest.raises(ValueError):
        gamma_lut(float("nan"))
    assert math.isfinite(levels_for_ratio(10))
