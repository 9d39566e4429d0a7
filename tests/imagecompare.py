"""Image metrics and the pass rule for comparing softgl's frames with Mesa's references.

Two correct GL implementations differ a little (rounding, tie-breaking at edges, texture
filter precision).  How much is measured per case by rendering it on two Mesa drivers,
llvmpipe and softpipe (tools/mesa_reference.py stores the numbers in
tests/references/calibration.json), and a case passes when softgl is not much further from
llvmpipe than softpipe is:

* at most max(2 x calibrated, 2 %) of pixels differ by more than 8 in some channel,
* PSNR at least min(calibrated, 30 dB),
* at most max(2 x calibrated, 0.5 %) of pixels find no pixel within +-8 (every channel) in
  the 3x3 neighbourhood of the same place in the other image, checked both ways (this
  forgives one-pixel edge shifts, not missing lines or glyphs).

Only numpy and Pillow are needed, so the Mesa tools use this module too.
"""
import math
from pathlib import Path

import numpy as np
from PIL import Image

CHANNEL_TOLERANCE = 8
MIN_FRAC_DIFF_ALLOWED = 0.02
MIN_FRAC_UNMATCHED_ALLOWED = 0.005
PSNR_FLOOR_DB = 30.0


def load_png(path):
    """A PNG as an (H, W, 3) uint8 array, top row first."""
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"), dtype=np.uint8).copy()


def save_png(path, pixels):
    """Write an (H, W, 3) uint8 array (top row first) as PNG."""
    Image.fromarray(as_rgb_image(pixels), "RGB").save(path)


def as_rgb_image(pixels):
    """Check and convert a frame to a contiguous (H, W, 3) uint8 array."""
    array = np.asarray(pixels)
    if array.ndim != 3 or array.shape[2] not in (3, 4):
        raise ValueError("a frame must have shape (H, W, 3) or (H, W, 4), not %s"
                         % (array.shape,))
    if array.dtype != np.uint8:
        raise ValueError("a frame must be uint8, not %s" % array.dtype)
    return np.ascontiguousarray(array[:, :, :3])


def channel_difference(a, b):
    """Per-pixel largest absolute channel difference, (H, W) int."""
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)


def unmatched_mask(image, other, tolerance=CHANNEL_TOLERANCE):
    """True where a pixel of `image` has no pixel within `tolerance` (all channels) among
    the 3x3 neighbours of the same place in `other` (borders replicated)."""
    height, width, _ = image.shape
    padded = np.pad(other.astype(np.int16), ((1, 1), (1, 1), (0, 0)), mode="edge")
    source = image.astype(np.int16)
    matched = np.zeros((height, width), dtype=bool)
    for dy in range(3):
        for dx in range(3):
            window = padded[dy:dy + height, dx:dx + width]
            matched |= (np.abs(source - window) <= tolerance).all(axis=2)
    return ~matched


def image_metrics(actual, expected):
    """Metrics of `actual` against `expected` (same shape): a dict with
    frac_diff (pixels differing by > 8 in a channel), frac_unmatched (worse direction of the
    3x3-neighbourhood test), mse (over all channels, 0-255 scale) and psnr (dB; None when
    the images are identical)."""
    actual, expected = as_rgb_image(actual), as_rgb_image(expected)
    if actual.shape != expected.shape:
        raise ValueError("shapes differ: %s vs %s" % (actual.shape, expected.shape))
    pixel_count = actual.shape[0] * actual.shape[1]
    frac_diff = float((channel_difference(actual, expected) > CHANNEL_TOLERANCE).sum())
    frac_diff /= pixel_count
    frac_unmatched = max(unmatched_mask(actual, expected).sum(),
                         unmatched_mask(expected, actual).sum()) / pixel_count
    mse = float(((actual.astype(np.float64) - expected.astype(np.float64)) ** 2).mean())
    psnr = None if mse == 0.0 else 10.0 * math.log10(255.0 ** 2 / mse)
    return {"frac_diff": round(frac_diff, 6), "frac_unmatched": round(float(frac_unmatched), 6),
            "mse": round(mse, 4), "psnr": None if psnr is None else round(psnr, 3)}


def tolerances(calibration):
    """The allowed limits for a case, from its llvmpipe-vs-softpipe calibration dict
    (None or {} means "no calibration": the fixed floors apply)."""
    calibration = calibration or {}
    cal_psnr = calibration.get("psnr")
    return {
        "max_frac_diff": max(2.0 * calibration.get("frac_diff", 0.0), MIN_FRAC_DIFF_ALLOWED),
        "max_frac_unmatched": max(2.0 * calibration.get("frac_unmatched", 0.0),
                                  MIN_FRAC_UNMATCHED_ALLOWED),
        "min_psnr": PSNR_FLOOR_DB if cal_psnr is None else min(float(cal_psnr), PSNR_FLOOR_DB),
    }


def judge(actual, expected, calibration):
    """(passed, metrics, problems): apply the pass rule; problems lists broken limits."""
    actual, expected = as_rgb_image(actual), as_rgb_image(expected)
    if actual.shape != expected.shape:
        return False, None, ["frame is %dx%d, the reference is %dx%d" % (
            actual.shape[1], actual.shape[0], expected.shape[1], expected.shape[0])]
    metrics = image_metrics(actual, expected)
    limits = tolerances(calibration)
    problems = []
    if metrics["frac_diff"] > limits["max_frac_diff"]:
        problems.append("%.2f%% of pixels differ by > %d (allowed %.2f%%)" % (
            100 * metrics["frac_diff"], CHANNEL_TOLERANCE, 100 * limits["max_frac_diff"]))
    if metrics["psnr"] is not None and metrics["psnr"] < limits["min_psnr"]:
        problems.append("PSNR %.1f dB (needs %.1f dB)" % (metrics["psnr"], limits["min_psnr"]))
    if metrics["frac_unmatched"] > limits["max_frac_unmatched"]:
        problems.append("%.2f%% of pixels have no match in the 3x3 neighbourhood "
                        "(allowed %.2f%%)" % (100 * metrics["frac_unmatched"],
                                              100 * limits["max_frac_unmatched"]))
    return not problems, metrics, problems


def difference_image(actual, expected):
    """A picture of where two frames disagree: the reference dimmed to grey, pixels
    differing by > 8 in red, pixels without any 3x3 match (either way) in yellow."""
    actual, expected = as_rgb_image(actual), as_rgb_image(expected)
    grey = (expected.astype(np.float32).mean(axis=2) * 0.35).astype(np.uint8)
    picture = np.repeat(grey[:, :, None], 3, axis=2)
    picture[channel_difference(actual, expected) > CHANNEL_TOLERANCE] = (255, 0, 0)
    unmatched = unmatched_mask(actual, expected) | unmatched_mask(expected, actual)
    picture[unmatched] = (255, 255, 0)
    return picture


def write_failure_images(name, actual, expected, directory):
    """Save softgl's frame, the reference and a difference picture; return their paths."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    actual = as_rgb_image(actual)
    paths = [directory / ("%s.softgl.png" % name), directory / ("%s.mesa.png" % name)]
    save_png(paths[0], actual)
    save_png(paths[1], expected)
    if actual.shape == as_rgb_image(expected).shape:
        paths.append(directory / ("%s.diff.png" % name))
        save_png(paths[2], difference_image(actual, expected))
    return paths


def assert_frame_matches(name, actual, expected, calibration, failure_dir):
    """Assert the pass rule; on failure write images to failure_dir and name them."""
    passed, metrics, problems = judge(actual, expected, calibration)
    if passed:
        return metrics
    paths = write_failure_images(name, actual, expected, failure_dir)
    raise AssertionError("%s does not match Mesa: %s.\n  images: %s" % (
        name, "; ".join(problems), ", ".join(str(p) for p in paths)))


def normalize_text(text):
    """Text output for comparison: lines stripped, inner whitespace runs collapsed to one
    space, blank lines dropped."""
    lines = (" ".join(line.split()) for line in text.splitlines())
    return "\n".join(line for line in lines if line)
