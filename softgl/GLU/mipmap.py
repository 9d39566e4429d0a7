"""Image scaling and mipmap building: gluScaleImage, gluBuild{1,2,3}DMipmaps and
gluBuild{1,2,3}DMipmapLevels.

Behaviour and numbers follow libGLU (Mesa GLU 9.0, libutil/mipmap.c):

* argument checks and their error codes (GLU_INVALID_VALUE for sizes < 1 or bad levels,
  GLU_INVALID_ENUM for formats/types GL 1.x does not have, GLU_INVALID_OPERATION for a packed
  type with the wrong format);
* gluBuild*DMipmaps scales a non-power-of-two image to libGLU's "nearest power of two"
  (sizes 3*2^k round up to 4*2^k, others down), shrunk further while a proxy texture says the
  GL cannot hold it, then halves down to 1x1, uploading every level with glTexImage*;
* gluBuild2DMipmaps works in the user's type: the area-weighted box filter of
  scale_internal_<type> (float32 accumulation, compiled in _mipmap_kernels) and the 2x2
  averages of halveImage_<type> with their integer rounding; the 12 packed-pixel types go
  through libGLU's float components (extract/shove with the same rounding);
* gluScaleImage and gluBuild1DMipmaps go through libGLU's 16-bit working image (fill_image /
  scale_internal / empty_image) exactly as libGLU does, including its rough conversions
  (GL_BYTE * 516, GL_SHORT * 2, ...).

gluBuild3DMipmaps builds the same levels with a box filter of its own (not bit-identical).

Image data is read from bytes-like objects or NumPy arrays (their memory, as PyOpenGL passes
them) or nested sequences (values of the GL `type`), honouring the GL_UNPACK_* state read with
glGetIntegerv.
"""
import numpy as np

from softgl.GLU import _gltokens as T
from softgl.GLU._backend import gl
from softgl.GLU.constants import GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE

f32 = np.float32

# ---------------------------------------------------------------------------------------------
# Formats and types

LEGAL_FORMATS = {T.GL_COLOR_INDEX, T.GL_STENCIL_INDEX, T.GL_DEPTH_COMPONENT, T.GL_RED,
                 T.GL_GREEN, T.GL_BLUE, T.GL_ALPHA, T.GL_RGB, T.GL_RGBA, T.GL_LUMINANCE,
                 T.GL_LUMINANCE_ALPHA, T.GL_BGR, T.GL_BGRA}

# type -> (numpy dtype of one element, bytes per element)
PLAIN_TYPES = {T.GL_UNSIGNED_BYTE: np.uint8, T.GL_BYTE: np.int8, T.GL_UNSIGNED_SHORT: np.uint16,
               T.GL_SHORT: np.int16, T.GL_UNSIGNED_INT: np.uint32, T.GL_INT: np.int32,
               T.GL_FLOAT: np.float32}

# packed type -> (storage dtype, [(mask, shift, max, shove multiplier is double?)] per component)
# The shove multiplier precision (float `* 7` vs double `* 7.0`) is libGLU's, per function.
PACKED_TYPES = {
    T.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, [(0xE0, 5, 7), (0x1C, 2, 7), (0x03, 0, 3)], False),
    T.GL_UNSIGNED_BYTE_2_3_3_REV: (np.uint8, [(0x07, 0, 7), (0x38, 3, 7), (0xC0, 6, 3)], True),
    T.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, [(0xF800, 11, 31), (0x07E0, 5, 63), (0x001F, 0, 31)], False),
    T.GL_UNSIGNED_SHORT_5_6_5_REV: (np.uint16, [(0x001F, 0, 31), (0x07E0, 5, 63), (0xF800, 11, 31)], True),
    T.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, [(0xF000, 12, 15), (0x0F00, 8, 15), (0x00F0, 4, 15),
                                              (0x000F, 0, 15)], False),
    T.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, [(0x000F, 0, 15), (0x00F0, 4, 15), (0x0F00, 8, 15),
                                                  (0xF000, 12, 15)], False),
    T.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, [(0xF800, 11, 31), (0x07C0, 6, 31), (0x003E, 1, 31),
                                              (0x0001, 0, 1)], False),
    T.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, [(0x001F, 0, 31), (0x03E0, 5, 31), (0x7C00, 10, 31),
                                                  (0x8000, 15, 1)], False),
    T.GL_UNSIGNED_INT_8_8_8_8: (np.uint32, [(0xFF000000, 24, 255), (0x00FF0000, 16, 255),
                                            (0x0000FF00, 8, 255), (0x000000FF, 0, 255)], False),
    T.GL_UNSIGNED_INT_8_8_8_8_REV: (np.uint32, [(0x000000FF, 0, 255), (0x0000FF00, 8, 255),
                                                (0x00FF0000, 16, 255), (0xFF000000, 24, 255)], False),
    T.GL_UNSIGNED_INT_10_10_10_2: (np.uint32, [(0xFFC00000, 22, 1023), (0x003FF000, 12, 1023),
                                               (0x00000FFC, 2, 1023), (0x00000003, 0, 3)], False),
    T.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, [(0x000003FF, 0, 1023), (0x000FFC00, 10, 1023),
                                                   (0x3FF00000, 20, 1023), (0xC0000000, 30, 3)], False),
}
LEGAL_TYPES = set(PLAIN_TYPES) | set(PACKED_TYPES) | {T.GL_BITMAP}
RGB_ONLY = {T.GL_UNSIGNED_BYTE_3_3_2, T.GL_UNSIGNED_BYTE_2_3_3_REV, T.GL_UNSIGNED_SHORT_5_6_5,
            T.GL_UNSIGNED_SHORT_5_6_5_REV}


def elements_per_group(format, type):
    """Elements per pixel: 1 for packed types, else the number of components of `format`."""
    if type in PACKED_TYPES:
        return 1
    if format in (T.GL_RGB, T.GL_BGR):
        return 3
    if format == T.GL_LUMINANCE_ALPHA:
        return 2
    if format in (T.GL_RGBA, T.GL_BGRA):
        return 4
    return 1


def bytes_per_element(type):
    if type == T.GL_BITMAP:
        return 1.0 / 8.0
    if type in PLAIN_TYPES:
        return np.dtype(PLAIN_TYPES[type]).itemsize
    if type in PACKED_TYPES:
        return np.dtype(PACKED_TYPES[type][0]).itemsize
    return 4


def is_index(format):
    return format in (T.GL_COLOR_INDEX, T.GL_STENCIL_INDEX)


def legal_format_for_packed_type(format, type):
    if type not in PACKED_TYPES:
        return True
    if type in RGB_ONLY:
        return format == T.GL_RGB
    return format in (T.GL_RGBA, T.GL_BGRA)


def check_mipmap_args(format, type):
    """libGLU's checkMipmapArgs: 0 or a GLU error code."""
    if format not in LEGAL_FORMATS or type not in LEGAL_TYPES:
        return GLU_INVALID_ENUM
    if format == T.GL_STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if not legal_format_for_packed_type(format, type):
        return GLU_INVALID_OPERATION
    return 0


def compute_log(value):
    """log2 of a power of two, -1 otherwise."""
    value = int(value)
    if value <= 0 or value & (value - 1):
        return -1
    return value.bit_length() - 1


def nearest_power(value):
    """libGLU's nearestPower: the leading power of two, doubled when the next bit is set too
    and nothing else (so 3 -> 4, 6 -> 8, 5 -> 4, 7 -> 4)."""
    value = int(value)
    if value <= 0:
        return -1
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def is_legal_levels(user_level, base_level, max_level, total_levels):
    return not (base_level < 0 or base_level < user_level or max_level < base_level
                or total_levels < max_level)


# ---------------------------------------------------------------------------------------------
# GL state and data

PACK_NAMES = ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "LSB_FIRST", "SWAP_BYTES",
              "SKIP_IMAGES", "IMAGE_HEIGHT")
_DEFAULTS = {"ALIGNMENT": 4}


def _get_int(pname, default):
    try:
        v = gl.glGetIntegerv(pname)
    except Exception:               # a GL without this query: use the GL default
        return default
    if v is None:
        return default
    return int(np.ravel(v)[0])


def retrieve_store_modes(three_d=False):
    """GL_UNPACK_* and GL_PACK_* as two dicts (ALIGNMENT, ROW_LENGTH, ...)."""
    names = PACK_NAMES if three_d else PACK_NAMES[:6]
    unpack = {n: _get_int(getattr(T, "GL_UNPACK_" + n), _DEFAULTS.get(n, 0)) for n in names}
    pack = {n: _get_int(getattr(T, "GL_PACK_" + n), _DEFAULTS.get(n, 0)) for n in names}
    for d in (unpack, pack):
        d.setdefault("SKIP_IMAGES", 0)
        d.setdefault("IMAGE_HEIGHT", 0)
        if d["ALIGNMENT"] not in (1, 2, 4, 8):
            d["ALIGNMENT"] = 4
    return unpack, pack


def _restore_unpack(psm):
    gl.glPixelStorei(T.GL_UNPACK_ALIGNMENT, psm["ALIGNMENT"])
    gl.glPixelStorei(T.GL_UNPACK_SKIP_ROWS, psm["SKIP_ROWS"])
    gl.glPixelStorei(T.GL_UNPACK_SKIP_PIXELS, psm["SKIP_PIXELS"])
    gl.glPixelStorei(T.GL_UNPACK_ROW_LENGTH, psm["ROW_LENGTH"])
    gl.glPixelStorei(T.GL_UNPACK_SWAP_BYTES, psm["SWAP_BYTES"])


def _type_dtype(type):
    if type in PLAIN_TYPES:
        return np.dtype(PLAIN_TYPES[type])
    if type in PACKED_TYPES:
        return np.dtype(PACKED_TYPES[type][0])
    return np.dtype(np.uint8)


def as_bytes(data, type):
    """The user's pixel data as a uint8 array (raw bytes, native byte order)."""
    if data is None:
        raise ValueError("image data is None")
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), dtype=np.uint8)
    if isinstance(data, np.ndarray):
        # as PyOpenGL passes an array to GLU: its memory, whatever its dtype
        if data.dtype == object:
            raise TypeError("image data must be numeric, got objects")
        return np.frombuffer(np.ascontiguousarray(data).tobytes(), dtype=np.uint8)
    arr = np.asarray(data, dtype=_type_dtype(type))      # nested sequences: values of `type`
    return np.frombuffer(arr.tobytes(), dtype=np.uint8)


def _rowsize(groups_per_line, group_size, alignment):
    rowsize = groups_per_line * group_size
    padding = rowsize % alignment
    if padding:
        rowsize += alignment - padding
    return rowsize


def _need(buf, nbytes):
    """Zero-extend a short buffer (libGLU would read past it; we read zeros)."""
    if buf.size >= nbytes:
        return buf
    out = np.zeros(nbytes, dtype=np.uint8)
    out[:buf.size] = buf
    return out


def _elements(buf, start, count, dtype, swap):
    """`count` elements of `dtype` from byte offset `start` (byte-swapped if asked)."""
    dt = np.dtype(dtype)
    raw = _need(buf, start + count * dt.itemsize)[start:start + count * dt.itemsize]
    vals = raw.view(dt).copy() if raw.size else np.zeros(0, dt)
    if swap and dt.itemsize > 1:
        vals = vals.byteswap()
    return vals


# ---------------------------------------------------------------------------------------------
# The 16-bit working image of gluScaleImage / gluBuild1DMipmaps (fill_image / empty_image)

def _trunc_to_u16(x):
    """C float/double -> GLushort on x86-64 (through int32, keep the low 16 bits)."""
    x = np.asarray(x, dtype=np.float64)
    ok = (x > -2147483649.0) & (x < 2147483648.0)
    i = np.where(ok, np.trunc(np.where(ok, x, 0.0)), -2147483648.0).astype(np.int64)
    return (i & 0xFFFF).astype(np.uint16)


def extract_packed(type, vals, swap=False):
    """Packed pixels -> float32 components, (float)bits / max in double, as libGLU's extract*."""
    _, comps, _ = PACKED_TYPES[type]
    v = vals.astype(np.uint64)
    out = np.empty((v.size, len(comps)), dtype=f32)
    for c, (mask, shift, maxv) in enumerate(comps):
        bits = (v & mask) >> shift
        out[:, c] = (bits.astype(f32).astype(np.float64) / float(maxv)).astype(f32)
    return out


def shove_packed(type, comps_f32):
    """float32 components (n, ncomp) -> packed pixel values, libGLU's shove* rounding."""
    dtype, comps, double_mult = PACKED_TYPES[type]
    c = np.asarray(comps_f32, dtype=f32)
    out = np.zeros(c.shape[0], dtype=np.uint64)
    for k, (mask, shift, maxv) in enumerate(comps):
        if maxv == 1:                            # the 1-bit alpha: (comp) + 0.5
            scaled = c[:, k].astype(np.float64)
        elif double_mult:
            scaled = c[:, k].astype(np.float64) * float(maxv)
        else:
            scaled = (c[:, k] * f32(maxv)).astype(np.float64)
        q = np.trunc(scaled + 0.5)
        q = np.where(np.isfinite(q), q, 0.0)
        q = np.clip(q, 0, 2 ** 32 - 1).astype(np.uint64)
        if dtype == np.uint8:                    # cast to GLubyte before shifting
            q &= 0xFF
        elif dtype == np.uint16:
            q &= 0xFFFF
        out |= (q << np.uint64(shift)) & np.uint64(mask)
    return out.astype(dtype)


def fill_image(psm, width, height, format, type, data):
    """User pixels -> libGLU's working image of GLushort, shape (height*width*components,)."""
    buf = as_bytes(data, type)
    index = is_index(format)
    components = elements_per_group(format, type)
    groups_per_line = psm["ROW_LENGTH"] if psm["ROW_LENGTH"] > 0 else width
    if type == T.GL_BITMAP:
        rowsize = _rowsize((groups_per_line * components + 7) // 8, 1, psm["ALIGNMENT"])
        start = psm["SKIP_ROWS"] * rowsize + (psm["SKIP_PIXELS"] * components // 8)
        buf = _need(buf, start + rowsize * height)
        out = np.zeros((height, width * components), dtype=np.uint16)
        bit0 = (psm["SKIP_PIXELS"] * components) % 8
        for i in range(height):
            nbytes = (bit0 + width * components + 7) // 8
            seg = _need(buf, start + i * rowsize + nbytes)[start + i * rowsize:start + i * rowsize + nbytes]
            bits = np.unpackbits(seg, bitorder="little" if psm["LSB_FIRST"] else "big")
            row = bits[bit0:bit0 + width * components]
            row = np.pad(row, (0, width * components - row.size))
            out[i] = np.where(row != 0, 1 if index else 65535, 0)
        return out.reshape(-1)
    element_size = bytes_per_element(type)
    group_size = element_size * components
    swap = psm["SWAP_BYTES"] and element_size > 1
    rowsize = _rowsize(groups_per_line, group_size, psm["ALIGNMENT"])
    start = psm["SKIP_ROWS"] * rowsize + psm["SKIP_PIXELS"] * group_size
    rows = []
    for i in range(height):
        rows.append(_elements(buf, start + i * rowsize, width * components, _type_dtype(type), swap))
    v = np.concatenate(rows) if rows else np.zeros(0, _type_dtype(type))
    if type in PACKED_TYPES:
        comps = extract_packed(type, v)
        return (comps * f32(65535)).astype(np.float64).astype(np.int64).astype(np.uint16).reshape(-1)
    if index:
        if type == T.GL_FLOAT:
            return _trunc_to_u16(v)
        return (v.astype(np.int64) & 0xFFFF).astype(np.uint16)
    if type == T.GL_UNSIGNED_BYTE:
        return v.astype(np.uint16) * np.uint16(257)
    if type == T.GL_BYTE:
        return ((v.astype(np.int64) * 516) & 0xFFFF).astype(np.uint16)
    if type == T.GL_UNSIGNED_SHORT:
        return v.astype(np.uint16)
    if type == T.GL_SHORT:
        return ((v.astype(np.int64) * 2) & 0xFFFF).astype(np.uint16)
    if type == T.GL_UNSIGNED_INT:
        return (v >> np.uint32(16)).astype(np.uint16)
    if type == T.GL_INT:
        return ((v.astype(np.int64) >> 15) & 0xFFFF).astype(np.uint16)
    # GL_FLOAT: 65535 * f in float, then to GLushort
    with np.errstate(all="ignore"):
        return _trunc_to_u16((f32(65535) * v.astype(f32)).astype(np.float64))


def empty_image(psm, width, height, format, type, image, out=None):
    """libGLU's working image (GLushort) -> user pixels in `type` with the GL_PACK_* modes.

    Writes into `out` (a writable buffer / array) when given, else returns a new bytearray.
    """
    index = is_index(format)
    components = elements_per_group(format, type)
    groups_per_line = psm["ROW_LENGTH"] if psm["ROW_LENGTH"] > 0 else width
    img = np.asarray(image, dtype=np.uint16).reshape(-1)
    if type == T.GL_BITMAP:
        rowsize = _rowsize((groups_per_line * components + 7) // 8, 1, psm["ALIGNMENT"])
        start = psm["SKIP_ROWS"] * rowsize + (psm["SKIP_PIXELS"] * components // 8)
        total = start + rowsize * height
        dest = _dest(out, total)
        bit0 = (psm["SKIP_PIXELS"] * components) % 8
        order = "little" if psm["LSB_FIRST"] else "big"
        for i in range(height):
            row = img[i * width * components:(i + 1) * width * components]
            on = (row & 1) if index else (row > 32767)
            seg = dest[start + i * rowsize:start + (i + 1) * rowsize]
            bits = np.unpackbits(seg.copy(), bitorder=order)
            bits[bit0:bit0 + on.size] = on.astype(np.uint8)
            seg[:] = np.packbits(bits, bitorder=order)[:seg.size]
        return _finish(out, dest)
    element_size = bytes_per_element(type)
    group_size = element_size * components
    swap = psm["SWAP_BYTES"] and element_size > 1
    rowsize = _rowsize(groups_per_line, group_size, psm["ALIGNMENT"])
    start = psm["SKIP_ROWS"] * rowsize + psm["SKIP_PIXELS"] * group_size
    dest = _dest(out, start + rowsize * (height - 1) + width * group_size if height else 0)
    if type in PACKED_TYPES:
        ncomp = len(PACKED_TYPES[type][1])
        comps = (img.reshape(-1, ncomp).astype(np.float64) / 65535.0).astype(f32)
        vals = shove_packed(type, comps)
    elif index:
        dt = _type_dtype(type)
        vals = img.astype(dt) if type != T.GL_FLOAT else img.astype(np.float32)
    elif type == T.GL_UNSIGNED_BYTE:
        vals = (img >> 8).astype(np.uint8)
    elif type == T.GL_BYTE:
        vals = (img >> 9).astype(np.int8)
    elif type == T.GL_UNSIGNED_SHORT:
        vals = img
    elif type == T.GL_SHORT:
        vals = (img >> 1).astype(np.int16)
    elif type == T.GL_UNSIGNED_INT:
        vals = img.astype(np.uint32) * np.uint32(65537)
    elif type == T.GL_INT:
        vals = ((img.astype(np.uint32) * np.uint32(65537)) // np.uint32(2)).astype(np.int32)
    else:
        vals = img.astype(f32) / f32(65535.0)
    vals = np.ascontiguousarray(vals)
    if swap:
        vals = vals.byteswap()
    raw = vals.view(np.uint8)
    per_row = width * group_size
    for i in range(height):
        dest[start + i * rowsize:start + i * rowsize + per_row] = raw[i * per_row:(i + 1) * per_row]
    return _finish(out, dest)


def _dest(out, nbytes):
    if out is None:
        return np.zeros(nbytes, dtype=np.uint8)
    view = np.frombuffer(out, dtype=np.uint8) if not isinstance(out, np.ndarray) \
        else out.reshape(-1).view(np.uint8)
    if view.size < nbytes:
        raise ValueError("dataout holds %d bytes, %d needed" % (view.size, nbytes))
    return view


def _finish(out, dest):
    return bytearray(dest.tobytes()) if out is None else out


# ---------------------------------------------------------------------------------------------
# Halving in the user's type (halveImage_<type>, halve1Dimage_<type>, halveImagePackedPixel)

def _c_div(a, b):
    """C integer division (truncates toward zero)."""
    q = np.abs(a) // b
    return np.where(a < 0, -q, q)


def _to_int32_c(x):
    """C double -> GLint on x86-64: out of range gives INT_MIN."""
    ok = (x > -2147483649.0) & (x < 2147483648.0)
    return np.where(ok, np.trunc(np.where(ok, x, 0.0)), -2147483648.0).astype(np.int32)


def _to_uint32_c(x):
    ok = (x > -1.0) & (x < 4294967296.0)
    return np.where(ok, np.trunc(np.where(ok, x, 0.0)), 0.0).astype(np.uint32)


def halve(type, vals, width, height, cmpts):
    """One halving step of libGLU's Build2D path on a tight (height, width, cmpts) image of
    the user's type (packed types: (height, width) of packed values)."""
    v = vals.reshape(height, width, -1)
    if width == 1 or height == 1:
        if height == 1:
            a, b = v[0, 0:(width // 2) * 2:2], v[0, 1:(width // 2) * 2:2]
        else:
            a, b = v[0:(height // 2) * 2:2, 0], v[1:(height // 2) * 2:2, 0]
        pairs = (a, b)
        quads = None
    else:
        h2, w2 = height // 2, width // 2
        quads = (v[0:2 * h2:2, 0:2 * w2:2], v[0:2 * h2:2, 1:2 * w2:2],
                 v[1:2 * h2:2, 0:2 * w2:2], v[1:2 * h2:2, 1:2 * w2:2])
    if type in PACKED_TYPES:
        parts = pairs if quads is None else quads
        ex = [extract_packed(type, p.reshape(-1)) for p in parts]
        tot = np.zeros_like(ex[0])
        for e in ex:
            tot = tot + e
        tot = tot / f32(len(ex))
        return shove_packed(type, tot)
    if quads is None:
        a, b = (p.astype(np.int64) if type not in (T.GL_FLOAT, T.GL_UNSIGNED_INT, T.GL_INT)
                else p for p in pairs)
        if type in (T.GL_UNSIGNED_BYTE, T.GL_BYTE, T.GL_UNSIGNED_SHORT, T.GL_SHORT):
            out = _c_div(a + b, 2)
        elif type == T.GL_UNSIGNED_INT:
            out = _to_uint32_c((a.astype(np.float64) + b.astype(np.float64)) / 2.0)
        elif type == T.GL_INT:          # libGLU reads these as GLuint (sic)
            s = a.view(np.uint32).astype(f32) + b.view(np.uint32).astype(f32)
            out = _to_int32_c(s.astype(np.float64) / 2.0)
        else:
            out = ((a + b).astype(np.float64) / 2.0).astype(f32)
        return out.astype(PLAIN_TYPES[type]).reshape(-1)
    a, b, c, d = quads
    if type in (T.GL_UNSIGNED_BYTE, T.GL_BYTE, T.GL_UNSIGNED_SHORT, T.GL_SHORT):
        s = a.astype(np.int64) + b + c + d + 2
        out = _c_div(s, 4)
    elif type == T.GL_UNSIGNED_INT:
        s = a.astype(np.float64) + b + c + d
        out = _to_uint32_c(s / 4 + 0.5)
    elif type == T.GL_INT:
        s = ((a.astype(f32) + b.astype(f32)) + c.astype(f32)) + d.astype(f32)
        out = _to_int32_c((s / f32(4)).astype(np.float64) + 0.5)
    else:
        out = (((a + b) + c) + d) / f32(4)
    return out.astype(PLAIN_TYPES[type]).reshape(-1)


def scale_typed(type, vals, width_in, height_in, cmpts, ystride_elems, width_out, height_out):
    """scale_internal_<type> / scaleInternalPackedPixel from the user's (strided) image.

    vals: the elements of the user's image from its first pixel (row stride ystride_elems
    elements). Returns a tight image of width_out x height_out in the user's type.
    """
    from softgl.GLU._mipmap_kernels import scale_box
    if width_in == width_out * 2 and height_in == height_out * 2:
        rows = [vals[i * ystride_elems:i * ystride_elems + width_in * cmpts] for i in range(height_in)]
        return halve(type, np.concatenate(rows), width_in, height_in, cmpts)
    if type in PACKED_TYPES:
        ncomp = len(PACKED_TYPES[type][1])
        comps = extract_packed(type, vals).reshape(-1)
        res = scale_box(comps, width_in, height_in, ncomp, ncomp, ystride_elems * ncomp,
                        width_out, height_out, False)
        return shove_packed(type, res.reshape(-1, ncomp))
    fv = vals.astype(f32)
    res = scale_box(fv, width_in, height_in, cmpts, cmpts, ystride_elems, width_out, height_out,
                    True)
    if type == T.GL_FLOAT:
        return res
    with np.errstate(all="ignore"):
        r = res.astype(np.float64)
        if type == T.GL_UNSIGNED_INT:
            return _to_uint32_c(r)
        i32 = _to_int32_c(r)
        return i32.astype(PLAIN_TYPES[type])       # wraps like C's int -> narrower type


# ---------------------------------------------------------------------------------------------
# closestFit (the proxy-texture probe)

def closest_fit(target, width, height, internal_format, format, type, depth=None):
    """libGLU's size choice: nearest powers of two, halved until a proxy texture fits."""
    wp, hp = nearest_power(width), nearest_power(height)
    dp = nearest_power(depth) if depth is not None else None
    try:
        version = gl.glGetString(T.GL_VERSION)
        ok = version is not None and float((version.decode() if isinstance(version, bytes)
                                            else str(version)).split()[0][:3]) >= 1.1
    except Exception:
        ok = False
    if ok:
        try:
            while True:
                w1 = wp >> 1 if wp > 1 else wp
                h1 = hp >> 1 if hp > 1 else hp
                d1 = (dp >> 1 if dp > 1 else dp) if dp is not None else None
                if depth is not None:
                    proxy = T.GL_PROXY_TEXTURE_3D
                    gl.glTexImage3D(proxy, 1, internal_format, w1, h1, d1, 0, format, type, None)
                elif target in (T.GL_TEXTURE_2D, T.GL_PROXY_TEXTURE_2D):
                    proxy = T.GL_PROXY_TEXTURE_2D
                    gl.glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format, type, None)
                elif target in (T.GL_TEXTURE_CUBE_MAP_POSITIVE_X, T.GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
                                T.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, T.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
                                T.GL_TEXTURE_CUBE_MAP_POSITIVE_Z, T.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z):
                    proxy = T.GL_PROXY_TEXTURE_CUBE_MAP
                    gl.glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format, type, None)
                else:
                    proxy = T.GL_PROXY_TEXTURE_1D
                    gl.glTexImage1D(proxy, 1, internal_format, w1, 0, format, type, None)
                pw = gl.glGetTexLevelParameteriv(proxy, 1, T.GL_TEXTURE_WIDTH)
                if pw is None:
                    raise LookupError("no proxy textures")
                if int(np.ravel(pw)[0]) != 0:
                    return wp, hp, dp
                if wp == 1 and hp == 1 and (dp is None or dp == 1):
                    break
                wp, hp, dp = w1, h1, d1
        except LookupError:
            pass
        except Exception:
            pass
    maxsize = _get_int(T.GL_MAX_3D_TEXTURE_SIZE if depth is not None else T.GL_MAX_TEXTURE_SIZE,
                       1 << 30)
    wp, hp = min(nearest_power(width), maxsize), min(nearest_power(height), maxsize)
    dp = min(nearest_power(depth), maxsize) if depth is not None else None
    return wp, hp, dp


# ---------------------------------------------------------------------------------------------
# Level upload with row padding (libGLU pads every level's rows to the unpack alignment)

def _padded(raw_tight, width, height, group_size, alignment):
    rowsize = width * group_size
    pad = rowsize % alignment
    if pad == 0:
        return raw_tight.tobytes()
    new_row = rowsize + alignment - pad
    out = np.zeros((height, new_row), dtype=np.uint8)
    out[:, :rowsize] = raw_tight.reshape(height, rowsize)
    return out.tobytes()


def _as_raw(values):
    return np.ascontiguousarray(values).view(np.uint8).reshape(-1)


# ---------------------------------------------------------------------------------------------
# gluScaleImage

def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout,
                  dataout=None):
    """Scale an image with libGLU's box filter (through its 16-bit working image).

    Writes the result into `dataout` (a writable buffer or NumPy array, as with PyOpenGL)
    and returns 0 or a GLU error code. With dataout=None the scaled image is returned as a
    bytearray instead (a GLUError is raised on an error code).
    """
    from softgl.GLU.errors import GLUError, gluErrorString
    from softgl.GLU._mipmap_kernels import scale_ushort
    widthin, heightin, widthout, heightout = int(widthin), int(heightin), int(widthout), int(heightout)
    rc = 0
    if widthin == 0 or heightin == 0 or widthout == 0 or heightout == 0:
        return bytearray() if dataout is None else 0
    if widthin < 0 or heightin < 0 or widthout < 0 or heightout < 0:
        rc = GLU_INVALID_VALUE
    elif format not in LEGAL_FORMATS or typein not in LEGAL_TYPES or typeout not in LEGAL_TYPES:
        rc = GLU_INVALID_ENUM
    elif not legal_format_for_packed_type(format, typein) or \
            not legal_format_for_packed_type(format, typeout):
        rc = GLU_INVALID_OPERATION
    if rc:
        if dataout is None:
            raise GLUError(gluErrorString(rc).decode(), rc)
        return rc
    unpack, pack = retrieve_store_modes()
    before = fill_image(unpack, widthin, heightin, format, typein, datain)
    components = elements_per_group(format, 0)
    if widthin == widthout * 2 and heightin == heightout * 2:
        after = _halve_ushort(before, components, widthin, heightin)
    else:
        after = scale_ushort(before, components, widthin, heightin, widthout, heightout)
    result = empty_image(pack, widthout, heightout, format, typeout, after, dataout)
    return result if dataout is None else 0


def _halve_ushort(img, components, width, height):
    """libGLU's halveImage on the 16-bit working image: (a + b + c + d + 2) / 4."""
    v = img.reshape(height, width, components).astype(np.int64)
    s = v[0::2, 0::2] + v[0::2, 1::2] + v[1::2, 0::2] + v[1::2, 1::2] + 2
    return (s // 4).astype(np.uint16).reshape(-1)


# ---------------------------------------------------------------------------------------------
# 1D mipmaps (libGLU builds them on the 16-bit working image)

def _build_ushort_levels(target, internal_format, width, height, wp2, hp2, format, type,
                         user_level, base_level, max_level, data, one_d):
    from softgl.GLU._mipmap_kernels import scale_ushort
    levels = max(compute_log(wp2), compute_log(hp2)) + user_level
    unpack, _ = retrieve_store_modes()
    image = fill_image(unpack, width, height, format, type, data)
    cmpts = elements_per_group(format, type)
    if type in PACKED_TYPES:
        cmpts = len(PACKED_TYPES[type][1])
    gl.glPixelStorei(T.GL_UNPACK_ALIGNMENT, 2)
    gl.glPixelStorei(T.GL_UNPACK_SKIP_ROWS, 0)
    gl.glPixelStorei(T.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(T.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(T.GL_UNPACK_SWAP_BYTES, 0)
    cur_w, cur_h = width, height
    new_w, new_h = wp2, hp2
    upload_format = format
    for level in range(user_level if one_d else 0, levels + 1):
        if not (cur_w == new_w and cur_h == new_h):
            if not one_d and cur_w == new_w * 2 and cur_h == new_h * 2:
                image = _halve_ushort(image, cmpts, cur_w, cur_h)
            else:
                image = scale_ushort(image, cmpts, cur_w, cur_h, new_w, new_h)
            cur_w, cur_h = new_w, new_h
        if (not one_d) or (base_level <= level <= max_level):
            payload = image.astype(np.uint16).tobytes()
            if one_d:
                gl.glTexImage1D(target, level, internal_format, cur_w, 0, upload_format,
                                T.GL_UNSIGNED_SHORT, payload)
            else:
                gl.glTexImage2D(target, level, internal_format, cur_w, cur_h, 0, upload_format,
                                T.GL_UNSIGNED_SHORT, payload)
        if new_w > 1:
            new_w //= 2
        if new_h > 1:
            new_h //= 2
    _restore_unpack(unpack)
    return 0


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, userLevel, baseLevel,
                           maxLevel, data):
    """Build levels baseLevel..maxLevel of a 1D mipmap whose width is a power of two."""
    rc = check_mipmap_args(format, type)
    if rc:
        return rc
    width = int(width)
    if width < 1:
        return GLU_INVALID_VALUE
    levels = compute_log(width) + int(userLevel)
    if not is_legal_levels(int(userLevel), int(baseLevel), int(maxLevel), levels):
        return GLU_INVALID_VALUE
    return _build_ushort_levels(target, internalFormat, width, 1, width, 1, format, type,
                                int(userLevel), int(baseLevel), int(maxLevel), data, True)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """Build and upload a complete 1D mipmap (any width; scaled to a power of two)."""
    rc = check_mipmap_args(format, type)
    if rc:
        return rc
    width = int(width)
    if width < 1:
        return GLU_INVALID_VALUE
    wp2, _, _ = closest_fit(target, width, 1, internalFormat, format, type)
    return _build_ushort_levels(target, internalFormat, width, 1, wp2, 1, format, type,
                                0, 0, compute_log(wp2), data, True)


# ---------------------------------------------------------------------------------------------
# 2D mipmaps

def _build2d_core(target, internal_format, width, height, wp2, hp2, format, type, user_level,
                  base_level, max_level, data):
    if type == T.GL_BITMAP:
        return _build_ushort_levels(target, internal_format, width, height, wp2, hp2, format,
                                    type, 0, 0, 1 << 30, data, False)
    levels = max(compute_log(wp2), compute_log(hp2)) + user_level
    unpack, _ = retrieve_store_modes()
    cmpts = elements_per_group(format, type)
    element_size = bytes_per_element(type)
    group_size = element_size * cmpts
    swap = bool(unpack["SWAP_BYTES"]) and element_size > 1
    groups_per_line = unpack["ROW_LENGTH"] if unpack["ROW_LENGTH"] > 0 else width
    rowsize = _rowsize(groups_per_line, group_size, unpack["ALIGNMENT"])
    start = unpack["SKIP_ROWS"] * rowsize + unpack["SKIP_PIXELS"] * group_size
    buf = as_bytes(data, type)
    dtype = _type_dtype(type)
    ystride = rowsize // element_size
    # the user's image from its first pixel, rows ystride elements apart
    count = ystride * (height - 1) + width * cmpts
    user_vals = _elements(buf, start, count, dtype, swap)

    gl.glPixelStorei(T.GL_UNPACK_SKIP_ROWS, 0)
    gl.glPixelStorei(T.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(T.GL_UNPACK_ROW_LENGTH, 0)
    level = user_level
    new_w, new_h = wp2, hp2
    if width == new_w and height == new_h:
        if base_level <= level <= max_level:
            gl.glPixelStorei(T.GL_UNPACK_ROW_LENGTH, unpack["ROW_LENGTH"])
            user_raw = _need(buf, start + rowsize * height)[start:]
            gl.glTexImage2D(target, level, internal_format, width, height, 0, format, type,
                            user_raw.tobytes())
        gl.glPixelStorei(T.GL_UNPACK_ROW_LENGTH, 0)
        if levels == 0:
            _restore_unpack(unpack)
            return 0
        tight = np.concatenate([user_vals[i * ystride:i * ystride + width * cmpts]
                                for i in range(height)])
        src = halve(type, tight, width, height, cmpts)
        new_w, new_h = max(width // 2, 1), max(height // 2, 1)
        level = user_level + 1
    else:
        src = scale_typed(type, user_vals, width, height, cmpts, ystride, new_w, new_h)
        level = user_level
    gl.glPixelStorei(T.GL_UNPACK_SWAP_BYTES, 0)
    alignment = unpack["ALIGNMENT"]
    if base_level <= level <= max_level:
        gl.glTexImage2D(target, level, internal_format, new_w, new_h, 0, format, type,
                        _padded(_as_raw(src), new_w, new_h, group_size, alignment))
    level += 1
    while level <= levels:
        src = halve(type, src, new_w, new_h, cmpts)
        if new_w > 1:
            new_w //= 2
        if new_h > 1:
            new_h //= 2
        if base_level <= level <= max_level:
            gl.glTexImage2D(target, level, internal_format, new_w, new_h, 0, format, type,
                            _padded(_as_raw(src), new_w, new_h, group_size, alignment))
        level += 1
    _restore_unpack(unpack)
    return 0


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, userLevel,
                           baseLevel, maxLevel, data):
    """Build levels baseLevel..maxLevel of a 2D mipmap from a power-of-two image."""
    rc = check_mipmap_args(format, type)
    if rc:
        return rc
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    levels = max(compute_log(width), compute_log(height)) + int(userLevel)
    if not is_legal_levels(int(userLevel), int(baseLevel), int(maxLevel), levels):
        return GLU_INVALID_VALUE
    return _build2d_core(target, internalFormat, width, height, width, height, format, type,
                         int(userLevel), int(baseLevel), int(maxLevel), data)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Build and upload a complete 2D mipmap pyramid (any size; scaled to powers of two).

    Returns 0, or GLU_INVALID_VALUE / GLU_INVALID_ENUM / GLU_INVALID_OPERATION.
    """
    rc = check_mipmap_args(format, type)
    if rc:
        return rc
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    wp2, hp2, _ = closest_fit(target, width, height, internalFormat, format, type)
    levels = max(compute_log(wp2), compute_log(hp2))
    return _build2d_core(target, internalFormat, width, height, wp2, hp2, format, type,
                         0, 0, levels, data)


# ---------------------------------------------------------------------------------------------
# 3D mipmaps (same level sizes as libGLU; box filter of this module)

def _box3d(vol, d_out, h_out, w_out):
    """Area-weighted box filter of a (d, h, w, c) float64 volume, separable per axis."""
    def axis_matrix(n_in, n_out):
        edges_in = np.arange(n_in + 1, dtype=np.float64)
        edges_out = np.linspace(0.0, n_in, n_out + 1)
        lo = np.maximum(edges_out[:-1, None], edges_in[None, :-1])
        hi = np.minimum(edges_out[1:, None], edges_in[None, 1:])
        w = np.clip(hi - lo, 0.0, None)
        return w / w.sum(axis=1, keepdims=True)
    out = np.einsum("ad,dhwc->ahwc", axis_matrix(vol.shape[0], d_out), vol)
    out = np.einsum("bh,ahwc->abwc", axis_matrix(vol.shape[1], h_out), out)
    return np.einsum("cw,abwk->abck", axis_matrix(vol.shape[2], w_out), out)


def _to_type(vals, type):
    if type == T.GL_FLOAT:
        return vals.astype(f32)
    info = np.iinfo(PLAIN_TYPES[type])
    return np.clip(np.floor(vals + 0.5), info.min, info.max).astype(PLAIN_TYPES[type])


def _build3d(target, internal_format, width, height, depth, wp2, hp2, dp2, format, type,
             user_level, base_level, max_level, data):
    if type == T.GL_BITMAP:
        return GLU_INVALID_ENUM
    levels = max(compute_log(wp2), compute_log(hp2), compute_log(dp2)) + user_level
    unpack, _ = retrieve_store_modes(three_d=True)
    cmpts = elements_per_group(format, type)
    element_size = bytes_per_element(type)
    group_size = element_size * cmpts
    swap = bool(unpack["SWAP_BYTES"]) and element_size > 1
    groups_per_line = unpack["ROW_LENGTH"] if unpack["ROW_LENGTH"] > 0 else width
    rowsize = _rowsize(groups_per_line, group_size, unpack["ALIGNMENT"])
    rows_per_image = unpack["IMAGE_HEIGHT"] if unpack["IMAGE_HEIGHT"] > 0 else height
    imagesize = rowsize * rows_per_image
    start = (unpack["SKIP_IMAGES"] * imagesize + unpack["SKIP_ROWS"] * rowsize
             + unpack["SKIP_PIXELS"] * group_size)
    buf = as_bytes(data, type)
    dtype = _type_dtype(type)
    slices = []
    for z in range(depth):
        for y in range(height):
            slices.append(_elements(buf, start + z * imagesize + y * rowsize, width * cmpts,
                                    dtype, swap))
    vals = np.concatenate(slices)
    packed = type in PACKED_TYPES
    if packed:
        ncomp = len(PACKED_TYPES[type][1])
        vol = extract_packed(type, vals).astype(np.float64).reshape(depth, height, width, ncomp)
    else:
        vol = vals.astype(np.float64).reshape(depth, height, width, cmpts)

    def encode(v):
        if packed:
            return _as_raw(shove_packed(type, np.clip(v.reshape(-1, v.shape[-1]), 0, 1)))
        return _as_raw(_to_type(v, type))

    for name in ("SKIP_ROWS", "SKIP_PIXELS", "ROW_LENGTH", "SKIP_IMAGES", "IMAGE_HEIGHT"):
        gl.glPixelStorei(getattr(T, "GL_UNPACK_" + name), 0)
    gl.glPixelStorei(T.GL_UNPACK_SWAP_BYTES, 0)
    gl.glPixelStorei(T.GL_UNPACK_ALIGNMENT, 1)
    w, h, d = wp2, hp2, dp2
    cur = vol if (w, h, d) == (width, height, depth) else _box3d(vol, d, h, w)
    for level in range(user_level, levels + 1):
        if base_level <= level <= max_level:
            gl.glTexImage3D(target, level, internal_format, w, h, d, 0, format, type,
                            encode(cur).tobytes())
        nw, nh, nd = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
        if (nw, nh, nd) != (w, h, d):
            cur = _box3d(cur, nd, nh, nw)
        w, h, d = nw, nh, nd
    _restore_unpack(unpack)
    for name in ("SKIP_IMAGES", "IMAGE_HEIGHT"):
        gl.glPixelStorei(getattr(T, "GL_UNPACK_" + name), unpack[name])
    return 0


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format, type,
                           userLevel, baseLevel, maxLevel, data):
    """Build levels baseLevel..maxLevel of a 3D mipmap from a power-of-two volume."""
    rc = check_mipmap_args(format, type)
    if rc:
        return rc
    width, height, depth = int(width), int(height), int(depth)
    if width < 1 or height < 1 or depth < 1:
        return GLU_INVALID_VALUE
    if type == T.GL_BITMAP:
        return GLU_INVALID_ENUM
    levels = max(compute_log(width), compute_log(height), compute_log(depth)) + int(userLevel)
    if not is_legal_levels(int(userLevel), int(baseLevel), int(maxLevel), levels):
        return GLU_INVALID_VALUE
    return _build3d(target, internalFormat, width, height, depth, width, height, depth, format,
                    type, int(userLevel), int(baseLevel), int(maxLevel), data)


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type, data):
    """Build and upload a complete 3D mipmap (any size; scaled to powers of two)."""
    rc = check_mipmap_args(format, type)
    if rc:
        return rc
    width, height, depth = int(width), int(height), int(depth)
    if width < 1 or height < 1 or depth < 1:
        return GLU_INVALID_VALUE
    if type == T.GL_BITMAP:
        return GLU_INVALID_ENUM
    wp2, hp2, dp2 = closest_fit(target, width, height, internalFormat, format, type, depth)
    levels = max(compute_log(wp2), compute_log(hp2), compute_log(dp2))
    return _build3d(target, internalFormat, width, height, depth, wp2, hp2, dp2, format, type,
                    0, 0, levels, data)
