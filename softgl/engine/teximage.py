"""Texture images (§3.8.1-§3.8.5): internal formats, conversion of client images to texels,
mipmap completeness (§3.8.10), automatic mipmap generation and image readback (§6.1.4).

Every colour texture is stored as RGBA8 in the *canonical* form that the texture
environment's sources see (GL 1.5 Table 3.21): ALPHA -> (0, 0, 0, A), LUMINANCE ->
(L, L, L, 1), LUMINANCE_ALPHA -> (L, L, L, A), INTENSITY -> (I, I, I, I), RGB -> (R, G, B, 1).
The base format travels with the image so that the classic environment modes can follow
Table 3.22.  Sized formats with fewer than 8 bits per component are quantized to the
resolution Mesa's gallium drivers pick for them (R3_G3_B2, RGB565, RGBA4444, RGB5_A1,
RGB10_A2), so that images match.  Depth textures keep float32 depth values.
"""
import math

import numpy as np

from softgl.GL import constants as C
from softgl.engine import pixels as PX

# base internal formats (Table 3.15), as small codes for the kernels
BASE_ALPHA, BASE_LUMINANCE, BASE_LUMINANCE_ALPHA, BASE_INTENSITY, BASE_RGB, BASE_RGBA, BASE_DEPTH = range(7)
BASE_TOKEN = {BASE_ALPHA: C.GL_ALPHA, BASE_LUMINANCE: C.GL_LUMINANCE,
              BASE_LUMINANCE_ALPHA: C.GL_LUMINANCE_ALPHA, BASE_INTENSITY: C.GL_INTENSITY,
              BASE_RGB: C.GL_RGB, BASE_RGBA: C.GL_RGBA, BASE_DEPTH: C.GL_DEPTH_COMPONENT}

MAX_LEVELS = 16          # levels 0..15 (MAX_TEXTURE_SIZE 8192 needs 14)


def _fmt(base, r=0, g=0, b=0, a=0, l=0, i=0, d=0, compressed=False):
    return (base, dict(r=r, g=g, b=b, a=a, l=l, i=i, d=d), compressed)


# internal format -> (base, component bits as stored, generic compressed request)
INTERNAL_FORMATS = {
    1: _fmt(BASE_LUMINANCE, l=8), 2: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    3: _fmt(BASE_RGB, 8, 8, 8), 4: _fmt(BASE_RGBA, 8, 8, 8, 8),
    C.GL_ALPHA: _fmt(BASE_ALPHA, a=8), C.GL_ALPHA4: _fmt(BASE_ALPHA, a=8),
    C.GL_ALPHA8: _fmt(BASE_ALPHA, a=8), C.GL_ALPHA12: _fmt(BASE_ALPHA, a=8),
    C.GL_ALPHA16: _fmt(BASE_ALPHA, a=8),
    C.GL_LUMINANCE: _fmt(BASE_LUMINANCE, l=8), C.GL_LUMINANCE4: _fmt(BASE_LUMINANCE, l=8),
    C.GL_LUMINANCE8: _fmt(BASE_LUMINANCE, l=8), C.GL_LUMINANCE12: _fmt(BASE_LUMINANCE, l=8),
    C.GL_LUMINANCE16: _fmt(BASE_LUMINANCE, l=8),
    C.GL_LUMINANCE_ALPHA: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    C.GL_LUMINANCE4_ALPHA4: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    C.GL_LUMINANCE6_ALPHA2: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    C.GL_LUMINANCE8_ALPHA8: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    C.GL_LUMINANCE12_ALPHA4: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    C.GL_LUMINANCE12_ALPHA12: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    C.GL_LUMINANCE16_ALPHA16: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8),
    C.GL_INTENSITY: _fmt(BASE_INTENSITY, i=8), C.GL_INTENSITY4: _fmt(BASE_INTENSITY, i=8),
    C.GL_INTENSITY8: _fmt(BASE_INTENSITY, i=8), C.GL_INTENSITY12: _fmt(BASE_INTENSITY, i=8),
    C.GL_INTENSITY16: _fmt(BASE_INTENSITY, i=8),
    C.GL_RGB: _fmt(BASE_RGB, 8, 8, 8), C.GL_R3_G3_B2: _fmt(BASE_RGB, 3, 3, 2),
    C.GL_RGB4: _fmt(BASE_RGB, 5, 6, 5), C.GL_RGB5: _fmt(BASE_RGB, 5, 6, 5),
    C.GL_RGB8: _fmt(BASE_RGB, 8, 8, 8), C.GL_RGB10: _fmt(BASE_RGB, 8, 8, 8),
    C.GL_RGB12: _fmt(BASE_RGB, 8, 8, 8), C.GL_RGB16: _fmt(BASE_RGB, 8, 8, 8),
    C.GL_RGBA: _fmt(BASE_RGBA, 8, 8, 8, 8), C.GL_RGBA2: _fmt(BASE_RGBA, 4, 4, 4, 4),
    C.GL_RGBA4: _fmt(BASE_RGBA, 4, 4, 4, 4), C.GL_RGB5_A1: _fmt(BASE_RGBA, 5, 5, 5, 1),
    C.GL_RGBA8: _fmt(BASE_RGBA, 8, 8, 8, 8), C.GL_RGB10_A2: _fmt(BASE_RGBA, 8, 8, 8, 2),
    C.GL_RGBA12: _fmt(BASE_RGBA, 8, 8, 8, 8), C.GL_RGBA16: _fmt(BASE_RGBA, 8, 8, 8, 8),
    # generic compressed formats (§3.8.3) may be stored uncompressed, as here
    C.GL_COMPRESSED_ALPHA: _fmt(BASE_ALPHA, a=8, compressed=True),
    C.GL_COMPRESSED_LUMINANCE: _fmt(BASE_LUMINANCE, l=8, compressed=True),
    C.GL_COMPRESSED_LUMINANCE_ALPHA: _fmt(BASE_LUMINANCE_ALPHA, l=8, a=8, compressed=True),
    C.GL_COMPRESSED_INTENSITY: _fmt(BASE_INTENSITY, i=8, compressed=True),
    C.GL_COMPRESSED_RGB: _fmt(BASE_RGB, 8, 8, 8, compressed=True),
    C.GL_COMPRESSED_RGBA: _fmt(BASE_RGBA, 8, 8, 8, 8, compressed=True),
    # depth textures (GL 1.4)
    C.GL_DEPTH_COMPONENT: _fmt(BASE_DEPTH, d=24), C.GL_DEPTH_COMPONENT16: _fmt(BASE_DEPTH, d=16),
    C.GL_DEPTH_COMPONENT24: _fmt(BASE_DEPTH, d=24), C.GL_DEPTH_COMPONENT32: _fmt(BASE_DEPTH, d=32),
}


class TextureImage:
    """One image of a texture (a level of a target or cube face).

    width/height/depth include the border (as glGetTexLevelParameter reports them);
    texels is (depth, height, width, 4) uint8 canonical RGBA, or (depth, height, width)
    float32 for depth textures, borders included."""

    def __init__(self, internal_format, width, height, depth, border, texels):
        self.internal_format = internal_format
        self.base, self.bits, self.compressed_request = INTERNAL_FORMATS[internal_format]
        self.width, self.height, self.depth = width, height, depth
        self.border = border
        self.texels = texels

    def __repr__(self):
        return "TextureImage(%s, %dx%dx%d, border %d)" % (self.internal_format, self.width,
                                                           self.height, self.depth, self.border)


def base_components(rgba, base):
    """Float RGBA (..., 4) -> the canonical RGBA of a base internal format (Table 3.15 then
    Table 3.21): luminance and intensity take R."""
    out = np.empty_like(rgba)
    if base == BASE_ALPHA:
        out[..., :3] = 0.0
        out[..., 3] = rgba[..., 3]
    elif base == BASE_LUMINANCE:
        out[..., :3] = rgba[..., 0:1]
        out[..., 3] = 1.0
    elif base == BASE_LUMINANCE_ALPHA:
        out[..., :3] = rgba[..., 0:1]
        out[..., 3] = rgba[..., 3]
    elif base == BASE_INTENSITY:
        out[...] = rgba[..., 0:1]
    elif base == BASE_RGB:
        out[..., :3] = rgba[..., :3]
        out[..., 3] = 1.0
    else:
        out[...] = rgba
    return out


def _quantize_bits(bits):
    """The per-channel bit depths (R, G, B, A) of the canonical texel."""
    return (bits["r"] or bits["l"] or bits["i"] or 8, bits["g"] or bits["l"] or bits["i"] or 8,
            bits["b"] or bits["l"] or bits["i"] or 8, bits["a"] or bits["i"] or 8)


def to_unorm8(rgba, bits=(8, 8, 8, 8)):
    """Float canonical RGBA in [0, 1] -> uint8, rounded to the stored resolution."""
    v = np.clip(np.nan_to_num(rgba, nan=0.0), 0.0, 1.0)
    out = np.empty(v.shape, np.uint8)
    for c in range(4):
        b = bits[c]
        if b >= 8:
            out[..., c] = np.floor(v[..., c] * 255.0 + 0.5)
        else:
            full = (1 << b) - 1
            q = np.floor(v[..., c] * full + 0.5)
            out[..., c] = np.floor(q * 255.0 / full + 0.5)
    return out


def quantize_canonical(texels, bits):
    """Re-quantize uint8 canonical texels to a low-resolution format (no-op for 8 bits)."""
    qb = _quantize_bits(bits)
    if all(b >= 8 for b in qb):
        return texels
    return to_unorm8(texels / 255.0, qb)


_UB_NAMES = {"RGBA": (0, 1, 2, 3), "RGB": (0, 1, 2, None), "BGRA": (2, 1, 0, 3),
             "BGR": (2, 1, 0, None), "ABGR": (3, 2, 1, 0)}


def client_texels(store, st, width, height, depth, fmt, typ, data, internal_format):
    """A client image (glTexImage / glTexSubImage data) as texels of internal_format.

    Returns uint8 (depth, height, width, 4) canonical RGBA, or float32 (depth, height,
    width) depth values.  data None gives zeros (the contents are then undefined).
    Raises ValueError when data is too short."""
    base, bits, _ = INTERNAL_FORMATS[internal_format]
    if base == BASE_DEPTH:
        if data is None:
            return np.zeros((depth, height, width), np.float32)
        elems = PX.unpack_elements(store, width, height, depth, fmt, typ, data)
        d = PX.packed_or_normalized(elems, typ)[..., 0]
        pt = st.pixel_transfer
        d = d * pt[C.GL_DEPTH_SCALE] + pt[C.GL_DEPTH_BIAS]
        return np.clip(np.nan_to_num(d), 0.0, 1.0).astype(np.float32)
    if data is None:
        return np.zeros((depth, height, width, 4), np.uint8)
    names = PX.FORMAT_COMPONENTS[fmt]
    if typ == C.GL_UNSIGNED_BYTE and PX.transfer_is_identity(st):
        # the common case: bytes straight into texels, no float round trip
        elems = PX.unpack_elements(store, width, height, depth, fmt, typ, data)
        rgba = np.empty((depth, height, width, 4), np.uint8)
        if names in _UB_NAMES:
            order = _UB_NAMES[names]
            for c in range(4):
                rgba[..., c] = 255 if order[c] is None else elems[..., order[c]]
        else:
            rgba[..., :3] = 0
            rgba[..., 3] = 255
            for i, c in enumerate(names):
                if c in "RGBA":
                    rgba[..., "RGBA".index(c)] = elems[..., i]
                else:                                   # L, I
                    rgba[..., :3] = elems[..., i:i + 1]
                    if c == "I":
                        rgba[..., 3] = elems[..., i]
        texels = _canonical_u8(rgba, base)
        return quantize_canonical(texels, bits)
    rgba = PX.unpack_color(store, width, height, depth, fmt, typ, data)
    if not PX.transfer_is_identity(st):
        PX.apply_transfer(rgba, st)
    return to_unorm8(base_components(rgba, base), _quantize_bits(bits))


def _canonical_u8(rgba, base):
    """uint8 RGBA -> canonical uint8 texels of a base format."""
    if base == BASE_RGBA:
        return rgba
    out = rgba.copy()
    if base == BASE_ALPHA:
        out[..., :3] = 0
    elif base == BASE_LUMINANCE:
        out[..., 1] = out[..., 2] = out[..., 0]
        out[..., 3] = 255
    elif base == BASE_LUMINANCE_ALPHA:
        out[..., 1] = out[..., 2] = out[..., 0]
    elif base == BASE_INTENSITY:
        out[..., 1] = out[..., 2] = out[..., 3] = out[..., 0]
    elif base == BASE_RGB:
        out[..., 3] = 255
    return out


def framebuffer_texels(rgba_float, internal_format):
    """Colours read from the framebuffer (float RGBA, pixel transfer applied) -> texels."""
    base, bits, _ = INTERNAL_FORMATS[internal_format]
    return to_unorm8(base_components(rgba_float, base), _quantize_bits(bits))


def readback_rgba(img):
    """The texture's components as §6.1.4 assigns them to R, G, B, A (float, (d, h, w, 4))."""
    if img.base == BASE_DEPTH:
        d = img.texels.astype(np.float64)
        out = np.zeros(d.shape + (4,))
        out[..., 0] = d
        out[..., 3] = 1.0
        return out
    t = img.texels.astype(np.float64) / 255.0
    out = t.copy()
    if img.base in (BASE_LUMINANCE, BASE_LUMINANCE_ALPHA, BASE_INTENSITY):
        out[..., 1] = 0.0
        out[..., 2] = 0.0
        if img.base == BASE_INTENSITY:
            out[..., 3] = 1.0
    return out


def component_size(img, pname):
    """glGetTexLevelParameter's *_SIZE queries for an image."""
    b = img.bits
    key = {C.GL_TEXTURE_RED_SIZE: "r", C.GL_TEXTURE_GREEN_SIZE: "g",
           C.GL_TEXTURE_BLUE_SIZE: "b", C.GL_TEXTURE_ALPHA_SIZE: "a",
           C.GL_TEXTURE_LUMINANCE_SIZE: "l", C.GL_TEXTURE_INTENSITY_SIZE: "i",
           C.GL_TEXTURE_DEPTH_SIZE: "d"}[pname]
    return b[key]


# ------------------------------------------------------------------ mipmap structure
def level_dims(w, h, d, i):
    """Interior size of mipmap level base+i for a base of interior size (w, h, d)."""
    return max(1, w >> i), max(1, h >> i), max(1, d >> i)


def max_level_count(w, h, d):
    """p - level_base + 1: the number of levels of a full mipmap of this base size."""
    m = max(w, h, d, 1)
    return int(math.floor(math.log2(m))) + 1


def uses_mipmaps(min_filter):
    return min_filter not in (C.GL_NEAREST, C.GL_LINEAR)


def dims_of_target(target):
    if target == C.GL_TEXTURE_1D:
        return 1
    if target == C.GL_TEXTURE_3D:
        return 3
    return 2


def image_interior(img, target):
    """(w, h, d) interior sizes of an image of a target (1D: h = d = 1, 2D: d = 1)."""
    b = img.border
    w = img.width - 2 * b
    if target == C.GL_TEXTURE_1D:
        return w, 1, 1
    h = img.height - 2 * b
    if target == C.GL_TEXTURE_3D:
        return w, h, img.depth - 2 * b
    return w, h, 1


def completeness(obj):
    """(complete, q): whether the object can be sampled under its current filter (§3.8.10)
    and its last usable level q (the spec's q = min(p, level_max))."""
    target = obj.target
    base = obj.base_level
    if base > obj.max_level:
        return False, base
    faces = obj.images
    img0 = faces[0].get(base)
    if img0 is None or img0.width - 2 * img0.border <= 0:
        return False, base
    w, h, d = image_interior(img0, target)
    if h <= 0 or d <= 0:
        return False, base
    if target == C.GL_TEXTURE_CUBE_MAP:
        if w != h:
            return False, base
        for f in range(1, 6):
            im = faces[f].get(base)
            if (im is None or im.width != img0.width or im.height != img0.height
                    or im.internal_format != img0.internal_format or im.border != img0.border):
                return False, base
    if not uses_mipmaps(obj.min_filter):
        return True, base
    p = base + max_level_count(w, h, d) - 1
    q = min(p, obj.max_level)
    for face in faces:
        for lv in range(base, q + 1):
            im = face.get(lv)
            if im is None:
                return False, q
            ew, eh, ed = level_dims(w, h, d, lv - base)
            iw, ih, idp = image_interior(im, target)
            if (iw, ih, idp) != (ew, eh, ed) or im.internal_format != img0.internal_format \
                    or im.border != img0.border:
                return False, q
    return True, q


def generate_mipmaps(obj, face):
    """GENERATE_MIPMAP: rebuild levels base+1..q of one face from the base image by 2x2(x2)
    box filtering (§3.8.8: 'derived as if by a box filter')."""
    base = obj.base_level
    img = obj.images[face].get(base)
    if img is None:
        return
    target = obj.target
    w, h, d = image_interior(img, target)
    if w <= 0 or h <= 0 or d <= 0:
        return
    b = img.border
    levels = max_level_count(w, h, d)
    q = min(base + levels - 1, obj.max_level)
    cur = img.texels.astype(np.float64)
    if b:
        if target == C.GL_TEXTURE_1D:
            cur = cur[:, :, b:-b]
        elif target == C.GL_TEXTURE_3D:
            cur = cur[b:-b, b:-b, b:-b]
        else:
            cur = cur[:, b:-b, b:-b]
    for lv in range(base + 1, q + 1):
        cur = _halve(cur)
        if img.base == BASE_DEPTH:
            tex = cur.astype(np.float32)
        else:
            tex = np.floor(cur + 0.5).astype(np.uint8)
        ci = cur.shape
        nh, nw = ci[1], ci[2]
        nd = ci[0]
        if b:
            pad = [(0, 0), (0, 0), (1, 1)] if target == C.GL_TEXTURE_1D else \
                [(1, 1), (1, 1), (1, 1)] if target == C.GL_TEXTURE_3D else [(0, 0), (1, 1), (1, 1)]
            if img.base != BASE_DEPTH:
                pad = pad + [(0, 0)]
            tex = np.pad(tex, pad, mode="edge")
        obj.images[face][lv] = TextureImage(img.internal_format, nw + 2 * b,
                                            nh + (2 * b if target != C.GL_TEXTURE_1D else 0),
                                            nd + (2 * b if target == C.GL_TEXTURE_3D else 0),
                                            b, tex)


def _halve(a):
    """Average 2x2x2 blocks along every axis of (d, h, w, ...) whose size exceeds 1."""
    for axis in range(3):
        n = a.shape[axis]
        if n <= 1:
            continue
        m = n // 2
        even = np.take(a, np.arange(0, 2 * m, 2), axis=axis)
        odd = np.take(a, np.arange(1, 2 * m, 2), axis=axis)
        a = (even + odd) * 0.5
    return a
