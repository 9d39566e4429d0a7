"""glAccum's table-driven kernels (integer addends, RETURN by lookup) against the general
float kernels they stand in for, on random buffers and values: the same stored values and
bytes, saturation, write masks and scissor rectangles included."""
import numpy as np
import pytest

from softgl.engine import accumulation as A

H, W = 19, 23
VALUES = [0.125, 1.0, -0.5, 0.3, 2.7, -3.0, 1e-6, 1.0 / 3.0, 0.0, 40000.0]


def random_buffers(seed):
    rng = np.random.default_rng(seed)
    acc = rng.integers(-32767, 32768, (H, W, 4)).astype(np.int16)
    acc[0, :4] = (32767, -32767, 0, 1)                      # the extremes and near zero
    color = rng.integers(0, 256, (H, W, 4)).astype(np.uint8)
    color[1, :3] = ((0, 0, 0, 0), (255, 255, 255, 255), (1, 254, 128, 127))
    return acc, color


@pytest.mark.parametrize("linear_light", [True, False])
@pytest.mark.parametrize("load", [False, True])
@pytest.mark.parametrize("value", VALUES)
def test_accumulate_table_matches_float_kernel(value, load, linear_light):
    acc, color = random_buffers(1)
    decode = A.DECODE if linear_light else A.LINEAR
    rect = (2, 3, W - 1, H - 2)
    expected = acc.copy()
    A._accumulate(expected, color, *rect, value * A.SNORM_MAX, load, decode)
    actual = acc.copy()
    A._accumulate_table(actual, color, *rect, A._addend_table(value * A.SNORM_MAX, decode),
                        load)
    np.testing.assert_array_equal(actual, expected)
    # outside the rectangle nothing changed
    assert (actual[:3] == acc[:3]).all() and (actual[:, :2] == acc[:, :2]).all()


@pytest.mark.parametrize("has_alpha", [True, False])
@pytest.mark.parametrize("linear_light", [True, False])
@pytest.mark.parametrize("mask", [(True,) * 4, (True, False, True, False),
                                  (False, False, False, True)])
@pytest.mark.parametrize("value", VALUES + [-1.0])
def test_return_table_matches_float_kernel(value, mask, linear_light, has_alpha):
    acc, _ = random_buffers(2)
    rng = np.random.default_rng(3)
    colors = rng.integers(0, 256, (2, H, W, 4)).astype(np.uint8)
    writemask = np.array(mask, np.bool_)
    rect = (1, 2, W - 3, H - 1)
    encode = A.ENCODE if linear_light else A._NO_ENCODE
    expected = colors.copy()
    A._return(acc, expected, np.array([0, 1], np.int64), *rect, value, writemask,
              has_alpha, encode)
    actual = colors.copy()
    table = A._return_bytes(value, has_alpha, linear_light)
    for b in (0, 1):
        A._return_table(acc, actual[b], *rect, table, writemask)
    np.testing.assert_array_equal(actual, expected)
