"""The geometry path of Fig. 1.11, from a batch of vertices to fragments.

    vertex.process            per-vertex operations (transform, lighting, texcoords)
    assembly.assemble         primitive assembly (Table 2.3)
    clip.*                    clipping in clip space, then the viewport transform
    facing, culling, polygon mode (§3.5.1, §3.5.4)
    raster.{points,lines,triangles}   rasterization, each fragment through fragment.py

`draw(ctx, mode, batch, indices)` is called by glEnd, glDrawArrays, glDrawElements and
display lists alike.
"""
import numpy as np
from numba import njit, prange

from softgl.GL import constants as C
from softgl.engine import antialias as AA
from softgl.engine import assembly
from softgl.engine import bump
from softgl.engine import clip as CL
from softgl.engine import fragment_state
from softgl.engine import inspector
from softgl.engine import queries
from softgl.engine import selection
from softgl.engine import texture_units
from softgl.engine.parallel import PARALLEL_ITEMS
from softgl.engine import vertex
from softgl.engine.raster import line_setup as LS
from softgl.engine.raster import points as RP
from softgl.engine.raster import triangles as RT

_EMPTY_PLANES = np.zeros((0, 4), np.float64)


def user_clip_planes(ctx):
    en = ctx.state.enabled
    planes = [ctx.state.clip_planes[i] for i in range(len(ctx.state.clip_planes))
              if en[C.GL_CLIP_PLANE0 + i]]
    return np.array(planes, np.float64).reshape(-1, 4) if planes else _EMPTY_PLANES


def scissor_rect(ctx):
    fb = ctx.framebuffer
    x0, y0, x1, y1 = 0, 0, fb.width, fb.height
    if ctx.state.enabled[C.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = ctx.state.scissor_box
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
    return x0, y0, max(x0, x1), max(y0, y1)


class RasterSetup:
    """Everything the rasterizers need that depends on state, not on geometry."""

    def __init__(self, ctx, layout):
        fb = ctx.framebuffer
        bufs = fb.buffers_of(ctx.state.draw_buffer) or []
        self.fsi, self.fsf = fragment_state.pack(ctx, scissor_rect(ctx), layout)
        if not bufs:
            self.fsi[fragment_state.ANY_COLOR_WRITE] = 0
        self.fsi[fragment_state.POLYGON_STIPPLE] = ctx.state.enabled[C.GL_POLYGON_STIPPLE]
        self.target = (fb.colors, fb.colors32, fb.depth, fb.stencil,
                       np.array(bufs or [0], np.int64))
        self.stipple = np.frombuffer(ctx.state.polygon_stipple, np.uint8).copy()
        self.tex_args = texture_units.kernel_arguments(ctx, layout, self.fsi)
        # room for the inspector's records while a pixel is watched (softgl.inspect)
        self.fsi, self.fsf = inspector.extend(ctx, self.fsi, self.fsf)
        # the bump map's gradients after them (engine/bump.py)
        self.fsf = bump.extend(ctx, layout, self.fsi, self.fsf)
        # per-row sample counters while an occlusion query is active (engine/queries.py)
        self.fsi = queries.extend(ctx, self.fsi)
        self.calls = inspector.CallMaps()

    def raster_call(self, kind, prim_map=None):
        """Tell the inspector which primitives the next rasterizer call draws."""
        inspector.raster_call(self.fsi, self.calls, kind, prim_map)

    def inspect(self, ctx, mode):
        """After the draw: the watched pixel's records (no-op when none is watched)."""
        inspector.collect(ctx, self.fsi, self.fsf, self.calls, mode)


def draw(ctx, mode, batch, indices=None):
    """Draw a batch as primitives of mode (indices: element indices, or None for 0..n-1)."""
    n = batch.count if indices is None else len(indices)
    if n == 0:
        return
    if ctx.state.render_mode != C.GL_RENDER:
        selection.draw(ctx, mode, batch, indices)
        return
    vout = vertex.process(ctx, batch)
    kind, prim = assembly.assemble(mode, n,
                                   None if indices is None else np.asarray(indices, np.int64))
    setup = RasterSetup(ctx, vout.layout)
    if kind == "points":
        _draw_points(ctx, vout, prim, setup)
    elif kind == "lines":
        _draw_segments(ctx, vout, prim.segments, prim.provoking, prim.resets, setup, vout.var,
                       vout.clip, vout.eye)
    else:
        _draw_polygons(ctx, mode, vout, prim, setup)
    setup.inspect(ctx, mode)


# ---------------------------------------------------------------------------- points
def _draw_points(ctx, vout, pts, setup):
    st = ctx.state
    codes = CL.outcodes(vout.clip, vout.eye, user_clip_planes(ctx))
    keep = codes[pts] == 0
    pts = pts[keep]
    if pts.size == 0:
        return
    win = CL.window_coordinates(vout.clip, st.viewport, st.depth_range)
    _raster_points(ctx, win, vout.var, pts, setup, np.nonzero(keep)[0])


def _raster_points(ctx, win, var, pts, setup, prim_map):
    """Aliased squares, or with GL_POINT_SMOOTH discs (engine/antialias.py)."""
    st = ctx.state
    setup.raster_call("point", prim_map)
    if st.enabled[C.GL_POINT_SMOOTH]:
        area = st.hints[C.GL_POINT_SMOOTH_HINT] == C.GL_NICEST
        AA.draw_smooth_points(setup.target, win, var, pts, max(_point_size(ctx), 1.0), 0.0,
                              area, setup.fsi, setup.fsf, setup.stipple, setup.tex_args)
        return
    RP.draw_points(setup.target, win, var, pts, _point_size(ctx), 0.0, setup.fsi,
                   setup.fsf, setup.stipple, setup.tex_args)


def _point_size(ctx):
    st = ctx.state
    return min(max(st.point_size, st.point_size_min, 1.0 if not st.enabled[C.GL_POINT_SMOOTH] else 0.0),
               st.point_size_max)


# ---------------------------------------------------------------------------- lines
def _draw_segments(ctx, vout, segs, prov, resets, setup, var, clipc, eye, flat=None,
                   win_z_offset=None, prim_of=None):
    st = ctx.state
    planes = user_clip_planes(ctx)
    codes = CL.outcodes(clipc, eye, planes)
    back = np.zeros((1, 4), np.float32)
    segs2, src, nclip, neye, nvar, _ = CL.clip_segments(clipc, eye, var, back, False,
                                                       segs.astype(np.int64), planes, codes)
    if segs2.shape[0] == 0:
        return
    if nclip.shape[0]:
        clipc = np.concatenate([clipc, nclip])
        var = np.concatenate([var, nvar])
    win = CL.window_coordinates(clipc, st.viewport, st.depth_range)
    if win_z_offset is not None:
        win[:len(win_z_offset), 2] += win_z_offset
    flat_colors = (st.shade_model == C.GL_FLAT) if flat is None else flat
    lprov = np.asarray(prov, np.int64)[src]
    if st.enabled[C.GL_LINE_STIPPLE]:
        win, var, segs2 = LS.stipple_pieces(
            win, var, segs2, lprov, np.asarray(resets, bool)[src],
            int(st.line_stipple_pattern), max(1, int(st.line_stipple_repeat)), flat_colors)
        flat_colors = False              # the pieces carry their provoking colour
        lprov = segs2[:, 1].copy()
        prim_of = None                   # (the pieces do not say which segment they cut)
        kind = "line piece"
    else:
        kind = "line"
        prim_of = src if prim_of is None else np.asarray(prim_of)[src]
    width = min(max(st.line_width, 1.0), 255.0)
    if st.enabled[C.GL_LINE_SMOOTH]:
        setup.raster_call(kind, prim_of)
        AA.draw_smooth_lines(setup.target, win, var, segs2,
                             np.full(segs2.shape[0], bool(flat_colors)), lprov, width,
                             setup.fsi, setup.fsf, setup.stipple, setup.tex_args)
        return
    qwin, qvar, qtris, kept = LS.line_quads(win, var, segs2, width, ctx.framebuffer.height,
                                            flat_colors, lprov)
    setup.raster_call(kind, None if prim_of is None else np.asarray(prim_of)[kept])
    if qtris.shape[0] == 0:
        return
    tflags = np.full(qtris.shape[0], RT.NOT_POLYGON, np.int32)
    RT.draw_triangles(setup.target, qwin, qvar, np.zeros((1, 4), np.float32), qtris, tflags,
                      np.zeros(qtris.shape[0], np.int32), (0.0, 0.0), setup.fsi, setup.fsf,
                      setup.stipple, setup.tex_args)


# ---------------------------------------------------------------------------- polygons
def _draw_polygons(ctx, mode, vout, prim, setup):
    st = ctx.state
    en = st.enabled
    planes = user_clip_planes(ctx)
    codes = CL.outcodes(vout.clip, vout.eye, planes)
    tris, src, nclip, neye, nvar, nback = CL.clip_polygons(
        vout.clip, vout.eye, vout.var, vout.back, vout.two_sided, prim.triangles, planes, codes)
    if tris.shape[0] == 0 and prim.count == 0:
        return
    clipc, var, back = vout.clip, vout.var, vout.back
    if nclip.shape[0]:
        clipc = np.concatenate([clipc, nclip])
        var = np.concatenate([var, nvar])
        if vout.two_sided:
            back = np.concatenate([back, nback])
    win = CL.window_coordinates(clipc, st.viewport, st.depth_range)
    cull = 0
    if en[C.GL_CULL_FACE]:
        cull = {C.GL_FRONT: 1, C.GL_BACK: 2}.get(st.cull_face_mode, 3)
    flat = st.shade_model == C.GL_FLAT
    two = vout.two_sided
    # facing per polygon (the sign of its window-space area, §3.5.1 eq. 3.6, summed over
    # its clipped triangles), culling, and the triangles of the filled polygons
    t, tflags, tprov, tp, front = _fill_triangles(
        win, tris, src, np.asarray(prim.polygon, np.int64), np.asarray(prim.provoking, np.int64),
        prim.count, st.front_face == C.GL_CCW, cull, st.polygon_mode[0], st.polygon_mode[1],
        C.GL_FILL, two, flat, RT.BACK_FACING, RT.FLAT)
    if t.shape[0]:
        offset = (0.0, 0.0)
        if en[C.GL_POLYGON_OFFSET_FILL]:
            offset = (st.polygon_offset_factor, st.polygon_offset_units)
        setup.raster_call("triangle", tp)
        if en[C.GL_POLYGON_SMOOTH] and st.hints[C.GL_POLYGON_SMOOTH_HINT] == C.GL_NICEST:
            AA.draw_smooth_triangles(setup.target, win, var,
                                     back if two else np.zeros((1, 4), np.float32),
                                     t.astype(np.int64), tflags, tprov.astype(np.int64),
                                     offset, setup.fsi, setup.fsf, setup.stipple,
                                     setup.tex_args)
        else:
            RT.draw_triangles(setup.target, win, var,
                              back if two else np.zeros((1, 4), np.float32),
                              t, tflags, tprov, offset,
                              setup.fsi, setup.fsf, setup.stipple, setup.tex_args)
    if st.polygon_mode[0] == C.GL_FILL and st.polygon_mode[1] == C.GL_FILL:
        return
    # outlined and point polygons: their boundary edges / corners, as lines and points
    visible = np.ones(prim.count, bool)
    if cull:
        visible = ~front if cull == 1 else (front.copy() if cull == 2 else ~visible)
    mode_of = np.where(front, st.polygon_mode[0], st.polygon_mode[1])
    line_poly = visible & (mode_of == C.GL_LINE)
    point_poly = visible & (mode_of == C.GL_POINT)
    if line_poly.any() or point_poly.any():
        edge_ok = _edge_flags(mode, vout.edge_flag, prim.corners)
        _draw_polygon_outlines(ctx, vout, prim, win, front, flat, line_poly, point_poly,
                               edge_ok, setup)


@njit(cache=True, error_model="numpy", nogil=True)
def _fill_triangles(win, tris, src, polygon, provoking, count, ccw_is_front, cull, mode_front,
                    mode_back, fill_mode, two_sided, flat, back_flag, flat_flag):
    """The triangles to fill, in one pass over the clipped triangles (tris, with src the
    assembled triangle each came from): (triangles int32 (T, 3), flags int32, provoking
    vertex int32, polygon int64 of each, front bool per polygon).  A polygon's facing is
    the sign of its window-space area (NaN and infinite parts ignored); cull: 0 none,
    1 front, 2 back, 3 both faces.  When nothing depends on the facing (no culling, one
    polygon mode, one-sided lighting) it is not computed and front is all True."""
    T = tris.shape[0]
    front = np.ones(count, np.bool_)
    if (T >= PARALLEL_ITEMS and cull == 0 and mode_front == fill_mode and mode_back == fill_mode
            and not two_sided):
        # every triangle filled, and nothing depends on the facing: no compaction, so a
        # large draw's copy can go in parallel
        out, flags, prov, poly = _all_triangles(tris, src, polygon, provoking,
                                                flat_flag if flat else 0)
        return out, flags, prov, poly, front
    if cull != 0 or mode_front != mode_back or two_sided:
        # (the vertex reads make this half of the pass: 1M triangles, 5 of 10 ms)
        area = np.zeros(count, np.float64)
        for t in range(T):
            a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
            s = ((win[b, 0] - win[a, 0]) * (win[c, 1] - win[a, 1])
                 - (win[c, 0] - win[a, 0]) * (win[b, 1] - win[a, 1]))
            if s == s and abs(s) != np.inf:
                area[polygon[src[t]]] += s
        for p in range(count):
            front[p] = (area[p] > 0) == ccw_is_front
    out = np.empty((T, 3), np.int32)
    flags = np.empty(T, np.int32)
    prov = np.empty(T, np.int32)
    poly = np.empty(T, np.int64)
    k = 0
    for t in range(T):
        p = polygon[src[t]]
        f = front[p]
        if cull == 3 or (cull == 1 and f) or (cull == 2 and not f):
            continue
        if (mode_front if f else mode_back) != fill_mode:
            continue
        out[k, 0] = tris[t, 0]
        out[k, 1] = tris[t, 1]
        out[k, 2] = tris[t, 2]
        fl = 0
        if two_sided and not f:
            fl |= back_flag
        if flat:
            fl |= flat_flag
        flags[k] = fl
        prov[k] = provoking[src[t]]
        poly[k] = p
        k += 1
    return out[:k], flags[:k], prov[:k], poly[:k], front


@njit(cache=True, error_model="numpy", nogil=True, parallel=True)
def _all_triangles(tris, src, polygon, provoking, flags_value):
    """_fill_triangles when every triangle is filled, in one pass parallel over them."""
    T = tris.shape[0]
    out = np.empty((T, 3), np.int32)
    flags = np.full(T, flags_value, np.int32)
    prov = np.empty(T, np.int32)
    poly = np.empty(T, np.int64)
    for t in prange(T):
        out[t, 0] = tris[t, 0]
        out[t, 1] = tris[t, 1]
        out[t, 2] = tris[t, 2]
        prov[t] = provoking[src[t]]
        poly[t] = polygon[src[t]]
    return out, flags, prov, poly


def _edge_flags(mode, flags, corners):
    """Which boundary edges are drawn: glEdgeFlag applies to independent triangles,
    quads and polygons; strip and fan edges are always boundary edges."""
    if flags is None or mode not in (C.GL_TRIANGLES, C.GL_QUADS, C.GL_POLYGON):
        return np.ones(len(corners), bool)
    f = np.asarray(flags, bool)
    return f[corners] if f.shape[0] > 1 else np.full(len(corners), bool(f[0]))


def _polygon_depth_offsets(ctx, prim, win, kind_enabled):
    """glPolygonOffset per polygon for GL_LINE / GL_POINT modes, from its depth slope."""
    st = ctx.state
    if not kind_enabled:
        return np.zeros(prim.count)
    t = prim.triangles
    a, b, c = win[t[:, 0]], win[t[:, 1]], win[t[:, 2]]
    dx1, dy1, dz1 = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1], b[:, 2] - a[:, 2]
    dx2, dy2, dz2 = c[:, 0] - a[:, 0], c[:, 1] - a[:, 1], c[:, 2] - a[:, 2]
    with np.errstate(all="ignore"):
        det = dx1 * dy2 - dx2 * dy1
        zx = np.where(det != 0, (dz1 * dy2 - dz2 * dy1) / det, 0.0)
        zy = np.where(det != 0, (dz2 * dx1 - dz1 * dx2) / det, 0.0)
    slope = np.nan_to_num(np.maximum(np.abs(zx), np.abs(zy)))
    per_poly = np.zeros(prim.count)
    np.maximum.at(per_poly, prim.polygon, slope)
    return st.polygon_offset_factor * per_poly + st.polygon_offset_units * RT.DEPTH_UNIT


def _gather(vout, rows, use_back, flat_rows):
    """Vertex rows for outline primitives: var (with back colours where use_back, and the
    provoking colour where flat_rows >= 0), clip and eye coordinates."""
    var = vout.var[rows].copy()
    if vout.two_sided and use_back.any():
        nb = vout.back.shape[1]
        var[use_back, :nb] = vout.back[rows[use_back]]
        if flat_rows is not None:
            pv_back = vout.back[flat_rows]
    if flat_rows is not None:
        var[:, :4] = vout.var[flat_rows, :4]
        if vout.two_sided and use_back.any():
            var[use_back, :4] = pv_back[use_back, :4]
    return var, vout.clip[rows], vout.eye[rows]


def _draw_polygon_outlines(ctx, vout, prim, win, front, flat, line_poly, point_poly, edge_ok,
                           setup):
    st = ctx.state
    en = st.enabled
    poly_prov = np.zeros(prim.count, np.int64)
    poly_prov[prim.polygon] = prim.provoking
    if line_poly.any():
        sel = line_poly[prim.edge_polygon] & edge_ok
        e = prim.edges[sel]
        ep = prim.edge_polygon[sel]
        rows = e.reshape(-1)
        pol = np.repeat(ep, 2)
        var, clipc, eye = _gather(vout, rows, ~front[pol], poly_prov[pol] if flat else None)
        zoff = _polygon_depth_offsets(ctx, prim, win, en[C.GL_POLYGON_OFFSET_LINE])[pol]
        segs = np.arange(len(rows), dtype=np.int64).reshape(-1, 2)
        resets = np.ones(len(segs), bool)
        if len(ep):
            resets[1:] = ep[1:] != ep[:-1]          # the stipple runs around each polygon
        _draw_segments(ctx, vout, segs, segs[:, 1], resets, setup, var, clipc, eye,
                       flat=False, win_z_offset=zoff, prim_of=ep)
    if point_poly.any():
        sel = point_poly[prim.edge_polygon] & edge_ok
        rows = prim.corners[sel]
        pol = prim.edge_polygon[sel]
        var, clipc, eye = _gather(vout, rows, ~front[pol], poly_prov[pol] if flat else None)
        inside = CL.outcodes(clipc, eye, user_clip_planes(ctx)) == 0
        if not inside.any():
            return
        pwin = CL.window_coordinates(clipc, st.viewport, st.depth_range)
        pwin[:, 2] += _polygon_depth_offsets(ctx, prim, win, en[C.GL_POLYGON_OFFSET_POINT])[pol]
        pts = np.nonzero(inside)[0].astype(np.int64)
        _raster_points(ctx, pwin, var, pts, setup, pol[pts])
