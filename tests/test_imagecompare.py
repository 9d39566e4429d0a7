"""The image pass rule of tests/imagecompare.py on constructed images."""
import numpy as np
import pytest

import imagecompare as ic


def canvas(size=64, value=20):
    return np.full((size, size, 3), value, np.uint8)


def with_line(image, row, colour=(255, 255, 255), start=4, stop=60):
    out = image.copy()
    out[row, start:stop] = colour
    return out


def test_identical_images_pass_with_infinite_psnr():
    image = with_line(canvas(), 30)
    metrics = ic.image_metrics(image, image)
    assert metrics == {"frac_diff": 0.0, "frac_unmatched": 0.0, "mse": 0.0, "psnr": None}
    assert ic.judge(image, image, None)[0]


def test_one_pixel_shift_is_forgiven_by_the_neighbourhood_test():
    a = with_line(canvas(), 30)
    b = with_line(canvas(), 31)
    metrics = ic.image_metrics(a, b)
    assert metrics["frac_diff"] == pytest.approx(2 * 56 / 64 ** 2, abs=1e-6)
    assert metrics["frac_unmatched"] == 0.0


def test_missing_line_fails_the_neighbourhood_test():
    a = with_line(with_line(canvas(), 30), 10)
    b = with_line(canvas(), 30)
    passed, metrics, problems = ic.judge(b, a, None)
    assert metrics["frac_unmatched"] == pytest.approx(56 / 64 ** 2, abs=1e-6)
    assert not passed
    assert any("3x3" in p for p in problems)


def test_missing_pixels_are_found_in_both_directions():
    empty, dotted = canvas(), canvas()
    dotted[::4, ::4] = 200                                  # 256 isolated dots
    forward = ic.unmatched_mask(dotted, empty).sum()
    backward = ic.unmatched_mask(empty, dotted).sum()
    assert forward == 256 and backward == 0
    assert ic.image_metrics(empty, dotted)["frac_unmatched"] == 256 / 64 ** 2


def test_small_uniform_offset_passes_and_large_one_fails():
    base = canvas(value=100)
    assert ic.judge(base + 5, base, None)[0]                # within +-8, PSNR 34 dB
    passed, metrics, problems = ic.judge(base + 12, base, None)
    assert not passed and metrics["frac_diff"] == 1.0
    assert metrics["psnr"] == pytest.approx(10 * np.log10(255 ** 2 / 144), abs=1e-3)


def test_psnr_floor_uses_the_calibration_when_it_is_lower():
    assert ic.tolerances({"psnr": 24.0})["min_psnr"] == 24.0
    assert ic.tolerances({"psnr": 45.0})["min_psnr"] == 30.0
    assert ic.tolerances({"psnr": None})["min_psnr"] == 30.0


def test_calibration_doubles_but_never_goes_below_the_floors():
    limits = ic.tolerances({"frac_diff": 0.05, "frac_unmatched": 0.001, "psnr": 28.0})
    assert limits["max_frac_diff"] == pytest.approx(0.10)
    assert limits["max_frac_unmatched"] == pytest.approx(0.005)
    assert ic.tolerances(None) == {"max_frac_diff": 0.02, "max_frac_unmatched": 0.005,
                                   "min_psnr": 30.0}


def test_wrong_size_fails_with_a_clear_reason():
    passed, metrics, problems = ic.judge(canvas(32), canvas(64), None)
    assert not passed and metrics is None
    assert "32x32" in problems[0] and "64x64" in problems[0]


def test_bad_frames_are_rejected():
    with pytest.raises(ValueError):
        ic.as_rgb_image(np.zeros((8, 8), np.uint8))
    with pytest.raises(ValueError):
        ic.as_rgb_image(np.zeros((8, 8, 3), np.float32))
    assert ic.as_rgb_image(np.zeros((8, 8, 4), np.uint8)).shape == (8, 8, 3)


def test_failure_writes_images_and_names_them(tmp_path):
    expected = with_line(canvas(), 20)
    actual = canvas()
    with pytest.raises(AssertionError) as failure:
        ic.assert_frame_matches("demo", actual, expected, None, tmp_path)
    for suffix in ("softgl", "mesa", "diff"):
        path = tmp_path / ("demo.%s.png" % suffix)
        assert path.exists() and str(path) in str(failure.value)
    diff = ic.load_png(tmp_path / "demo.diff.png")
    assert tuple(diff[20, 10]) == (255, 255, 0)             # unmatched: yellow
    assert tuple(ic.load_png(tmp_path / "demo.softgl.png")[20, 10]) == (20, 20, 20)


def test_png_round_trip_keeps_top_row_first(tmp_path):
    image = canvas()
    image[0, 0] = (255, 0, 0)
    ic.save_png(tmp_path / "a.png", image)
    assert np.array_equal(ic.load_png(tmp_path / "a.png"), image)


def test_text_normalisation_ignores_spacing_only():
    assert ic.normalize_text("a   b\n\n  c\t d  \n") == "a b\nc d"
    assert ic.normalize_text("a b") != ic.normalize_text("ab")
