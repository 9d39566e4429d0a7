"""CIE XYZ, xyY and dominant wavelength against colour-science (oracle data in tests/data)."""
import json
import pathlib

import numpy as np
import pytest

from softgl.color import (complementary_wavelength, convert, cmfs, dominant_wavelength,
                          excitation_purity, rgb_to_xyz_matrix, spectral_locus, spectrum_to_xyz)

ORACLE = json.loads((pathlib.Path(__file__).parent / "data" / "cie_oracle.json").read_text())


@pytest.mark.parametrize("white", ["D65", "C"])
def test_rgb_to_xyz_matches_colour_science(white):
    rgb = np.array(ORACLE["rgb"])
    assert np.allclose(rgb_to_xyz_matrix(white), ORACLE[f"matrix_rgb_to_xyz_{white}"], atol=1e-12)
    xyz = convert(rgb, "rgb", "xyz", white=white)
    assert np.allclose(xyz, ORACLE[f"xyz_{white}"], atol=1e-10)
    xyy = convert(rgb, "rgb", "xyy", white=white)
    assert np.allclose(xyy[3:], ORACLE[f"xyy_{white}"], atol=1e-10)


@pytest.mark.parametrize("white", ["D65", "C"])
def test_dominant_and_complementary_wavelength_match_colour_science(white):
    xy = np.array(ORACLE[f"xy_points_{white}"])
    # colour-science reports the nearest 1 nm table entry; we interpolate along the locus
    dom = dominant_wavelength(xy, white)
    comp = complementary_wavelength(xy, white)
    assert np.all(np.abs(dom - ORACLE[f"dominant_{white}"]) <= 0.5 + 1e-6)
    assert np.all(np.abs(comp - ORACLE[f"complementary_{white}"]) <= 0.5 + 1e-6)
    assert np.any(dom < 0) and np.any(comp < 0)          # both purple cases occur
    assert np.allclose(excitation_purity(xy, white), ORACLE[f"purity_{white}"], atol=1e-6)


def test_colour_matching_functions_facts():
    wl, bars = cmfs()
    assert wl[0] == 360 and wl[-1] == 830 and len(wl) == 471
    assert wl[np.argmax(bars[:, 1])] == 555 and bars[:, 1].max() == pytest.approx(1.0, abs=1e-4)
    # the three functions have equal areas: equal-energy white is x = y = 1/3
    flat = spectrum_to_xyz(wl, np.ones_like(wl, dtype=float), k=None)
    assert flat[0] / flat.sum() == pytest.approx(1 / 3, abs=1e-3)
    assert flat[1] / flat.sum() == pytest.approx(1 / 3, abs=1e-3)


@pytest.mark.parametrize("lam", [450.0, 480.0, 505.0, 530.0, 575.0, 610.0])
def test_monochromatic_light_has_its_own_dominant_wavelength(lam):
    wl = np.arange(360.0, 831.0, 0.25)
    spike = np.exp(-0.5 * ((wl - lam) / 0.3) ** 2)
    xyz = spectrum_to_xyz(wl, spike)
    xy = xyz[:2] / xyz.sum()
    assert float(dominant_wavelength(xy, "C")) == pytest.approx(lam, abs=0.5)
    assert float(excitation_purity(xy, "C")) == pytest.approx(1.0, abs=0.01)


def test_complementary_is_on_the_opposite_side():
    wl, locus = spectral_locus()
    green = locus[np.searchsorted(wl, 520)] * 0.5 + np.array([0.31006, 0.31616]) * 0.5
    d = float(dominant_wavelength(green, "C"))
    c = float(complementary_wavelength(green, "C"))
    assert d == pytest.approx(520, abs=0.5) and c < 0        # opposite of green: purple
    assert np.isnan(dominant_wavelength([0.31006, 0.31616], "C"))
