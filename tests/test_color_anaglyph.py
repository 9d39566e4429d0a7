"""Red/green and red/cyan anaglyphs (§4.1.1)."""
import numpy as np
import pytest

from softgl.color import luminance, make_anaglyph


def test_channels_carry_the_two_views():
    rng = np.random.default_rng(0)
    left = rng.uniform(0, 1, (6, 8, 3))
    right = rng.uniform(0, 1, (6, 8, 3))
    rg = make_anaglyph(left, right, "red-green")
    assert np.allclose(rg[..., 0], luminance(left)) and np.allclose(rg[..., 1], luminance(right))
    assert np.all(rg[..., 2] == 0)
    rc = make_anaglyph(left, right, "red-cyan")
    assert np.allclose(rc[..., 1], rc[..., 2]) and np.allclose(rc[..., 2], luminance(right))
    colour = make_anaglyph(left, right, "red-cyan-color")
    assert np.allclose(colour[..., 0], left[..., 0]) and np.allclose(colour[..., 1:], right[..., 1:])


def test_grey_and_integer_inputs():
    left = np.full((4, 4), 255, np.uint8)
    right = np.zeros((4, 4))
    out = make_anaglyph(left, right, "red-green")
    assert np.allclose(out[..., 0], 1.0) and np.allclose(out[..., 1], 0.0)


def test_errors():
    with pytest.raises(ValueError):
        make_anaglyph(np.zeros((4, 4)), np.zeros((4, 5)))
    with pytest.raises(ValueError):
        make_anaglyph(np.zeros((4, 4)), np.zeros((4, 4)), "blue-yellow")
