"""Pixel operations (§3.6-§3.7, §4.3): glPixelStore, glPixelTransfer, glPixelZoom,
glPixelMap, glRasterPos, glWindowPos, glBitmap, glDrawPixels, glReadPixels, glCopyPixels.

glReadPixels returns what PyOpenGL returns: bytes for GL_UNSIGNED_BYTE and GL_BYTE,
otherwise a NumPy array of shape (width, height[, components]) holding the rows
bottom-up (PyOpenGL's own shape convention); like PyOpenGL it first resets the pack
modes to tight packing (alignment 1).
"""
import math

import numpy as np

from softgl.engine import clip as CL
from softgl.engine import context as _cx
from softgl.engine import framebuffer as FB
from softgl.engine import pipeline
from softgl.engine import pixels as PX
from softgl.engine import state as S
from softgl.engine import vertex
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                command, fail, touch, values)

__all__ = ["glPixelStoref", "glPixelStorei", "glPixelTransferf", "glPixelTransferi",
           "glPixelZoom", "glPixelMapfv", "glPixelMapuiv", "glPixelMapusv", "glGetPixelMapfv",
           "glGetPixelMapuiv", "glGetPixelMapusv", "glBitmap", "glDrawPixels", "glReadPixels",
           "glCopyPixels", "glReadPixelsub", "glReadPixelsf", "glReadPixelsb",
           "glReadPixelsus", "glReadPixelss", "glReadPixelsui", "glReadPixelsi",
           "glDrawPixelsub", "glDrawPixelsf", "glDrawPixelsb", "glDrawPixelsus",
           "glDrawPixelss", "glDrawPixelsui", "glDrawPixelsi", "glPixelStore"]

_STORE_FIELDS = {"SWAP_BYTES": "swap_bytes", "LSB_FIRST": "lsb_first",
                 "ROW_LENGTH": "row_length", "SKIP_ROWS": "skip_rows",
                 "SKIP_PIXELS": "skip_pixels", "ALIGNMENT": "alignment",
                 "IMAGE_HEIGHT": "image_height", "SKIP_IMAGES": "skip_images"}
_STORE = {}
for _side in ("PACK", "UNPACK"):
    for _k, _f in _STORE_FIELDS.items():
        _STORE[int(getattr(C, "GL_%s_%s" % (_side, _k)))] = (_side.lower(), _f)


# ------------------------------------------------------------------ pixel store / transfer
@command(compiled=False)
def glPixelStorei(pname, param):
    ctx = _cx.get()
    entry = _STORE.get(int(pname))
    if entry is None:
        fail(GL_INVALID_ENUM, glPixelStorei, (pname, param))
        return
    side, field = entry
    if field in ("swap_bytes", "lsb_first"):
        value = bool(param)
    else:
        value = int(param)
        if value < 0 or (field == "alignment" and value not in (1, 2, 4, 8)):
            fail(GL_INVALID_VALUE, glPixelStorei, (pname, param))
            return
    setattr(getattr(ctx.state, side), field, value)


def glPixelStoref(pname, param):
    glPixelStorei(pname, int(round(float(param))) if int(pname) not in (
        C.GL_PACK_SWAP_BYTES, C.GL_UNPACK_SWAP_BYTES, C.GL_PACK_LSB_FIRST,
        C.GL_UNPACK_LSB_FIRST) else bool(param))


glPixelStore = glPixelStorei


@command()
def glPixelTransferf(pname, param):
    ctx = _cx.get()
    pname = int(pname)
    pt = ctx.state.pixel_transfer
    if pname not in pt:
        fail(GL_INVALID_ENUM, glPixelTransferf, (pname, param))
        return
    if pname in (C.GL_MAP_COLOR, C.GL_MAP_STENCIL):
        pt[pname] = bool(param)
    elif pname in (C.GL_INDEX_SHIFT, C.GL_INDEX_OFFSET):
        pt[pname] = int(param)
    else:
        pt[pname] = float(param)


glPixelTransferi = glPixelTransferf


@command()
def glPixelZoom(xfactor, yfactor):
    _cx.get().state.pixel_zoom = [float(xfactor), float(yfactor)]


_INDEX_MAPS = (C.GL_PIXEL_MAP_I_TO_I, C.GL_PIXEL_MAP_S_TO_S, C.GL_PIXEL_MAP_I_TO_R,
               C.GL_PIXEL_MAP_I_TO_G, C.GL_PIXEL_MAP_I_TO_B, C.GL_PIXEL_MAP_I_TO_A)


def _pixel_map(op, map_, mapsize, vals, scale):
    ctx = _cx.get()
    map_ = int(map_)
    if map_ not in ctx.state.pixel_maps:
        fail(GL_INVALID_ENUM, op, (map_, mapsize))
        return
    if vals is None:
        vals, mapsize = mapsize, None
    v = values(vals)
    n = int(mapsize) if mapsize is not None else v.size
    if n < 1 or n > S.MAX_PIXEL_MAP_TABLE or (map_ in _INDEX_MAPS and n & (n - 1)):
        fail(GL_INVALID_VALUE, op, (map_, n))
        return
    table = v[:n].astype(np.float64)
    if scale and map_ not in (C.GL_PIXEL_MAP_I_TO_I, C.GL_PIXEL_MAP_S_TO_S):
        table = table / scale
    ctx.state.pixel_maps[map_] = table


@command()
def glPixelMapfv(map, mapsize, values=None):
    _pixel_map(glPixelMapfv, map, mapsize, values, None)


@command()
def glPixelMapuiv(map, mapsize, values=None):
    _pixel_map(glPixelMapuiv, map, mapsize, values, 4294967295.0)


@command()
def glPixelMapusv(map, mapsize, values=None):
    _pixel_map(glPixelMapusv, map, mapsize, values, 65535.0)


def _get_pixel_map(op, map_, dtype, scale):
    ctx = _cx.get()
    table = ctx.state.pixel_maps.get(int(map_))
    if table is None:
        fail(GL_INVALID_ENUM, op, (map_,))
        return None
    if scale and int(map_) not in (C.GL_PIXEL_MAP_I_TO_I, C.GL_PIXEL_MAP_S_TO_S):
        return np.floor(np.clip(table, 0, 1) * scale + 0.5).astype(dtype)
    return table.astype(dtype)


@command(compiled=False)
def glGetPixelMapfv(map):
    return _get_pixel_map(glGetPixelMapfv, map, np.float32, None)


@command(compiled=False)
def glGetPixelMapuiv(map):
    return _get_pixel_map(glGetPixelMapuiv, map, np.uint32, 4294967295.0)


@command(compiled=False)
def glGetPixelMapusv(map):
    return _get_pixel_map(glGetPixelMapusv, map, np.uint16, 65535.0)


# ------------------------------------------------------------------ raster position
def set_raster_pos(ctx, x, y, z, w):
    """glRasterPos (§2.13): the point goes through the vertex stage like a vertex."""
    st = ctx.state
    batch = vertex.VertexBatch(
        np.array([[x, y, z, w]], np.float64),
        np.asarray(st.current_color, np.float32).reshape(1, 4),
        np.asarray(st.current_normal, np.float32).reshape(1, 3),
        [np.asarray(tc, np.float32).reshape(1, 4) for tc in st.current_texcoord],
        np.asarray(st.current_secondary_color, np.float32).reshape(1, 4), None, None)
    out = vertex.process(ctx, batch)
    codes = CL.outcodes(out.clip, out.eye, pipeline.user_clip_planes(ctx))
    if codes[0] != 0:
        st.raster_valid = False
        return
    win = CL.window_coordinates(out.clip, st.viewport, st.depth_range)[0]
    st.raster_valid = True
    st.raster_pos = [float(win[0]), float(win[1]), float(win[2]), float(out.clip[0, 3])]
    st.raster_distance = (float(st.current_fog_coord) if st.fog_coord_src == C.GL_FOG_COORD
                          else float(np.linalg.norm(out.eye[0, :3])))
    st.raster_color = [float(c) for c in out.var[0, :4]]
    lay = out.layout
    if lay.secondary >= 0:
        st.raster_secondary_color = [float(c) for c in out.var[0, lay.secondary:lay.secondary + 4]]
    for u in range(len(st.raster_texcoord)):
        if lay.tex[u] >= 0:
            st.raster_texcoord[u] = [float(c) for c in out.var[0, lay.tex[u]:lay.tex[u] + 4]]
        else:
            st.raster_texcoord[u] = list(st.current_texcoord[u])


def set_window_pos(ctx, x, y, z):
    """glWindowPos (GL 1.4): window coordinates directly; colour not lit."""
    st = ctx.state
    n, f = st.depth_range
    z = min(1.0, max(0.0, float(z)))
    st.raster_pos = [float(x), float(y), n + z * (f - n), 1.0]
    st.raster_valid = True
    st.raster_distance = 0.0
    st.raster_color = [min(1.0, max(0.0, c)) for c in st.current_color]
    st.raster_secondary_color = list(st.current_secondary_color)
    st.raster_texcoord = [list(t) for t in st.current_texcoord]


def _export_raster_variants():
    names = []

    @command()
    def raster4(x, y, z=0.0, w=1.0):
        set_raster_pos(_cx.get(), float(x), float(y), float(z), float(w))

    @command()
    def window3(x, y, z=0.0):
        set_window_pos(_cx.get(), float(x), float(y), float(z))

    for n in (2, 3, 4):
        for t in ("s", "i", "f", "d"):
            name = "glRasterPos%d%s" % (n, t)
            globals()[name] = (lambda n: lambda *a: raster4(*a[:n]))(n)
            globals()[name + "v"] = (lambda n: lambda v: raster4(*[float(c) for c in v[:n]]))(n)
            names += [name, name + "v"]
            if n < 4:
                wname = "glWindowPos%d%s" % (n, t)
                globals()[wname] = (lambda n: lambda *a: window3(*a[:n]))(n)
                globals()[wname + "v"] = (lambda n: lambda v: window3(*[float(c) for c in v[:n]]))(n)
                globals()[wname + "ARB"] = globals()[wname]
                globals()[wname + "vARB"] = globals()[wname + "v"]
                names += [wname, wname + "v", wname + "ARB", wname + "vARB"]
    globals()["glRasterPos"] = lambda *a: raster4(*(a[0] if len(a) == 1 else a))
    globals()["glWindowPos"] = lambda *a: window3(*(a[0] if len(a) == 1 else a))
    return names + ["glRasterPos", "glWindowPos"]


__all__ += _export_raster_variants()


def _raster_varyings(ctx):
    """The raster position's varyings for pixel rectangles (colour in slots 0..3)."""
    st = ctx.state
    layout = vertex.VaryingLayout(False, vertex.enabled_texture_units(ctx), st.enabled[C.GL_FOG],
                                  len(st.texture_units))
    var = np.zeros(layout.size, np.float32)
    var[:4] = st.raster_color
    for u, s in enumerate(layout.tex):
        if s >= 0:
            var[s:s + 4] = st.raster_texcoord[u]
    if layout.fog >= 0:
        # Mesa's pixel rectangles carry fog coordinate 0 (not the raster distance): with
        # glFog their fragments get the fog factor f(0) (checked on llvmpipe)
        var[layout.fog] = 0.0
    return layout, var


_NO_ZIMAGE = np.zeros((1, 1), np.uint32)


def _draw_fragments(ctx, rows, src_rows, cols, src_cols, image, const_rgba, z, zimage=None,
                    op="glDrawPixels"):
    """Fragments of a pixel rectangle through the fragment pipeline (see PX.draw_rect)."""
    layout, var = _raster_varyings(ctx)
    setup = pipeline.RasterSetup(ctx, layout)
    setup.raster_call("pixel")
    z24 = np.uint32(min(1.0, max(0.0, z)) * FB.DEPTH_MAX + 0.5)
    const = const_rgba is not None
    crgba = np.asarray(const_rgba if const else var[:4], np.float32)
    PX.draw_rect(rows.astype(np.int64), cols.astype(np.int64), src_rows.astype(np.int64),
                 src_cols.astype(np.int64), image, z24,
                 _NO_ZIMAGE if zimage is None else zimage, zimage is not None, var, const,
                 crgba, *setup.target, setup.fsi, setup.fsf, setup.stipple, *setup.tex_args)
    setup.inspect(ctx, op)


def _non_render_pixels(ctx, token):
    """Pixel rectangles in selection (a hit) and feedback (a token) mode draw nothing."""
    from softgl.engine import selection
    if ctx.state.render_mode == C.GL_FEEDBACK:
        selection.emit_raster(ctx, token)
    else:
        selection.raster_hit(ctx)


# ------------------------------------------------------------------ glBitmap
@command()
def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    ctx = _cx.get()
    st = ctx.state
    width, height = int(width), int(height)
    if width < 0 or height < 0:
        fail(GL_INVALID_VALUE, glBitmap, (width, height))
        return
    if not st.raster_valid:
        return
    if st.render_mode != C.GL_RENDER:
        _non_render_pixels(ctx, C.GL_BITMAP_TOKEN)
    elif width > 0 and height > 0 and bitmap is not None:
        bits = PX.unpack_bitmap(st.unpack, width, height, bitmap)
        fb = ctx.framebuffer
        # a small epsilon before truncating, as Mesa (and SGI's GL) do, so that a raster
        # position a rounding error below an integer does not drop a whole pixel
        x0 = math.floor(st.raster_pos[0] + 1e-4 - float(xorig))
        y0 = math.floor(st.raster_pos[1] + 1e-4 - float(yorig))
        sx0, sy0, sx1, sy1 = pipeline.scissor_rect(ctx)
        cols = np.arange(x0, x0 + width)
        rows = np.arange(y0, y0 + height)
        ck = (cols >= sx0) & (cols < sx1)
        rk = (rows >= sy0) & (rows < sy1)
        if ck.any() and rk.any():
            image = bits.astype(np.float32)[:, :, None]
            _draw_fragments(ctx, rows[rk], np.nonzero(rk)[0], cols[ck], np.nonzero(ck)[0],
                            np.ascontiguousarray(image), st.raster_color, st.raster_pos[2],
                            op="glBitmap")
    st.raster_pos = [st.raster_pos[0] + float(xmove), st.raster_pos[1] + float(ymove),
                     st.raster_pos[2], st.raster_pos[3]]


# ------------------------------------------------------------------ glDrawPixels
@command()
def glDrawPixels(width, height, format, type, pixels):
    ctx = _cx.get()
    st = ctx.state
    width, height, fmt, typ = int(width), int(height), int(format), int(type)
    if width < 0 or height < 0:
        fail(GL_INVALID_VALUE, glDrawPixels, (width, height, format, type))
        return
    err = PX.check_format_type(fmt, typ)
    if err:
        fail(err, glDrawPixels, (width, height, format, type))
        return
    fb = ctx.framebuffer
    if (fmt == C.GL_DEPTH_COMPONENT and not fb.has_depth) or (
            fmt == C.GL_STENCIL_INDEX and not fb.has_stencil) or fmt == C.GL_COLOR_INDEX:
        fail(GL_INVALID_OPERATION, glDrawPixels, (width, height, format, type))
        return
    if not st.raster_valid or width == 0 or height == 0:
        return
    if st.render_mode != C.GL_RENDER:
        _non_render_pixels(ctx, C.GL_DRAW_PIXEL_TOKEN)
        return
    zx, zy = st.pixel_zoom
    sx0, sy0, sx1, sy1 = pipeline.scissor_rect(ctx)
    xr, yr = st.raster_pos[0], st.raster_pos[1]
    cols, src_cols = PX.zoomed_indices(xr, width, zx, sx0, sx1)
    rows, src_rows = PX.zoomed_indices(yr, height, zy, sy0, sy1)
    if fmt == C.GL_STENCIL_INDEX:
        elems = PX.unpack_elements(st.unpack, width, height, 1, fmt, typ, pixels)[0, :, :, 0]
        if cols.size and rows.size:
            vals = elems.astype(np.int64)[np.ix_(src_rows, src_cols)] & 0xFF
            wm = st.stencil_writemask & 0xFF
            region = fb.stencil[np.ix_(rows, cols)]
            fb.stencil[np.ix_(rows, cols)] = (region & (~wm & 0xFF)) | (vals & wm)
        return
    if fmt == C.GL_DEPTH_COMPONENT:
        elems = PX.unpack_elements(st.unpack, width, height, 1, fmt, typ, pixels)[0]
        depth = PX.normalize(elems, typ)[:, :, 0]
        pt = st.pixel_transfer
        depth = np.clip(depth * pt[C.GL_DEPTH_SCALE] + pt[C.GL_DEPTH_BIAS], 0, 1)
        if cols.size and rows.size:
            # depth pixels make fragments of the raster colour with their own depth (§3.6.5)
            z24 = np.floor(depth * FB.DEPTH_MAX + 0.5).astype(np.uint32)
            _draw_fragments(ctx, rows, src_rows, cols, src_cols, np.zeros((1, 1, 4), np.float32),
                            st.raster_color, st.raster_pos[2], zimage=z24)
        return
    rgba = PX.unpack_color(st.unpack, width, height, 1, fmt, typ, pixels)[0]
    if not PX.transfer_is_identity(st):
        PX.apply_transfer(rgba, st)
    rgba = np.clip(rgba, 0.0, 1.0).astype(np.float32)
    if cols.size and rows.size:
        _draw_fragments(ctx, rows, src_rows, cols, src_cols, np.ascontiguousarray(rgba), None,
                        st.raster_pos[2])


def _typed_draw(t):
    def draw(width, height, format, pixels):
        glDrawPixels(width, height, format, t, pixels)
    return draw


glDrawPixelsub = _typed_draw(C.GL_UNSIGNED_BYTE)
glDrawPixelsb = _typed_draw(C.GL_BYTE)
glDrawPixelsus = _typed_draw(C.GL_UNSIGNED_SHORT)
glDrawPixelss = _typed_draw(C.GL_SHORT)
glDrawPixelsui = _typed_draw(C.GL_UNSIGNED_INT)
glDrawPixelsi = _typed_draw(C.GL_INT)
glDrawPixelsf = _typed_draw(C.GL_FLOAT)


# ------------------------------------------------------------------ glReadPixels
def read_region(ctx, x, y, width, height, fmt):
    """Framebuffer values of a rectangle as float components (height, width, n) for
    colour formats, float depth or integer stencil (height, width, 1); outside: 0."""
    fb = ctx.framebuffer
    st = ctx.state
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, fb.width), min(y + height, fb.height)
    if fmt == C.GL_DEPTH_COMPONENT:
        out = np.zeros((height, width, 1), np.float64)
        if x1 > x0 and y1 > y0:
            d = fb.depth[y0:y1, x0:x1] / float(FB.DEPTH_MAX)
            pt = st.pixel_transfer
            out[y0 - y:y1 - y, x0 - x:x1 - x, 0] = np.clip(
                d * pt[C.GL_DEPTH_SCALE] + pt[C.GL_DEPTH_BIAS], 0, 1)
        return out
    if fmt == C.GL_STENCIL_INDEX:
        out = np.zeros((height, width, 1), np.int64)
        if x1 > x0 and y1 > y0:
            out[y0 - y:y1 - y, x0 - x:x1 - x, 0] = fb.stencil[y0:y1, x0:x1]
        return out
    bufs = fb.buffers_of(st.read_buffer) or [0]
    rgba = np.zeros((height, width, 4), np.float64)
    if x1 > x0 and y1 > y0:
        rgba[y0 - y:y1 - y, x0 - x:x1 - x] = fb.colors[bufs[0], y0:y1, x0:x1] / 255.0
    if not fb.has_alpha:
        rgba[..., 3] = 1.0
    if not PX.transfer_is_identity(st):
        PX.apply_transfer(rgba, st)
    return PX.rgba_to_components(rgba, fmt)


@command(compiled=False)
def glReadPixels(x, y, width, height, format, type, array=None, outputType=bytes):
    ctx = _cx.get()
    st = ctx.state
    x, y, width, height, fmt, typ = int(x), int(y), int(width), int(height), int(format), int(type)
    if width < 0 or height < 0:
        fail(GL_INVALID_VALUE, glReadPixels, (x, y, width, height, format, type))
        return None
    err = PX.check_format_type(fmt, typ)
    if err:
        fail(err, glReadPixels, (x, y, width, height, format, type))
        return None
    fb = ctx.framebuffer
    if (fmt == C.GL_DEPTH_COMPONENT and not fb.has_depth) or (
            fmt == C.GL_STENCIL_INDEX and not fb.has_stencil) or fmt == C.GL_COLOR_INDEX or (
            fmt in PX.COLOR_FORMATS and not fb.buffers_of(st.read_buffer)):
        fail(GL_INVALID_OPERATION, glReadPixels, (x, y, width, height, format, type))
        return None
    # PyOpenGL resets the pack modes to tight packing before reading
    st.pack = S.PixelStore()
    st.pack.alignment = 1
    ncomp = len(PX.FORMAT_COMPONENTS[fmt])
    # fast path: the usual RGBA/RGB unsigned bytes straight from the buffer
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, fb.width), min(y + height, fb.height)
    if (typ == C.GL_UNSIGNED_BYTE and fmt in (C.GL_RGBA, C.GL_RGB) and PX.transfer_is_identity(st)
            and fb.has_alpha and (x0, y0, x1, y1) == (x, y, x + width, y + height)):
        bufs = fb.buffers_of(st.read_buffer)
        elems = fb.colors[bufs[0], y:y + height, x:x + width, :ncomp]
    else:
        data = read_region(ctx, x, y, width, height, fmt)
        if fmt == C.GL_STENCIL_INDEX:
            elems = data.astype(PX.SCALAR_TYPES.get(typ, (np.uint8,))[0])
        elif typ in PX.PACKED_TYPES:
            elems = PX.float_to_packed(data, typ)[..., None]
        else:
            elems = PX.float_to_type(data, typ)
    if array is not None:
        out = np.asarray(array)
        flat = np.ascontiguousarray(elems).reshape(-1)
        out.reshape(-1)[:flat.size] = flat.view(out.dtype) if out.dtype.itemsize == flat.dtype.itemsize and out.dtype != flat.dtype else flat
        return array
    if typ in (C.GL_UNSIGNED_BYTE, C.GL_BYTE):
        return np.ascontiguousarray(elems).tobytes()
    g = elems.shape[-1]
    shape = (width, height) if g == 1 else (width, height, g)
    return np.ascontiguousarray(elems).reshape(shape)


def _typed_read(t, as_array):
    def read(x, y, width, height, format, array=None):
        r = glReadPixels(x, y, width, height, format, t, array)
        if as_array and isinstance(r, bytes):
            n = len(PX.FORMAT_COMPONENTS[int(format)])
            a = np.frombuffer(r, np.uint8 if t == C.GL_UNSIGNED_BYTE else np.int8)
            return a.reshape((int(width), int(height)) + ((n,) if n > 1 else ()))
        return r
    return read


glReadPixelsub = _typed_read(C.GL_UNSIGNED_BYTE, False)
glReadPixelsb = _typed_read(C.GL_BYTE, False)
glReadPixelsus = _typed_read(C.GL_UNSIGNED_SHORT, True)
glReadPixelss = _typed_read(C.GL_SHORT, True)
glReadPixelsui = _typed_read(C.GL_UNSIGNED_INT, True)
glReadPixelsi = _typed_read(C.GL_INT, True)
glReadPixelsf = _typed_read(C.GL_FLOAT, True)


# ------------------------------------------------------------------ glCopyPixels
@command()
def glCopyPixels(x, y, width, height, type):
    ctx = _cx.get()
    st = ctx.state
    typ = int(type)
    if int(width) < 0 or int(height) < 0:
        fail(GL_INVALID_VALUE, glCopyPixels, (x, y, width, height, type))
        return
    fmt = {C.GL_COLOR: C.GL_RGBA, C.GL_DEPTH: C.GL_DEPTH_COMPONENT,
           C.GL_STENCIL: C.GL_STENCIL_INDEX}.get(typ)
    if fmt is None:
        fail(GL_INVALID_ENUM, glCopyPixels, (x, y, width, height, type))
        return
    fb = ctx.framebuffer
    if (fmt == C.GL_DEPTH_COMPONENT and not fb.has_depth) or (
            fmt == C.GL_STENCIL_INDEX and not fb.has_stencil):
        fail(GL_INVALID_OPERATION, glCopyPixels, (x, y, width, height, type))
        return
    if not st.raster_valid:
        return
    if st.render_mode != C.GL_RENDER:
        _non_render_pixels(ctx, C.GL_COPY_PIXEL_TOKEN)
        return
    saved_transfer = dict(st.pixel_transfer)
    # the transfer operations apply once (§4.3.3): on reading; drawing sees them off
    data = read_region(ctx, int(x), int(y), int(width), int(height), fmt)
    saved_unpack = st.unpack
    st.unpack = S.PixelStore()
    st.unpack.alignment = 1
    try:
        if fmt == C.GL_RGBA:
            for k in (C.GL_RED_SCALE, C.GL_GREEN_SCALE, C.GL_BLUE_SCALE, C.GL_ALPHA_SCALE):
                st.pixel_transfer[k] = 1.0
            for k in (C.GL_RED_BIAS, C.GL_GREEN_BIAS, C.GL_BLUE_BIAS, C.GL_ALPHA_BIAS):
                st.pixel_transfer[k] = 0.0
            st.pixel_transfer[C.GL_MAP_COLOR] = False
            glDrawPixels.__wrapped__(int(width), int(height), C.GL_RGBA, C.GL_FLOAT,
                                     np.ascontiguousarray(data, np.float32))
        elif fmt == C.GL_DEPTH_COMPONENT:
            st.pixel_transfer[C.GL_DEPTH_SCALE] = 1.0
            st.pixel_transfer[C.GL_DEPTH_BIAS] = 0.0
            glDrawPixels.__wrapped__(int(width), int(height), fmt, C.GL_FLOAT,
                                     np.ascontiguousarray(data, np.float32))
        else:
            glDrawPixels.__wrapped__(int(width), int(height), fmt, C.GL_UNSIGNED_INT,
                                     np.ascontiguousarray(data, np.uint32))
    finally:
        st.unpack = saved_unpack
        st.pixel_transfer.clear()
        st.pixel_transfer.update(saved_transfer)
