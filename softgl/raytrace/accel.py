"""Acceleration structures (§7.5) and scene-level ray queries, compiled with Numba.

Objects of the scene (after flattening) are either single primitives (``obj_ref >= 0``)
or CSG trees (``obj_ref = -(tree + 1)``).  Bounded objects live in a BVH built with the
binned surface area heuristic, or in a uniform grid walked with the Amanatides–Woo
algorithm; unbounded ones (planes, inverted shapes) are tested separately.

CSG trees contain only union / merge / intersection nodes after flattening (difference
becomes intersection with inverted children, inverse is pushed to the leaves), so a
crossing of a leaf is a surface of the tree when its point passes the sibling tests of
every ancestor.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .geometry import INF, MAYBE_TRANSPARENT, NO_SHADOW, nearest_hit, prim_hits, prim_inside

jit = njit(cache=True, error_model="numpy", nogil=True)
jit_inline = njit(cache=True, error_model="numpy", nogil=True, inline="always")

# CSG node types
CSG_LEAF, CSG_UNION, CSG_INTERSECTION, CSG_MERGE = 0, 1, 2, 3
# csg_i columns
C_TYPE, C_PARENT, C_KIDS, C_NKIDS, C_PRIM, C_START = range(6)

# statistics counters (per tile)
ST_CAMERA, ST_SHADOW, ST_REFLECT, ST_REFRACT, ST_TRANSMIT, ST_TIR, ST_TESTS, ST_NODES, \
    ST_SHADOW_CACHE = range(9)
N_STATS = 12

BVH_BINS = 16
BVH_LEAF = 4
STACK = 128

# layout of the per-thread int64 work array iw
IW_STACK = 0                    # BVH traversal stack (STACK entries)
IW_REG = IW_STACK + STACK       # area-light region stack (64 x 5)
IW_CURL = IW_REG + 64 * 5       # interior list of the ray being shaded (8)
IW_CACHE = IW_CURL + 8          # shadow cache: 2 x number of lights
IW_SIZE = IW_CACHE              # plus 2 * lights


# ---------------------------------------------------------------------- CSG

@jit
def csg_node_inside(ci, ck, pi, pf, node, px, py, pz):
    """Inside test of a CSG subtree, evaluated bottom-up over its post-order range."""
    start = ci[node, C_START]
    size = node - start + 1
    vals = np.empty(size, np.bool_)
    for j in range(start, node + 1):
        typ = ci[j, C_TYPE]
        if typ == CSG_LEAF:
            v = prim_inside(pi, pf, ci[j, C_PRIM], px, py, pz)
        else:
            k0 = ci[j, C_KIDS]
            nk = ci[j, C_NKIDS]
            if typ == CSG_INTERSECTION:
                v = True
                for q in range(nk):
                    if not vals[ck[k0 + q] - start]:
                        v = False
                        break
            else:
                v = False
                for q in range(nk):
                    if vals[ck[k0 + q] - start]:
                        v = True
                        break
        vals[j - start] = v
    return vals[size - 1]


@jit
def csg_valid(ci, ck, pi, pf, leaf, px, py, pz):
    """Is the crossing of leaf node ``leaf`` at P a surface of the whole tree?"""
    child = leaf
    parent = ci[leaf, C_PARENT]
    while parent >= 0:
        typ = ci[parent, C_TYPE]
        if typ != CSG_UNION:
            k0 = ci[parent, C_KIDS]
            for q in range(ci[parent, C_NKIDS]):
                s = ck[k0 + q]
                if s == child:
                    continue
                ins = csg_node_inside(ci, ck, pi, pf, s, px, py, pz)
                if typ == CSG_INTERSECTION and not ins:
                    return False
                if typ == CSG_MERGE and ins:
                    return False
        child = parent
        parent = ci[parent, C_PARENT]
    return True


@jit
def csg_hit(ci, ck, ct, pi, pf, tree, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """Nearest surface of CSG tree ``tree`` in (tmin, tmax): (t, prim, surface)."""
    best = tmax
    bp = -1
    bs = 0
    for j in range(ct[tree, 0], ct[tree, 1]):
        if ci[j, C_TYPE] != CSG_LEAF:
            continue
        k = ci[j, C_PRIM]
        n, t0, t1, t2, t3, s0, s1, s2, s3 = prim_hits(pi, pf, k, ox, oy, oz, dx, dy, dz)
        for r in range(n):
            t = t0 if r == 0 else (t1 if r == 1 else (t2 if r == 2 else t3))
            s = s0 if r == 0 else (s1 if r == 1 else (s2 if r == 2 else s3))
            if t > tmin and t < best:
                if csg_valid(ci, ck, pi, pf, j, ox + t * dx, oy + t * dy, oz + t * dz):
                    best = t
                    bp = k
                    bs = s
    if bp < 0:
        return INF, -1, 0
    return best, bp, bs


@jit_inline
def object_hit(pi, pf, refs, ci, ck, ct, j, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """Nearest hit of scene object j: (t, prim, surface); prim -1 if none."""
    ref = refs[j]
    if ref >= 0:
        t, s = nearest_hit(pi, pf, ref, ox, oy, oz, dx, dy, dz, tmin, tmax)
        if t < tmax:
            return t, ref, s
        return INF, -1, 0
    return csg_hit(ci, ck, ct, pi, pf, -ref - 1, ox, oy, oz, dx, dy, dz, tmin, tmax)


# ---------------------------------------------------------------------- BVH build

@jit
def _area(b0, b1, b2, b3, b4, b5):
    ex = b3 - b0
    ey = b4 - b1
    ez = b5 - b2
    if ex < 0.0 or ey < 0.0 or ez < 0.0:
        return 0.0
    return ex * ey + ey * ez + ez * ex


@njit(cache=True, error_model="numpy")
def build_bvh(bmin, bmax):
    """Binned-SAH BVH over boxes: returns (node_bounds (M, 6), node_info (M, 3), order).

    node_info = (right child | first item, item count (0: inner node), split axis); the
    left child of inner node k is k + 1 (depth-first layout)."""
    n = bmin.shape[0]
    order = np.arange(n).astype(np.int32)
    cap = max(1, 2 * n)
    nb = np.zeros((cap, 6))
    ni = np.zeros((cap, 3), np.int32)
    if n == 0:
        return nb[:0], ni[:0], order
    cen = 0.5 * (bmin + bmax)
    st_start = np.empty(128, np.int64)
    st_end = np.empty(128, np.int64)
    st_parent = np.empty(128, np.int64)
    sp = 0
    st_start[0] = 0
    st_end[0] = n
    st_parent[0] = -1
    sp = 1
    count = 0
    bin_cnt = np.zeros(BVH_BINS, np.int64)
    bin_b = np.zeros((BVH_BINS, 6))
    left_area = np.zeros(BVH_BINS)
    left_cnt = np.zeros(BVH_BINS, np.int64)
    while sp > 0:
        sp -= 1
        s = st_start[sp]
        e = st_end[sp]
        parent = st_parent[sp]
        node = count
        count += 1
        if parent >= 0:
            ni[parent, 0] = node      # this node is the right child of parent
        # bounds and centroid bounds
        b = np.array([INF, INF, INF, -INF, -INF, -INF])
        c = np.array([INF, INF, INF, -INF, -INF, -INF])
        for q in range(s, e):
            it = order[q]
            for a in range(3):
                b[a] = min(b[a], bmin[it, a])
                b[3 + a] = max(b[3 + a], bmax[it, a])
                c[a] = min(c[a], cen[it, a])
                c[3 + a] = max(c[3 + a], cen[it, a])
        for a in range(6):
            nb[node, a] = b[a]
        m = e - s
        if m <= 2:
            ni[node, 0] = s
            ni[node, 1] = m
            continue
        parent_area = _area(b[0], b[1], b[2], b[3], b[4], b[5])
        best_cost = INF
        best_axis = -1
        best_split = 0
        for a in range(3):
            lo = c[a]
            ext = c[3 + a] - lo
            if ext <= 0.0:
                continue
            bin_cnt[:] = 0
            for q in range(BVH_BINS):
                bin_b[q, 0] = INF
                bin_b[q, 1] = INF
                bin_b[q, 2] = INF
                bin_b[q, 3] = -INF
                bin_b[q, 4] = -INF
                bin_b[q, 5] = -INF
            scale = BVH_BINS / ext
            for q in range(s, e):
                it = order[q]
                k = int((cen[it, a] - lo) * scale)
                if k >= BVH_BINS:
                    k = BVH_BINS - 1
                bin_cnt[k] += 1
                for r in range(3):
                    bin_b[k, r] = min(bin_b[k, r], bmin[it, r])
                    bin_b[k, 3 + r] = max(bin_b[k, 3 + r], bmax[it, r])
            # sweep from the left
            x0 = INF
            x1 = INF
            x2 = INF
            x3 = -INF
            x4 = -INF
            x5 = -INF
            cnt = 0
            for q in range(BVH_BINS - 1):
                cnt += bin_cnt[q]
                if bin_cnt[q] > 0:
                    x0 = min(x0, bin_b[q, 0])
                    x1 = min(x1, bin_b[q, 1])
                    x2 = min(x2, bin_b[q, 2])
                    x3 = max(x3, bin_b[q, 3])
                    x4 = max(x4, bin_b[q, 4])
                    x5 = max(x5, bin_b[q, 5])
                left_cnt[q] = cnt
                left_area[q] = _area(x0, x1, x2, x3, x4, x5) if cnt > 0 else 0.0
            x0 = INF
            x1 = INF
            x2 = INF
            x3 = -INF
            x4 = -INF
            x5 = -INF
            cnt = 0
            for q in range(BVH_BINS - 1, 0, -1):
                cnt += bin_cnt[q]
                if bin_cnt[q] > 0:
                    x0 = min(x0, bin_b[q, 0])
                    x1 = min(x1, bin_b[q, 1])
                    x2 = min(x2, bin_b[q, 2])
                    x3 = max(x3, bin_b[q, 3])
                    x4 = max(x4, bin_b[q, 4])
                    x5 = max(x5, bin_b[q, 5])
                lc = left_cnt[q - 1]
                if lc == 0 or cnt == 0:
                    continue
                right_area = _area(x0, x1, x2, x3, x4, x5)
                cost = left_area[q - 1] * lc + right_area * cnt
                if cost < best_cost:
                    best_cost = cost
                    best_axis = a
                    best_split = q
        leaf_cost = float(m)
        split_cost = 0.125 + best_cost / parent_area if parent_area > 0.0 else INF
        if best_axis < 0:
            # all centroids coincide: a leaf if small, else split the list in halves
            if m <= 8:
                ni[node, 0] = s
                ni[node, 1] = m
                continue
            a = 0
            mid = s + m // 2
        elif m <= BVH_LEAF and leaf_cost <= split_cost:
            ni[node, 0] = s
            ni[node, 1] = m
            continue
        else:
            # partition by bin
            a = best_axis
            lo = c[a]
            scale = BVH_BINS / (c[3 + a] - lo)
            i = s
            j = e - 1
            while i <= j:
                it = order[i]
                k = int((cen[it, a] - lo) * scale)
                if k >= BVH_BINS:
                    k = BVH_BINS - 1
                if k < best_split:
                    i += 1
                else:
                    order[i] = order[j]
                    order[j] = it
                    j -= 1
            mid = i
            if mid == s or mid == e:
                mid = s + m // 2
        ni[node, 1] = 0
        ni[node, 2] = a
        if sp + 2 > st_start.shape[0]:
            st_start = np.concatenate((st_start, np.empty(st_start.shape[0], np.int64)))
            st_end = np.concatenate((st_end, np.empty(st_end.shape[0], np.int64)))
            st_parent = np.concatenate((st_parent, np.empty(st_parent.shape[0], np.int64)))
        # right child first on the stack, so the left child is allocated next (node + 1)
        st_start[sp] = mid
        st_end[sp] = e
        st_parent[sp] = node
        sp += 1
        st_start[sp] = s
        st_end[sp] = mid
        st_parent[sp] = -1
        sp += 1
    return nb[:count].copy(), ni[:count].copy(), order


# ---------------------------------------------------------------------- grid build

@njit(cache=True, error_model="numpy")
def build_grid(bmin, bmax, density):
    """Uniform grid over boxes: (origin, cell size, resolution (9,), cell_start, items).

    About ``density`` cells per object, shaped after the scene's extent."""
    n = bmin.shape[0]
    info = np.zeros(9)
    res = np.ones(3, np.int64)
    if n == 0:
        return info, np.zeros(2, np.int64), np.zeros(0, np.int32)
    lo = np.empty(3)
    hi = np.empty(3)
    for a in range(3):
        lo[a] = bmin[:, a].min()
        hi[a] = bmax[:, a].max()
    ext = hi - lo
    maxe = ext.max()
    for a in range(3):
        if ext[a] < 1e-9 * maxe + 1e-12:
            pad = 1e-6 * maxe + 1e-9
            lo[a] -= pad
            hi[a] += pad
    ext = hi - lo
    vol = ext[0] * ext[1] * ext[2]
    cell = (vol / (density * n)) ** (1.0 / 3.0)
    for a in range(3):
        r = int(math.ceil(ext[a] / cell))
        res[a] = max(1, min(256, r))
    for a in range(3):
        info[a] = lo[a]
        info[3 + a] = ext[a] / res[a]
        info[6 + a] = res[a]
    ncell = res[0] * res[1] * res[2]
    counts = np.zeros(ncell + 1, np.int64)
    for pass_ in range(2):
        if pass_ == 1:
            total = 0
            for q in range(ncell):
                c = counts[q]
                counts[q] = total
                total += c
            counts[ncell] = total
            items = np.empty(total, np.int32)
            fill = counts[:ncell].copy()
        for it in range(n):
            i0 = np.empty(3, np.int64)
            i1 = np.empty(3, np.int64)
            for a in range(3):
                f0 = (bmin[it, a] - lo[a]) / info[3 + a]
                f1 = (bmax[it, a] - lo[a]) / info[3 + a]
                i0[a] = min(res[a] - 1, max(0, int(math.floor(f0))))
                i1[a] = min(res[a] - 1, max(0, int(math.floor(f1))))
            for z in range(i0[2], i1[2] + 1):
                for y in range(i0[1], i1[1] + 1):
                    for x in range(i0[0], i1[0] + 1):
                        cidx = (z * res[1] + y) * res[0] + x
                        if pass_ == 0:
                            counts[cidx] += 1
                        else:
                            items[fill[cidx]] = it
                            fill[cidx] += 1
    return info, counts, items


# ---------------------------------------------------------------------- traversal

@jit_inline
def _ray_box(nb, k, ox, oy, oz, ix, iy, iz, tmin, tmax):
    t0 = (nb[k, 0] - ox) * ix
    t1 = (nb[k, 3] - ox) * ix
    if t0 > t1:
        t0, t1 = t1, t0
    ty0 = (nb[k, 1] - oy) * iy
    ty1 = (nb[k, 4] - oy) * iy
    if ty0 > ty1:
        ty0, ty1 = ty1, ty0
    tz0 = (nb[k, 2] - oz) * iz
    tz1 = (nb[k, 5] - oz) * iz
    if tz0 > tz1:
        tz0, tz1 = tz1, tz0
    lo = max(max(t0, ty0), max(tz0, tmin))
    hi = min(min(t1, ty1), min(tz1, tmax))
    return lo <= hi * 1.0000000000001 + 1e-300


@jit_inline
def _inv(d):
    if d == 0.0:
        return 1e300
    return 1.0 / d


@jit
def _bvh_query(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ox, oy, oz, dx, dy, dz,
               tmin, tmax, shadow, iw, stats):
    """BVH walk: nearest hit in (tmin, tmax).  With ``shadow`` no_shadow objects are
    skipped and the walk stops at the first opaque hit (returned with surface -2)."""
    best = tmax
    bp = -1
    bs = 0
    for q in range(unb.shape[0]):
        t, p, s = object_hit(pi, pf, refs, ci, ck, ct, unb[q], ox, oy, oz, dx, dy, dz, tmin, best)
        stats[ST_TESTS] += 1
        if p >= 0 and t < best:
            if shadow:
                if pi[p, 2] & NO_SHADOW:
                    continue
                if (pi[p, 2] & MAYBE_TRANSPARENT) == 0:
                    return t, p, -2
            best = t
            bp = p
            bs = s
    if nb.shape[0] == 0:
        return best, bp, bs
    ix = _inv(dx)
    iy = _inv(dy)
    iz = _inv(dz)
    iw[IW_STACK] = 0
    sp = 1
    while sp > 0:
        sp -= 1
        node = iw[IW_STACK + sp]
        stats[ST_NODES] += 1
        if not _ray_box(nb, node, ox, oy, oz, ix, iy, iz, tmin, best):
            continue
        cnt = ni[node, 1]
        if cnt > 0:
            first = ni[node, 0]
            for q in range(first, first + cnt):
                ref = refs[order[q]]
                stats[ST_TESTS] += 1
                if ref >= 0:
                    t, s = nearest_hit(pi, pf, ref, ox, oy, oz, dx, dy, dz, tmin, best)
                    p = ref if t < best else -1
                else:
                    t, p, s = csg_hit(ci, ck, ct, pi, pf, -ref - 1, ox, oy, oz, dx, dy, dz,
                                      tmin, best)
                if p >= 0 and t < best:
                    if shadow:
                        if pi[p, 2] & NO_SHADOW:
                            continue
                        if (pi[p, 2] & MAYBE_TRANSPARENT) == 0:
                            return t, p, -2
                    best = t
                    bp = p
                    bs = s
        else:
            if sp + 2 > STACK:
                continue
            # visit the child on the ray's side of the split first (pushed last)
            ax = ni[node, 2]
            d = dx if ax == 0 else (dy if ax == 1 else dz)
            if d < 0.0:
                iw[IW_STACK + sp] = node + 1
                iw[IW_STACK + sp + 1] = ni[node, 0]
            else:
                iw[IW_STACK + sp] = ni[node, 0]
                iw[IW_STACK + sp + 1] = node + 1
            sp += 2
    return best, bp, bs


@jit
def _grid_query(pi, pf, refs, ci, ck, ct, unb, info, cstart, items, ox, oy, oz,
                dx, dy, dz, tmin, tmax, shadow, stats):
    """Amanatides–Woo walk through the uniform grid (same contract as _bvh_query)."""
    best = tmax
    bp = -1
    bs = 0
    for q in range(unb.shape[0]):
        t, p, s = object_hit(pi, pf, refs, ci, ck, ct, unb[q], ox, oy, oz, dx, dy, dz, tmin, best)
        stats[ST_TESTS] += 1
        if p >= 0 and t < best:
            if shadow:
                if pi[p, 2] & NO_SHADOW:
                    continue
                if (pi[p, 2] & MAYBE_TRANSPARENT) == 0:
                    return t, p, -2
            best = t
            bp = p
            bs = s
    if items.shape[0] == 0:
        return best, bp, bs
    r0 = int(info[6])
    r1 = int(info[7])
    r2 = int(info[8])
    ix = _inv(dx)
    iy = _inv(dy)
    iz = _inv(dz)
    # clip to the grid box
    t0 = tmin
    t1 = best
    for a in range(3):
        o = ox if a == 0 else (oy if a == 1 else oz)
        iv = ix if a == 0 else (iy if a == 1 else iz)
        lo = info[a]
        hi = info[a] + info[3 + a] * info[6 + a]
        ta = (lo - o) * iv
        tb = (hi - o) * iv
        if ta > tb:
            ta, tb = tb, ta
        t0 = max(t0, ta)
        t1 = min(t1, tb)
    if t0 > t1:
        return best, bp, bs
    px = ox + t0 * dx
    py = oy + t0 * dy
    pz = oz + t0 * dz
    cx = min(r0 - 1, max(0, int((px - info[0]) / info[3])))
    cy = min(r1 - 1, max(0, int((py - info[1]) / info[4])))
    cz = min(r2 - 1, max(0, int((pz - info[2]) / info[5])))
    stepx = 1 if dx > 0.0 else -1
    stepy = 1 if dy > 0.0 else -1
    stepz = 1 if dz > 0.0 else -1
    tmx = (info[0] + (cx + (1 if stepx > 0 else 0)) * info[3] - ox) * ix if dx != 0.0 else INF
    tmy = (info[1] + (cy + (1 if stepy > 0 else 0)) * info[4] - oy) * iy if dy != 0.0 else INF
    tmz = (info[2] + (cz + (1 if stepz > 0 else 0)) * info[5] - oz) * iz if dz != 0.0 else INF
    tdx = abs(info[3] * ix) if dx != 0.0 else INF
    tdy = abs(info[4] * iy) if dy != 0.0 else INF
    tdz = abs(info[5] * iz) if dz != 0.0 else INF
    while True:
        stats[ST_NODES] += 1
        cidx = (cz * r1 + cy) * r0 + cx
        for q in range(cstart[cidx], cstart[cidx + 1]):
            ref = refs[items[q]]
            stats[ST_TESTS] += 1
            if ref >= 0:
                t, s = nearest_hit(pi, pf, ref, ox, oy, oz, dx, dy, dz, tmin, best)
                p = ref if t < best else -1
            else:
                t, p, s = csg_hit(ci, ck, ct, pi, pf, -ref - 1, ox, oy, oz, dx, dy, dz, tmin, best)
            if p >= 0 and t < best:
                if shadow:
                    if pi[p, 2] & NO_SHADOW:
                        continue
                    if (pi[p, 2] & MAYBE_TRANSPARENT) == 0:
                        return t, p, -2
                best = t
                bp = p
                bs = s
        tnext = min(tmx, min(tmy, tmz))
        if best <= tnext or tnext > t1:
            break
        if tmx <= tmy and tmx <= tmz:
            cx += stepx
            if cx < 0 or cx >= r0:
                break
            tmx += tdx
        elif tmy <= tmz:
            cy += stepy
            if cy < 0 or cy >= r1:
                break
            tmy += tdy
        else:
            cz += stepz
            if cz < 0 or cz >= r2:
                break
            tmz += tdz
    return best, bp, bs


@njit(cache=True, error_model="numpy", nogil=True, inline="always")
def query(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, O, D,
          tmin, tmax, shadow, iw, stats):
    """Scene query on explicit arrays: the grid if it has items, else the BVH.
    O and D are (x, y, z) tuples; see scene_hit / shadow_hit for the result."""
    ox, oy, oz = O
    dx, dy, dz = D
    if gitems.shape[0] == 0:
        return _bvh_query(pi, pf, refs, ci, ck, ct, unb, nb, ni, order,
                          ox, oy, oz, dx, dy, dz, tmin, tmax, shadow, iw, stats)
    return _grid_query(pi, pf, refs, ci, ck, ct, unb, ginfo, gstart, gitems,
                       ox, oy, oz, dx, dy, dz, tmin, tmax, shadow, stats)


@njit(cache=True, error_model="numpy", nogil=True)
def scene_hit(S, O, D, tmin, tmax, iw, stats):
    """Nearest surface along the ray in (tmin, tmax): (t, prim, surface), prim -1 = miss."""
    return query(S[0], S[1], S[2], S[3], S[4], S[5], S[6], S[7], S[8], S[9], S[10], S[11],
                 S[12], O, D, tmin, tmax, False, iw, stats)


@njit(cache=True, error_model="numpy", nogil=True)
def shadow_hit(S, O, D, tmin, tmax, iw, stats):
    """Shadow query in (tmin, tmax): (t, prim, code); code -2 = blocked by an opaque
    object (found in any order), else the nearest possibly transparent hit (prim -1:
    the light is visible)."""
    return query(S[0], S[1], S[2], S[3], S[4], S[5], S[6], S[7], S[8], S[9], S[10], S[11],
                 S[12], O, D, tmin, tmax, True, iw, stats)


@njit(cache=True)
def hits_for_rays(S, origins, directions, tmin, tmax):
    """Nearest hit (t, prim) for many rays through the scene's structure (tests, tools)."""
    m = origins.shape[0]
    ts = np.full(m, np.inf)
    ps = np.full(m, -1, np.int64)
    stats = np.zeros(N_STATS, np.int64)
    iw = np.empty(IW_SIZE, np.int64)
    for r in range(m):
        t, p, s = scene_hit(S, (origins[r, 0], origins[r, 1], origins[r, 2]),
                            (directions[r, 0], directions[r, 1], directions[r, 2]), tmin, tmax,
                            iw, stats)
        if p >= 0:
            ts[r] = t
            ps[r] = p
    return ts, ps
