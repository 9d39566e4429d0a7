"""Pixel transfer (§3.6, §4.3): unpacking client images, packing framebuffer pixels, pixel
transfer operations, and pixel rectangles (glDrawPixels, glBitmap) as fragments.

Client images are read with the glPixelStore modes of §3.6.1 (row length, skip rows /
pixels / images, alignment, swap bytes, LSB first) in every format and type of GL 1.5,
packed types included.  Colour components become floats in [0, 1] by Table 2.9 (GL 1.x's
signed conversion (2c + 1) / (2^b - 1)); packing goes back by the inverse conversions of
§4.3.2.
"""
import math

import numpy as np
from numba import njit

from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F
from softgl.GL import constants as C

# format -> component names in the order they are stored
FORMAT_COMPONENTS = {
    C.GL_RGBA: "RGBA", C.GL_RGB: "RGB", C.GL_BGR: "BGR", C.GL_BGRA: "BGRA",
    C.GL_RED: "R", C.GL_GREEN: "G", C.GL_BLUE: "B", C.GL_ALPHA: "A",
    C.GL_LUMINANCE: "L", C.GL_LUMINANCE_ALPHA: "LA", C.GL_INTENSITY: "I",
    C.GL_DEPTH_COMPONENT: "D", C.GL_STENCIL_INDEX: "S", C.GL_COLOR_INDEX: "X",
    0x8000: "ABGR",                       # GL_ABGR_EXT
}
COLOR_FORMATS = {f for f, c in FORMAT_COMPONENTS.items() if c not in ("D", "S", "X", "I")}

# type -> (NumPy dtype, signed, normalisation bits); float types have bits 0
SCALAR_TYPES = {
    C.GL_UNSIGNED_BYTE: (np.uint8, False, 8), C.GL_BYTE: (np.int8, True, 8),
    C.GL_UNSIGNED_SHORT: (np.uint16, False, 16), C.GL_SHORT: (np.int16, True, 16),
    C.GL_UNSIGNED_INT: (np.uint32, False, 32), C.GL_INT: (np.int32, True, 32),
    C.GL_FLOAT: (np.float32, True, 0), C.GL_HALF_FLOAT: (np.float16, True, 0),
    C.GL_DOUBLE: (np.float64, True, 0),
}

# packed type -> (dtype, bit widths from the most significant field, reversed order)
PACKED_TYPES = {
    C.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, (3, 3, 2), False),
    C.GL_UNSIGNED_BYTE_2_3_3_REV: (np.uint8, (2, 3, 3), True),
    C.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, (5, 6, 5), False),
    C.GL_UNSIGNED_SHORT_5_6_5_REV: (np.uint16, (5, 6, 5), True),
    C.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, (4, 4, 4, 4), False),
    C.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, (4, 4, 4, 4), True),
    C.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, (5, 5, 5, 1), False),
    C.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, (1, 5, 5, 5), True),
    C.GL_UNSIGNED_INT_8_8_8_8: (np.uint32, (8, 8, 8, 8), False),
    C.GL_UNSIGNED_INT_8_8_8_8_REV: (np.uint32, (8, 8, 8, 8), True),
    C.GL_UNSIGNED_INT_10_10_10_2: (np.uint32, (10, 10, 10, 2), False),
    C.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, (2, 10, 10, 10), True),
}
ALL_TYPES = set(SCALAR_TYPES) | set(PACKED_TYPES) | {C.GL_BITMAP}


def check_format_type(fmt, typ):
    """The GL error for a format/type pair (0 if valid), as glDrawPixels/glTexImage check."""
    if fmt not in FORMAT_COMPONENTS:
        return C.GL_INVALID_ENUM
    if typ not in ALL_TYPES:
        return C.GL_INVALID_ENUM
    if typ == C.GL_BITMAP and fmt not in (C.GL_STENCIL_INDEX, C.GL_COLOR_INDEX):
        return C.GL_INVALID_ENUM
    if typ in PACKED_TYPES:
        n = len(PACKED_TYPES[typ][1])
        comps = FORMAT_COMPONENTS[fmt]
        if len(comps) != n or comps in ("D", "S", "X"):
            return C.GL_INVALID_OPERATION
    return 0


def as_bytes(data):
    """Client memory (bytes, NumPy array, ctypes array, list of numbers) as a uint8 view."""
    if data is None:
        return None
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, np.uint8)
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).view(np.uint8).reshape(-1)
    try:
        import ctypes
        if isinstance(data, ctypes.Array):
            return np.frombuffer(bytes(data), np.uint8)
    except TypeError:
        pass
    return None


def client_array(data, dtype):
    """Client memory as elements of dtype: a NumPy array of another type or a list of
    numbers is converted value by value (as PyOpenGL does), raw memory is reinterpreted."""
    if isinstance(data, np.ndarray):
        if data.dtype == dtype:
            return np.ascontiguousarray(data).reshape(-1)
        return np.ascontiguousarray(data, dtype).reshape(-1)
    raw = as_bytes(data)
    if raw is not None:
        n = raw.size // np.dtype(dtype).itemsize
        return raw[:n * np.dtype(dtype).itemsize].view(dtype)
    return np.asarray(data, dtype).reshape(-1)


def _row_stride_elems(store, width, group_elems, elem_size):
    """Elements from one row to the next (§3.6.4 eq. 3.13)."""
    n = group_elems
    l = store.row_length if store.row_length > 0 else width
    a = store.alignment
    s = elem_size
    if s >= a:
        return n * l
    return (a // s) * math.ceil(s * n * l / a)


def unpack_elements(store, width, height, depth, fmt, typ, data):
    """The client image as an array (depth, height, width, groups) of its raw elements
    (for packed types one element per pixel).  Raises ValueError if data is too short."""
    if typ in PACKED_TYPES:
        dtype, group = PACKED_TYPES[typ][0], 1
    else:
        dtype, group = SCALAR_TYPES[typ][0], len(FORMAT_COMPONENTS[fmt])
    esize = np.dtype(dtype).itemsize
    if isinstance(data, np.ndarray) and data.dtype != dtype and data.dtype != np.uint8:
        elems = np.ascontiguousarray(data, dtype).reshape(-1)
    elif isinstance(data, (list, tuple)):
        elems = np.asarray(data, dtype).reshape(-1)
    else:
        raw = as_bytes(data)
        if raw is None:
            raise TypeError("pixel data must be bytes, a NumPy array or a sequence of numbers")
        usable = raw.size - raw.size % esize
        elems = raw[:usable].view(dtype)
        if store.swap_bytes and esize > 1:
            elems = elems.byteswap()
    row = _row_stride_elems(store, width, group, esize)
    rows_per_image = store.image_height if store.image_height > 0 else height
    image = row * rows_per_image
    start = (store.skip_pixels * group + store.skip_rows * row + store.skip_images * image)
    need = start + (depth - 1) * image + (height - 1) * row + width * group
    if width == 0 or height == 0 or depth == 0:
        return np.zeros((depth, height, width, group), dtype)
    if elems.size < need:
        raise ValueError("pixel data too short: %d elements, the image needs %d"
                         % (elems.size, need))
    view = np.lib.stride_tricks.as_strided(
        elems[start:], shape=(depth, height, width, group),
        strides=(image * esize, row * esize, group * esize, esize), writeable=False)
    return np.array(view)


def normalize(elems, typ):
    """Raw colour elements -> float64 components in [0, 1] (or [-1, 1] for signed)."""
    dtype, signed, bits = SCALAR_TYPES[typ]
    e = elems.astype(np.float64)
    if bits == 0:
        return e
    full = float(2 ** bits - 1)
    if signed:
        return (2.0 * e + 1.0) / full
    return e / full


def unpack_packed(elems, typ):
    """Packed pixels -> (..., n) float components in [0, 1], in the format's order."""
    dtype, widths, rev = PACKED_TYPES[typ]
    v = elems[..., 0].astype(np.uint64)
    out = []
    if not rev:
        shift = sum(widths)
        for w in widths:
            shift -= w
            out.append(((v >> np.uint64(shift)) & np.uint64((1 << w) - 1)) / float((1 << w) - 1))
    else:
        # _REV: the first component is in the least significant bits
        shift = 0
        for w in widths[::-1]:
            out.append(((v >> np.uint64(shift)) & np.uint64((1 << w) - 1)) / float((1 << w) - 1))
            shift += w
    return np.stack(out, axis=-1)


def unpack_color(store, width, height, depth, fmt, typ, data):
    """A client colour image -> float64 RGBA (depth, height, width, 4), missing components
    filled as §3.6.4 (Table 3.6) says: R, G, B 0, A 1; luminance replicated to R, G, B."""
    elems = unpack_elements(store, width, height, depth, fmt, typ, data)
    comps = packed_or_normalized(elems, typ)
    return components_to_rgba(comps, FORMAT_COMPONENTS[fmt])


def packed_or_normalized(elems, typ):
    if typ in PACKED_TYPES:
        return unpack_packed(elems, typ)
    return normalize(elems, typ)


def components_to_rgba(comps, names):
    shape = comps.shape[:-1] + (4,)
    rgba = np.zeros(shape, np.float64)
    rgba[..., 3] = 1.0
    for i, c in enumerate(names):
        if c == "R":
            rgba[..., 0] = comps[..., i]
        elif c == "G":
            rgba[..., 1] = comps[..., i]
        elif c == "B":
            rgba[..., 2] = comps[..., i]
        elif c == "A":
            rgba[..., 3] = comps[..., i]
        elif c in ("L", "I"):
            rgba[..., 0] = rgba[..., 1] = rgba[..., 2] = comps[..., i]
            if c == "I":
                rgba[..., 3] = comps[..., i]
    return rgba


def unpack_bitmap(store, width, height, data):
    """A GL_BITMAP image (glBitmap, glPolygonStipple) as (height, width) uint8 0/1, row 0
    the first row in memory (the bottom of the bitmap)."""
    if width <= 0 or height <= 0:
        return np.zeros((max(height, 0), max(width, 0)), np.uint8)
    raw = as_bytes(data)
    if raw is None:
        raw = np.asarray(data, np.uint8).reshape(-1)
    l = store.row_length if store.row_length > 0 else width
    a = store.alignment
    row_bytes = a * math.ceil(math.ceil(l / 8) / a)
    first_bit = store.skip_pixels
    start = store.skip_rows * row_bytes
    need = start + (height - 1) * row_bytes + math.ceil((first_bit + width) / 8)
    if raw.size < need:
        raise ValueError("bitmap data too short: %d bytes, %d needed" % (raw.size, need))
    rows = np.zeros((height, row_bytes), np.uint8)
    for r in range(height):
        chunk = raw[start + r * row_bytes: start + (r + 1) * row_bytes]
        rows[r, :chunk.size] = chunk
    bits = np.unpackbits(rows, axis=1, bitorder="little" if store.lsb_first else "big")
    return bits[:, first_bit:first_bit + width].copy()


def apply_transfer(rgba, st):
    """Scale, bias and (if GL_MAP_COLOR) colour maps of §3.6.5 on float RGBA in place."""
    pt = st.pixel_transfer
    scale = np.array([pt[C.GL_RED_SCALE], pt[C.GL_GREEN_SCALE], pt[C.GL_BLUE_SCALE],
                      pt[C.GL_ALPHA_SCALE]])
    bias = np.array([pt[C.GL_RED_BIAS], pt[C.GL_GREEN_BIAS], pt[C.GL_BLUE_BIAS],
                     pt[C.GL_ALPHA_BIAS]])
    if (scale != 1.0).any() or (bias != 0.0).any():
        rgba *= scale
        rgba += bias
    if pt[C.GL_MAP_COLOR]:
        np.clip(rgba, 0.0, 1.0, out=rgba)
        for c, m in enumerate((C.GL_PIXEL_MAP_R_TO_R, C.GL_PIXEL_MAP_G_TO_G,
                               C.GL_PIXEL_MAP_B_TO_B, C.GL_PIXEL_MAP_A_TO_A)):
            table = st.pixel_maps[m]
            idx = np.floor(rgba[..., c] * (len(table) - 1) + 0.5).astype(np.int64)
            rgba[..., c] = table[np.clip(idx, 0, len(table) - 1)]
    return rgba


def transfer_is_identity(st):
    pt = st.pixel_transfer
    return (not pt[C.GL_MAP_COLOR] and pt[C.GL_RED_SCALE] == 1.0 and pt[C.GL_GREEN_SCALE] == 1.0
            and pt[C.GL_BLUE_SCALE] == 1.0 and pt[C.GL_ALPHA_SCALE] == 1.0
            and pt[C.GL_RED_BIAS] == 0.0 and pt[C.GL_GREEN_BIAS] == 0.0
            and pt[C.GL_BLUE_BIAS] == 0.0 and pt[C.GL_ALPHA_BIAS] == 0.0)


def rgba_to_components(rgba, fmt):
    """Float RGBA -> the components of a format (§4.3.2: L = R + G + B, clamped)."""
    names = FORMAT_COMPONENTS[fmt]
    out = []
    for c in names:
        if c == "L":
            out.append(np.clip(rgba[..., 0] + rgba[..., 1] + rgba[..., 2], 0.0, 1.0))
        elif c == "I":
            out.append(rgba[..., 0])
        else:
            out.append(rgba[..., "RGBA".index(c)])
    return np.stack(out, axis=-1)


def float_to_type(comps, typ):
    """Float components -> elements of a scalar type (§4.3.2, Table 4.7)."""
    dtype, signed, bits = SCALAR_TYPES[typ]
    if bits == 0:
        return comps.astype(dtype)
    full = float(2 ** bits - 1)
    if signed:
        v = np.clip(comps, -1.0, 1.0)
        return np.floor((v * full - 1.0) / 2.0 + 0.5).astype(dtype)
    v = np.clip(comps, 0.0, 1.0)
    return np.floor(v * full + 0.5).astype(np.float64).astype(dtype)


def float_to_packed(comps, typ):
    dtype, widths, rev = PACKED_TYPES[typ]
    v = np.zeros(comps.shape[:-1], np.uint64)
    if not rev:
        shift = sum(widths)
        for i, w in enumerate(widths):
            shift -= w
            q = np.floor(np.clip(comps[..., i], 0, 1) * ((1 << w) - 1) + 0.5).astype(np.uint64)
            v |= q << np.uint64(shift)
    else:
        shift = 0                       # _REV: the first component in the low bits
        for i, w in enumerate(widths[::-1]):
            q = np.floor(np.clip(comps[..., i], 0, 1) * ((1 << w) - 1) + 0.5).astype(np.uint64)
            v |= q << np.uint64(shift)
            shift += w
    return v.astype(dtype)


def pack_image(elems_per_pixel, store):
    """(h, w, g) elements -> packed client memory bytes with the pack store modes."""
    h, w, g = elems_per_pixel.shape
    esize = elems_per_pixel.dtype.itemsize
    row = _row_stride_elems(store, w, g, esize)
    start = store.skip_pixels * g + store.skip_rows * row
    total = start + (h - 1) * row + w * g if h and w else 0
    out = np.zeros(max(total, 0), elems_per_pixel.dtype)
    for r in range(h):
        o = start + r * row
        out[o:o + w * g] = elems_per_pixel[r].reshape(-1)
    if store.swap_bytes and esize > 1:
        out = out.byteswap()
    return out


# ------------------------------------------------------------------ pixel rectangles
@njit(cache=True, error_model="numpy", nogil=True)
def draw_rect(rows, cols, src_rows, src_cols, image, z24, zimage, use_zimage, texcoords, const_color,
              const_rgba, colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple,
              tex_images, tex_desc, tex_params):
    """Fragments of a pixel rectangle: output row rows[j] takes source row src_rows[j],
    output column cols[0] + i takes source column src_cols[i]; image is (h, w, 4) float32
    RGBA (ignored when const_color, e.g. glBitmap: then a one-channel image masks the
    fragments); zimage (h, w) gives per-pixel depth when use_zimage (glDrawPixels of
    GL_DEPTH_COMPONENT), else all take z24; texcoords (K) are the raster
    position's varyings, constant over the rectangle."""
    n = cols.shape[0]
    if n == 0:
        return
    K = texcoords.shape[0]
    zspan = np.empty(n, np.uint32)
    rgba = np.empty((4, n), np.float32)
    vspan = np.empty((K, n), np.float32)
    planes = np.zeros((K + 1, 3), np.float64)
    mask = np.empty(n, np.uint8)
    cov = np.ones(n, np.float32)
    x0 = cols[0]
    for j in range(rows.shape[0]):
        y = rows[j]
        sr = src_rows[j]
        for i in range(n):
            zspan[i] = zimage[sr, src_cols[i]] if use_zimage else z24
            mask[i] = 1
            if not const_color:
                for c in range(4):
                    rgba[c, i] = image[sr, src_cols[i], c]
            elif image.shape[2] == 1:
                mask[i] = image[sr, src_cols[i], 0] != 0
            for k in range(4, K):
                vspan[k, i] = texcoords[k]
        FR.shade_span(y, x0, n, zspan, rgba, vspan, planes, mask, cov, False, const_color,
                      const_rgba, False, colors, colors32, depth, stencil, draw_bufs, fsi,
                      fsf, stipple, tex_images, tex_desc, tex_params)


def zoomed_indices(origin, size, zoom, limit_lo, limit_hi):
    """Window positions covered by `size` source pixels drawn at `origin` with `zoom`, and
    the source pixel of each: pixel i covers [origin + zoom i, origin + zoom (i + 1)),
    a window pixel belongs to it when its centre lies inside (§3.6.4)."""
    if size <= 0 or zoom == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    i = np.arange(size)
    a = origin + zoom * i
    b = origin + zoom * (i + 1)
    lo = np.minimum(a, b)
    hi = np.maximum(a, b)
    first = np.ceil(lo - 0.5).astype(np.int64)
    last = np.ceil(hi - 0.5).astype(np.int64) - 1
    counts = np.maximum(last - first + 1, 0)
    pos = np.concatenate([np.arange(f, f + c) for f, c in zip(first, counts)]) if counts.sum() else np.zeros(0, np.int64)
    src = np.repeat(i, counts)
    keep = (pos >= limit_lo) & (pos < limit_hi)
    pos, src = pos[keep], src[keep]
    order = np.argsort(pos, kind="stable")
    return pos[order], src[order]
