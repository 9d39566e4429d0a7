"""softgl.GLU tessellator: the triangles cover exactly the region each winding rule selects."""
import math

import numpy as np
import pytest

import softgl.GLU as G
from softgl.GLU import _gltokens as T

RULES = [G.GLU_TESS_WINDING_ODD, G.GLU_TESS_WINDING_NONZERO, G.GLU_TESS_WINDING_POSITIVE,
         G.GLU_TESS_WINDING_NEGATIVE, G.GLU_TESS_WINDING_ABS_GEQ_TWO]


def tessellate(contours, rule=G.GLU_TESS_WINDING_ODD, normal=None, boundary=False,
               flags=False, polygon_data=None, old_api=False):
    t = G.gluNewTess()
    out = {"prims": [], "errors": [], "combines": 0, "flags": []}

    def begin(mode, *pd):
        out["prims"].append([mode, []])

    def vertex(d, *pd):
        out["prims"][-1][1].append(d)
        if flags:
            out["flags"].append(out.get("flag"))

    def combine(coords, data, weights, *pd):
        out["combines"] += 1
        assert abs(sum(weights) - 1) < 1e-9
        return tuple(coords)

    def edge(f, *pd):
        out["flag"] = f

    G.gluTessCallback(t, G.GLU_TESS_BEGIN_DATA if polygon_data else G.GLU_TESS_BEGIN, begin)
    G.gluTessCallback(t, G.GLU_TESS_VERTEX_DATA if polygon_data else G.GLU_TESS_VERTEX, vertex)
    G.gluTessCallback(t, G.GLU_TESS_END, lambda: None)
    G.gluTessCallback(t, G.GLU_TESS_ERROR, out["errors"].append)
    G.gluTessCallback(t, G.GLU_TESS_COMBINE, combine)
    if flags:
        G.gluTessCallback(t, G.GLU_TESS_EDGE_FLAG, edge)
    G.gluTessProperty(t, G.GLU_TESS_WINDING_RULE, rule)
    G.gluTessProperty(t, G.GLU_TESS_BOUNDARY_ONLY, boundary)
    if normal is not None:
        G.gluTessNormal(t, *normal)
    if old_api:
        G.gluBeginPolygon(t)
        for i, c in enumerate(contours):
            if i:
                G.gluNextContour(t, G.GLU_UNKNOWN)
            for p in c:
                G.gluTessVertex(t, p, tuple(p))
        G.gluEndPolygon(t)
        return out
    G.gluTessBeginPolygon(t, polygon_data)
    for c in contours:
        G.gluTessBeginContour(t)
        for p in c:
            G.gluTessVertex(t, p, tuple(float(x) for x in p))
        G.gluTessEndContour(t)
    G.gluTessEndPolygon(t)
    return out


def triangles(out):
    tris = []
    for mode, verts in out["prims"]:
        assert mode == T.GL_TRIANGLES
        assert len(verts) % 3 == 0
        tris.extend(np.array(verts[k:k + 3])[:, :2] for k in range(0, len(verts), 3))
    return tris


def winding_by_angles(contours, p):
    """Independent oracle: the winding number as the total turning angle / 2 pi."""
    total = 0.0
    for c in contours:
        q = np.array(c)[:, :2] - p
        ang = np.arctan2(q[:, 1], q[:, 0])
        d = np.diff(np.append(ang, ang[0]))
        d = (d + np.pi) % (2 * np.pi) - np.pi
        total += d.sum()
    return int(round(total / (2 * np.pi)))


def dist_to_edges(contours, p):
    best = math.inf
    for c in contours:
        a = np.array(c)[:, :2]
        b = np.roll(a, -1, axis=0)
        ab = b - a
        t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
        d = np.linalg.norm(a + t[:, None] * ab - p, axis=1)
        best = min(best, float(d.min()))
    return best


def coverage(tris, p):
    n = 0
    for t in tris:
        a, b, c = t
        d1 = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        d2 = (c[0] - b[0]) * (p[1] - b[1]) - (c[1] - b[1]) * (p[0] - b[0])
        d3 = (a[0] - c[0]) * (p[1] - c[1]) - (a[1] - c[1]) * (p[0] - c[0])
        if (d1 > 0 and d2 > 0 and d3 > 0) or (d1 < 0 and d2 < 0 and d3 < 0):
            n += 1
    return n


def inside(rule, w):
    return {G.GLU_TESS_WINDING_ODD: w % 2 == 1, G.GLU_TESS_WINDING_NONZERO: w != 0,
            G.GLU_TESS_WINDING_POSITIVE: w > 0, G.GLU_TESS_WINDING_NEGATIVE: w < 0,
            G.GLU_TESS_WINDING_ABS_GEQ_TWO: abs(w) >= 2}[rule]


def check_region(contours, rule, samples=300, seed=0):
    out = tessellate(contours, rule, normal=(0, 0, 1))
    tris = triangles(out)
    for t in tris:     # counter-clockwise about +z (the input is in the xy plane, normal +z)
        a, b, c = t    # (slivers at new crossing vertices may round either way)
        assert (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) >= -1e-6
    rng = np.random.default_rng(seed)
    pts = np.vstack([np.array(c)[:, :2] for c in contours])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    checked = 0
    for p in rng.uniform(lo, hi, size=(samples, 2)):
        if dist_to_edges(contours, p) < 1e-4 * float(np.max(hi - lo)):
            continue
        want = 1 if inside(rule, winding_by_angles(contours, p)) else 0
        assert coverage(tris, p) == want, (rule, p.tolist())
        checked += 1
    assert checked > samples // 2
    return out


@pytest.mark.parametrize("rule", RULES)
def test_random_self_intersecting_polygons(rule):
    rng = np.random.default_rng(int(rule))
    for case in range(12):
        contours = []
        for _ in range(rng.integers(1, 3)):
            n = int(rng.integers(3, 9))
            contours.append([(x, y, 0.0) for x, y in rng.uniform(-10, 10, size=(n, 2))])
        check_region(contours, rule, samples=120, seed=case)


@pytest.mark.parametrize("rule", RULES)
def test_nested_and_overlapping_contours(rule):
    def square(c, r, ccw=True):
        pts = [(c[0] - r, c[1] - r), (c[0] + r, c[1] - r), (c[0] + r, c[1] + r), (c[0] - r, c[1] + r)]
        return [(x, y, 0.0) for x, y in (pts if ccw else pts[::-1])]
    contours = [square((0, 0), 5), square((0, 0), 3), square((1, 1), 1, ccw=False),
                square((4, 4), 2), square((-6, 0), 1.5, ccw=False)]
    check_region(contours, rule, samples=400)


def test_square_with_hole_area_and_edge_flags():
    outer = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)]
    hole = [(1, 1, 0), (1, 3, 0), (3, 3, 0), (3, 1, 0)]
    out = tessellate([outer, hole], flags=True)
    tris = triangles(out)
    area = sum(abs((t[1][0] - t[0][0]) * (t[2][1] - t[0][1])
                   - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0])) / 2 for t in tris)
    assert math.isclose(area, 12.0)
    assert out["combines"] == 0 and out["errors"] == []
    assert set(out["flags"]) == {True, False}


def test_boundary_only_gives_line_loops():
    outer = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)]
    bow = [(0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)]   # a bow tie: one crossing
    out = tessellate([outer], boundary=True)
    assert [m for m, v in out["prims"]] == [T.GL_LINE_LOOP]
    assert len(out["prims"][0][1]) == 4
    out = tessellate([bow], boundary=True)
    assert [m for m, v in out["prims"]] == [T.GL_LINE_LOOP] * 2
    assert out["combines"] == 1


def test_clockwise_input_keeps_its_orientation_and_normal_flips_it():
    cw = [(0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)]
    for t in triangles(tessellate([cw])):       # normal computed: -z, triangles clockwise in xy
        (ax, ay), (bx, by) = t[1] - t[0], t[2] - t[0]
        assert ax * by - ay * bx < 0
    assert triangles(tessellate([cw], normal=(0, 0, 1), rule=G.GLU_TESS_WINDING_POSITIVE)) == []
    assert len(triangles(tessellate([cw], normal=(0, 0, 1), rule=G.GLU_TESS_WINDING_NEGATIVE))) == 2


def test_polygon_in_another_plane():
    pts = [(0, 0, 0), (0, 2, 0), (0, 2, 2), (0, 0, 2)]         # in the yz plane
    out = tessellate([pts])
    verts = [v for m, vs in out["prims"] for v in vs]
    assert len(verts) == 6 and all(v[0] == 0 for v in verts)


def test_polygon_data_old_api_properties_and_errors():
    sq = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    out = tessellate([sq], polygon_data="poly")
    assert len(out["prims"][0][1]) == 6
    out = tessellate([sq, [(0.25, 0.25, 0), (0.25, 0.75, 0), (0.75, 0.75, 0), (0.75, 0.25, 0)]],
                     old_api=True)
    assert len(out["prims"][0][1]) == 3 * 8
    t = G.gluNewTess()
    errors = []
    G.gluTessCallback(t, G.GLU_TESS_ERROR, errors.append)
    G.gluTessProperty(t, G.GLU_TESS_WINDING_RULE, G.GLU_TESS_WINDING_POSITIVE)
    assert G.gluGetTessProperty(t, G.GLU_TESS_WINDING_RULE) == G.GLU_TESS_WINDING_POSITIVE
    G.gluTessProperty(t, G.GLU_TESS_WINDING_RULE, 5)
    G.gluTessProperty(t, G.GLU_TESS_TOLERANCE, 0.5)
    assert G.gluGetTessProperty(t, G.GLU_TESS_TOLERANCE) == 0.5
    G.gluTessEndPolygon(t)
    G.gluTessBeginPolygon(t, None)
    G.gluTessVertex(t, (0, 0, float("nan")))
    G.gluTessEndPolygon(t)
    assert errors == [G.GLU_INVALID_VALUE, G.GLU_TESS_MISSING_BEGIN_POLYGON,
                      G.GLU_TESS_MISSING_BEGIN_CONTOUR, G.GLU_TESS_COORD_TOO_LARGE,
                      G.GLU_TESS_MISSING_END_CONTOUR]
    # without a combine callback a crossing reports GLU_TESS_NEED_COMBINE_CALLBACK
    t = G.gluNewTess()
    errors = []
    G.gluTessCallback(t, G.GLU_TESS_ERROR, errors.append)
    G.gluTessBeginPolygon(t, None)
    G.gluTessBeginContour(t)
    for p in [(0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)]:
        G.gluTessVertex(t, p)
    G.gluTessEndContour(t)
    G.gluTessEndPolygon(t)
    assert errors == [G.GLU_TESS_NEED_COMBINE_CALLBACK]
