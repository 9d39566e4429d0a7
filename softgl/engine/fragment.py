"""The fragment pipeline: one function that fixes the order of §3.8-§4.1 for a span.

    polygon stipple -> [bump mapping -> Phong shading] -> texturing -> colour sum -> fog -> coverage (AA)
    -> [scissor: the rasterizers clip spans to the scissor box]
    -> alpha test -> stencil test -> depth test -> blending | logic op -> dither
    -> colour mask -> write to every draw buffer

Every rasterizer (triangles, lines, points, pixel rectangles) hands its fragments to
`shade_span` a row-run at a time.  The stages live in their own modules: phong.py,
texture.py, fog.py, fragment_tests.py, blend.py.
"""
import numpy as np
from numba import njit

from softgl.engine import blend as B
from softgl.engine import bump as BUMP
from softgl.engine import fog as FOG
from softgl.engine import fragment_state as F
from softgl.engine import fragment_tests as T
from softgl.engine import inspector as INS
from softgl.engine import phong as PH
from softgl.engine import texture as TEX
from softgl.engine.framebuffer import DEPTH_MAX

_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(**_JIT)
def fill_constant_color(n, rgba, r, g, b, a):
    for i in range(n):
        rgba[0, i] = r
        rgba[1, i] = g
        rgba[2, i] = b
        rgba[3, i] = a


@njit(inline="always", **_JIT)
def count_samples(fsi, y, n, mask):
    """Occlusion queries: add the live fragments of a span to its row's counter."""
    c = 0
    for i in range(n):
        if mask[i] != 0:
            c += 1
    fsi[fsi[F.SAMPLE_COUNTER] + y] += c


@njit(inline="always", **_JIT)
def shade_span(y, x0, n, z, rgba, var, planes, mask, cov, use_cov, const_color, const_rgba,
               is_polygon, colors, colors32, depth, stencil, draw_bufs, fsi, fsf,
               stipple, tex_images, tex_desc, tex_params):
    """Run n fragments of row y, columns x0.., through the per-fragment stages.

    z: uint32 depths; rgba: float32 (4, n) colours (ignored when const_color, then
    const_rgba holds the colour); var: float32 (K, n) other varyings (texture coordinates,
    fog coordinate, secondary colour) at slots 4..K-1; planes: float64 (K + 1, 3), for
    each varying a the plane of a/w (value at the span's first pixel, d/dx, d/dy) and
    last the plane of 1/w, from which the texture stage derives its LOD; mask: uint8 live flags, updated in place;
    cov: float32 coverage, used when use_cov."""
    if n <= 0:
        return
    # the inspector's watched pixel (softgl.inspect): -1 unless this span holds it
    wi = INS.watched_index(fsi, y, x0, n, mask)
    wk = -1
    if wi >= 0:
        wk = INS.begin(fsi, fsf, wi, y, x0, z, colors, depth, stencil, draw_bufs, use_cov, cov)
    # polygon stipple (§3.5.2): a 32x32 pattern anchored at the window origin
    if is_polygon and fsi[F.POLYGON_STIPPLE]:
        srow = (y % 32) * 4
        for i in range(n):
            xs = (x0 + i) % 32
            if not (stipple[srow + (xs >> 3)] >> (7 - (xs & 7))) & 1:
                mask[i] = 0
        if wi >= 0:
            INS.note(fsi, wk, mask[wi] != 0, INS.STIPPLE)
    units = fsi[F.TEXTURE_UNITS_ON]
    shading_needed = (units != 0 or fsi[F.COLOR_SUM] != 0 or fsi[F.FOG] != 0 or use_cov
                      or fsi[F.PHONG_SLOT] != 0)
    if const_color and fsi[F.SIMPLE_WRITE] and not shading_needed and wi < 0:
        # fastest path: flat colour, no per-fragment colour work, plain tests
        if fsi[F.DEPTH_TEST]:
            T.depth_test(depth[y], x0, n, z, mask, fsi[F.DEPTH_FUNC], fsi[F.DEPTH_WRITE] != 0)
        if fsi[F.SAMPLE_COUNTER]:
            count_samples(fsi, y, n, mask)
        if fsi[F.ANY_COLOR_WRITE]:
            a = 255 if fsi[F.ALPHA_BITS] == 0 else B.to_unorm8(const_rgba[3])
            packed = B.pack_rgba8(B.to_unorm8(const_rgba[0]), B.to_unorm8(const_rgba[1]),
                                  B.to_unorm8(const_rgba[2]), a)
            for k in range(draw_bufs.shape[0]):
                B.write_constant(colors32[draw_bufs[k], y], x0, n, packed, mask)
        return
    if const_color:
        fill_constant_color(n, rgba, const_rgba[0], const_rgba[1], const_rgba[2], const_rgba[3])
    # per-fragment lighting (softgl's Phong shading): the colour from the lighting equation
    if fsi[F.PHONG_SLOT] != 0:
        if fsi[F.BUMP_MAP] != 0:          # bump mapping (softgl): perturbed normals first
            BUMP.perturb_normals(n, var, planes, mask, fsi, fsf)
        PH.shade_fragments(n, rgba, var, mask, fsi, fsf)
    # texturing (§3.8): each enabled unit combines its texel with the running colour
    if units != 0:
        TEX.apply_units(n, x0, y, rgba, var, planes, mask, fsi, fsf, tex_images, tex_desc,
                        tex_params)
    # colour sum (§3.9): primary + secondary
    if fsi[F.COLOR_SUM]:
        s = fsi[F.SECONDARY_SLOT]
        for c in range(3):
            for i in range(n):
                rgba[c, i] = min(1.0, rgba[c, i] + var[s + c, i])
    # fog (§3.10)
    if fsi[F.FOG]:
        FOG.apply_fog(n, rgba, var[fsi[F.FOG_SLOT]], fsi, fsf)
    # antialiasing coverage (§3.2): multiplies alpha
    if use_cov:
        for i in range(n):
            rgba[3, i] *= cov[i]
    if wi >= 0:
        INS.note_color(fsf, wk, rgba, wi)
    # alpha test (§4.1.4)
    if fsi[F.ALPHA_TEST]:
        T.alpha_test(n, rgba[3], mask, fsi[F.ALPHA_FUNC], fsf[F.ALPHA_REF])
        if wi >= 0:
            INS.note(fsi, wk, mask[wi] != 0, INS.ALPHA)
    # stencil and depth tests (§4.1.5, §4.1.6)
    if fsi[F.STENCIL_TEST]:
        T.stencil_depth_test(stencil[y], depth[y], x0, n, z, mask, fsi)
    elif fsi[F.DEPTH_TEST]:
        T.depth_test(depth[y], x0, n, z, mask, fsi[F.DEPTH_FUNC], fsi[F.DEPTH_WRITE] != 0)
    if wi >= 0:
        INS.note_stencil_depth(fsi, wk, mask[wi] != 0)
    if fsi[F.SAMPLE_COUNTER]:
        count_samples(fsi, y, n, mask)
    if not fsi[F.ANY_COLOR_WRITE]:
        if wi >= 0:
            INS.end(fsi, fsf, wk, y, x0 + wi, colors, depth, stencil, draw_bufs, False)
        return
    # blending or logic op, dithering (identity for RGBA8), colour mask, write (§4.1.7-§4.2.2)
    if fsi[F.SIMPLE_WRITE]:
        force_alpha = fsi[F.ALPHA_BITS] == 0
        for k in range(draw_bufs.shape[0]):
            B.write_simple(colors32[draw_bufs[k], y], x0, n, rgba, mask, force_alpha)
    else:
        for k in range(draw_bufs.shape[0]):
            B.blend_logic_write(colors[draw_bufs[k], y], colors32[draw_bufs[k], y], x0, n, rgba,
                                    mask, fsi, fsf)
    if wi >= 0:
        INS.end(fsi, fsf, wk, y, x0 + wi, colors, depth, stencil, draw_bufs, True)


@njit(inline="always", **_JIT)
def no_fragment_shading(fsi):
    """No stage between rasterization and the tests changes a fragment's colour (texturing,
    colour sum, fog, Phong shading), no occlusion query counts it and no pixel is watched
    (engine/inspector.py): the condition of the rasterizers' fused spans."""
    return fsi[F.FOG] == 0 and no_shading_but_fog(fsi)


@njit(inline="always", **_JIT)
def no_shading_but_fog(fsi):
    """no_fragment_shading, fog allowed."""
    return (fsi[F.TEXTURE_UNITS_ON] == 0 and fsi[F.COLOR_SUM] == 0
            and fsi[F.PHONG_SLOT] == 0 and fsi[F.SAMPLE_COUNTER] == 0
            and fsi.shape[0] <= F.FSI_SIZE)


@njit(inline="always", **_JIT)
def constant_path(fsi, is_polygon):
    """True when a flat-coloured primitive needs no per-fragment work but the depth test
    and the write (shade_constant_span then does the whole pipeline)."""
    return (fsi[F.SIMPLE_WRITE] != 0 and no_fragment_shading(fsi)
            and not (is_polygon and fsi[F.POLYGON_STIPPLE]))


@njit(inline="always", **_JIT)
def coverage_path(fsi, nbuf):
    """True when an antialiased (coverage-carrying) primitive needs no per-fragment work
    but the coverage, a GL_LESS depth test and the over-blend or a plain write into one
    buffer (the rasterizer's loop and fused_fragment then do the whole pipeline)."""
    return fsi[F.FOG] == 0 and fused_tests_and_write(fsi, nbuf)


@njit(inline="always", **_JIT)
def fog_blend_path(fsi, nbuf, is_polygon):
    """True when a primitive needs no per-fragment work but linear fog, a GL_LESS depth
    test and the over-blend or a plain write into one buffer (the rasterizer's fused loop
    over shaded_color and fused_fragment then does the whole pipeline; exponential fog
    calls exp(), which would keep that loop from vectorising)."""
    return (fused_tests_and_write(fsi, nbuf) and (fsi[F.FOG] == 0 or fsi[F.FOG_MODE] == 0)
            and not (is_polygon and fsi[F.POLYGON_STIPPLE]))


@njit(inline="always", **_JIT)
def fused_tests_and_write(fsi, nbuf):
    """The conditions the fused paths share: nothing but fog changes a fragment's colour,
    no alpha or stencil test, depth test off or GL_LESS, the over-blend or a plain write,
    one draw buffer."""
    return (nbuf == 1 and no_shading_but_fog(fsi)
            and fsi[F.ALPHA_TEST] == 0 and fsi[F.STENCIL_TEST] == 0
            and fsi[F.ANY_COLOR_WRITE] != 0
            and (fsi[F.SIMPLE_WRITE] != 0 or B.is_over_blend(fsi))
            and (fsi[F.DEPTH_TEST] == 0 or fsi[F.DEPTH_FUNC] == F.FUNC_LESS))


@njit(inline="always", **_JIT)
def fog_terms(fsi, fsf):
    """The linear fog shaded_color applies: (slope, bias, fog colour); with fog off a fog
    that leaves every colour as it is (f = 1)."""
    z = np.float32(0.0)
    if fsi[F.FOG] == 0:
        return z, np.float32(1.0), z, z, z
    slope, bias = FOG.linear_terms(fsf[F.FOG_START], fsf[F.FOG_END])
    return slope, bias, fsf[F.FOG_COLOR], fsf[F.FOG_COLOR + 1], fsf[F.FOG_COLOR + 2]


@njit(inline="always", **_JIT)
def shaded_color(const, cr, cg, cb, ca, pr, pg, pb, pa, pf, w, fog):
    """A fragment's float32 colour after fog under fog_blend_path: the flat colour cr.. if
    const, else the colour planes' a/w values pr.. times w; pf w is the fog coordinate;
    fog: fog_terms.  The same float32 values the general path computes, as a value
    function for the rasterizer's fused loop."""
    r = cr if const else np.float32(pr * w)
    g = cg if const else np.float32(pg * w)
    b = cb if const else np.float32(pb * w)
    a = ca if const else np.float32(pa * w)
    slope, bias, fr, fg, fb = fog
    z = np.float32(0.0)
    r, g, b = FOG.fogged(0, np.float32(pf * w), r, g, b, slope, bias, z, z, z, fr, fg, fb)
    return r, g, b, a


@njit(inline="always", **_JIT)
def fused_fragment(d, r, g, b, a, live, over, force_alpha):
    """shade_span's blend-or-write for one fragment under coverage_path or fog_blend_path:
    the packed pixel d and the fragment's float32 colour (alpha already times coverage)
    -> the new pixel (d itself unless live).  A value function without branches: the
    caller loads and stores in its own loop, which LLVM then vectorises (it does not
    through array accesses in inlined functions, nor with conditional stores)."""
    sa = B.to_unorm8(a)
    r8, g8, b8 = B.to_unorm8(r), B.to_unorm8(g), B.to_unorm8(b)
    blended = B.over_pixel(d, r8, g8, b8, sa, force_alpha)
    written = np.uint32(B.pack_rgba8(r8, g8, b8, B.I32(255) if force_alpha else sa))
    p = blended if over else written
    return p if live else d


@njit(inline="always", **_JIT)
def one_color_terms(r, g, b, a, fog_coord, w, fog, force_alpha):
    """A flat colour r.. fogged at one fog coordinate (shaded_color; w its 1/w's inverse)
    as the fused loops use it for a whole span: (the packed pixel a plain write stores,
    then B.over_constant_terms for the over-blend)."""
    ur, ug, ub, ua = shaded_color(True, r, g, b, a, 0.0, 0.0, 0.0, 0.0, fog_coord, w, fog)
    fd, k_rb, k_ga = B.over_constant_terms(B.to_unorm8(ur), B.to_unorm8(ug), B.to_unorm8(ub),
                                           B.to_unorm8(ua))
    return pack_constant(ur, ug, ub, ua, force_alpha), fd, k_rb, k_ga


@njit(inline="always", **_JIT)
def over_constant_fragment(d, z, zb, pass_all, keep, fd, k_rb, k_ga, alpha_ones):
    """fused_depth, then the over-blend of one colour (B.over_constant with the terms of
    one_color_terms; alpha_ones 0xFF000000 without alpha bits, else 0) for the pixel d:
    (the new pixel, the depth to store back).  A value function, as fused_fragment."""
    live, z_new = fused_depth(z, zb, pass_all, keep)
    p = np.uint32(B.over_constant(d, fd, k_rb, k_ga) | alpha_ones)
    return (p if live else d), z_new


@njit(inline="always", **_JIT)
def pack_constant(r, g, b, a, force_alpha):
    """A flat colour as the packed RGBA8 pixel shade_constant_span writes."""
    return B.pack_rgba8(B.to_unorm8(r), B.to_unorm8(g), B.to_unorm8(b),
                        255 if force_alpha else B.to_unorm8(a))


@njit(inline="always", **_JIT)
def shade_constant_span(y, x0, n, zs, zx, packed, colors32, depth, draw_bufs, fsi):
    """shade_span for a flat-coloured span with nothing but the depth test before the write
    (see constant_path): depth zs + zx i, one fused loop per buffer.
    (The buffers are indexed directly with unsigned columns, not through row views: a view
    costs a reference-count update, which a span of a pixel or two feels; and an unsigned
    index needs no wrap-around select, so the loops still vectorise.)"""
    write_color = fsi[F.ANY_COLOR_WRITE] != 0
    nbuf = draw_bufs.shape[0]
    o = np.uintp(x0)
    if fsi[F.DEPTH_TEST] == 0:
        if write_color:
            for k in range(nbuf):
                b = draw_bufs[k]
                for i in range(n):
                    colors32[b, y, o + np.uintp(i)] = packed
        return
    func = fsi[F.DEPTH_FUNC]
    dwrite = fsi[F.DEPTH_WRITE] != 0
    if func == F.FUNC_LESS and dwrite and write_color and nbuf == 1:
        # the common case as one loop that LLVM vectorises: the column index converted
        # from int32 (a packed conversion; int64 -> double is not), unconditional stores
        # (min() for the depth, a select for the colour: no masked stores)
        b = draw_bufs[0]
        if zx == 0.0:
            # a depth constant along the span (a face parallel to the screen): converted
            # once; the conversion per pixel costs more than the rest of the loop
            z = span_depth(zs, 0.0, 0.0)
            for i in range(n):
                j = o + np.uintp(i)
                zb = depth[y, j]
                c = colors32[b, y, j]
                depth[y, j] = min(z, zb)
                colors32[b, y, j] = packed if z < zb else c
            return
        for i in range(n):
            j = o + np.uintp(i)
            z = span_depth(zs, zx, np.float64(np.int32(i)))
            zb = depth[y, j]
            c = colors32[b, y, j]
            depth[y, j] = min(z, zb)
            colors32[b, y, j] = packed if z < zb else c
        return
    for i in range(n):
        j = o + np.uintp(i)
        z = span_depth(zs, zx, i)
        if T.compare(func, z, depth[y, j]):
            if dwrite:
                depth[y, j] = z
            if write_color:
                for k in range(nbuf):
                    colors32[draw_bufs[k], y, j] = packed


@njit(inline="always", **_JIT)
def stored_depth(z):
    """A window depth as the depth buffer stores it: clamped to [0, 1] (NaN to 0), to
    DEPTH_BITS bits, rounded."""
    zf = min(1.0, max(0.0, z))
    return np.uint32(np.int32(zf * DEPTH_MAX + 0.5))     # (through int32: it vectorises)


@njit(inline="always", **_JIT)
def span_depth(zs, zx, i):
    """The stored depth of pixel i of a span whose depth is zs + zx i."""
    return stored_depth(zs + zx * i)


@njit(inline="always", **_JIT)
def depth_masks(depth_test, depth_write):
    """fused_depth's form of the depth state, fixed for a draw: (pass_all, keep).  pass_all
    is 0x7FFFFFFF when the test is off (every fragment passes), keep all ones when nothing
    is stored (the buffer keeps its value); else 0."""
    return (np.uint32(0) if depth_test else np.uint32(0x7FFFFFFF),
            np.uint32(0) if (depth_test and depth_write) else np.uint32(0xFFFFFFFF))


@njit(inline="always", **_JIT)
def fused_depth(z, zb, pass_all, keep):
    """The GL_LESS depth test of the fused loops without branches: (whether the fragment
    passes, the depth to store back), the state as depth_masks gives it.  Depths have
    framebuffer.DEPTH_BITS = 24 bits, so z < (zb | 0x7FFFFFFF) always holds and
    min(z | all ones, zb) is zb; below 2^31 a signed comparison is the unsigned one, and
    AVX2 has it as one instruction (the unsigned one takes two).  Bit operations, because
    a select on a flag, even a loop-invariant one, kept LLVM from vectorising the loop as
    well (one draw: 132 -> 112 ms)."""
    return (np.int32(z) < np.int32(zb | pass_all)), min(np.uint32(z | keep), zb)


@njit(inline="always", **_JIT)
def smooth_pixel(c0, c1, c2, c3, w, force_alpha):
    """The packed RGBA8 pixel of a smooth-shaded fragment under constant_path: the colour
    planes' a/w values c0..c3 at the pixel times its w, rounded through float32 as the
    general path stores them (§3.5.1, eq. 3.9)."""
    r = B.to_unorm8(np.float32(c0 * w))
    g = B.to_unorm8(np.float32(c1 * w))
    b = B.to_unorm8(np.float32(c2 * w))
    a = 255 if force_alpha else B.to_unorm8(np.float32(c3 * w))
    return B.pack_rgba8(r, g, b, a)


def empty_texture_arguments():
    """Texture arguments for draws with texturing off (the kernels' types stay fixed)."""
    return (np.zeros(1, np.uint8), np.zeros((1, TEX.DESC_SIZE), np.int64),
            np.zeros((1, TEX.PARAM_SIZE), np.float32))
