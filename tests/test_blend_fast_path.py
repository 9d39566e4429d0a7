"""The transparency fast path of blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD, all
channels written) gives the bytes of the general blend stage, on random colours and
buffer contents with and without destination alpha; every other setting still takes the
general path."""
import numpy as np
import pytest
from numba import njit

from softgl.engine import blend as B
from softgl.engine import fragment_state as F

W = 257


def span(seed):
    rng = np.random.default_rng(seed)
    row = rng.integers(0, 256, (W + 8, 4)).astype(np.uint8)
    rgba = rng.random((4, W)).astype(np.float32)
    rgba[:, :6] = np.array([[0, 1, 0.5, 0.3, 1 / 255, 254.5 / 255]] * 4, np.float32)
    rgba[3, 6:12] = (0.0, 1.0, 0.5, 0.75, 1e-7, 0.9999999)
    mask = (rng.random(W) < 0.8).astype(np.uint8)
    return row, rgba, mask


def packed(row):
    """The uint32 view of an RGBA8 row, as the framebuffer's colors32 holds it."""
    return np.ascontiguousarray(row).view(np.uint32)[:, 0]


def state(src=6, dst=7, eq=0, src_a=None, dst_a=None, eq_a=None, alpha_bits=8, wmask=15,
          logic=False):
    fsi = np.zeros(F.FSI_SIZE, np.int32)
    fsi[F.BLEND] = 1
    fsi[F.BLEND_SRC_RGB], fsi[F.BLEND_DST_RGB] = src, dst
    fsi[F.BLEND_SRC_A] = src if src_a is None else src_a
    fsi[F.BLEND_DST_A] = dst if dst_a is None else dst_a
    fsi[F.BLEND_EQ_RGB] = eq
    fsi[F.BLEND_EQ_A] = eq if eq_a is None else eq_a
    fsi[F.ALPHA_BITS] = alpha_bits
    fsi[F.COLOR_WRITE_MASK] = wmask
    fsi[F.LOGIC_OP] = int(logic)
    fsi[F.LOGIC_OP_MODE] = 6
    fsf = np.zeros(F.FSF_SIZE, np.float32)
    fsf[F.BLEND_COLOR:F.BLEND_COLOR + 4] = (0.2, 0.4, 0.6, 0.8)
    return fsi, fsf


@pytest.mark.parametrize("alpha_bits", [8, 0])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_over_equals_general(seed, alpha_bits):
    row, rgba, mask = span(seed)
    fsi, fsf = state(alpha_bits=alpha_bits)
    expected = row.copy()
    B.blend_logic_write_general(expected, 3, W, rgba, mask.copy(), fsi, fsf)
    fast = row.copy()
    B.blend_over(packed(fast), 3, W, rgba, mask.copy(), alpha_bits == 0)
    np.testing.assert_array_equal(fast, expected)
    dispatched = row.copy()
    B.blend_logic_write(dispatched, packed(dispatched), 3, W, rgba, mask.copy(), fsi, fsf)
    np.testing.assert_array_equal(dispatched, expected)
    assert (fast[:3] == row[:3]).all() and (fast[3 + W:] == row[3 + W:]).all()
    assert (fast[3:3 + W][mask == 0] == row[3:3 + W][mask == 0]).all()


@pytest.mark.parametrize("setting", [
    dict(src=1, dst=7),                       # ONE, ONE_MINUS_SRC_ALPHA
    dict(src=6, dst=7, eq=1),                 # SUBTRACT
    dict(src=6, dst=7, src_a=1, dst_a=0),     # separate alpha factors
    dict(src=6, dst=7, eq_a=4),               # MAX for alpha
    dict(src=6, dst=7, wmask=7),              # alpha not written
    dict(src=6, dst=7, logic=True),           # logic op wins over blending
])
def test_other_settings_take_the_general_path(setting):
    row, rgba, mask = span(4)
    fsi, fsf = state(**setting)
    expected = row.copy()
    B.blend_logic_write_general(expected, 0, W, rgba, mask.copy(), fsi, fsf)
    dispatched = row.copy()
    B.blend_logic_write(dispatched, packed(dispatched), 0, W, rgba, mask.copy(), fsi, fsf)
    np.testing.assert_array_equal(dispatched, expected)
    over = row.copy()
    B.blend_over(packed(over), 0, W, rgba, mask.copy(), False)
    assert not np.array_equal(over, expected)          # the setting matters


@njit(cache=False)
def _over_pixel_mismatches():
    """over_pixel against the per-channel blend equation (ADD of x sa and y (255 - sa),
    saturated) for every source value x, destination value y and source alpha sa, each
    channel of the pixel carrying them; returns the number of differing pixels."""
    bad = 0
    for x in range(256):
        for y in range(256):
            d = np.uint32(y | (y << 8) | (y << 16) | (y << 24))
            for sa in range(256):
                p = B.over_pixel(d, x, x, x, sa, False)
                c = B.blend_equation(0, x, sa, y, 255 - sa)
                a = B.blend_equation(0, sa, sa, y, 255 - sa)
                if p != np.uint32(c | (c << 8) | (c << 16) | (a << 24)):
                    bad += 1
    return bad


@njit(cache=False)
def _pair_mismatches():
    bad = 0
    for x in range(256):
        for y in range(256):
            p = B.mul_unorm8_pair(np.uint32(x | ((255 - x) << 16)), y)
            if (p & 0xFFFF) != B.mul_unorm8(x, y) or (p >> 16) != B.mul_unorm8(255 - x, y):
                bad += 1
    return bad


@njit(cache=False)
def _over_constant_mismatches():
    """over_constant (the source terms precomputed) against over_pixel for every source
    value x (in r, g and b), destination value y (all four channels) and alpha sa."""
    bad = 0
    for x in range(256):
        for sa in range(256):
            fd, k_rb, k_ga = B.over_constant_terms(x, x, x, sa)
            for y in range(256):
                d = np.uint32(y | (y << 8) | (y << 16) | (y << 24))
                if B.over_constant(d, fd, k_rb, k_ga) != B.over_pixel(d, x, x, x, sa, False):
                    bad += 1
    return bad


def test_over_constant_equals_over_pixel():
    assert _over_constant_mismatches() == 0


def test_over_pixel_two_channels_per_lane_is_exact():
    """The packed arithmetic of over_pixel (two channels per 32-bit lane, no saturation)
    equals the channel-wise blend for all 2^24 combinations."""
    assert _pair_mismatches() == 0
    assert _over_pixel_mismatches() == 0
