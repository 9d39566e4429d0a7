"""Visible-surface algorithms (§4.2, §7.5): all four against a brute-force per-pixel oracle."""
import numpy as np
import pytest

from softgl.algorithms import (depth_sort, random_scene, render_scene, scan_line, warnock,
                               z_buffer)

ALGOS = {"depth-sort": depth_sort, "scan-line": scan_line, "warnock": warnock}


def oracle(polys, width, height):
    """Nearest polygon at every pixel centre: convex inside test by half-planes (no scanline),
    depth from the plane through three vertices."""
    yy, xx = np.mgrid[0:height, 0:width] + 0.5
    best = np.full((height, width), np.inf)
    ids = np.full((height, width), -1)
    for i, p in enumerate(polys):
        p = np.asarray(p, float)
        xy = p[:, :2]
        area = np.dot(xy[:, 0], np.roll(xy[:, 1], -1)) - np.dot(np.roll(xy[:, 0], -1), xy[:, 1])
        inside = np.ones_like(xx, bool)
        for a, b in zip(xy, np.roll(xy, -1, axis=0)):
            s = (b[0] - a[0]) * (yy - a[1]) - (b[1] - a[1]) * (xx - a[0])
            inside &= (s > 0) if area > 0 else (s < 0)
        n = np.cross(p[1] - p[0], p[2] - p[0])
        if abs(n[2]) < 1e-12:
            continue
        z = p[0, 2] - (n[0] * (xx - p[0, 0]) + n[1] * (yy - p[0, 1])) / n[2]
        nearer = inside & (z < best)
        best[nearer] = z[nearer]
        ids[nearer] = i
    return ids


SCENES = [dict(n=25, tilt=0.5, depth_range=20, depth_complexity=3, seed=s) for s in range(6)] + \
         [dict(n=60, tilt=0.05, depth_range=1000, depth_complexity=2, seed=s) for s in range(3)] + \
         [dict(n=12, tilt=0.0, depth_range=10, depth_complexity=4, seed=9, sides=3)]


@pytest.mark.parametrize("params", SCENES)
def test_all_four_algorithms_give_the_oracle_image(params):
    w, h = 40, 32
    scene = random_scene(width=w, height=h, **params)
    ref = oracle(scene, w, h)
    zb = z_buffer(scene, w, h)
    assert np.array_equal(zb, ref)
    for name, run in ALGOS.items():
        assert np.array_equal(run(scene, w, h), ref), name


def woven_bars():
    """Four bars, each lying over the next: a cyclic overlap with no interpenetration."""
    def bar(x0, x1, y0, y1, z_of):
        corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        return [(x, y, z_of(x, y)) for x, y in corners]
    return [bar(0, 40, 4, 8, lambda x, y: 1 + x / 10),          # bottom, far at its right
            bar(32, 36, 0, 40, lambda x, y: 1 + y / 10),        # right, far at its top
            bar(0, 40, 32, 36, lambda x, y: 1 + (40 - x) / 10),  # top, far at its left
            bar(4, 8, 0, 40, lambda x, y: 1 + (40 - y) / 10)]   # left, far at its bottom


def test_cyclic_overlap_is_resolved_by_splitting():
    bars = woven_bars()
    ref = oracle(bars, 40, 40)
    assert ref[6, 34] == 1 and ref[34, 34] == 2 and ref[34, 6] == 3 and ref[6, 6] == 0
    ids, steps = depth_sort(bars, 40, 40, trace=True)
    assert np.array_equal(ids, ref)
    assert "0 splits" not in steps.algorithm
    for run in (z_buffer, scan_line, warnock):
        assert np.array_equal(run(bars, 40, 40), ref)


def test_depth_sort_order_is_back_to_front_for_layers():
    layers = [[(0, 0, z), (20, 0, z), (20, 20, z), (0, 20, z)] for z in (3.0, 1.0, 2.0)]
    ids, steps = depth_sort(layers, 20, 20, trace=True)
    assert list(steps["order"]) == [0, 2, 1] and np.all(ids == 1)


def test_warnock_areas_tile_the_screen():
    scene = random_scene(15, 33, 27, seed=2)
    ids, steps = warnock(scene, 33, 27, trace=True)
    cover = np.zeros((27, 33), int)
    for x0, y0, x1, y1 in zip(steps["x0"], steps["y0"], steps["x1"], steps["y1"]):
        cover[y0:y1, x0:x1] += 1
    assert np.all(cover == 1)
    assert {"a", "b", "pixel"} <= set(steps["case"])


def test_z_buffer_depth_is_the_plane_depth():
    scene = random_scene(10, 24, 20, seed=5, tilt=0.4)
    ids, depth = z_buffer(scene, 24, 20, trace=True)
    y, x = np.nonzero(ids >= 0)
    for yi, xi in zip(y[::7], x[::7]):
        p = scene[ids[yi, xi]]
        n = np.cross(p[1] - p[0], p[2] - p[0])
        z = p[0, 2] - (n[0] * (xi + 0.5 - p[0, 0]) + n[1] * (yi + 0.5 - p[0, 1])) / n[2]
        assert depth[yi, xi] == pytest.approx(z, abs=1e-9)
    assert np.all(np.isinf(depth[ids < 0]))


def test_edge_on_polygons_and_colours():
    edge_on = [(2, 2, 0), (10, 10, 0), (10, 10, 5), (2, 2, 5)]
    square = [(0, 0, 1), (8, 0, 1), (8, 8, 1), (0, 8, 1)]
    for name in ("z-buffer", "depth-sort", "scan-line", "warnock"):
        ids = render_scene([edge_on, square], 12, 12, algorithm=name)
        assert set(np.unique(ids)) == {-1, 1}
    rgb = render_scene([square], 12, 12, colors=[[1, 0, 0]], background=(0, 0, 1))
    assert rgb.shape == (12, 12, 3) and tuple(rgb[0, 0]) == (1, 0, 0) and tuple(rgb[11, 11]) == (0, 0, 1)


def test_bad_input():
    with pytest.raises(ValueError):
        z_buffer([[(0, 0, 0), (1, np.nan, 0), (1, 1, 0)]], 4, 4)
    with pytest.raises(ValueError):
        z_buffer([[(0, 0, 0), (1, 0, 0)]], 4, 4)
    with pytest.raises(ValueError):
        render_scene([], 4, 4, algorithm="ray casting")
    with pytest.raises(ValueError):
        warnock([], 0, 4)
    assert np.all(scan_line([], 5, 3) == -1)
