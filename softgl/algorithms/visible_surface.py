"""Visible-surface algorithms over a list of 3D polygons (course §4.2 and §7.5, Table 7.1).

A scene is a list of planar convex polygons already in screen space: x and y in pixels, z the
depth (smaller z is nearer to the eye, as in §4.2).  Every algorithm returns an id image
``ids[y, x]``: the index of the polygon seen at pixel centre (x + 0.5, y + 0.5), or -1 for
the background.  All four sample the same way -- a polygon covers a pixel when the pixel
centre is inside by the scanline rule of :func:`softgl.algorithms.fill_polygon` -- so for
scenes without cyclic overlap and without interpenetration they produce identical images:

* :func:`z_buffer` (Catmull, Straßer 1974): clear, then for each polygon and each of its
  pixels write colour and depth when the new depth is nearer; depth is stepped along the
  scanline by the constant -A/C of the plane equation.
* :func:`depth_sort` (Newell, Newell, Sancha): sort by farthest z, fix the order with the
  five overlap tests (x extents, y extents, P behind Q's plane, Q in front of P's plane,
  projections disjoint), move a polygon that must come first to the front, split a polygon
  by the other's plane when the order is cyclic or the polygons interpenetrate, then paint
  back to front (painter's algorithm).
* :func:`scan_line` (Watkins): per scanline, an active polygon list; the crossings of the
  active polygons cut the scanline into spans with a constant set of polygons, and the
  depth test is done once per span, not per pixel (per pixel only in spans where two
  polygons interpenetrate).
* :func:`warnock` (area subdivision, §7.5.4): an area is done when all polygons are
  disjoint from it (a), only one intersects or is contained in it (b), one surrounds it and
  is alone (c), or a surrounding polygon is in front of all others (d); otherwise split it
  in four, down to single pixels.

Polygons seen edge-on cover no pixel centre and are ignored by all four.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._steps import Steps
from .polygons import crossing_x, first_pixel_at_or_after

__all__ = ["prepare_scene", "z_buffer", "depth_sort", "scan_line", "warnock",
           "render_scene", "random_scene", "ALGORITHMS"]

EXTRA_VERTICES = 8       # room for vertices added by depth-sort splits


# --------------------------------------------------------------------------- scene set-up
def prepare_scene(polygons):
    """Pack polygons into arrays: (verts (N, K, 3), counts (N,), planes (N, 4), bbox (N, 6)).

    ``polygons`` is an (N, K, 3) array or a sequence of (k, 3) arrays.  Planes are fitted by
    Newell's method and scaled so that the z coefficient is positive (the plane's positive
    side is the far side); polygons seen edge-on get count 0.
    """
    if isinstance(polygons, np.ndarray) and polygons.ndim == 3 and polygons.shape[2] == 3:
        verts = np.asarray(polygons, np.float64)
        counts = np.full(len(verts), verts.shape[1], np.int64)
    else:
        polys = [np.asarray(p, np.float64) for p in polygons]
        for p in polys:
            if p.ndim != 2 or p.shape[1] != 3:
                raise ValueError("every polygon must have shape (k, 3): x, y, z per vertex")
        kmax = max((len(p) for p in polys), default=3)
        verts = np.zeros((len(polys), kmax, 3))
        counts = np.zeros(len(polys), np.int64)
        for i, p in enumerate(polys):
            verts[i, :len(p)] = p
            counts[i] = len(p)
    if verts.size and not np.all(np.isfinite(verts)):
        raise ValueError("polygon coordinates must be finite")
    if verts.size and np.abs(verts).max() > 1e7:
        raise ValueError("polygon coordinates must lie within ±1e7")
    if np.any((counts > 0) & (counts < 3)):
        raise ValueError("every polygon needs at least 3 vertices")
    n, k = len(verts), verts.shape[1] if verts.ndim == 3 else 3
    store = np.zeros((n, k + EXTRA_VERTICES, 3))
    if n:
        store[:, :k] = verts
    planes = np.zeros((n, 4))
    bbox = np.zeros((n, 6))
    _scene_kernel(store, counts, planes, bbox)
    return store, counts, planes, bbox


@njit(cache=True)
def _plane_and_box(verts, counts, planes, bbox, p):
    c = counts[p]
    nx = ny = nz = 0.0
    cx = cy = cz = 0.0
    for i in range(c):
        j = (i + 1) % c
        xi, yi, zi = verts[p, i, 0], verts[p, i, 1], verts[p, i, 2]
        xj, yj, zj = verts[p, j, 0], verts[p, j, 1], verts[p, j, 2]
        nx += (yi - yj) * (zi + zj)
        ny += (zi - zj) * (xi + xj)
        nz += (xi - xj) * (yi + yj)
        cx += xi
        cy += yi
        cz += zi
    length = math.sqrt(nx * nx + ny * ny + nz * nz)
    if c < 3 or length == 0.0 or abs(nz) < 1e-9 * length:
        counts[p] = 0               # edge-on or degenerate: covers no pixel centre
        return
    if nz < 0.0:
        nx, ny, nz = -nx, -ny, -nz
    nx /= length
    ny /= length
    nz /= length
    planes[p, 0], planes[p, 1], planes[p, 2] = nx, ny, nz
    planes[p, 3] = -(nx * cx + ny * cy + nz * cz) / c
    bbox[p, 0] = bbox[p, 2] = bbox[p, 4] = np.inf
    bbox[p, 1] = bbox[p, 3] = bbox[p, 5] = -np.inf
    for i in range(c):
        for a in range(3):
            v = verts[p, i, a]
            if v < bbox[p, 2 * a]:
                bbox[p, 2 * a] = v
            if v > bbox[p, 2 * a + 1]:
                bbox[p, 2 * a + 1] = v


@njit(cache=True)
def _scene_kernel(verts, counts, planes, bbox):
    for p in range(verts.shape[0]):
        _plane_and_box(verts, counts, planes, bbox, p)


# ------------------------------------------------------------------ shared raster helpers
@njit(cache=True)
def depth_at(planes, p, x, y):
    """Depth of polygon p's plane A x + B y + C z + D = 0 at (x, y): z = -(A x + B y + D) / C."""
    return -(planes[p, 0] * x + planes[p, 1] * y + planes[p, 3]) / planes[p, 2]


@njit(cache=True)
def row_span(verts, counts, p, yc):
    """Crossings of convex polygon p with scanline yc: (covered, x_left, x_right).

    Uses the rule of the scanline fill: an edge takes part when y_low <= yc < y_high.
    """
    c = counts[p]
    xl = np.inf
    xr = -np.inf
    found = 0
    for i in range(c):
        j = i + 1 if i + 1 < c else 0
        y0 = verts[p, i, 1]
        y1 = verts[p, j, 1]
        if y0 == y1:
            continue
        if y0 < y1:
            if not (y0 <= yc < y1):
                continue
            x = crossing_x(verts[p, i, 0], y0, verts[p, j, 0], y1, yc)
        else:
            if not (y1 <= yc < y0):
                continue
            x = crossing_x(verts[p, j, 0], y1, verts[p, i, 0], y0, yc)
        found += 1
        if x < xl:
            xl = x
        if x > xr:
            xr = x
    return found >= 2, xl, xr


@njit(cache=True)
def pixel_rows(bbox, p, height):
    """Rows y whose centre can lie in polygon p: range(y_first, y_stop)."""
    y_first = max(first_pixel_at_or_after(bbox[p, 2]), 0)
    y_stop = min(first_pixel_at_or_after(bbox[p, 3]), height)
    return y_first, y_stop


@njit(cache=True)
def covers(verts, counts, p, xc, yc):
    """Is the pixel centre (xc, yc) inside polygon p by the scanline rule?"""
    ok, xl, xr = row_span(verts, counts, p, yc)
    return ok and xl <= xc < xr


@njit(cache=True)
def paint_polygon(verts, counts, bbox, p, ids, x_lo, x_hi, y_lo, y_hi, value):
    """Scan-convert polygon p into ``ids`` (writing ``value``) within [x_lo, x_hi) × [y_lo, y_hi)."""
    height = ids.shape[0]
    y_first, y_stop = pixel_rows(bbox, p, height)
    for y in range(max(y_first, y_lo), min(y_stop, y_hi)):
        ok, xl, xr = row_span(verts, counts, p, y + 0.5)
        if not ok:
            continue
        for x in range(max(first_pixel_at_or_after(xl), x_lo), min(first_pixel_at_or_after(xr), x_hi)):
            ids[y, x] = value


# ------------------------------------------------------------------------------ z-buffer
@njit(cache=True)
def z_buffer_kernel(verts, counts, planes, bbox, ids, depth):
    """The z-buffer pseudocode of §4.2.1 with the incremental depth of §4.2.2."""
    height, width = ids.shape
    for y in range(height):          # clear colour and depth
        for x in range(width):
            ids[y, x] = -1
            depth[y, x] = np.inf
    for p in range(verts.shape[0]):
        if counts[p] == 0:
            continue
        dz_dx = -planes[p, 0] / planes[p, 2]        # z(x + 1, y) = z(x, y) - A/C
        y_first, y_stop = pixel_rows(bbox, p, height)
        for y in range(y_first, y_stop):
            yc = y + 0.5
            ok, xl, xr = row_span(verts, counts, p, yc)
            if not ok:
                continue
            x_start = max(first_pixel_at_or_after(xl), 0)
            x_stop = min(first_pixel_at_or_after(xr), width)
            if x_stop <= x_start:
                continue
            z = depth_at(planes, p, x_start + 0.5, yc)
            for x in range(x_start, x_stop):
                if z < depth[y, x]:      # new point is nearer
                    depth[y, x] = z
                    ids[y, x] = p
                z += dz_dx


def _check_size(width, height):
    for v, n in ((width, "width"), (height, "height")):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 0 < v <= 1 << 14:
            raise ValueError(f"{n} must be an int in 1..16384, got {v!r}")
    return int(width), int(height)


def _scene(polygons):
    return polygons if isinstance(polygons, tuple) and len(polygons) == 4 else prepare_scene(polygons)


def z_buffer(polygons, width, height, trace: bool = False):
    """Visible polygon per pixel by the z-buffer; with ``trace=True`` also the depth buffer."""
    width, height = _check_size(width, height)
    verts, counts, planes, bbox = _scene(polygons)
    ids = np.empty((height, width), np.int32)
    depth = np.empty((height, width))
    z_buffer_kernel(verts, counts.copy(), planes, bbox, ids, depth)
    return (ids, depth) if trace else ids


# ---------------------------------------------------------------------------- depth sort
@njit(cache=True)
def _side_range(planes, q, verts, counts, p):
    """min and max of Q's plane function over P's vertices (> 0: behind Q's plane)."""
    lo = np.inf
    hi = -np.inf
    for i in range(counts[p]):
        s = (planes[q, 0] * verts[p, i, 0] + planes[q, 1] * verts[p, i, 1]
             + planes[q, 2] * verts[p, i, 2] + planes[q, 3])
        lo = min(lo, s)
        hi = max(hi, s)
    return lo, hi


@njit(cache=True)
def _projections_disjoint(verts, counts, p, q, eps):
    """Separating-axis test of the two convex projections (touching counts as disjoint)."""
    for rep in range(2):
        a = p if rep == 0 else q
        b = q if rep == 0 else p
        ca = counts[a]
        for i in range(ca):
            j = i + 1 if i + 1 < ca else 0
            ex = verts[a, j, 0] - verts[a, i, 0]
            ey = verts[a, j, 1] - verts[a, i, 1]
            nx, ny = -ey, ex
            amin = np.inf
            amax = -np.inf
            for k in range(ca):
                v = nx * verts[a, k, 0] + ny * verts[a, k, 1]
                amin = min(amin, v)
                amax = max(amax, v)
            bmin = np.inf
            bmax = -np.inf
            for k in range(counts[b]):
                v = nx * verts[b, k, 0] + ny * verts[b, k, 1]
                bmin = min(bmin, v)
                bmax = max(bmax, v)
            scale = eps * (abs(nx) + abs(ny))
            if amax <= bmin + scale or bmax <= amin + scale:
                return True
    return False


@njit(cache=True)
def may_obscure(verts, counts, planes, bbox, p, q, eps):
    """False when one of the five tests proves that P (painted first) cannot hide Q."""
    if bbox[p, 1] <= bbox[q, 0] or bbox[q, 1] <= bbox[p, 0]:      # 1. x extents
        return False
    if bbox[p, 3] <= bbox[q, 2] or bbox[q, 3] <= bbox[p, 2]:      # 2. y extents
        return False
    lo, hi = _side_range(planes, q, verts, counts, p)
    if lo >= -eps:                                                # 3. P behind Q's plane
        return False
    lo, hi = _side_range(planes, p, verts, counts, q)
    if hi <= eps:                                                 # 4. Q in front of P's plane
        return False
    if _projections_disjoint(verts, counts, p, q, eps):           # 5. projections disjoint
        return False
    return True


@njit(cache=True)
def _split(verts, counts, planes, bbox, victim, plane_owner, n, eps):
    """Split polygon ``victim`` by the plane of ``plane_owner`` into slots n and n + 1.

    Returns the number of pieces made (0 when the plane does not really cut it or there is
    no room).
    """
    if n + 2 > verts.shape[0]:
        return 0
    c = counts[victim]
    kmax = verts.shape[1]
    m_back = 0
    m_front = 0
    behind = 0
    ahead = 0
    for i in range(c):
        j = i + 1 if i + 1 < c else 0
        si = (planes[plane_owner, 0] * verts[victim, i, 0] + planes[plane_owner, 1] * verts[victim, i, 1]
              + planes[plane_owner, 2] * verts[victim, i, 2] + planes[plane_owner, 3])
        sj = (planes[plane_owner, 0] * verts[victim, j, 0] + planes[plane_owner, 1] * verts[victim, j, 1]
              + planes[plane_owner, 2] * verts[victim, j, 2] + planes[plane_owner, 3])
        if si > eps:
            behind += 1
        elif si < -eps:
            ahead += 1
        if m_back + 2 > kmax or m_front + 2 > kmax:
            return 0
        if si >= -eps:
            for a in range(3):
                verts[n, m_back, a] = verts[victim, i, a]
            m_back += 1
        if si <= eps:
            for a in range(3):
                verts[n + 1, m_front, a] = verts[victim, i, a]
            m_front += 1
        if (si > eps and sj < -eps) or (si < -eps and sj > eps):
            t = si / (si - sj)
            for a in range(3):
                v = verts[victim, i, a] + t * (verts[victim, j, a] - verts[victim, i, a])
                verts[n, m_back, a] = v
                verts[n + 1, m_front, a] = v
            m_back += 1
            m_front += 1
    if behind == 0 or ahead == 0 or m_back < 3 or m_front < 3:
        return 0
    counts[n] = m_back
    counts[n + 1] = m_front
    for piece in range(n, n + 2):
        for a in range(4):
            planes[piece, a] = planes[victim, a]
        for a in range(6):
            bbox[piece, a] = np.inf if a % 2 == 0 else -np.inf
        for i in range(counts[piece]):
            for a in range(3):
                v = verts[piece, i, a]
                bbox[piece, 2 * a] = min(bbox[piece, 2 * a], v)
                bbox[piece, 2 * a + 1] = max(bbox[piece, 2 * a + 1], v)
    return 2


@njit(cache=True)
def _move_to_front(pending, n_pending, q):
    """Put Q on top of the pending stack (removing an earlier entry of Q); returns the size."""
    k = 0
    while k < n_pending and pending[k] != q:
        k += 1
    if k < n_pending:
        for m in range(k, n_pending - 1):
            pending[m] = pending[m + 1]
        pending[n_pending - 1] = q
        return n_pending
    pending[n_pending] = q
    return n_pending + 1


@njit(cache=True)
def depth_sort_kernel(verts, counts, planes, bbox, n, order, origin, eps):
    """Newell's depth sort; fills ``order`` (painting order, far to near).

    ``origin[k]`` is set to the input polygon a split piece k came from.  Returns (number
    painted, number of polygons in the store, splits, moves, tests); a negative first value
    means the store ran out of room for split pieces.
    """
    cap = verts.shape[0]
    zmax = np.empty(n)
    for i in range(n):
        zmax[i] = -bbox[i, 5] if counts[i] > 0 else np.inf
    sorted_ids = np.argsort(zmax)            # farthest (largest z max) first
    alive = np.zeros(cap, np.bool_)
    marked = np.zeros(cap, np.bool_)
    for i in range(n):
        alive[i] = counts[i] > 0
    pending = np.empty(cap, np.int64)       # polygons moved to the front (and split pieces)
    n_pending = 0
    head = 0
    painted = 0
    splits = moves = tests = 0
    n_store = n
    guard = 0
    while True:
        while head < n and not alive[sorted_ids[head]]:
            head += 1
        while n_pending > 0 and not alive[pending[n_pending - 1]]:
            n_pending -= 1
        if n_pending > 0:
            p = pending[n_pending - 1]
        elif head < n:
            p = sorted_ids[head]
        else:
            break
        guard += 1
        blocker = -1
        # compare P with every remaining polygon that is not wholly nearer than P
        for k in range(n_pending + (n - head)):
            q = pending[k] if k < n_pending else sorted_ids[head + k - n_pending]
            if q == p or not alive[q]:
                continue
            if k >= n_pending and bbox[q, 5] <= bbox[p, 4]:
                break                      # sorted by z max: no later Q overlaps in z
            if bbox[q, 5] <= bbox[p, 4]:
                continue                   # Q wholly nearer than P: P may go first
            tests += 1
            if may_obscure(verts, counts, planes, bbox, p, q, eps):
                blocker = q
                break
        if blocker < 0 or guard > 20 * n + 10000:
            order[painted] = p
            painted += 1
            alive[p] = False
            continue
        q = blocker
        # can Q be painted before P?  (3') Q behind P's plane or (4') P in front of Q's plane
        lo, hi = _side_range(planes, p, verts, counts, q)
        q_first = lo >= -eps
        if not q_first:
            lo, hi = _side_range(planes, q, verts, counts, p)
            q_first = hi <= eps
        if q_first and not marked[q]:
            n_pending = _move_to_front(pending, n_pending, q)
            marked[q] = True
            moves += 1
            continue
        # Q was moved before (a possible cycle) or neither order works (interpenetration):
        # split Q by P's plane, or P by Q's
        made = _split(verts, counts, planes, bbox, q, p, n_store, eps)
        victim = q
        if made == 0:
            made = _split(verts, counts, planes, bbox, p, q, n_store, eps)
            victim = p
        if made == 0:
            if n_store + 2 > cap:
                return -1, n_store, splits, moves, tests
            if q_first:                      # no cut possible: Q simply has to come first
                n_pending = _move_to_front(pending, n_pending, q)
                moves += 1
            else:                            # cannot resolve: paint P as it is
                order[painted] = p
                painted += 1
                alive[p] = False
            continue
        alive[victim] = False
        for piece in range(n_store, n_store + 2):
            origin[piece] = origin[victim]
            alive[piece] = True
            pending[n_pending] = piece
            n_pending += 1
        n_store += 2
        splits += 1
    return painted, n_store, splits, moves, tests


@njit(cache=True)
def paint_in_order(verts, counts, bbox, order, painted, origin, ids):
    """Painter's algorithm: scan-convert the polygons back to front, later ones overwrite.

    A split piece is painted with the id of the polygon it came from (``origin``).
    """
    height, width = ids.shape
    for y in range(height):
        for x in range(width):
            ids[y, x] = -1
    for k in range(painted):
        p = order[k]
        paint_polygon(verts, counts, bbox, p, ids, 0, width, 0, height, origin[p])


def depth_sort(polygons, width, height, trace: bool = False):
    """Visible polygon per pixel by depth sort (painter's algorithm with the overlap tests).

    Split pieces keep the id of the polygon they came from.  With ``trace=True`` returns
    ``(ids, steps)``; ``steps`` has the painting ``order`` (original ids) and, in
    ``steps.algorithm``, the counts of tests, moves and splits.
    """
    width, height = _check_size(width, height)
    verts, counts, planes, bbox = _scene(polygons)
    n = len(verts)
    scale = max(1.0, float(np.abs(verts).max()) if verts.size else 1.0)
    eps = 1e-9 * scale
    extra = 64 + n // 4
    while True:
        cap = n + extra
        v = np.zeros((cap, verts.shape[1], 3))
        v[:n] = verts
        c = np.zeros(cap, np.int64)
        c[:n] = counts
        pl = np.zeros((cap, 4))
        pl[:n] = planes
        bb = np.zeros((cap, 6))
        bb[:n] = bbox
        order = np.empty(cap, np.int64)
        origin = np.arange(cap, dtype=np.int64)
        painted, n_store, splits, moves, tests = depth_sort_kernel(v, c, pl, bb, n, order,
                                                                   origin, eps)
        if painted >= 0:
            break
        extra *= 4
    ids = np.empty((height, width), np.int32)
    paint_in_order(v, c, bb, order, painted, origin, ids)
    if trace:
        return ids, Steps(f"depth sort ({tests} overlap tests, {moves} moves, {splits} splits)",
                          order=origin[order[:painted]])
    return ids


# ----------------------------------------------------------------------------- scan line
@njit(cache=True)
def scan_line_kernel(verts, counts, planes, bbox, ids):
    """Watkins-style scan-line algorithm with span coherence."""
    height, width = ids.shape
    n = verts.shape[0]
    first_row = np.empty(n, np.int64)
    for p in range(n):
        if counts[p] == 0:
            first_row[p] = height
        else:
            first_row[p] = pixel_rows(bbox, p, height)[0]
    by_row = np.argsort(first_row)
    active = np.empty(n, np.int64)
    n_active = 0
    nxt = 0
    starts = np.empty(n, np.int64)
    stops = np.empty(n, np.int64)
    ev_pos = np.empty(2 * n, np.int64)
    ev_poly = np.empty(2 * n, np.int64)
    inside = np.empty(n, np.int64)
    where = np.full(n, -1, np.int64)
    for y in range(height):
        yc = y + 0.5
        for x in range(width):
            ids[y, x] = -1
        # update the active polygon list
        while nxt < n and first_row[by_row[nxt]] <= y:
            active[n_active] = by_row[nxt]
            n_active += 1
            nxt += 1
        k = 0
        n_ev = 0
        for a in range(n_active):
            p = active[a]
            if pixel_rows(bbox, p, height)[1] <= y:
                continue                      # polygon finished above this scanline
            active[k] = p
            k += 1
            ok, xl, xr = row_span(verts, counts, p, yc)
            if not ok:
                continue
            s = max(first_pixel_at_or_after(xl), 0)
            e = min(first_pixel_at_or_after(xr), width)
            if e <= s:
                continue
            ev_pos[n_ev] = 2 * s + 1          # odd: polygon enters at pixel s
            ev_poly[n_ev] = p
            n_ev += 1
            ev_pos[n_ev] = 2 * e              # even: leaves before pixel e (sorted first)
            ev_poly[n_ev] = p
            n_ev += 1
        n_active = k
        if n_ev == 0:
            continue
        ev_order = np.argsort(ev_pos[:n_ev])
        n_in = 0
        i = 0
        while i < n_ev:
            pos = ev_pos[ev_order[i]] // 2
            # apply all events at this pixel position
            while i < n_ev and ev_pos[ev_order[i]] // 2 == pos:
                e = ev_order[i]
                p = ev_poly[e]
                if ev_pos[e] % 2 == 1:        # enter
                    inside[n_in] = p
                    where[p] = n_in
                    n_in += 1
                else:                         # leave
                    w = where[p]
                    last = inside[n_in - 1]
                    inside[w] = last
                    where[last] = w
                    where[p] = -1
                    n_in -= 1
                i += 1
            if n_in == 0 or i >= n_ev:
                continue
            span_end = ev_pos[ev_order[i]] // 2
            # one depth comparison for the whole span: the nearest polygon at the span's first
            # pixel wins if it is also nearer than every other at the last pixel (depth is
            # linear along the span); otherwise polygons interpenetrate here -> per pixel
            best = _nearest(planes, inside, n_in, pos + 0.5, yc)
            coherent = True
            x_last = span_end - 0.5
            for m in range(n_in):
                p = inside[m]
                if p != best and not (depth_at(planes, best, pos + 0.5, yc) < depth_at(planes, p, pos + 0.5, yc)
                                      and depth_at(planes, best, x_last, yc) < depth_at(planes, p, x_last, yc)):
                    coherent = False
                    break
            if coherent:
                for x in range(pos, span_end):
                    ids[y, x] = best
            else:
                for x in range(pos, span_end):
                    ids[y, x] = _nearest(planes, inside, n_in, x + 0.5, yc)


@njit(cache=True)
def _nearest(planes, inside, n_in, xc, yc):
    """The polygon of ``inside[:n_in]`` nearest at (xc, yc) (ties: lowest index)."""
    best = -1
    best_z = np.inf
    for m in range(n_in):
        p = inside[m]
        z = depth_at(planes, p, xc, yc)
        if z < best_z or (z == best_z and p < best):
            best_z = z
            best = p
    return best


def scan_line(polygons, width, height):
    """Visible polygon per pixel by the scan-line algorithm."""
    width, height = _check_size(width, height)
    verts, counts, planes, bbox = _scene(polygons)
    ids = np.empty((height, width), np.int32)
    scan_line_kernel(verts, counts, planes, bbox, ids)
    return ids


# ------------------------------------------------------------------------------- Warnock
@njit(cache=True)
def _disjoint(verts, counts, bbox, p, cx0, cy0, cx1, cy1):
    """True when polygon p cannot cover a pixel centre of the centre rectangle."""
    if bbox[p, 1] <= cx0 or bbox[p, 0] > cx1 or bbox[p, 3] <= cy0 or bbox[p, 2] > cy1:
        return True
    # an edge of the (convex) polygon with all four corners strictly outside
    c = counts[p]
    orient = 0.0
    for i in range(c):                       # orientation of the polygon's projection
        j = i + 1 if i + 1 < c else 0
        orient += verts[p, i, 0] * verts[p, j, 1] - verts[p, j, 0] * verts[p, i, 1]
    for i in range(c):
        j = i + 1 if i + 1 < c else 0
        ax, ay = verts[p, i, 0], verts[p, i, 1]
        ex, ey = verts[p, j, 0] - ax, verts[p, j, 1] - ay
        outside = 0
        for corner in range(4):
            qx = cx0 if corner % 2 == 0 else cx1
            qy = cy0 if corner < 2 else cy1
            s = ex * (qy - ay) - ey * (qx - ax)
            if (s < 0.0) if orient > 0.0 else (s > 0.0):
                outside += 1
        if outside == 4:
            return True
    return False


@njit(cache=True)
def _surrounds(verts, counts, p, cx0, cy0, cx1, cy1):
    """True when polygon p covers all four corner centres (hence every centre in between)."""
    for rep in range(2):
        yc = cy0 if rep == 0 else cy1
        ok, xl, xr = row_span(verts, counts, p, yc)
        if not ok or not (xl <= cx0 and cx1 < xr):
            return False
    return True


@njit(cache=True)
def warnock_kernel(verts, counts, planes, bbox, ids, leaves):
    """Warnock's area subdivision with an explicit stack; returns the number of leaves recorded.

    ``leaves[k] = (x0, y0, x1, y1, case)`` with case 0..3 for a..d and 4 for a single pixel.
    """
    height, width = ids.shape
    n = verts.shape[0]
    buf = np.empty(4 * n + 64, np.int64)
    m = 0
    for p in range(n):
        if counts[p] > 0:
            buf[m] = p
            m += 1
    stack = np.empty((256, 6), np.int64)   # x0, y0, x1, y1, list start, list length
    stack[0, 0], stack[0, 1], stack[0, 2], stack[0, 3], stack[0, 4], stack[0, 5] = 0, 0, width, height, 0, m
    top = 1
    buf_top = m
    n_leaves = 0
    while top > 0:
        top -= 1
        x0, y0, x1, y1, start, length = (stack[top, 0], stack[top, 1], stack[top, 2],
                                          stack[top, 3], stack[top, 4], stack[top, 5])
        buf_top = start + length        # everything above belongs to popped areas
        cx0, cy0, cx1, cy1 = x0 + 0.5, y0 + 0.5, x1 - 0.5, y1 - 0.5
        # keep the polygons not disjoint from this area (appended after the parent's list)
        if buf_top + length > buf.shape[0]:
            grown = np.empty(2 * buf.shape[0] + length, np.int64)
            grown[:buf_top] = buf[:buf_top]
            buf = grown
        kept_start = buf_top
        kept = 0
        n_surround = 0
        surrounder = -1
        surrounder_z = np.inf
        for k in range(length):
            p = buf[start + k]
            if _disjoint(verts, counts, bbox, p, cx0, cy0, cx1, cy1):
                continue
            buf[kept_start + kept] = p
            kept += 1
            if _surrounds(verts, counts, p, cx0, cy0, cx1, cy1):
                n_surround += 1
                z = depth_at(planes, p, cx0, cy0)
                if z < surrounder_z:
                    surrounder_z = z
                    surrounder = p
        case = -1
        if kept == 0:                                       # (a) all disjoint
            for y in range(y0, y1):
                for x in range(x0, x1):
                    ids[y, x] = -1
            case = 0
        elif x1 - x0 == 1 and y1 - y0 == 1:                 # a single pixel: nearest wins
            best = -1
            best_z = np.inf
            for k in range(kept):
                p = buf[kept_start + k]
                if covers(verts, counts, p, cx0, cy0):
                    z = depth_at(planes, p, cx0, cy0)
                    if z < best_z or (z == best_z and p < best):
                        best_z = z
                        best = p
            ids[y0, x0] = best
            case = 4
        elif kept == 1 and n_surround == 0:                 # (b) one intersecting/contained
            for y in range(y0, y1):
                for x in range(x0, x1):
                    ids[y, x] = -1
            paint_polygon(verts, counts, bbox, buf[kept_start], ids, x0, x1, y0, y1, buf[kept_start])
            case = 1
        elif n_surround > 0:
            # (c)/(d): the nearest surrounding polygon in front of all others at the corners
            front = True
            for k in range(kept):
                p = buf[kept_start + k]
                if p == surrounder:
                    continue
                for corner in range(4):
                    qx = cx0 if corner % 2 == 0 else cx1
                    qy = cy0 if corner < 2 else cy1
                    if not depth_at(planes, surrounder, qx, qy) < depth_at(planes, p, qx, qy):
                        front = False
                        break
                if not front:
                    break
            if front:
                for y in range(y0, y1):
                    for x in range(x0, x1):
                        ids[y, x] = surrounder
                case = 2 if kept == 1 else 3
        if case >= 0:
            if n_leaves < leaves.shape[0]:
                leaves[n_leaves, 0], leaves[n_leaves, 1] = x0, y0
                leaves[n_leaves, 2], leaves[n_leaves, 3] = x1, y1
                leaves[n_leaves, 4] = case
                n_leaves += 1
            continue
        # subdivide into quadrants (halves when one side is a single pixel)
        xm = (x0 + x1) // 2 if x1 - x0 > 1 else x1
        ym = (y0 + y1) // 2 if y1 - y0 > 1 else y1
        if top + 4 > stack.shape[0]:
            grown_stack = np.empty((2 * stack.shape[0], 6), np.int64)
            grown_stack[:top] = stack[:top]
            stack = grown_stack
        for q in range(4):
            qx0 = x0 if q % 2 == 0 else xm
            qx1 = xm if q % 2 == 0 else x1
            qy0 = y0 if q < 2 else ym
            qy1 = ym if q < 2 else y1
            if qx1 <= qx0 or qy1 <= qy0:
                continue
            stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3] = qx0, qy0, qx1, qy1
            stack[top, 4], stack[top, 5] = kept_start, kept
            top += 1
    return n_leaves


def warnock(polygons, width, height, trace: bool = False):
    """Visible polygon per pixel by Warnock's area subdivision.

    With ``trace=True`` returns ``(ids, steps)``: the finished areas (``x0, y0, x1, y1``,
    exclusive ends) and their ``case`` -- "a" all disjoint, "b" one intersecting or contained
    polygon, "c" one surrounding polygon, "d" a surrounding polygon in front of all others,
    "pixel" an area subdivided down to one pixel -- as in Fig. 7.16.
    """
    width, height = _check_size(width, height)
    verts, counts, planes, bbox = _scene(polygons)
    ids = np.empty((height, width), np.int32)
    leaves = np.zeros((width * height + 1 if trace else 0, 5), np.int64)
    n = warnock_kernel(verts, counts.copy(), planes, bbox, ids, leaves)
    if trace:
        names = np.array(["a", "b", "c", "d", "pixel"])
        leaves = leaves[:n]
        return ids, Steps("Warnock subdivision", x0=leaves[:, 0], y0=leaves[:, 1],
                          x1=leaves[:, 2], y1=leaves[:, 3], case=names[leaves[:, 4]])
    return ids


ALGORITHMS = {"depth-sort": depth_sort, "z-buffer": z_buffer, "scan-line": scan_line,
              "warnock": warnock}


def render_scene(polygons, width, height, algorithm="z-buffer", colors=None,
                    background=(0.0, 0.0, 0.0)):
    """Run one of :data:`ALGORITHMS` and return the id image, or an RGB image.

    With ``colors`` ((N, 3) floats, one per polygon) returns a (height, width, 3) float image
    with ``background`` where no polygon is seen.
    """
    try:
        run = ALGORITHMS[algorithm]
    except (KeyError, TypeError):
        raise ValueError(f"algorithm must be one of {sorted(ALGORITHMS)}, got {algorithm!r}") from None
    ids = run(polygons, width, height)
    if colors is None:
        return ids
    colors = np.asarray(colors, np.float64)
    table = np.concatenate([colors.reshape(-1, 3), np.asarray(background, np.float64)[None]])
    return table[np.where(ids >= 0, ids, len(table) - 1)]


def random_scene(n, width, height, depth_complexity=2.0, tilt=0.3, seed=0, sides=4,
                 depth_range=1000.0):
    """A reproducible test scene of ``n`` convex polygons with (N, sides, 3) vertices.

    Polygons are regular ``sides``-gons at random positions and rotations, sized so that
    their projected areas add up to ``depth_complexity`` times the screen (Table 7.1 grows
    the polygon count at constant picture content), in random planes whose depth slope is at
    most ``tilt`` per pixel, with depths spread over [0, depth_range).  Interpenetrations and
    cyclic overlaps may occur (depth sort then splits).
    """
    rng = np.random.default_rng(seed)
    area = depth_complexity * width * height / max(n, 1)
    # area of a regular k-gon of circumradius r: k/2 r^2 sin(2 pi / k)
    r = math.sqrt(2 * area / (sides * math.sin(2 * math.pi / sides)))
    centres = rng.uniform([0, 0], [width, height], (n, 2))
    phase = rng.uniform(0, 2 * math.pi, n)
    ang = phase[:, None] + 2 * math.pi * np.arange(sides)[None, :] / sides
    xy = centres[:, None, :] + r * np.stack([np.cos(ang), np.sin(ang)], axis=2)
    z0 = rng.uniform(0, depth_range, n)
    slopes = rng.uniform(-tilt, tilt, (n, 2))
    z = z0[:, None] + np.einsum("nkc,nc->nk", xy - centres[:, None, :], slopes)
    return np.concatenate([xy, z[:, :, None]], axis=2)
