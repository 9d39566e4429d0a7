"""Per-vertex operations (§2.10-§2.14): transformation, lighting, texture coordinates.

A draw hands a VertexBatch (the vertices' attributes as arrays) to `process`, which
returns clip coordinates, eye coordinates and the varyings: the values the rasterizer
interpolates, laid out by a VaryingLayout (colour first, then secondary colour, texture
coordinates per enabled unit and the fog coordinate, as the state needs them).
"""
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from softgl.GL import constants as C
from softgl.engine import lighting
from softgl.engine.parallel import PARALLEL_ITEMS
from softgl.engine import phong as phong_shading
from softgl.engine import texgen

TEXTURE_TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP)


@dataclass
class VertexBatch:
    """The attributes of n vertices.  An attribute array with one row is the same for
    every vertex (a current value), so constants cost nothing per vertex."""
    position: np.ndarray                       # (n, 4) float64 object coordinates
    color: np.ndarray                          # (n|1, 4) float32
    normal: np.ndarray                         # (n|1, 3) float32
    texcoord: list                             # per unit: (n|1, 4) float32
    secondary_color: np.ndarray = None         # (n|1, 4) float32
    fog_coord: np.ndarray = None               # (n|1,) float32
    edge_flag: np.ndarray = None               # (n|1,) bool
    material_changes: list = field(default_factory=list)   # glMaterial inside glBegin/End

    @property
    def count(self):
        return self.position.shape[0]


class VaryingLayout:
    """Which varying slots hold what: colour is always slots 0..3."""

    def __init__(self, secondary=False, tex_units=(), fog=False, units=4, phong=False,
                 bump=False):
        k = 4
        self.secondary = -1
        if secondary:
            self.secondary = k
            k += 4
        self.phong = -1                 # eye position, normal, face (engine/phong.py)
        if phong:
            self.phong = k
            k += phong_shading.PHONG_SLOTS
        self.tex = [-1] * units
        for u in tex_units:
            self.tex[u] = k
            k += 4
        self.fog = -1
        if fog:
            self.fog = k
            k += 1
        self.bump = -1                  # the bump map's (s, t, r, q) (engine/bump.py)
        if bump:
            self.bump = k
            k += 4
        self.size = k


@dataclass
class VertexOutput:
    clip: np.ndarray          # (n, 4) float64
    eye: np.ndarray           # (n, 4) float64
    var: np.ndarray           # (n, K) float32 front colours and other varyings
    back: np.ndarray          # (n, 4|8) float32 back colours (two-sided lighting) or (1, 4)
    two_sided: bool
    layout: VaryingLayout
    edge_flag: np.ndarray


def enabled_texture_units(ctx):
    en = ctx.state.enabled
    units = []
    for u in range(len(ctx.state.texture_units)):
        if any(en[(t, u)] for t in TEXTURE_TARGETS):
            units.append(u)
    return units


def _broadcast(a, n):
    return np.broadcast_to(a, (n,) + a.shape[1:]) if a.shape[0] == 1 else a


def transform(position, modelview, projection):
    """Eye coordinates M p and clip coordinates P M p of every vertex (one pass; NumPy's
    matmul of an (n, 4) array by a 4x4 matrix is many times slower)."""
    n = position.shape[0]
    eye = np.empty((n, 4), np.float64)
    clip = np.empty((n, 4), np.float64)
    if n >= PARALLEL_ITEMS:
        _transform_parallel(position, modelview, projection, eye, clip)
    else:
        _transform(position, modelview, projection, eye, clip)
    return eye, clip


@njit(inline="always", cache=True, error_model="numpy", nogil=True)
def _transform_vertex(position, modelview, projection, eye, clip, i):
    x, y, z, w = position[i, 0], position[i, 1], position[i, 2], position[i, 3]
    for r in range(4):
        eye[i, r] = (modelview[r, 0] * x + modelview[r, 1] * y + modelview[r, 2] * z
                     + modelview[r, 3] * w)
    ex, ey, ez, ew = eye[i, 0], eye[i, 1], eye[i, 2], eye[i, 3]
    for r in range(4):
        clip[i, r] = (projection[r, 0] * ex + projection[r, 1] * ey + projection[r, 2] * ez
                      + projection[r, 3] * ew)


@njit(cache=True, error_model="numpy", nogil=True)
def _transform(position, modelview, projection, eye, clip):
    for i in range(position.shape[0]):
        _transform_vertex(position, modelview, projection, eye, clip, i)


@njit(cache=True, error_model="numpy", nogil=True, parallel=True)
def _transform_parallel(position, modelview, projection, eye, clip):
    for i in prange(position.shape[0]):
        _transform_vertex(position, modelview, projection, eye, clip, i)


def process(ctx, batch):
    """Transform and light a batch; the varyings as the current state needs them."""
    st = ctx.state
    en = st.enabled
    n = batch.count
    mv = ctx.modelview.top
    eye, clip = transform(np.ascontiguousarray(batch.position, np.float64), mv,
                          ctx.projection.top)
    tex_units = enabled_texture_units(ctx)
    lit = en[C.GL_LIGHTING]
    separate_specular = lit and st.light_model_color_control == C.GL_SEPARATE_SPECULAR_COLOR
    secondary = separate_specular or (en[C.GL_COLOR_SUM] and not lit)
    fog = en[C.GL_FOG]
    per_fragment = lit and phong_shading.active(ctx, batch)
    bump_map = getattr(st, "bump_map", None) if per_fragment else None
    layout = VaryingLayout(secondary, tex_units, fog, len(st.texture_units), per_fragment,
                           bump_map is not None)
    var = np.empty((n, layout.size), np.float32)
    back = np.zeros((1, 4), np.float32)
    two_sided = False
    if per_fragment:
        res = phong_shading.vertex_varyings(ctx, batch, eye, mv, var, layout)
        if res is not None:
            two_sided = True
            back = res
    elif lit:
        res = lighting.shade_vertices(ctx, batch, eye, mv)
        var[:, 0:4] = res.front
        if layout.secondary >= 0:
            var[:, layout.secondary:layout.secondary + 4] = res.front_secondary
        if res.back is not None:
            two_sided = True
            back = np.empty((n, 4 if layout.secondary < 0 else 8), np.float32)
            back[:, 0:4] = res.back
            if layout.secondary >= 0:
                back[:, 4:8] = res.back_secondary
    else:
        var[:, 0:4] = np.clip(_broadcast(batch.color, n), 0.0, 1.0)
        if layout.secondary >= 0:
            sc = batch.secondary_color if batch.secondary_color is not None else np.zeros((1, 4), np.float32)
            var[:, layout.secondary:layout.secondary + 4] = np.clip(_broadcast(sc, n), 0.0, 1.0)
    for u in tex_units:
        s = layout.tex[u]
        var[:, s:s + 4] = texgen.texture_coordinates(ctx, u, batch, eye, mv)
    if bump_map is not None:
        s = layout.bump
        var[:, s:s + 4] = texgen.texture_coordinates(ctx, bump_map.unit, batch, eye, mv)
    if fog:
        if st.fog_coord_src == C.GL_FOG_COORD:
            fc = batch.fog_coord if batch.fog_coord is not None else [st.current_fog_coord]
            var[:, layout.fog] = _broadcast(np.asarray(fc, np.float32).reshape(-1, 1), n)[:, 0]
        else:
            var[:, layout.fog] = np.abs(eye[:, 2])
    edge = batch.edge_flag
    return VertexOutput(clip, eye, var, back, two_sided, layout, edge)
