"""Rasterization rules checked against the spec, not against an implementation:

- polygons produce exactly the pixels whose centres are inside, and triangles sharing an
  edge never both produce a fragment (additive blending would show a double hit);
- all ten glBegin modes with the leftover-vertex rules, strip orientation, provoking vertex;
- x-major lines produce one fragment per column, within half a pixel of the line, and the
  segments of a strip share no fragment; wide lines are w pixels across the minor axis;
- points are squares of the rounded size around the pixel centre or corner.
"""
import numpy as np
import pytest

from conftest import pixel_ortho, read_rgb


def draw(gl, mode, verts, colors=None):
    gl.glBegin(mode)
    for i, v in enumerate(verts):
        if colors is not None:
            gl.glColor3f(*colors[i])
        gl.glVertex2f(*v)
    gl.glEnd()


def lit(img):
    return img.max(axis=2) > 0


def inside_triangle(p, a, b, c):
    def cross(o, u, v):
        return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0])
    d1, d2, d3 = cross(a, b, p), cross(b, c, p), cross(c, a, p)
    return (d1 > 0 and d2 > 0 and d3 > 0) or (d1 < 0 and d2 < 0 and d3 < 0)


def test_triangles_cover_the_pixel_centres_inside(gl):
    pixel_ortho(gl)
    rng = np.random.default_rng(5)
    for _ in range(12):
        tri = np.round(rng.uniform(2, 62, (3, 2)) * 256) / 256   # on the 1/256 sub-pixel grid
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        draw(gl, gl.GL_TRIANGLES, tri)
        got = lit(read_rgb(gl))
        for y in range(64):
            for x in range(64):
                if inside_triangle((x + 0.5, y + 0.5), *tri):
                    assert got[y, x], (tri, x, y)
        # no pixel far outside (ties on edges may go either way)
        ys, xs = np.nonzero(got)
        for x, y in zip(xs, ys):
            cx, cy = x + 0.5, y + 0.5
            near = any(np.hypot(*(np.array([cx, cy]) - v)) < 1 for v in tri)
            assert inside_triangle((cx, cy), *tri) or near or _on_edge((cx, cy), tri)


def _on_edge(p, tri):
    for i in range(3):
        a, b = tri[i], tri[(i + 1) % 3]
        d = abs((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])) / np.hypot(*(b - a))
        if d < 0.01:            # vertices are snapped to 1/256 pixel
            return True
    return False


def test_shared_edges_are_hit_exactly_once(gl):
    """A fan of triangles with vertices on pixel centres and corners, added with blending:
    every covered pixel has been written exactly once."""
    pixel_ortho(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(0.25, 0.25, 0.25)
    center = (32.5, 32.0)
    ring = [(32 + 25 * np.cos(a), 32 + 25 * np.sin(a)) for a in np.linspace(0, 2 * np.pi, 13)]
    ring = [(round(x * 2) / 2, round(y * 2) / 2) for x, y in ring]       # on .0 / .5 positions
    draw(gl, gl.GL_TRIANGLE_FAN, [center] + ring)
    img = read_rgb(gl)
    assert set(np.unique(img[..., 0])) == {0, 64}
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    draw(gl, gl.GL_QUADS, [(4, 4), (14, 4), (14, 14), (4, 14), (14, 4), (24, 4), (24, 14), (14, 14)])
    img = read_rgb(gl)
    assert set(np.unique(img[..., 0])) == {0, 64}


def test_leftover_vertices_are_ignored(gl):
    pixel_ortho(gl)
    cases = [(gl.GL_TRIANGLES, 3), (gl.GL_QUADS, 4), (gl.GL_LINES, 2)]
    for mode, k in cases:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        full = [(8, 8), (56, 8), (56, 56), (8, 56)][:k]
        extra = [(30, 30), (40, 40), (32, 50)][:k - 1]
        draw(gl, mode, full + extra)
        with_extra = lit(read_rgb(gl))
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        draw(gl, mode, full)
        assert np.array_equal(lit(read_rgb(gl)), with_extra)
    for mode, n in ((gl.GL_TRIANGLE_STRIP, 2), (gl.GL_POLYGON, 2), (gl.GL_QUAD_STRIP, 3),
                    (gl.GL_LINE_STRIP, 1)):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        draw(gl, mode, [(8, 8), (56, 8), (56, 56)][:n])
        assert not lit(read_rgb(gl)).any()


def test_strip_triangles_all_face_the_same_way(gl):
    pixel_ortho(gl)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_BACK)
    strip = [(8, 8), (8, 56), (24, 8), (24, 56), (40, 8), (40, 56)]   # clockwise first triangle
    draw(gl, gl.GL_TRIANGLE_STRIP, strip)
    assert not lit(read_rgb(gl)).any()            # all back-facing: culled
    gl.glFrontFace(gl.GL_CW)
    draw(gl, gl.GL_TRIANGLE_STRIP, strip)
    assert lit(read_rgb(gl))[8:56, 8:40].all()


@pytest.mark.parametrize("mode,n,provoking", [("GL_TRIANGLES", 3, 2), ("GL_TRIANGLE_STRIP", 3, 2),
                                              ("GL_TRIANGLE_FAN", 3, 2), ("GL_QUADS", 4, 3),
                                              ("GL_QUAD_STRIP", 4, 3), ("GL_POLYGON", 4, 0)])
def test_flat_shading_uses_the_provoking_vertex(gl, mode, n, provoking):
    pixel_ortho(gl)
    gl.glShadeModel(gl.GL_FLAT)
    verts = {3: [(8, 8), (56, 8), (32, 56)], 4: [(8, 8), (56, 8), (56, 56), (8, 56)]}[n]
    if mode == "GL_QUAD_STRIP":
        verts = [(8, 8), (56, 8), (8, 56), (56, 56)]
    colors = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)][:n]
    draw(gl, getattr(gl, mode), verts, colors)
    img = read_rgb(gl)
    want = (np.array(colors[provoking]) * 255).astype(np.uint8)
    assert (img[lit(img)] == want).all()


def test_lines_one_fragment_per_column_and_strips_share_none(gl):
    pixel_ortho(gl)
    rng = np.random.default_rng(9)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(0.25, 0.25, 0.25)
    for _ in range(10):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        pts = np.sort(rng.uniform(3, 61, (4, 2)), axis=0)       # x increasing: no overlaps
        pts[1:, 1] = pts[0, 1] + np.cumsum(np.diff(pts[:, 0]) * rng.uniform(-0.9, 0.9, 3))
        pts[:, 1] = np.clip(pts[:, 1], 1, 63)
        draw(gl, gl.GL_LINE_STRIP, pts)
        img = read_rgb(gl)[..., 0]
        assert set(np.unique(img)) <= {0, 64}                 # no fragment twice
        for k in range(3):
            a, b = pts[k], pts[k + 1]
            if abs(b[0] - a[0]) < abs(b[1] - a[1]):
                continue
            lo, hi = sorted((a[0], b[0]))
            for x in range(int(np.ceil(lo + 0.5)), int(np.floor(hi - 0.5))):
                ys = np.nonzero(img[:, x])[0]
                yline = a[1] + (x + 0.5 - a[0]) * (b[1] - a[1]) / (b[0] - a[0])
                assert any(abs(y + 0.5 - yline) <= 0.5 + 1e-6 for y in ys)


@pytest.mark.parametrize("width", [1, 2, 3, 5])
def test_wide_lines_span_width_pixels_along_the_minor_axis(gl, width):
    pixel_ortho(gl)
    gl.glLineWidth(width)
    draw(gl, gl.GL_LINES, [(10.3, 30.2), (50.7, 33.1)])      # x-major
    img = lit(read_rgb(gl))
    for x in range(14, 47):
        assert img[:, x].sum() == width


@pytest.mark.parametrize("size", [1, 2, 3, 4, 7])
def test_points_are_squares_of_the_rounded_size(gl, size):
    pixel_ortho(gl)
    gl.glPointSize(size + 0.3)
    draw(gl, gl.GL_POINTS, [(20.3, 40.8)])
    ys, xs = np.nonzero(lit(read_rgb(gl)))
    assert len(xs) == size * size
    first = int(np.floor(20.3 - (size - 1) / 2))
    assert xs.min() == first and xs.max() == first + size - 1


def _centres_inside_exactly(tri256):
    """The pixels a triangle with vertices in 1/256 pixel units (integers) must produce, by
    the rule of §3.5.1 with GL's tie-break: a centre strictly inside counts; one exactly on
    an edge counts when the triangle lies to the right of that edge (a left edge) or, for a
    horizontal edge, above it (a bottom edge) -- so that triangles sharing an edge never
    both take its centres.  Exact integer arithmetic, pixel by pixel."""
    (ax, ay), (bx, by), (cx, cy) = tri256
    if (bx - ax) * (cy - ay) - (cx - ax) * (by - ay) < 0:        # make it counter-clockwise
        (bx, by), (cx, cy) = (cx, cy), (bx, by)
    edges = [((ax, ay), (bx, by)), ((bx, by), (cx, cy)), ((cx, cy), (ax, ay))]
    pixels = set()
    for y in range(64):
        for x in range(64):
            px, py = 256 * x + 128, 256 * y + 128
            ok = True
            for (x0, y0), (x1, y1) in edges:
                side = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)   # > 0: interior side
                if side < 0:
                    ok = False
                elif side == 0:
                    # counter-clockwise: the interior is left of the edge's direction; it
                    # lies to the right of the edge as a line (a left edge) when the edge
                    # points down, above a horizontal edge when it points right
                    ok = ok and (y1 < y0 or (y1 == y0 and x1 > x0))
            if ok:
                pixels.add((x, y))
    return pixels


@pytest.mark.parametrize("scale", [1.5, 4.0, 12.0])
def test_small_and_large_triangles_take_exactly_the_centres_the_rule_gives(gl, scale):
    """Tiny primitives (a few columns wide) are tested pixel by pixel, larger ones walk
    their edges (raster/triangles.py); both must give exactly the rule's pixels, ties on
    edges included (vertices often on pixel centres, so ties happen)."""
    pixel_ortho(gl)
    rng = np.random.default_rng(int(scale * 10))
    for _ in range(40):
        base = rng.uniform(8, 56, 2)
        tri = base + rng.uniform(-scale, scale, (3, 2))
        tri = np.where(rng.random((3, 2)) < 0.4, np.floor(tri) + 0.5, tri)   # ties
        tri256 = [tuple(int(round(c * 256)) for c in v) for v in tri]
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        draw(gl, gl.GL_TRIANGLES, [(v[0] / 256, v[1] / 256) for v in tri256])
        ys, xs = np.nonzero(lit(read_rgb(gl)))
        assert set(zip(xs.tolist(), ys.tolist())) == _centres_inside_exactly(tri256), tri256
