"""Selection and feedback (§5.2, §5.3): glRenderMode GL_SELECT and GL_FEEDBACK.

Nothing is drawn in these modes.  In selection mode every primitive that survives clipping
(and culling) makes a hit for the current name stack, with the minimum and maximum window
depth of the clipped primitive; the hit record is written when the name stack changes or
the mode ends.  In feedback mode the clipped primitives are reported as tokens with their
window coordinates, colours and texture coordinates (GL_2D ... GL_4D_COLOR_TEXTURE).
"""
import numpy as np

from softgl.GL import constants as C
from softgl.engine import assembly
from softgl.engine import clip as CL
from softgl.engine import vertex

_NO_BACK = np.zeros((1, 4), np.float32)


class FeedbackVertex:
    """One vertex of a feedback record, as PyOpenGL's OpenGL.GL.feedback.Vertex."""

    def __init__(self, vertex, color=None, texture=None):
        self.vertex = vertex
        self.color = color
        self.texture = texture

    def __repr__(self):
        return "Vertex(%r, %r, %r)" % (self.vertex, self.color, self.texture)


def _window(ctx, clipc):
    st = ctx.state
    return CL.window_coordinates(clipc, st.viewport, st.depth_range)


def _facing(ctx, win, loops, starts):
    """(front, visible) per polygon: the sign of its window-space area, culling."""
    st = ctx.state
    P = len(starts) - 1
    front = np.ones(P, bool)
    visible = np.ones(P, bool)
    for p in range(P):
        idx = loops[starts[p]:starts[p + 1]]
        x, y = win[idx, 0], win[idx, 1]
        area = float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
        ccw = area > 0
        front[p] = ccw if st.front_face == C.GL_CCW else not ccw
    if st.enabled[C.GL_CULL_FACE]:
        if st.cull_face_mode == C.GL_FRONT:
            visible = ~front
        elif st.cull_face_mode == C.GL_BACK:
            visible = front.copy()
        else:
            visible[:] = False
    return front, visible


def _polygon_loops(prim):
    counts = np.bincount(prim.edge_polygon, minlength=prim.count)
    starts = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    return prim.corners.astype(np.int64), starts


def draw(ctx, mode, batch, indices=None):
    from softgl.engine.pipeline import user_clip_planes
    st = ctx.state
    vout = vertex.process(ctx, batch)
    n = batch.count if indices is None else len(indices)
    kind, prim = assembly.assemble(mode, n)
    idx = np.arange(batch.count) if indices is None else np.asarray(indices, np.int64)
    planes = user_clip_planes(ctx)
    codes = CL.outcodes(vout.clip, vout.eye, planes)
    feedback = st.render_mode == C.GL_FEEDBACK
    texcoords = None
    if feedback and ctx.feedback_type in (C.GL_3D_COLOR_TEXTURE, C.GL_4D_COLOR_TEXTURE):
        from softgl.engine import texgen
        lay = vout.layout.tex[0]
        texcoords = (vout.var[:, lay:lay + 4].astype(np.float64) if lay >= 0 else
                     texgen.texture_coordinates(ctx, 0, batch, vout.eye, ctx.modelview.top))
    var = vout.var
    if texcoords is not None:
        var = np.concatenate([var, texcoords.astype(np.float32)], axis=1)
    if kind == "points":
        p = idx[prim]
        p = p[codes[p] == 0]
        win = _window(ctx, vout.clip)
        if feedback:
            for v in p:
                _emit(ctx, C.GL_POINT_TOKEN, [_vertex(ctx, win, vout.clip, var, v)])
        elif p.size:
            _hit(ctx, win[p, 2])
        return
    if kind == "lines":
        segs, src, nclip, _, nvar, _ = CL.clip_segments(vout.clip, vout.eye, var, _NO_BACK,
                                                        False, idx[prim.segments], planes, codes)
        if segs.shape[0] == 0:
            return
        allc = np.concatenate([vout.clip, nclip])
        allv = np.concatenate([var, nvar])
        win = _window(ctx, allc)
        if not feedback:
            _hit(ctx, win[np.unique(segs), 2])
            return
        flat = st.shade_model == C.GL_FLAT
        prov = idx[prim.provoking][src]
        resets = prim.resets[src]
        for s in range(segs.shape[0]):
            token = (C.GL_LINE_RESET_TOKEN if resets[s] and st.enabled[C.GL_LINE_STIPPLE]
                     else C.GL_LINE_TOKEN)
            vs = [_vertex(ctx, win, allc, allv, v, prov[s] if flat else None, var)
                  for v in segs[s]]
            _emit(ctx, token, vs)
        return
    loops, starts = _polygon_loops(prim)
    loops = idx[loops]
    two = vout.two_sided
    out, ostarts, src, nclip, _, nvar, nback = CL.clip_loops(
        vout.clip, vout.eye, var, vout.back if two else _NO_BACK, two,
        loops, starts, planes, codes)
    if len(src) == 0:
        return
    allc = np.concatenate([vout.clip, nclip])
    allv = np.concatenate([var, nvar])
    if two:
        # back-facing polygons report their back colours (two-sided lighting)
        nb = vout.back.shape[1]
        var_back = var.copy()
        var_back[:, :nb] = vout.back
        allv_back = allv.copy()
        allv_back[:, :nb] = np.concatenate([vout.back, nback[:, :nb]])
    win = _window(ctx, allc)
    front, visible = _facing(ctx, win, out, ostarts)
    flat = st.shade_model == C.GL_FLAT
    prov = idx[prim.provoking][np.searchsorted(prim.polygon, src)] if len(prim.polygon) else src
    for q in range(len(src)):
        if not visible[q]:
            continue
        vs_idx = out[ostarts[q]:ostarts[q + 1]]
        if not feedback:
            _hit(ctx, win[vs_idx, 2])
            continue
        mode_q = st.polygon_mode[0 if front[q] else 1]
        pv = prov[q] if flat else None
        if two and not front[q]:
            vs = [_vertex(ctx, win, allc, allv_back, v, pv, var_back) for v in vs_idx]
        else:
            vs = [_vertex(ctx, win, allc, allv, v, pv, var) for v in vs_idx]
        if mode_q == C.GL_FILL:
            _emit(ctx, C.GL_POLYGON_TOKEN, vs, count=len(vs))
        elif mode_q == C.GL_LINE:
            for e in range(len(vs)):
                _emit(ctx, C.GL_LINE_TOKEN, [vs[e], vs[(e + 1) % len(vs)]])
        else:
            for v in vs:
                _emit(ctx, C.GL_POINT_TOKEN, [v])


def _vertex(ctx, win, clipc, var, v, provoking=None, orig_var=None):
    t = ctx.feedback_type
    if t == C.GL_2D:
        coords = [float(win[v, 0]), float(win[v, 1])]
    elif t == C.GL_4D_COLOR_TEXTURE:
        coords = [float(win[v, 0]), float(win[v, 1]), float(win[v, 2]), float(clipc[v, 3])]
    else:
        coords = [float(win[v, 0]), float(win[v, 1]), float(win[v, 2])]
    color = texture = None
    if t in (C.GL_3D_COLOR, C.GL_3D_COLOR_TEXTURE, C.GL_4D_COLOR_TEXTURE):
        src = orig_var[provoking] if provoking is not None else var[v]
        color = [float(c) for c in src[:4]]
    if t in (C.GL_3D_COLOR_TEXTURE, C.GL_4D_COLOR_TEXTURE):
        texture = [float(c) for c in var[v, -4:]]
    return FeedbackVertex(coords, color, texture)


def _emit(ctx, token, vertices, count=None):
    rec = [float(token)] + ([float(count)] if count is not None else [])
    record = [token]
    for v in vertices:
        rec += v.vertex + (v.color or []) + (v.texture or [])
        record.append(v)
    ctx.feedback_records.append(tuple(record))
    ctx.feedback_values.extend(rec)


def emit_pass_through(ctx, value):
    ctx.feedback_records.append((C.GL_PASS_THROUGH_TOKEN, float(value)))
    ctx.feedback_values.extend([float(C.GL_PASS_THROUGH_TOKEN), float(value)])


def emit_raster(ctx, token):
    """glBitmap / glDrawPixels / glCopyPixels in feedback mode: the raster position."""
    st = ctx.state
    if not st.raster_valid:
        return
    x, y, z, w = st.raster_pos
    t = ctx.feedback_type
    coords = [x, y] if t == C.GL_2D else ([x, y, z, w] if t == C.GL_4D_COLOR_TEXTURE else [x, y, z])
    color = list(st.raster_color) if t in (C.GL_3D_COLOR, C.GL_3D_COLOR_TEXTURE,
                                           C.GL_4D_COLOR_TEXTURE) else None
    texture = list(st.raster_texcoord[0]) if t in (C.GL_3D_COLOR_TEXTURE,
                                                   C.GL_4D_COLOR_TEXTURE) else None
    _emit(ctx, token, [FeedbackVertex(coords, color, texture)])


def raster_hit(ctx):
    """glBitmap / glDrawPixels / glCopyPixels in selection mode: a hit at the raster z."""
    if ctx.state.raster_valid:
        _hit(ctx, np.array([ctx.state.raster_pos[2]]))


def _hit(ctx, z):
    if z.size == 0:
        return
    ctx.select_hit_pending = True
    ctx.select_min_z = min(ctx.select_min_z, float(np.clip(z.min(), 0, 1)))
    ctx.select_max_z = max(ctx.select_max_z, float(np.clip(z.max(), 0, 1)))


def flush_hit(ctx):
    """Write the pending hit record (names, min z, max z) into the select buffer."""
    if not ctx.select_hit_pending:
        return
    scale = 0xFFFFFFFF
    rec = [len(ctx.name_stack), int(ctx.select_min_z * scale), int(ctx.select_max_z * scale)]
    rec += list(ctx.name_stack)
    ctx.select_hits.append(rec)
    ctx.select_hit_pending = False
    ctx.select_min_z, ctx.select_max_z = 1.0, 0.0
