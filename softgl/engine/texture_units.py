"""The texture images and parameters of the enabled units, packed for the kernels.

For every draw `kernel_arguments` finds, per enabled texture unit, the texture object of
the highest-priority enabled target (cube map > 3D > 2D > 1D, §3.8.15), checks that it is
complete (§3.8.10; an incomplete texture disables its unit, as in GL 1.x), and builds

  tex_images  uint8 memory holding uint32 RGBA8 texels (float32 bits for depth textures)
              of all levels and faces, each padded with the ring that its wrap modes imply
              (see engine/texture.py);
  tex_desc    int64 (units, DESC_SIZE): target, formats, filters, wrap modes, levels, the
              texture environment as GL_COMBINE operations, and the level table;
  tex_params  float32 (units, PARAM_SIZE): LOD bias and clamps, switch-over point,
              environment colour and scales, maximum anisotropy.

The padded texels of a texture object are cached on the object and rebuilt only when its
images, wrap modes or border colour change, so static textures are packed once; the
complete argument tuple is cached while neither the objects nor the units' state change.
"""
import numpy as np

from softgl.GL import constants as C
from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F
from softgl.engine import state as S
from softgl.engine import teximage as TI
from softgl.engine import texture as TX

WRAP_CODES = {C.GL_REPEAT: TX.WRAP_REPEAT, C.GL_CLAMP: TX.WRAP_CLAMP,
              C.GL_CLAMP_TO_EDGE: TX.WRAP_CLAMP_TO_EDGE,
              C.GL_CLAMP_TO_BORDER: TX.WRAP_CLAMP_TO_BORDER,
              C.GL_MIRRORED_REPEAT: TX.WRAP_MIRRORED_REPEAT}
FILTER_CODES = {C.GL_NEAREST: TX.FILTER_NEAREST, C.GL_LINEAR: TX.FILTER_LINEAR,
                C.GL_NEAREST_MIPMAP_NEAREST: TX.FILTER_NEAREST_MIPMAP_NEAREST,
                C.GL_LINEAR_MIPMAP_NEAREST: TX.FILTER_LINEAR_MIPMAP_NEAREST,
                C.GL_NEAREST_MIPMAP_LINEAR: TX.FILTER_NEAREST_MIPMAP_LINEAR,
                C.GL_LINEAR_MIPMAP_LINEAR: TX.FILTER_LINEAR_MIPMAP_LINEAR}
TARGET_CODES = {C.GL_TEXTURE_1D: TX.T_1D, C.GL_TEXTURE_2D: TX.T_2D, C.GL_TEXTURE_3D: TX.T_3D,
                C.GL_TEXTURE_CUBE_MAP: TX.T_CUBE}
TARGET_PRIORITY = (C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D, C.GL_TEXTURE_2D, C.GL_TEXTURE_1D)
COMBINE_CODES = {C.GL_REPLACE: TX.COMB_REPLACE, C.GL_MODULATE: TX.COMB_MODULATE,
                 C.GL_ADD: TX.COMB_ADD, C.GL_ADD_SIGNED: TX.COMB_ADD_SIGNED,
                 C.GL_INTERPOLATE: TX.COMB_INTERPOLATE, C.GL_SUBTRACT: TX.COMB_SUBTRACT,
                 C.GL_DOT3_RGB: TX.COMB_DOT3_RGB, C.GL_DOT3_RGBA: TX.COMB_DOT3_RGBA}
OPERAND_CODES = {C.GL_SRC_COLOR: TX.OP_COLOR, C.GL_ONE_MINUS_SRC_COLOR: TX.OP_ONE_MINUS_COLOR,
                 C.GL_SRC_ALPHA: TX.OP_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA: TX.OP_ONE_MINUS_ALPHA}
DEPTH_MODES = {C.GL_LUMINANCE: (0, TI.BASE_LUMINANCE), C.GL_INTENSITY: (1, TI.BASE_INTENSITY),
               C.GL_ALPHA: (2, TI.BASE_ALPHA)}

_EMPTY = None
_ARGS_CACHE = {}            # key -> (args, units mask); a few entries
_MULTI_CACHE = {}           # tuple of (id, pack key) -> (texels, starts)


def enabled_target(ctx, unit):
    """The target whose texture unit `unit` samples, or None when texturing is off there."""
    en = ctx.state.enabled
    for t in TARGET_PRIORITY:
        if en[(t, unit)]:
            return t
    return None


def completeness(obj):
    """TI.completeness, cached per object version."""
    cached = getattr(obj, "_complete_cache", None)
    if cached is not None and cached[0] == obj.version:
        return cached[1]
    res = TI.completeness(obj)
    obj._complete_cache = (obj.version, res)
    return res


# ----------------------------------------------------------------------------- packing
def _axis_map(n, border, wrap, pad):
    """For padded indices -1 .. n+1 (pad=True) the index into the bordered image, and a
    mask of the indices that show the border colour (CLAMP/CLAMP_TO_BORDER without a
    border).  pad=False: the axis has no pads (a 1D texture's t, a 2D texture's r)."""
    if not pad:
        return np.zeros(1, np.int64), np.zeros(1, bool)
    idx = np.arange(-1, n + 2)
    colour = np.zeros(idx.shape, bool)
    if wrap == C.GL_REPEAT:
        src = idx % n + border
    elif wrap in (C.GL_CLAMP_TO_EDGE, C.GL_MIRRORED_REPEAT):
        src = np.clip(idx, 0, n - 1) + border
    elif border:
        src = np.clip(idx, -1, n) + border
    else:
        colour = (idx < 0) | (idx >= n)
        src = np.clip(idx, 0, n - 1)
    return src, colour


def _border_texel(obj, img):
    rgba = np.clip(np.asarray(obj.border_color, np.float64), 0.0, 1.0)
    if img.base == TI.BASE_DEPTH:
        return np.float32(rgba[0])
    return TI.to_unorm8(TI.base_components(rgba[None, :], img.base))[0]


def pad_image(obj, img):
    """The image with its wrap-mode pads: (d', h', w'[, 4]) array, and the flat offset of
    texel (0, 0, 0) in it."""
    target = obj.target
    dims = TI.dims_of_target(target)
    w, h, d = TI.image_interior(img, target)
    b = img.border
    cs, cm = _axis_map(w, b, obj.wrap_s, True)
    rs, rm = _axis_map(h, b if dims >= 2 else 0, obj.wrap_t, dims >= 2)
    ss, sm = _axis_map(d, b if dims == 3 else 0, obj.wrap_r, dims == 3)
    t = img.texels
    if dims == 1:
        t = t[0:1, 0:1]
    elif dims == 2:
        t = t[0:1]
    padded = t[ss][:, rs][:, :, cs]
    colour = sm[:, None, None] | rm[None, :, None] | cm[None, None, :]
    if colour.any():
        padded = padded.copy()
        padded[colour] = _border_texel(obj, img)
    wp, hp = len(cs), len(rs)
    origin = 1 + (wp if dims >= 2 else 0) + (wp * hp if dims == 3 else 0)
    return np.ascontiguousarray(padded), origin, (w, h, d)


def packed_texels(obj):
    """(uint32 texels, {(face, level): (origin, w, h, d)}) of an object, cached."""
    key = (obj.image_version, obj.wrap_s, obj.wrap_t, obj.wrap_r, tuple(obj.border_color))
    cached = getattr(obj, "_packed_cache", None)
    if cached is not None and cached[0] == key:
        return cached[1], cached[2], key
    parts = []
    table = {}
    offset = 0
    for face, levels in enumerate(obj.images):
        for lv, img in sorted(levels.items()):
            if img is None or lv >= TX.MAX_LEVELS:
                continue
            w, h, d = TI.image_interior(img, obj.target)
            if w <= 0 or h <= 0 or d <= 0:
                continue
            padded, origin, size = pad_image(obj, img)
            words = padded.reshape(-1).view(np.uint32) if padded.dtype == np.float32 else \
                padded.reshape(-1, 4).view(np.uint32).reshape(-1)
            parts.append(words)
            table[(face, lv)] = (offset + origin,) + size
            offset += words.size
    texels = np.concatenate(parts) if parts else np.zeros(1, np.uint32)
    if texels.size == 0:
        texels = np.zeros(1, np.uint32)
    obj._packed_cache = (key, texels, table)
    return texels, table, key


# ----------------------------------------------------------------------------- environment
_PREV = C.GL_PREVIOUS
_TEX = C.GL_TEXTURE


def _classic_env(mode, base):
    """A classic environment mode (Table 3.22) as combine settings:
    (rgb op, alpha op, rgb sources, rgb operands, alpha sources, alpha operands)."""
    sc, sa = C.GL_SRC_COLOR, C.GL_SRC_ALPHA
    rep_prev = (C.GL_REPLACE, (_PREV, _PREV, _PREV), (sc, sc, sc))
    rep_prev_a = (C.GL_REPLACE, (_PREV, _PREV, _PREV), (sa, sa, sa))
    mod = (C.GL_MODULATE, (_PREV, _TEX, _PREV), (sc, sc, sc))
    mod_a = (C.GL_MODULATE, (_PREV, _TEX, _PREV), (sa, sa, sa))
    if mode == C.GL_REPLACE:
        rgb = rep_prev if base == TI.BASE_ALPHA else (C.GL_REPLACE, (_TEX, _TEX, _TEX), (sc, sc, sc))
        a = rep_prev_a if base in (TI.BASE_LUMINANCE, TI.BASE_RGB) else \
            (C.GL_REPLACE, (_TEX, _TEX, _TEX), (sa, sa, sa))
    elif mode == C.GL_MODULATE:
        rgb = rep_prev if base == TI.BASE_ALPHA else mod
        a = mod_a
    elif mode == C.GL_DECAL:
        rgb = (C.GL_INTERPOLATE, (_TEX, _PREV, _TEX), (sc, sc, sa))
        a = rep_prev_a
    elif mode == C.GL_BLEND:
        rgb = rep_prev if base == TI.BASE_ALPHA else \
            (C.GL_INTERPOLATE, (C.GL_CONSTANT, _PREV, _TEX), (sc, sc, sc))
        if base == TI.BASE_INTENSITY:
            a = (C.GL_INTERPOLATE, (C.GL_CONSTANT, _PREV, _TEX), (sa, sa, sa))
        else:
            a = mod_a
    else:                                   # GL_ADD
        rgb = rep_prev if base == TI.BASE_ALPHA else (C.GL_ADD, (_PREV, _TEX, _PREV), (sc, sc, sc))
        a = (C.GL_ADD, (_PREV, _TEX, _PREV), (sa, sa, sa)) if base == TI.BASE_INTENSITY else mod_a
    return rgb[0], a[0], rgb[1], rgb[2], a[1], a[2]


def _source_code(src, enabled_units):
    if src == C.GL_TEXTURE:
        return TX.SRC_TEXTURE
    if src == C.GL_CONSTANT:
        return TX.SRC_CONSTANT
    if src == C.GL_PRIMARY_COLOR:
        return TX.SRC_PRIMARY
    if src == C.GL_PREVIOUS:
        return TX.SRC_PREVIOUS
    m = src - C.GL_TEXTURE0
    if 0 <= m < S.MAX_TEXTURE_UNITS and m in enabled_units:
        return TX.SRC_TEXTURE0 + m
    return None                 # a disabled unit: the environment is as if disabled


def environment(unit, base, enabled_units):
    """The unit's environment as combine codes: (rgb op, alpha op, rgb sources, rgb
    operands, alpha sources, alpha operands, rgb scale, alpha scale, fast path)."""
    if unit.env_mode == C.GL_COMBINE:
        op_rgb, op_a = unit.combine_rgb, unit.combine_alpha
        src_rgb, opd_rgb = unit.source_rgb, unit.operand_rgb
        src_a, opd_a = unit.source_alpha, unit.operand_alpha
        rgb_scale, alpha_scale = unit.rgb_scale, unit.alpha_scale
    else:
        op_rgb, op_a, src_rgb, opd_rgb, src_a, opd_a = _classic_env(unit.env_mode, base)
        rgb_scale = alpha_scale = 1.0
    srgb = [_source_code(s, enabled_units) for s in src_rgb]
    sa = [_source_code(s, enabled_units) for s in src_a]
    if None in srgb or None in sa:
        # §3.8.13: referencing a disabled unit disables blending for this unit
        return (TX.COMB_REPLACE, TX.COMB_REPLACE, [TX.SRC_PREVIOUS] * 3, [TX.OP_COLOR] * 3,
                [TX.SRC_PREVIOUS] * 3, [TX.OP_ALPHA] * 3, 1.0, 1.0, TX.ENV_GENERIC)
    c_rgb, c_a = COMBINE_CODES[op_rgb], COMBINE_CODES[op_a]
    o_rgb = [OPERAND_CODES[o] for o in opd_rgb]
    o_a = [OPERAND_CODES[o] for o in opd_a]
    fast = TX.ENV_GENERIC
    if rgb_scale == 1.0 and alpha_scale == 1.0:
        plain = o_rgb[:2] == [TX.OP_COLOR, TX.OP_COLOR] and o_a[:2] == [TX.OP_ALPHA, TX.OP_ALPHA]
        pair = {TX.SRC_TEXTURE, TX.SRC_PREVIOUS}
        if (c_rgb == c_a == TX.COMB_MODULATE and plain and set(srgb[:2]) == pair
                and set(sa[:2]) == pair):
            fast = TX.ENV_MODULATE
        elif (c_rgb == c_a == TX.COMB_REPLACE and o_rgb[0] == TX.OP_COLOR
              and o_a[0] == TX.OP_ALPHA and srgb[0] == sa[0] == TX.SRC_TEXTURE):
            fast = TX.ENV_REPLACE
    return c_rgb, c_a, srgb, o_rgb, sa, o_a, rgb_scale, alpha_scale, fast


# ----------------------------------------------------------------------------- arguments
def _unit_signature(unit):
    return (unit.env_mode, unit.combine_rgb, unit.combine_alpha, tuple(unit.source_rgb),
            tuple(unit.source_alpha), tuple(unit.operand_rgb), tuple(unit.operand_alpha),
            unit.rgb_scale, unit.alpha_scale, tuple(unit.env_color), unit.lod_bias)


def _lambda_needed(obj):
    return TI.uses_mipmaps(obj.min_filter) or obj.min_filter != obj.mag_filter


def kernel_arguments(ctx, layout, fsi):
    """(tex_images, tex_desc, tex_params) for a draw; sets fsi[TEXTURE_UNITS_ON] to the
    units that are sampled (an enabled unit with an incomplete texture is not)."""
    global _EMPTY
    if _EMPTY is None:
        _EMPTY = FR.empty_texture_arguments()
    st = ctx.state
    active = []
    for u, slot in enumerate(layout.tex):
        if slot < 0:
            continue
        target = enabled_target(ctx, u)
        if target is None:
            continue
        obj = ctx.bound_texture(target, u)
        complete, q = completeness(obj)
        if complete:
            active.append((u, slot, target, obj, q))
    if not active:
        fsi[F.TEXTURE_UNITS_ON] = 0
        return _EMPTY
    key = tuple((u, slot, id(obj), obj.version, obj.image_version,
                 _unit_signature(st.texture_units[u])) for u, slot, target, obj, q in active)
    hit = _ARGS_CACHE.get(key)
    if hit is not None:
        fsi[F.TEXTURE_UNITS_ON] = hit[1]
        return hit[0]
    # texel memory: one object's packed array as is, several concatenated (cached)
    objs = {}
    for _, _, _, obj, _ in active:
        objs.setdefault(id(obj), obj)
    packs = {i: packed_texels(o) for i, o in objs.items()}
    if len(packs) == 1:
        (oid, (texels, table, pkey)), = packs.items()
        starts = {oid: 0}
    else:
        mkey = tuple((i, p[2]) for i, p in packs.items())
        cached = _MULTI_CACHE.get(mkey)
        if cached is None:
            starts, off = {}, 0
            for i, p in packs.items():
                starts[i] = off
                off += p[0].size
            cached = (np.concatenate([p[0] for p in packs.values()]), starts)
            if len(_MULTI_CACHE) > 8:
                _MULTI_CACHE.clear()
            _MULTI_CACHE[mkey] = cached
        texels, starts = cached
    nunits = len(layout.tex)
    desc = np.zeros((nunits, TX.DESC_SIZE), np.int64)
    params = np.zeros((nunits, TX.PARAM_SIZE), np.float32)
    enabled_units = {u for u, _, _, _, _ in active}
    mask = 0
    for u, slot, target, obj, q in active:
        unit = st.texture_units[u]
        table = packs[id(obj)][1]
        start = starts[id(obj)]
        img0 = obj.images[0][obj.base_level]
        d = desc[u]
        p = params[u]
        d[TX.D_ENABLED] = 1
        d[TX.D_TARGET] = TARGET_CODES[target]
        base = img0.base
        if base == TI.BASE_DEPTH:
            d[TX.D_DEPTH] = 1
            d[TX.D_COMPARE] = obj.compare_mode == C.GL_COMPARE_R_TO_TEXTURE
            d[TX.D_COMPARE_FUNC] = obj.compare_func - C.GL_NEVER
            mode_code, base = DEPTH_MODES.get(obj.depth_mode, DEPTH_MODES[C.GL_LUMINANCE])
            d[TX.D_DEPTH_MODE] = mode_code
        d[TX.D_BASE] = base
        d[TX.D_MIN] = FILTER_CODES[obj.min_filter]
        d[TX.D_MAG] = FILTER_CODES[obj.mag_filter]
        d[TX.D_WRAP_S] = WRAP_CODES[obj.wrap_s]
        d[TX.D_WRAP_T] = WRAP_CODES[obj.wrap_t]
        d[TX.D_WRAP_R] = WRAP_CODES[obj.wrap_r]
        d[TX.D_LEVEL_BASE] = obj.base_level
        d[TX.D_LEVEL_Q] = q if TI.uses_mipmaps(obj.min_filter) else obj.base_level
        d[TX.D_SLOT] = slot
        env = environment(unit, base, enabled_units)
        d[TX.D_COMB_RGB], d[TX.D_COMB_A] = env[0], env[1]
        d[TX.D_SRC_RGB:TX.D_SRC_RGB + 3] = env[2]
        d[TX.D_OP_RGB:TX.D_OP_RGB + 3] = env[3]
        d[TX.D_SRC_A:TX.D_SRC_A + 3] = env[4]
        d[TX.D_OP_A:TX.D_OP_A + 3] = env[5]
        d[TX.D_FAST_ENV] = env[8]
        d[TX.D_USES_PRIMARY] = TX.SRC_PRIMARY in env[2] or TX.SRC_PRIMARY in env[4]
        d[TX.D_NEED_LAMBDA] = _lambda_needed(obj)
        d[TX.D_ANISO] = obj.max_anisotropy > 1.0 and d[TX.D_NEED_LAMBDA]
        for (face, lv), (origin, w, h, dd) in table.items():
            e = TX.D_LEVELS + (face * TX.MAX_LEVELS + lv) * TX.LEVEL_ENTRY
            d[e:e + 4] = (start + origin, w, h, dd)
        bias = obj.lod_bias + unit.lod_bias
        p[TX.P_BIAS] = min(max(bias, -S.MAX_TEXTURE_LOD_BIAS), S.MAX_TEXTURE_LOD_BIAS)
        p[TX.P_MIN_LOD] = obj.min_lod
        p[TX.P_MAX_LOD] = obj.max_lod
        p[TX.P_C] = 0.5 if (obj.mag_filter == C.GL_LINEAR and obj.min_filter in (
            C.GL_NEAREST_MIPMAP_NEAREST, C.GL_NEAREST_MIPMAP_LINEAR)) else 0.0
        p[TX.P_ENV_COLOR:TX.P_ENV_COLOR + 4] = [min(1.0, max(0.0, c)) for c in unit.env_color]
        p[TX.P_RGB_SCALE] = env[6]
        p[TX.P_ALPHA_SCALE] = env[7]
        p[TX.P_MAX_ANISO] = obj.max_anisotropy
        mask |= 1 << u
    args = (texels.view(np.uint8), desc, params)
    if len(_ARGS_CACHE) > 16:
        _ARGS_CACHE.clear()
    _ARGS_CACHE[key] = (args, mask)
    fsi[F.TEXTURE_UNITS_ON] = mask
    return args
