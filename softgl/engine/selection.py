"""Selection and feedback (§5.2, §5.3): glRenderMode GL_SELECT and GL_FEEDBACK.

In selection mode nothing is drawn: every primitive that survives clipping makes a hit
for the current name stack, with the minimum and maximum window depth of the clipped
primitive; a hit record is written when the name stack changes or the mode ends.
"""
import numpy as np

from softgl.GL import constants as C
from softgl.engine import assembly
from softgl.engine import clip as CL
from softgl.engine import vertex


def draw(ctx, mode, batch, indices=None):
    if ctx.state.render_mode != C.GL_SELECT:
        return          # feedback mode: not implemented yet, nothing is drawn
    from softgl.engine.pipeline import user_clip_planes
    vout = vertex.process(ctx, batch)
    n = batch.count if indices is None else len(indices)
    kind, prim = assembly.assemble(mode, n)
    idx = np.arange(batch.count) if indices is None else np.asarray(indices, np.int64)
    d = CL.plane_distances(vout.clip, vout.eye, user_clip_planes(ctx))
    codes = CL.outcodes(d)
    zs = []
    st = ctx.state
    back = np.zeros((1, 4), np.float32)
    if kind == "points":
        p = idx[prim]
        p = p[codes[p] == 0]
        if p.size:
            zs.append(CL.window_coordinates(vout.clip[p], st.viewport, st.depth_range)[:, 2])
    elif kind == "lines":
        segs, _, nclip, _, _, _ = CL.clip_segments(vout.clip, vout.eye, vout.var, back, False,
                                                   idx[prim.segments], d, codes)
        if segs.shape[0]:
            allc = np.concatenate([vout.clip, nclip])
            zs.append(CL.window_coordinates(allc[np.unique(segs)], st.viewport, st.depth_range)[:, 2])
    else:
        tris, _, nclip, _, _, _ = CL.clip_polygons(vout.clip, vout.eye, vout.var, back, False,
                                                   idx[prim.triangles], d, codes)
        if tris.shape[0]:
            allc = np.concatenate([vout.clip, nclip])
            zs.append(CL.window_coordinates(allc[np.unique(tris)], st.viewport, st.depth_range)[:, 2])
    if zs:
        z = np.concatenate(zs)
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
