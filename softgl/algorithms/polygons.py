"""Polygons on the raster (course §3.4): scanline fill, monotone polygons, triangulation.

Scanline fill, as the notes list it: (1) intersect the scanline with all edges, (2) sort the
intersections by x, (3) fill between them by the parity rule -- start with even parity,
every crossing flips it, odd parity is inside.  The non-zero rule instead adds +1 for an
edge going up and -1 for one going down and fills where the sum is not zero; it differs
from parity for self-intersecting polygons and for contours nested with the same
orientation.

Sampling rule: pixel (x, y) is inside when its centre (x + 0.5, y + 0.5) is.  An edge takes
part in scanline y when ``y_low <= y + 0.5 < y_high`` (horizontal edges never do), and the
span between crossings x_a < x_b fills the centres with ``x_a <= x + 0.5 < x_b``.  So a centre
exactly on an edge belongs to the polygon on its right (or above a horizontal edge), and
polygons sharing an edge never both fill, nor both miss, a pixel.

GL differs only in the tie rule: GL 1.x samples at the same pixel centres but only asks that
a centre on an edge shared by two polygons be drawn exactly once; implementations pick their
own rule (commonly "top-left"), so pixels whose centre lies exactly on an edge may differ
from the rule here (left and bottom edges inclusive, y up).  GL_POLYGON assumes a convex
polygon; :func:`fill_polygon` fills any.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._steps import Steps

__all__ = ["fill_polygon", "polygon_edges", "is_convex", "is_monotone", "ear_clipping",
           "triangulate_monotone", "point_in_polygon"]

MAX_SIDE = 1 << 14


@njit(cache=True)
def crossing_x(xa, ya, xb, yb, yc):
    """x where the edge (xa, ya)-(xb, yb), ya < yb, meets the scanline y = yc."""
    return xa + (yc - ya) * (xb - xa) / (yb - ya)


@njit(cache=True)
def first_pixel_at_or_after(x):
    """Smallest integer pixel index whose centre p + 0.5 is >= x."""
    return int(math.ceil(x - 0.5))


@njit(cache=True)
def build_edges(xs, ys, starts, counts):
    """Edge table: rows (x_low, y_low, x_high, y_high, direction) of all non-horizontal edges.

    ``direction`` is +1 for an edge that goes up (y increasing) in vertex order, -1 down.
    """
    total = 0
    for c in range(starts.shape[0]):
        total += counts[c]
    edges = np.empty((total, 5))
    m = 0
    for c in range(starts.shape[0]):
        s = starts[c]
        n = counts[c]
        for k in range(n):
            i0 = s + k
            i1 = s + (k + 1) % n
            x0, y0, x1, y1 = xs[i0], ys[i0], xs[i1], ys[i1]
            if y0 == y1:
                continue
            if y0 < y1:
                edges[m, 0], edges[m, 1], edges[m, 2], edges[m, 3], edges[m, 4] = x0, y0, x1, y1, 1.0
            else:
                edges[m, 0], edges[m, 1], edges[m, 2], edges[m, 3], edges[m, 4] = x1, y1, x0, y0, -1.0
            m += 1
    return edges[:m]


@njit(cache=True)
def _sort_crossings(xc, wc, n):
    """Insertion sort of the crossings by x (active lists are short and nearly sorted)."""
    for i in range(1, n):
        x = xc[i]
        w = wc[i]
        j = i - 1
        while j >= 0 and xc[j] > x:
            xc[j + 1] = xc[j]
            wc[j + 1] = wc[j]
            j -= 1
        xc[j + 1] = x
        wc[j + 1] = w


@njit(cache=True)
def scanline_fill_kernel(edges, width, height, nonzero, mask, spans):
    """Scanline fill with an active edge table; returns the number of spans recorded.

    ``spans[k] = (y, x_start, x_stop)`` lists filled runs (x_stop exclusive) while there is
    room in ``spans``; filling the mask does not depend on it.
    """
    n_edges = edges.shape[0]
    order = np.argsort(edges[:, 1])
    active = np.empty(n_edges, np.int64)
    n_active = 0
    next_edge = 0
    xc = np.empty(n_edges)
    wc = np.empty(n_edges)
    n_spans = 0
    for y in range(height):
        yc = y + 0.5
        # (1a) edges that start at or below this scanline join the active edge table
        while next_edge < n_edges and edges[order[next_edge], 1] <= yc:
            active[n_active] = order[next_edge]
            n_active += 1
            next_edge += 1
        # (1b) intersect, dropping edges that end at or below the scanline
        k = 0
        m = 0
        for a in range(n_active):
            e = active[a]
            if edges[e, 3] <= yc:
                continue
            active[k] = e
            k += 1
            xc[m] = crossing_x(edges[e, 0], edges[e, 1], edges[e, 2], edges[e, 3], yc)
            wc[m] = edges[e, 4]
            m += 1
        n_active = k
        # (2) sort by x
        _sort_crossings(xc, wc, m)
        # (3) fill by parity / winding
        winding = 0.0
        parity = 0
        for c in range(m - 1):
            winding += wc[c]
            parity ^= 1
            inside = (winding != 0.0) if nonzero else (parity == 1)
            if not inside:
                continue
            x_start = max(first_pixel_at_or_after(xc[c]), 0)
            x_stop = min(first_pixel_at_or_after(xc[c + 1]), width)
            if x_stop <= x_start:
                continue
            for x in range(x_start, x_stop):
                mask[y, x] = True
            if n_spans < spans.shape[0]:
                spans[n_spans, 0] = y
                spans[n_spans, 1] = x_start
                spans[n_spans, 2] = x_stop
                n_spans += 1
    return n_spans


def _contours(vertices):
    """Vertices as one (N, 2) array or a list of contours -> (xs, ys, starts, counts)."""
    if isinstance(vertices, np.ndarray) and vertices.ndim == 2:
        contours = [vertices]
    else:
        seq = list(vertices)
        if seq and np.ndim(seq[0]) == 1:
            contours = [np.asarray(seq, dtype=np.float64)]
        else:
            contours = [np.asarray(c, dtype=np.float64) for c in seq]
    out = []
    for c in contours:
        c = np.asarray(c, dtype=np.float64)
        if c.ndim != 2 or c.shape[1] != 2:
            raise ValueError("a polygon contour must have shape (N, 2)")
        if not np.all(np.isfinite(c)):
            raise ValueError("polygon vertices must be finite")
        if c.size and np.abs(c).max() > 1e9:
            raise ValueError("polygon vertices must lie within ±1e9")
        if len(c):
            out.append(c)
    if not out:
        return np.zeros(0), np.zeros(0), np.zeros(0, np.int64), np.zeros(0, np.int64)
    allv = np.concatenate(out)
    counts = np.array([len(c) for c in out], np.int64)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
    return (np.ascontiguousarray(allv[:, 0]), np.ascontiguousarray(allv[:, 1]), starts, counts)


def polygon_edges(vertices):
    """The edge table (E, 5) of a polygon or list of contours (see :func:`build_edges`)."""
    return build_edges(*_contours(vertices))


def _size(width, height):
    for v, n in ((width, "width"), (height, "height")):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 0 <= v <= MAX_SIDE:
            raise ValueError(f"{n} must be an int in 0..{MAX_SIDE}, got {v!r}")
    return int(width), int(height)


def fill_polygon(vertices, width, height, rule: str = "evenodd", trace: bool = False):
    """Scanline fill of a polygon into a (height, width) bool mask.

    ``vertices`` is an (N, 2) array of (x, y) or a list of such contours (holes are
    contours too).  ``mask[y, x]`` is true when the pixel centre (x + 0.5, y + 0.5) is inside
    by ``rule``: ``"evenodd"`` (the parity rule of §3.4) or ``"nonzero"`` (winding number).
    Convex, monotone, self-intersecting polygons and polygons with holes are all handled by
    the same edge-table algorithm.  With ``trace=True`` returns ``(mask, steps)``; the
    steps are the filled spans (``y``, ``x_start``, ``x_stop`` exclusive) in scanline order.
    """
    if rule not in ("evenodd", "nonzero"):
        raise ValueError(f"rule must be 'evenodd' or 'nonzero', got {rule!r}")
    width, height = _size(width, height)
    edges = polygon_edges(vertices)
    mask = np.zeros((height, width), np.bool_)
    cap = min(height * (len(edges) // 2 + 1), 1 << 22) if trace else 0
    spans = np.zeros((cap, 3), np.int64)
    n = scanline_fill_kernel(edges, width, height, rule == "nonzero", mask, spans)
    if trace:
        return mask, Steps(f"scanline fill ({rule})", y=spans[:n, 0], x_start=spans[:n, 1],
                           x_stop=spans[:n, 2])
    return mask


def point_in_polygon(points, vertices, rule: str = "evenodd"):
    """Inside test for many points (M, 2) by the crossing rule used by :func:`fill_polygon`.

    Vectorised NumPy (no scanline); a point exactly on an edge follows the same half-open
    convention as the fill.
    """
    pts = np.asarray(points, np.float64).reshape(-1, 2)
    edges = polygon_edges(vertices)
    px = pts[:, 0][:, None]
    py = pts[:, 1][:, None]
    xa, ya, xb, yb, w = (edges[:, k][None, :] for k in range(5))
    spans = (ya <= py) & (py < yb)
    with np.errstate(invalid="ignore", divide="ignore"):
        xcross = xa + (py - ya) * (xb - xa) / (yb - ya)
    left = spans & (xcross <= px)
    if rule == "nonzero":
        return (np.where(left, w, 0.0).sum(axis=1) != 0)
    return (left.sum(axis=1) % 2) == 1


def _simple(vertices):
    v = np.asarray(vertices, np.float64)
    if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3:
        raise ValueError("polygon must have shape (N, 2) with N >= 3")
    if not np.all(np.isfinite(v)):
        raise ValueError("polygon vertices must be finite")
    return np.ascontiguousarray(v)


def _signed_area2(v):
    x, y = v[:, 0], v[:, 1]
    return float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def is_convex(vertices) -> bool:
    """True when the polygon turns the same way at every vertex (collinear vertices allowed)
    and winds around once."""
    v = _simple(vertices)
    e = np.roll(v, -1, axis=0) - v
    cross = e[:, 0] * np.roll(e[:, 1], -1) - e[:, 1] * np.roll(e[:, 0], -1)
    if not (np.all(cross >= 0) or np.all(cross <= 0)):
        return False
    angles = np.arctan2(e[:, 1], e[:, 0])
    turn = np.angle(np.exp(1j * (np.roll(angles, -1) - angles)))
    return bool(abs(abs(turn.sum()) - 2 * np.pi) < 1e-6)


def is_monotone(vertices, axis: str = "y") -> bool:
    """Definition 3.1: every line orthogonal to ``axis`` meets the polygon at most twice.

    For a simple polygon that means its vertex sequence, read along ``axis``, goes down once
    and up once (edges orthogonal to the axis allowed).
    """
    v = _simple(vertices)
    c = v[:, 1] if axis == "y" else v[:, 0]
    d = np.sign(np.roll(c, -1) - c)
    d = d[d != 0]
    if len(d) == 0:
        return True
    changes = np.count_nonzero(d != np.roll(d, 1))
    return changes <= 2


@njit(cache=True)
def _orient(ax, ay, bx, by, cx, cy):
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


@njit(cache=True)
def ear_clipping_kernel(xs, ys, tris, ears):
    """Ear clipping of a counter-clockwise simple polygon; returns the number of triangles.

    A vertex is an ear when it is convex and no other remaining vertex lies in the triangle
    (previous, vertex, next); cutting it off leaves a simple polygon with one vertex less.
    ``ears[k]`` is the vertex cut off in step k.
    """
    n = xs.shape[0]
    prev = np.empty(n, np.int64)
    nxt = np.empty(n, np.int64)
    for i in range(n):
        prev[i] = (i - 1) % n
        nxt[i] = (i + 1) % n
    remaining = n
    t = 0
    i = 0
    misses = 0
    while remaining > 3:
        a = prev[i]
        c = nxt[i]
        is_ear = _orient(xs[a], ys[a], xs[i], ys[i], xs[c], ys[c]) > 0.0
        if is_ear:
            j = nxt[c]
            while j != a:
                if (j != i and _orient(xs[a], ys[a], xs[i], ys[i], xs[j], ys[j]) >= 0.0
                        and _orient(xs[i], ys[i], xs[c], ys[c], xs[j], ys[j]) >= 0.0
                        and _orient(xs[c], ys[c], xs[a], ys[a], xs[j], ys[j]) >= 0.0):
                    # a vertex on the ear's boundary only blocks if it is not a duplicate
                    if not ((xs[j] == xs[a] and ys[j] == ys[a]) or (xs[j] == xs[c] and ys[j] == ys[c])):
                        is_ear = False
                        break
                j = nxt[j]
        if is_ear or misses > remaining:   # no ear found in a full round: degenerate input
            tris[t, 0], tris[t, 1], tris[t, 2] = a, i, c
            ears[t] = i
            t += 1
            nxt[a] = c
            prev[c] = a
            remaining -= 1
            misses = 0
            i = c
        else:
            misses += 1
            i = nxt[i]
    a = prev[i]
    c = nxt[i]
    tris[t, 0], tris[t, 1], tris[t, 2] = a, i, c
    ears[t] = i
    return t + 1


def ear_clipping(vertices, trace: bool = False):
    """Triangulate a simple polygon (N, 2), either orientation, by ear clipping.

    Returns an (N-2, 3) int64 array of vertex indices, each triangle in the polygon's own
    orientation.  O(N²).  With ``trace=True`` also :class:`Steps` listing the ear cut off in
    each step.
    """
    v = _simple(vertices)
    ccw = _signed_area2(v) >= 0
    idx = np.arange(len(v)) if ccw else np.arange(len(v))[::-1].copy()
    w = v[idx]
    tris = np.empty((len(v) - 2, 3), np.int64)
    ears = np.empty(len(v) - 2, np.int64)
    t = ear_clipping_kernel(np.ascontiguousarray(w[:, 0]), np.ascontiguousarray(w[:, 1]),
                            tris, ears)
    tris = idx[tris[:t]]
    if not ccw:
        tris = tris[:, ::-1].copy()
    if trace:
        return tris, Steps("ear clipping", ear=idx[ears[:t]])
    return tris


@njit(cache=True)
def monotone_kernel(xs, ys, order, chain, tris):
    """Linear-time triangulation of a y-monotone CCW polygon (vertex ``order`` top to bottom).

    ``chain[v]`` is 0 for the left chain, 1 for the right one (top and bottom: either).
    A stack holds the vertices still waiting for a diagonal; a vertex on the other chain
    than the stack top sees all of them, one on the same chain pops while the diagonal
    stays inside.  Returns the number of triangles.
    """
    n = order.shape[0]
    stack = np.empty(n, np.int64)
    top = 0
    stack[0] = order[0]
    stack[1] = order[1]
    top = 2
    t = 0
    for k in range(2, n - 1):
        u = order[k]
        if chain[u] != chain[stack[top - 1]]:
            for s in range(top - 1):
                tris[t, 0], tris[t, 1], tris[t, 2] = u, stack[s], stack[s + 1]
                t += 1
            stack[0] = order[k - 1]
            stack[1] = u
            top = 2
        else:
            last = stack[top - 1]
            top -= 1
            while top > 0:
                v = stack[top - 1]
                o = _orient(xs[v], ys[v], xs[last], ys[last], xs[u], ys[u])
                inside = o > 0.0 if chain[u] == 0 else o < 0.0
                if not inside:
                    break
                tris[t, 0], tris[t, 1], tris[t, 2] = u, last, v
                t += 1
                last = v
                top -= 1
            stack[top] = last
            stack[top + 1] = u
            top += 2
    u = order[n - 1]
    for s in range(top - 1):
        tris[t, 0], tris[t, 1], tris[t, 2] = u, stack[s], stack[s + 1]
        t += 1
    return t


def triangulate_monotone(vertices):
    """Triangulate a y-monotone simple polygon (N, 2) in linear time (§3.4).

    Raises ValueError when the polygon is not monotone with respect to the y axis.  Returns
    an (N-2, 3) int64 array of vertex indices, every triangle counter-clockwise.
    """
    v = _simple(vertices)
    if not is_monotone(v, "y"):
        raise ValueError("polygon is not monotone with respect to the y axis")
    n = len(v)
    idx = np.arange(n) if _signed_area2(v) >= 0 else np.arange(n)[::-1].copy()
    w = v[idx]
    # walk CCW from the top vertex: down the left chain to the bottom, then up the right one
    key = np.lexsort((w[:, 0], -w[:, 1]))          # y descending, then x ascending
    top_v, bottom_v = key[0], key[-1]
    chain = np.zeros(n, np.int64)
    k = top_v
    while k != bottom_v:
        k = (k + 1) % n
        chain[k] = 0
    while k != top_v:
        k = (k + 1) % n
        chain[k] = 1
    chain[top_v] = 0
    chain[bottom_v] = 1
    tris = np.empty((n - 2, 3), np.int64)
    t = monotone_kernel(np.ascontiguousarray(w[:, 0]), np.ascontiguousarray(w[:, 1]),
                        key.astype(np.int64), chain, tris)
    tris = tris[:t]
    # orient every triangle counter-clockwise
    a, b, c = w[tris[:, 0]], w[tris[:, 1]], w[tris[:, 2]]
    cw = ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])) < 0
    tris[cw] = tris[cw][:, ::-1]
    return idx[tris]
