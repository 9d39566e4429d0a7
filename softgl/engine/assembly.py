"""Primitive assembly (§2.6.1, Table 2.3): vertices in submission order -> primitives.

For n vertices of a glBegin mode this gives the points, line segments or polygons GL
draws, with the leftover-vertex rules (an incomplete last primitive is ignored), the
orientation rule of strips (every second triangle of a strip is taken as (i+1, i, i+2) so
that all have the strip's orientation), and the provoking vertex whose colour flat
shading uses.  Polygons (quads, quad strips, GL_POLYGON) are kept as polygons: their
boundary edges and vertices for GL_LINE and GL_POINT polygon modes, and fan triangles
for filling; facing is decided per polygon.
"""
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from softgl.GL import constants as C

POINT_MODES = (C.GL_POINTS,)
LINE_MODES = (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)
POLYGON_MODES = (C.GL_TRIANGLES, C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS,
                 C.GL_QUAD_STRIP, C.GL_POLYGON)
ALL_MODES = POINT_MODES + LINE_MODES + POLYGON_MODES


@dataclass
class Lines:
    segments: np.ndarray      # (L, 2) vertex indices
    provoking: np.ndarray     # (L,) vertex whose colour flat shading uses
    resets: np.ndarray        # (L,) bool: the line stipple counter restarts here


class Polygons:
    """The polygons of a draw: loops (P, k) vertex indices of each polygon in boundary
    order, their fan triangles (T, 3) with the polygon and provoking vertex of each, and,
    computed only when asked for (outlines, points, selection), the boundary edges."""

    def __init__(self, loops, provoking_of_polygon, sequential=False):
        self.loops = loops
        P, k = loops.shape
        self.count = P
        self.sequential = sequential        # loops are 0, 1, 2, ... in order (GL_TRIANGLES)
        if k == 3:                          # triangles are their own fans
            self.triangles = loops
            self.polygon = _ar(P)
            self.provoking = provoking_of_polygon
        else:                               # fan triangles (v0, v_j, v_j+1)
            j = _ar(k - 2)
            self.triangles = np.stack([np.repeat(loops[:, :1], k - 2, axis=1),
                                       loops[:, 1 + j], loops[:, 2 + j]], axis=2).reshape(-1, 3)
            self.polygon = np.repeat(_ar(P), k - 2)
            self.provoking = np.repeat(provoking_of_polygon, k - 2)

    def map_vertices(self, idx):
        """Replace vertex numbers by idx[number] (glDrawElements' indices)."""
        P, k = self.loops.shape
        if self.sequential:                 # no gather: the first P k indices, as they are
            self.loops = np.ascontiguousarray(idx[:P * k]).reshape(P, k)
        else:
            self.loops = idx[self.loops]
        if k == 3:                          # triangles are their loops (see __init__)
            self.triangles = self.loops
            self.provoking = self.loops[:, 2].copy() if self.sequential else idx[self.provoking]
        else:
            self.triangles = idx[self.triangles]
            self.provoking = idx[self.provoking]
        self.sequential = False
        for derived in ("edges", "corners"):
            self.__dict__.pop(derived, None)

    @cached_property
    def edges(self):
        """(E, 2) boundary edges v_i -> v_i+1 of every polygon."""
        return np.stack([self.loops, np.roll(self.loops, -1, axis=1)], axis=2).reshape(-1, 2)

    @cached_property
    def edge_polygon(self):
        """(E,) polygon of each edge."""
        return np.repeat(_ar(self.count), self.loops.shape[1])

    @cached_property
    def corners(self):
        """(E,) vertex at the start of each boundary edge."""
        return self.loops.reshape(-1)


def _ar(n):
    return np.arange(n, dtype=np.int64)


def points(n):
    return _ar(n)


def lines(mode, n):
    """Segments of GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP over vertices 0..n-1."""
    if mode == C.GL_LINES:
        m = n // 2
        seg = np.stack([2 * _ar(m), 2 * _ar(m) + 1], axis=1)
        return Lines(seg, seg[:, 1].copy(), np.ones(m, bool))
    if n < 2:
        return Lines(np.zeros((0, 2), np.int64), np.zeros(0, np.int64), np.zeros(0, bool))
    seg = np.stack([_ar(n - 1), _ar(n - 1) + 1], axis=1)
    prov = seg[:, 1].copy()
    if mode == C.GL_LINE_LOOP:
        seg = np.vstack([seg, [[n - 1, 0]]])
        prov = np.append(prov, 0)                       # Table 2.3: vertex 1 closes the loop
    resets = np.zeros(len(seg), bool)
    resets[0] = True
    return Lines(seg, prov, resets)


def _polygon_loops(mode, n):
    """Vertex index lists of the polygons (each in boundary order) and provoking vertices."""
    if mode == C.GL_TRIANGLES:
        m = n // 3
        loops = _ar(3 * m).reshape(m, 3)
        return loops, loops[:, 2].copy()
    if mode == C.GL_TRIANGLE_STRIP:
        m = max(n - 2, 0)
        i = _ar(m)
        odd = (i & 1).astype(bool)
        a = np.where(odd, i + 1, i)
        b = np.where(odd, i, i + 1)
        loops = np.stack([a, b, i + 2], axis=1)
        return loops, i + 2
    if mode == C.GL_TRIANGLE_FAN:
        m = max(n - 2, 0)
        i = _ar(m)
        loops = np.stack([np.zeros(m, np.int64), i + 1, i + 2], axis=1)
        return loops, i + 2
    if mode == C.GL_QUADS:
        m = n // 4
        q = 4 * _ar(m)
        loops = np.stack([q, q + 1, q + 2, q + 3], axis=1)
        return loops, q + 3
    if mode == C.GL_QUAD_STRIP:
        m = max((n - 2) // 2, 0)
        q = 2 * _ar(m)
        loops = np.stack([q, q + 1, q + 3, q + 2], axis=1)
        return loops, q + 3
    # GL_POLYGON: one polygon of all vertices (at least 3)
    if n < 3:
        return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
    return _ar(n)[None, :], np.zeros(1, np.int64)


def polygons(mode, n, indices=None):
    """The Polygons of n vertices 0..n-1, or of the element indices (int64) when given."""
    if mode == C.GL_TRIANGLES and indices is not None:
        # the triangles are the indices as they come: no 0..n-1 loops to build and map
        m = n // 3
        loops = np.ascontiguousarray(indices[:3 * m]).reshape(m, 3)
        return Polygons(loops, loops[:, 2].copy())
    loops, prov = _polygon_loops(mode, n)
    if loops.size == 0:
        loops = np.zeros((0, 3), np.int64)
        prov = np.zeros(0, np.int64)
    prim = Polygons(loops, prov, sequential=mode == C.GL_TRIANGLES)
    if indices is not None:
        prim.map_vertices(indices)
    return prim


def assemble(mode, n, indices=None):
    """('points', idx) | ('lines', Lines) | ('polygons', Polygons) for n vertices, numbered
    0..n-1 or, when given, by glDrawElements' element indices (int64, n of them)."""
    if mode == C.GL_POINTS:
        return "points", points(n) if indices is None else indices[:n]
    if mode in LINE_MODES:
        prim = lines(mode, n)
        if indices is not None:
            prim = Lines(indices[prim.segments], indices[prim.provoking], prim.resets)
        return "lines", prim
    return "polygons", polygons(mode, n, indices)
