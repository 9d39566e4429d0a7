"""Texturing (§3.8, §2.11.4, §6.1.3-§6.1.4): texture objects, images, parameters, the
texture environment and texture coordinate generation, with PyOpenGL's conventions.

* glGenTextures(1) returns one name (a NumPy uint32), glGenTextures(n) an array;
  glDeleteTextures / glAreTexturesResident / glPrioritizeTextures take the Pythonic
  (array) or the C-style (n, array) form.
* Image data (glTexImage*, glTexSubImage*) is bytes, a NumPy array (converted value by
  value to the type's element type, as PyOpenGL does), a sequence of numbers, or None,
  read with the glPixelStore unpack modes; glGetTexImage returns bytes for
  GL_UNSIGNED_BYTE / GL_BYTE and an array of shape (width, height[, depth][, comps])
  otherwise, like glReadPixels.
* Inside glNewList a glTexImage / glTexSubImage call is unpacked at once and recorded
  with its texels (§5.4: client state is captured at compile time); proxy targets run
  immediately.
* Errors are the ones Mesa gives: GL_INVALID_ENUM for a bad target, format, type or
  parameter name/value, GL_INVALID_VALUE for a bad level, border, size or internal
  format, GL_INVALID_OPERATION for a format/type or depth/colour mismatch or a sub-image
  of an undefined level.  Compressed images: no compressed formats are supported
  (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0), so every glCompressedTex* call is
  GL_INVALID_ENUM.
"""
import itertools
import math
import weakref

import numpy as np

from softgl.engine import context as _cx
from softgl.engine import display_list as _dl
from softgl.engine import pixels as PX
from softgl.engine import state as S
from softgl.engine import teximage as TI
from softgl.GL import constants as C
from softgl.GL import state_queries as _sq
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                command, fail, touch, values)

__all__ = []


def _export(*funcs):
    for f in funcs:
        __all__.append(f.__name__)


GL_TEXTURE_MAX_ANISOTROPY_EXT = C.GL_TEXTURE_MAX_ANISOTROPY
GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT = C.GL_MAX_TEXTURE_MAX_ANISOTROPY
__all__ += ["GL_TEXTURE_MAX_ANISOTROPY_EXT", "GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT"]

TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP)
CUBE_FACES = tuple(C.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6))
PROXY_OF = {C.GL_PROXY_TEXTURE_1D: C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_2D: C.GL_TEXTURE_2D,
            C.GL_PROXY_TEXTURE_3D: C.GL_TEXTURE_3D,
            C.GL_PROXY_TEXTURE_CUBE_MAP: C.GL_TEXTURE_CUBE_MAP}
IMAGE_TARGETS = {1: (C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_1D),
                 2: (C.GL_TEXTURE_2D, C.GL_PROXY_TEXTURE_2D, C.GL_PROXY_TEXTURE_CUBE_MAP)
                 + CUBE_FACES,
                 3: (C.GL_TEXTURE_3D, C.GL_PROXY_TEXTURE_3D)}
MAX_SIZE = {C.GL_TEXTURE_1D: S.MAX_TEXTURE_SIZE, C.GL_TEXTURE_2D: S.MAX_TEXTURE_SIZE,
            C.GL_TEXTURE_3D: S.MAX_3D_TEXTURE_SIZE,
            C.GL_TEXTURE_CUBE_MAP: S.MAX_CUBE_MAP_TEXTURE_SIZE}
COLOR_FORMATS = (C.GL_RED, C.GL_GREEN, C.GL_BLUE, C.GL_ALPHA, C.GL_RGB, C.GL_RGBA, C.GL_BGR,
                 C.GL_BGRA, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, 0x8000)   # 0x8000: ABGR_EXT
MIN_FILTERS = (C.GL_NEAREST, C.GL_LINEAR, C.GL_NEAREST_MIPMAP_NEAREST,
               C.GL_LINEAR_MIPMAP_NEAREST, C.GL_NEAREST_MIPMAP_LINEAR, C.GL_LINEAR_MIPMAP_LINEAR)
WRAP_MODES = (C.GL_REPEAT, C.GL_CLAMP, C.GL_CLAMP_TO_EDGE, C.GL_CLAMP_TO_BORDER,
              C.GL_MIRRORED_REPEAT)
COMPARE_FUNCS = (C.GL_NEVER, C.GL_LESS, C.GL_EQUAL, C.GL_LEQUAL, C.GL_GREATER,
                 C.GL_NOTEQUAL, C.GL_GEQUAL, C.GL_ALWAYS)

# per context: names handed out by glGenTextures, and the proxy texture objects
_generated = weakref.WeakKeyDictionary()
_proxies = weakref.WeakKeyDictionary()


def _names(ctx):
    s = _generated.get(ctx)
    if s is None:
        s = _generated[ctx] = set()
    return s


def proxy_object(ctx, proxy_target):
    d = _proxies.get(ctx)
    if d is None:
        d = _proxies[ctx] = {}
    obj = d.get(proxy_target)
    if obj is None:
        obj = d[proxy_target] = S.TextureObject(0, PROXY_OF[proxy_target])
    return obj


_VERSIONS = itertools.count(1)


def _changed(ctx, obj, images=False):
    # Versions come from one global counter, not per object: the texture stage caches
    # its packed arguments under (id(obj), version, image_version), and a deleted
    # object's id is reused by the next one created, whose per-object counts would
    # repeat the old ones and hit the stale entry (another texture's texels and format).
    obj.version = next(_VERSIONS)
    if images:
        obj.image_version = obj.version
    touch(ctx)


def _name_list(n_or_names, names):
    """The names of the Pythonic (array) or C-style (n, array) call forms."""
    if names is None:
        a = values(n_or_names, dtype=np.int64) if not np.isscalar(n_or_names) else \
            np.array([int(n_or_names)], np.int64)
        return [int(x) for x in a], None
    n = int(n_or_names)
    if n < 0:
        return None, n
    return [int(x) for x in values(names, dtype=np.int64)[:n]], n


# ------------------------------------------------------------------ texture objects
@command(compiled=False)
def glGenTextures(n, textures=None):
    """n new texture names (the lowest unused ones): one NumPy uint32 for n == 1."""
    ctx = _cx.get()
    n = int(n)
    if n < 0:
        fail(GL_INVALID_VALUE, glGenTextures, (n,))
        return None
    used = _names(ctx)
    out = []
    k = 1
    while len(out) < n:
        if k not in used and k not in ctx.textures:
            out.append(k)
        k += 1
    used.update(out)
    arr = np.array(out, np.uint32)
    if textures is not None:
        np.asarray(textures).reshape(-1)[:n] = arr
    return arr[0] if n == 1 else arr


@command()
def glBindTexture(target, texture):
    ctx = _cx.get()
    target, name = int(target), int(texture)
    if target not in TARGETS:
        fail(GL_INVALID_ENUM, glBindTexture, (target, texture))
        return
    if name != 0:
        obj = ctx.textures.get(name)
        if obj is None:
            obj = ctx.textures[name] = S.TextureObject(name, target)
            _names(ctx).add(name)
        elif obj.target != target:
            fail(GL_INVALID_OPERATION, glBindTexture, (target, texture))
            return
    ctx.state.texture_units[ctx.state.active_texture].binding[target] = name
    touch(ctx)


@command(compiled=False)
def glDeleteTextures(n, textures=None):
    ctx = _cx.get()
    names, count = _name_list(n, textures)
    if names is None:
        fail(GL_INVALID_VALUE, glDeleteTextures, (n,))
        return
    for name in names:
        if name <= 0:
            continue
        obj = ctx.textures.pop(name, None)
        _names(ctx).discard(name)
        if obj is not None:
            for unit in ctx.state.texture_units:
                for t, b in unit.binding.items():
                    if b == name:
                        unit.binding[t] = 0
    touch(ctx)


@command(compiled=False)
def glIsTexture(texture):
    """GL_TRUE for the name of a texture object (one that has been bound)."""
    ctx = _cx.get()
    return int(int(texture) in ctx.textures)


@command(compiled=False)
def glAreTexturesResident(*args):
    """All textures are resident: an array of GL_TRUE per name (PyOpenGL's return)."""
    ctx = _cx.get()
    if len(args) == 1:
        names = [int(x) for x in values(args[0], dtype=np.int64)]
    elif len(args) >= 2:
        try:
            n = int(args[0])
            names = [int(x) for x in values(args[1], dtype=np.int64)[:n]]
        except TypeError:
            names = [int(x) for x in values(args[0], dtype=np.int64)]
    else:
        raise TypeError("glAreTexturesResident expects 1 to 3 arguments")
    for name in names:
        if name not in ctx.textures:
            fail(GL_INVALID_VALUE, glAreTexturesResident, args)
            return None
    return np.ones(len(names), np.uint8)


@command()
def glPrioritizeTextures(*args):
    ctx = _cx.get()
    if len(args) == 3:
        n = int(args[0])
        if n < 0:
            fail(GL_INVALID_VALUE, glPrioritizeTextures, args)
            return
        names = values(args[1], dtype=np.int64)[:n]
        prio = values(args[2], dtype=np.float64)[:n]
    elif len(args) == 2:
        names = values(args[0], dtype=np.int64)
        prio = values(args[1], dtype=np.float64)
    else:
        raise TypeError("glPrioritizeTextures expects (textures, priorities) or (n, textures, "
                        "priorities)")
    for name, p in zip(names, prio):
        obj = ctx.textures.get(int(name))
        if obj is not None:
            obj.priority = min(1.0, max(0.0, float(p)))


_export(glGenTextures, glBindTexture, glDeleteTextures, glIsTexture, glAreTexturesResident,
        glPrioritizeTextures)


# ------------------------------------------------------------------ image helpers
def _image_target(ctx, target):
    """(object, face, proxy?) for a glTexImage target."""
    if target in PROXY_OF:
        return proxy_object(ctx, target), 0, True
    if target in CUBE_FACES:
        return ctx.bound_texture(C.GL_TEXTURE_CUBE_MAP), target - CUBE_FACES[0], False
    return ctx.bound_texture(target), 0, False


def _base_target(target):
    if target in PROXY_OF:
        return PROXY_OF[target]
    if target in CUBE_FACES:
        return C.GL_TEXTURE_CUBE_MAP
    return target


def _max_level(target):
    return int(math.log2(MAX_SIZE[_base_target(target)]))


def _check_image(op, dims, target, level, internal_format, sizes, border, fmt, typ, args):
    """The glTexImage checks in Mesa's order; returns (error code or 0, proxy too big)."""
    if target not in IMAGE_TARGETS[dims]:
        return GL_INVALID_ENUM, False
    if level < 0 or level > _max_level(target):
        return GL_INVALID_VALUE, False
    if internal_format not in TI.INTERNAL_FORMATS:
        return GL_INVALID_VALUE, False
    if border not in (0, 1):
        return GL_INVALID_VALUE, False
    for k, s in enumerate(sizes):
        if s - 2 * border < 0 or (k > 0 and dims == 1):
            return GL_INVALID_VALUE, False
    base_t = _base_target(target)
    if base_t == C.GL_TEXTURE_CUBE_MAP and sizes[0] != sizes[1]:
        return GL_INVALID_VALUE, False
    if fmt is not None:
        err = PX.check_format_type(fmt, typ)
        if err:
            return err, False
        if fmt in (C.GL_STENCIL_INDEX, C.GL_COLOR_INDEX, C.GL_INTENSITY):
            return (GL_INVALID_ENUM if fmt == C.GL_INTENSITY else GL_INVALID_OPERATION), False
        is_depth = TI.INTERNAL_FORMATS[internal_format][0] == TI.BASE_DEPTH
        if is_depth != (fmt == C.GL_DEPTH_COMPONENT):
            return GL_INVALID_OPERATION, False
        if is_depth and base_t == C.GL_TEXTURE_3D:
            return GL_INVALID_OPERATION, False
    limit = MAX_SIZE[base_t] >> level
    too_big = any(s - 2 * border > max(limit, 1) for s in sizes)
    if too_big and target not in PROXY_OF:
        return GL_INVALID_VALUE, False
    return 0, too_big


def _store_image(ctx, obj, face, level, internal_format, w, h, d, border, texels, proxy):
    if proxy:
        obj.images[face][level] = TI.TextureImage(internal_format, w, h, d, border, texels)
        return
    obj.images[face][level] = TI.TextureImage(internal_format, w, h, d, border, texels)
    if obj.generate_mipmap and level == obj.base_level:
        TI.generate_mipmaps(obj, face)
    _changed(ctx, obj, images=True)


def _tight_store():
    st = S.PixelStore()
    st.alignment = 1
    return st


def _record_image(func, args, pixels_index, store, fmt, typ, sizes):
    """Inside glNewList: unpack the client image now and record the call with tightly
    packed elements (returns True when the call was recorded and must not run now)."""
    rec = _dl.recording()
    if rec is None:
        return False
    args = list(args)
    data = args[pixels_index]
    if data is not None and fmt in PX.FORMAT_COMPONENTS and typ in PX.ALL_TYPES and typ != C.GL_BITMAP:
        w, h, d = (list(sizes) + [1, 1])[:3]
        try:
            elems = PX.unpack_elements(store, w, h, d, fmt, typ, data)
            args[pixels_index] = np.ascontiguousarray(elems).tobytes()
        except (ValueError, TypeError):
            pass
        else:
            rec.record_call(_TIGHT[func], tuple(args))
            if rec.execute:
                _TIGHT[func](*args)
            return True
    rec.record_call(func, tuple(args))
    if rec.execute:
        func(*args)
    return True


def _tex_image(op, dims, target, level, internal_format, sizes, border, fmt, typ, pixels,
               store=None):
    ctx = _cx.get()
    st = ctx.state
    target, level, border = int(target), int(level), int(border)
    internal_format, fmt, typ = int(internal_format), int(fmt), int(typ)
    sizes = [int(s) for s in sizes]
    args = (target, level, internal_format) + tuple(sizes) + (border, fmt, typ)
    err, too_big = _check_image(op, dims, target, level, internal_format, sizes, border, fmt,
                                typ, args)
    if err:
        fail(err, op, args)
        return
    obj, face, proxy = _image_target(ctx, target)
    w = sizes[0]
    h = sizes[1] if dims >= 2 else 1
    d = sizes[2] if dims == 3 else 1
    if proxy:
        if too_big:
            obj.images[face].pop(level, None)
            obj._proxy_failed = getattr(obj, "_proxy_failed", set()) | {level}
            return
        getattr(obj, "_proxy_failed", set()).discard(level)
        _store_image(ctx, obj, face, level, internal_format, w, h, d, border,
                     np.zeros((1, 1, 1, 4), np.uint8), True)
        return
    texels = TI.client_texels(store or st.unpack, st, w, h, d, fmt, typ, pixels,
                              internal_format)
    _store_image(ctx, obj, face, level, internal_format, w, h, d, border, texels, False)


@command(compiled=False)
def glTexImage1D(target, level, internalformat, width, border, format, type, pixels):
    if int(target) not in PROXY_OF and _record_image(
            glTexImage1D, (target, level, internalformat, width, border, format, type, pixels),
            7, _cx.get().state.unpack, int(format), int(type), (int(width),)):
        return
    _tex_image(glTexImage1D, 1, target, level, internalformat, (width,), border, format, type,
               pixels)


@command(compiled=False)
def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels):
    if int(target) not in PROXY_OF and _record_image(
            glTexImage2D, (target, level, internalformat, width, height, border, format, type,
                           pixels), 8, _cx.get().state.unpack, int(format), int(type),
            (int(width), int(height))):
        return
    _tex_image(glTexImage2D, 2, target, level, internalformat, (width, height), border, format,
               type, pixels)


@command(compiled=False)
def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type,
                 pixels):
    if int(target) not in PROXY_OF and _record_image(
            glTexImage3D, (target, level, internalformat, width, height, depth, border, format,
                           type, pixels), 9, _cx.get().state.unpack, int(format), int(type),
            (int(width), int(height), int(depth))):
        return
    _tex_image(glTexImage3D, 3, target, level, internalformat, (width, height, depth), border,
               format, type, pixels)


def _tight_tex_image(dims):
    def run(*args):
        sizes = args[3:3 + dims]
        border, fmt, typ, pixels = args[3 + dims:7 + dims]
        op = (glTexImage1D, glTexImage2D, glTexImage3D)[dims - 1]
        _tex_image(op, dims, args[0], args[1], args[2], sizes, border, fmt, typ, pixels,
                   store=_tight_store())
    return run


_export(glTexImage1D, glTexImage2D, glTexImage3D)


# ------------------------------------------------------------------ sub-images
def _sub_region(img, target, dims, offsets, sizes):
    """INVALID_VALUE unless the region lies inside the image (borders included)."""
    b = img.border
    full = (img.width, img.height, img.depth)
    for k in range(dims):
        if sizes[k] < 0 or offsets[k] < -b or offsets[k] + sizes[k] > full[k] - b:
            return False
    return True


def _tex_sub_image(op, dims, target, level, offsets, sizes, fmt, typ, pixels, store=None,
                   from_framebuffer=None):
    ctx = _cx.get()
    st = ctx.state
    target, level = int(target), int(level)
    offsets = [int(o) for o in offsets]
    sizes = [int(s) for s in sizes]
    args = (target, level) + tuple(offsets) + tuple(sizes)
    if target not in IMAGE_TARGETS[dims] or target in PROXY_OF:
        fail(GL_INVALID_ENUM, op, args)
        return
    if level < 0 or level > _max_level(target):
        fail(GL_INVALID_VALUE, op, args)
        return
    if fmt is not None:
        fmt, typ = int(fmt), int(typ)
        err = PX.check_format_type(fmt, typ)
        if err or fmt in (C.GL_STENCIL_INDEX, C.GL_COLOR_INDEX, C.GL_INTENSITY):
            fail(err or (GL_INVALID_ENUM if fmt == C.GL_INTENSITY else GL_INVALID_OPERATION),
                 op, args)
            return
    obj, face, _ = _image_target(ctx, target)
    img = obj.images[face].get(level)
    if img is None:
        fail(GL_INVALID_OPERATION, op, args)
        return
    if fmt is not None and (img.base == TI.BASE_DEPTH) != (fmt == C.GL_DEPTH_COMPONENT):
        fail(GL_INVALID_OPERATION, op, args)
        return
    if not _sub_region(img, target, dims, offsets, sizes):
        fail(GL_INVALID_VALUE, op, args)
        return
    w = sizes[0]
    h = sizes[1] if dims >= 2 else 1
    d = sizes[2] if dims == 3 else 1
    if w == 0 or h == 0 or d == 0:
        return
    if from_framebuffer is not None:
        texels = from_framebuffer(img.internal_format, w, h)
    else:
        texels = TI.client_texels(store or st.unpack, st, w, h, d, fmt, typ, pixels,
                                  img.internal_format)
    b = img.border
    x0 = offsets[0] + b
    y0 = offsets[1] + b if dims >= 2 else 0
    z0 = offsets[2] + b if dims == 3 else 0
    new = img.texels.copy()
    new[z0:z0 + d, y0:y0 + h, x0:x0 + w] = texels
    img.texels = new
    if obj.generate_mipmap and level == obj.base_level:
        TI.generate_mipmaps(obj, face)
    _changed(ctx, obj, images=True)


@command(compiled=False)
def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    if _record_image(glTexSubImage1D, (target, level, xoffset, width, format, type, pixels), 6,
                     _cx.get().state.unpack, int(format), int(type), (int(width),)):
        return
    _tex_sub_image(glTexSubImage1D, 1, target, level, (xoffset,), (width,), format, type, pixels)


@command(compiled=False)
def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    if _record_image(glTexSubImage2D, (target, level, xoffset, yoffset, width, height, format,
                                       type, pixels), 8, _cx.get().state.unpack, int(format),
                     int(type), (int(width), int(height))):
        return
    _tex_sub_image(glTexSubImage2D, 2, target, level, (xoffset, yoffset), (width, height),
                   format, type, pixels)


@command(compiled=False)
def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format,
                    type, pixels):
    if _record_image(glTexSubImage3D, (target, level, xoffset, yoffset, zoffset, width, height,
                                       depth, format, type, pixels), 10, _cx.get().state.unpack,
                     int(format), int(type), (int(width), int(height), int(depth))):
        return
    _tex_sub_image(glTexSubImage3D, 3, target, level, (xoffset, yoffset, zoffset),
                   (width, height, depth), format, type, pixels)


def _tight_sub_image(dims):
    def run(*args):
        offsets = args[2:2 + dims]
        sizes = args[2 + dims:2 + 2 * dims]
        fmt, typ, pixels = args[2 + 2 * dims:5 + 2 * dims]
        op = (glTexSubImage1D, glTexSubImage2D, glTexSubImage3D)[dims - 1]
        _tex_sub_image(op, dims, args[0], args[1], offsets, sizes, fmt, typ, pixels,
                       store=_tight_store())
    return run


_TIGHT = {glTexImage1D: _tight_tex_image(1), glTexImage2D: _tight_tex_image(2),
          glTexImage3D: _tight_tex_image(3), glTexSubImage1D: _tight_sub_image(1),
          glTexSubImage2D: _tight_sub_image(2), glTexSubImage3D: _tight_sub_image(3)}
__all__ += ["glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D"]


# ------------------------------------------------------------------ copies from the framebuffer
def _framebuffer_region(ctx, x, y, w, h, internal_format):
    from softgl.GL import pixels as GLP
    base = TI.INTERNAL_FORMATS[internal_format][0]
    if base == TI.BASE_DEPTH:
        depth = GLP.read_region(ctx, x, y, w, h, C.GL_DEPTH_COMPONENT)[..., 0]
        return depth[None].astype(np.float32)
    rgba = GLP.read_region(ctx, x, y, w, h, C.GL_RGBA)
    return TI.framebuffer_texels(rgba[None], internal_format)


def _copy_allowed(ctx, internal_format, op, args):
    fb = ctx.framebuffer
    base = TI.INTERNAL_FORMATS[internal_format][0]
    if base == TI.BASE_DEPTH and not fb.has_depth:
        fail(GL_INVALID_OPERATION, op, args)
        return False
    if base != TI.BASE_DEPTH and not fb.buffers_of(ctx.state.read_buffer):
        fail(GL_INVALID_OPERATION, op, args)
        return False
    return True


def _copy_tex_image(op, dims, target, level, internal_format, x, y, sizes, border):
    ctx = _cx.get()
    target, level, internal_format = int(target), int(level), int(internal_format)
    x, y, border = int(x), int(y), int(border)
    sizes = [int(s) for s in sizes]
    args = (target, level, internal_format, x, y) + tuple(sizes) + (border,)
    if target in PROXY_OF:
        fail(GL_INVALID_ENUM, op, args)
        return
    if (target in IMAGE_TARGETS[dims] and 0 <= level <= _max_level(target) and border in (0, 1)
            and (internal_format not in TI.INTERNAL_FORMATS or internal_format in (1, 2, 3, 4))):
        # Mesa checks glCopyTexImage's internal format after target, level and border but
        # before the sizes, and rejects unknown formats and the component counts 1-4 (not
        # allowed here, unlike glTexImage) with INVALID_ENUM, not INVALID_VALUE (Mesa 22)
        fail(GL_INVALID_ENUM, op, args)
        return
    err, _ = _check_image(op, dims, target, level, internal_format, sizes, border, None, None,
                          args)
    if err:
        fail(err, op, args)
        return
    if not _copy_allowed(ctx, internal_format, op, args):
        return
    obj, face, _ = _image_target(ctx, target)
    w = sizes[0]
    h = sizes[1] if dims == 2 else 1
    texels = _framebuffer_region(ctx, x, y, w, h, internal_format)
    _store_image(ctx, obj, face, level, internal_format, w, h, 1, border, texels, False)


@command()
def glCopyTexImage1D(target, level, internalformat, x, y, width, border):
    _copy_tex_image(glCopyTexImage1D, 1, target, level, internalformat, x, y, (width,), border)


@command()
def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border):
    _copy_tex_image(glCopyTexImage2D, 2, target, level, internalformat, x, y, (width, height),
                    border)


def _copy_sub(op, dims, target, level, offsets, x, y, width, height):
    ctx = _cx.get()
    x, y = int(x), int(y)
    width, height = int(width), int(height)

    def read(internal_format, w, h):
        return _framebuffer_region(ctx, x, y, w, h, internal_format)

    obj_target = int(target)
    if obj_target in IMAGE_TARGETS[dims] and obj_target not in PROXY_OF:
        obj, face, _ = _image_target(ctx, obj_target)
        img = obj.images[face].get(int(level)) if 0 <= int(level) < 64 else None
        if img is not None and not _copy_allowed(ctx, img.internal_format, op,
                                                 (target, level, x, y, width, height)):
            return
    sizes = (width,) if dims == 1 else ((width, height) if dims == 2 else (width, height, 1))
    if dims == 3:
        # one slice of a 3D texture at zoffset
        _tex_sub_image(op, 3, target, level, offsets, sizes, None, None, None,
                       from_framebuffer=read)
    else:
        _tex_sub_image(op, dims, target, level, offsets, sizes, None, None, None,
                       from_framebuffer=read)


@command()
def glCopyTexSubImage1D(target, level, xoffset, x, y, width):
    _copy_sub(glCopyTexSubImage1D, 1, target, level, (xoffset,), x, y, width, 1)


@command()
def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height):
    _copy_sub(glCopyTexSubImage2D, 2, target, level, (xoffset, yoffset), x, y, width, height)


@command()
def glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height):
    _copy_sub(glCopyTexSubImage3D, 3, target, level, (xoffset, yoffset, zoffset), x, y, width,
              height)


__all__ += ["glCopyTexImage1D", "glCopyTexImage2D", "glCopyTexSubImage1D",
            "glCopyTexSubImage2D", "glCopyTexSubImage3D"]


# ------------------------------------------------------------------ compressed images
def _compressed(name):
    def entry(target, level, *args):
        """No compressed internal formats are supported (GL_NUM_COMPRESSED_TEXTURE_FORMATS
        is 0): GL_INVALID_ENUM, as for an unknown format."""
        fail(GL_INVALID_ENUM, entry, (target, level) + args)
    entry.__name__ = entry.__qualname__ = name
    return command(compiled=False)(entry)


for _n in ("glCompressedTexImage1D", "glCompressedTexImage2D", "glCompressedTexImage3D",
           "glCompressedTexSubImage1D", "glCompressedTexSubImage2D", "glCompressedTexSubImage3D",
           "glGetCompressedTexImage"):
    globals()[_n] = _compressed(_n)
    __all__.append(_n)


# ------------------------------------------------------------------ glGetTexImage
@command(compiled=False)
def glGetTexImage(target, level, format, type, array=None, outputType=bytes):
    ctx = _cx.get()
    st = ctx.state
    target, level, fmt, typ = int(target), int(level), int(format), int(type)
    args = (target, level, fmt, typ)
    if target not in (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D) + CUBE_FACES:
        fail(GL_INVALID_ENUM, glGetTexImage, args)
        return None
    if level < 0 or level > _max_level(target):
        fail(GL_INVALID_VALUE, glGetTexImage, args)
        return None
    err = PX.check_format_type(fmt, typ)
    if err or fmt not in COLOR_FORMATS + (C.GL_DEPTH_COMPONENT,):
        fail(err or GL_INVALID_ENUM, glGetTexImage, args)
        return None
    obj, face, _ = _image_target(ctx, target)
    img = obj.images[face].get(level)
    if img is None:
        return b"" if typ in (C.GL_UNSIGNED_BYTE, C.GL_BYTE) else np.zeros(0, np.float32)
    if (img.base == TI.BASE_DEPTH) != (fmt == C.GL_DEPTH_COMPONENT):
        fail(GL_INVALID_OPERATION, glGetTexImage, args)
        return None
    rgba = TI.readback_rgba(img)                     # (d, h, w, 4)
    if fmt == C.GL_DEPTH_COMPONENT:
        comps = rgba[..., 0:1]
    else:
        comps = PX.rgba_to_components(rgba, fmt)
    if typ in PX.PACKED_TYPES:
        elems = PX.float_to_packed(comps, typ)[..., None]
    else:
        elems = PX.float_to_type(comps, typ)
    st.pack = S.PixelStore()
    st.pack.alignment = 1
    d, h, w, g = elems.shape
    if array is not None:
        out = np.asarray(array)
        flat = np.ascontiguousarray(elems).reshape(-1)
        out.reshape(-1)[:flat.size] = flat
        return array
    if typ in (C.GL_UNSIGNED_BYTE, C.GL_BYTE) and outputType is bytes:
        return np.ascontiguousarray(elems).tobytes()
    dims = [w, h] if target != C.GL_TEXTURE_1D else [w]
    if target == C.GL_TEXTURE_3D:
        dims = [w, h, d]
    shape = tuple(dims) + ((g,) if g > 1 else ())
    return np.ascontiguousarray(elems).reshape(shape)


__all__.append("glGetTexImage")


# ------------------------------------------------------------------ glTexParameter
_ENUM_PARAMS = {
    C.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS),
    C.GL_TEXTURE_MAG_FILTER: ("mag_filter", (C.GL_NEAREST, C.GL_LINEAR)),
    C.GL_TEXTURE_WRAP_S: ("wrap_s", WRAP_MODES),
    C.GL_TEXTURE_WRAP_T: ("wrap_t", WRAP_MODES),
    C.GL_TEXTURE_WRAP_R: ("wrap_r", WRAP_MODES),
    C.GL_DEPTH_TEXTURE_MODE: ("depth_mode", (C.GL_LUMINANCE, C.GL_INTENSITY, C.GL_ALPHA)),
    C.GL_TEXTURE_COMPARE_MODE: ("compare_mode", (C.GL_NONE, C.GL_COMPARE_R_TO_TEXTURE)),
    C.GL_TEXTURE_COMPARE_FUNC: ("compare_func", COMPARE_FUNCS),
}
_FLOAT_PARAMS = {C.GL_TEXTURE_MIN_LOD: "min_lod", C.GL_TEXTURE_MAX_LOD: "max_lod",
                 C.GL_TEXTURE_LOD_BIAS: "lod_bias", C.GL_TEXTURE_PRIORITY: "priority",
                 C.GL_TEXTURE_MAX_ANISOTROPY: "max_anisotropy"}
_INT_PARAMS = {C.GL_TEXTURE_BASE_LEVEL: "base_level", C.GL_TEXTURE_MAX_LEVEL: "max_level"}


def _param_object(ctx, target, op, args):
    target = int(target)
    if target not in TARGETS:
        fail(GL_INVALID_ENUM, op, args)
        return None
    return ctx.bound_texture(target)


def _set_param(op, target, pname, vals, integer):
    ctx = _cx.get()
    pname = int(pname)
    args = (target, pname) + tuple(vals)
    obj = _param_object(ctx, target, op, args)
    if obj is None:
        return
    v = vals[0]
    if pname in _ENUM_PARAMS:
        field, allowed = _ENUM_PARAMS[pname]
        if not np.isfinite(v) or int(v) != v or int(v) not in allowed:
            fail(GL_INVALID_ENUM, op, args)
            return
        setattr(obj, field, int(v))
    elif pname in _FLOAT_PARAMS:
        field = _FLOAT_PARAMS[pname]
        v = float(v)
        if field == "priority":
            v = min(1.0, max(0.0, v))
        elif field == "max_anisotropy":
            if not v >= 1.0:
                fail(GL_INVALID_VALUE, op, args)
                return
            v = min(v, S.MAX_TEXTURE_MAX_ANISOTROPY)
        elif not math.isfinite(v) and not math.isinf(v):
            fail(GL_INVALID_VALUE, op, args)
            return
        setattr(obj, field, v)
    elif pname in _INT_PARAMS:
        iv = int(round(float(v))) if np.isfinite(v) else -1
        if iv < 0:
            fail(GL_INVALID_VALUE, op, args)
            return
        setattr(obj, _INT_PARAMS[pname], iv)
    elif pname == C.GL_GENERATE_MIPMAP:
        obj.generate_mipmap = bool(v)
    elif pname == C.GL_TEXTURE_BORDER_COLOR:
        if len(vals) < 4:
            fail(GL_INVALID_ENUM, op, args)
            return
        if integer:
            obj.border_color = [min(1.0, max(0.0, (2.0 * float(c) + 1.0) / 4294967295.0))
                                for c in vals[:4]]
        else:
            obj.border_color = [min(1.0, max(0.0, float(c))) for c in vals[:4]]
    else:
        fail(GL_INVALID_ENUM, op, args)
        return
    _changed(ctx, obj)


@command()
def glTexParameterf(target, pname, param):
    if int(pname) == C.GL_TEXTURE_BORDER_COLOR:
        fail(GL_INVALID_ENUM, glTexParameterf, (target, pname, param))
        return
    _set_param(glTexParameterf, target, pname, [float(param)], False)


@command()
def glTexParameteri(target, pname, param):
    if int(pname) == C.GL_TEXTURE_BORDER_COLOR:
        fail(GL_INVALID_ENUM, glTexParameteri, (target, pname, param))
        return
    _set_param(glTexParameteri, target, pname, [float(int(param))], True)


@command()
def glTexParameterfv(target, pname, params):
    _set_param(glTexParameterfv, target, pname, [float(x) for x in values(params)], False)


@command()
def glTexParameteriv(target, pname, params):
    _set_param(glTexParameteriv, target, pname,
               [float(x) for x in values(params, dtype=np.int64)], True)


def _int_of_float_param(pname, v):
    return int(np.floor(v + 0.5)) if np.isfinite(v) else (2147483647 if v > 0 else -2147483648)


def _get_param(op, target, pname, integer):
    ctx = _cx.get()
    pname = int(pname)
    obj = _param_object(ctx, target, op, (target, pname))
    if obj is None:
        return None
    if pname in _ENUM_PARAMS:
        vals = [getattr(obj, _ENUM_PARAMS[pname][0])]
    elif pname in _FLOAT_PARAMS:
        vals = [getattr(obj, _FLOAT_PARAMS[pname])]
    elif pname in _INT_PARAMS:
        vals = [getattr(obj, _INT_PARAMS[pname])]
    elif pname == C.GL_GENERATE_MIPMAP:
        vals = [int(obj.generate_mipmap)]
    elif pname == C.GL_TEXTURE_RESIDENT:
        vals = [1]
    elif pname == C.GL_TEXTURE_BORDER_COLOR:
        vals = list(obj.border_color)
        if integer:
            return np.array([_sq._float_to_int_normalized(c) for c in vals], np.int32)
        return np.array(vals, np.float32)
    else:
        fail(GL_INVALID_ENUM, op, (target, pname))
        return None
    if integer:
        v = vals[0]
        return np.int32(_int_of_float_param(pname, v) if isinstance(v, float) else int(v))
    return np.float32(vals[0])


@command(compiled=False)
def glGetTexParameteriv(target, pname, params=None):
    return _out(_get_param(glGetTexParameteriv, target, pname, True), params)


@command(compiled=False)
def glGetTexParameterfv(target, pname, params=None):
    return _out(_get_param(glGetTexParameterfv, target, pname, False), params)


def _out(result, params):
    if params is not None and result is not None:
        np.asarray(params).reshape(-1)[:np.size(result)] = np.ravel(result)
        return params
    return result


__all__ += ["glTexParameterf", "glTexParameteri", "glTexParameterfv", "glTexParameteriv",
            "glGetTexParameteriv", "glGetTexParameterfv"]


# ------------------------------------------------------------------ glGetTexLevelParameter
def _level_image(ctx, target, level, op):
    target, level = int(target), int(level)
    ok_targets = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D) + CUBE_FACES + tuple(PROXY_OF)
    if target not in ok_targets:
        fail(GL_INVALID_ENUM, op, (target, level))
        return None, False, False
    if level < 0 or level > _max_level(target):
        fail(GL_INVALID_VALUE, op, (target, level))
        return None, False, False
    obj, face, proxy = _image_target(ctx, target)
    failed = proxy and level in getattr(obj, "_proxy_failed", set())
    return obj.images[face].get(level), failed, True


def _level_param(op, target, level, pname):
    ctx = _cx.get()
    pname = int(pname)
    img, proxy_failed, ok = _level_image(ctx, target, level, op)
    if not ok:
        return None
    if pname == C.GL_TEXTURE_WIDTH:
        return img.width if img else 0
    if pname == C.GL_TEXTURE_HEIGHT:
        return img.height if img else 0
    if pname == C.GL_TEXTURE_DEPTH:
        return img.depth if img else 0
    if pname == C.GL_TEXTURE_BORDER:
        return img.border if img else 0
    if pname == C.GL_TEXTURE_INTERNAL_FORMAT:
        return img.internal_format if img else (0 if proxy_failed else 1)
    if pname in (C.GL_TEXTURE_RED_SIZE, C.GL_TEXTURE_GREEN_SIZE, C.GL_TEXTURE_BLUE_SIZE,
                 C.GL_TEXTURE_ALPHA_SIZE, C.GL_TEXTURE_LUMINANCE_SIZE,
                 C.GL_TEXTURE_INTENSITY_SIZE, C.GL_TEXTURE_DEPTH_SIZE):
        return TI.component_size(img, pname) if img else 0
    if pname == C.GL_TEXTURE_COMPRESSED:
        return 0
    if pname == C.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        fail(GL_INVALID_OPERATION, op, (target, level, pname))
        return None
    fail(GL_INVALID_ENUM, op, (target, level, pname))
    return None


@command(compiled=False)
def glGetTexLevelParameteriv(target, level, pname, params=None):
    v = _level_param(glGetTexLevelParameteriv, target, level, pname)
    return _out(None if v is None else np.int32(v), params)


@command(compiled=False)
def glGetTexLevelParameterfv(target, level, pname, params=None):
    v = _level_param(glGetTexLevelParameterfv, target, level, pname)
    return _out(None if v is None else np.float32(v), params)


__all__ += ["glGetTexLevelParameteriv", "glGetTexLevelParameterfv"]


# ------------------------------------------------------------------ glTexEnv
_COMBINE_RGB = (C.GL_REPLACE, C.GL_MODULATE, C.GL_ADD, C.GL_ADD_SIGNED, C.GL_INTERPOLATE,
                C.GL_SUBTRACT, C.GL_DOT3_RGB, C.GL_DOT3_RGBA)
_COMBINE_ALPHA = _COMBINE_RGB[:6]
_SOURCES = (C.GL_TEXTURE, C.GL_CONSTANT, C.GL_PRIMARY_COLOR, C.GL_PREVIOUS) + tuple(
    C.GL_TEXTURE0 + i for i in range(S.MAX_TEXTURE_UNITS))
_OPERANDS_RGB = (C.GL_SRC_COLOR, C.GL_ONE_MINUS_SRC_COLOR, C.GL_SRC_ALPHA,
                 C.GL_ONE_MINUS_SRC_ALPHA)
_OPERANDS_ALPHA = (C.GL_SRC_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA)
_ENV_MODES = (C.GL_MODULATE, C.GL_DECAL, C.GL_BLEND, C.GL_REPLACE, C.GL_ADD, C.GL_COMBINE)
_SRC_RGB = tuple(C.GL_SOURCE0_RGB + i for i in range(3))
_SRC_ALPHA = tuple(C.GL_SOURCE0_ALPHA + i for i in range(3))
_OP_RGB = tuple(C.GL_OPERAND0_RGB + i for i in range(3))
_OP_ALPHA = tuple(C.GL_OPERAND0_ALPHA + i for i in range(3))


def _env_unit(ctx):
    return ctx.state.texture_units[ctx.state.active_texture]


def _enum_value(v):
    f = float(v)
    return int(f) if np.isfinite(f) and int(f) == f else -1


def _set_env(op, target, pname, vals, integer):
    ctx = _cx.get()
    target, pname = int(target), int(pname)
    args = (target, pname) + tuple(vals)
    unit = _env_unit(ctx)
    if target == C.GL_TEXTURE_FILTER_CONTROL:
        if pname != C.GL_TEXTURE_LOD_BIAS:
            fail(GL_INVALID_ENUM, op, args)
            return
        unit.lod_bias = float(vals[0])
    elif target == C.GL_POINT_SPRITE:
        if pname != C.GL_COORD_REPLACE:
            fail(GL_INVALID_ENUM, op, args)
            return
        unit.coord_replace = bool(vals[0])
    elif target != C.GL_TEXTURE_ENV:
        fail(GL_INVALID_ENUM, op, args)
        return
    elif pname == C.GL_TEXTURE_ENV_COLOR:
        if len(vals) < 4:
            fail(GL_INVALID_ENUM, op, args)
            return
        if integer:
            unit.env_color = [min(1.0, max(0.0, (2.0 * float(c) + 1.0) / 4294967295.0))
                              for c in vals[:4]]
        else:
            unit.env_color = [min(1.0, max(0.0, float(c))) for c in vals[:4]]
    elif pname in (C.GL_RGB_SCALE, C.GL_ALPHA_SCALE):
        s = float(vals[0])
        if s not in (1.0, 2.0, 4.0):
            fail(GL_INVALID_VALUE, op, args)
            return
        setattr(unit, "rgb_scale" if pname == C.GL_RGB_SCALE else "alpha_scale", s)
    else:
        v = _enum_value(vals[0])
        if pname == C.GL_TEXTURE_ENV_MODE:
            ok = v in _ENV_MODES
            field, index = "env_mode", None
        elif pname == C.GL_COMBINE_RGB:
            ok, field, index = v in _COMBINE_RGB, "combine_rgb", None
        elif pname == C.GL_COMBINE_ALPHA:
            ok, field, index = v in _COMBINE_ALPHA, "combine_alpha", None
        elif pname in _SRC_RGB:
            ok, field, index = v in _SOURCES, "source_rgb", _SRC_RGB.index(pname)
        elif pname in _SRC_ALPHA:
            ok, field, index = v in _SOURCES, "source_alpha", _SRC_ALPHA.index(pname)
        elif pname in _OP_RGB:
            ok, field, index = v in _OPERANDS_RGB, "operand_rgb", _OP_RGB.index(pname)
        elif pname in _OP_ALPHA:
            ok, field, index = v in _OPERANDS_ALPHA, "operand_alpha", _OP_ALPHA.index(pname)
        else:
            fail(GL_INVALID_ENUM, op, args)
            return
        if not ok:
            fail(GL_INVALID_ENUM, op, args)
            return
        if index is None:
            setattr(unit, field, v)
        else:
            lst = list(getattr(unit, field))
            lst[index] = v
            setattr(unit, field, lst)
    touch(ctx)


@command()
def glTexEnvf(target, pname, param):
    if int(pname) == C.GL_TEXTURE_ENV_COLOR:
        fail(GL_INVALID_ENUM, glTexEnvf, (target, pname, param))
        return
    _set_env(glTexEnvf, target, pname, [float(param)], False)


@command()
def glTexEnvi(target, pname, param):
    if int(pname) == C.GL_TEXTURE_ENV_COLOR:
        fail(GL_INVALID_ENUM, glTexEnvi, (target, pname, param))
        return
    _set_env(glTexEnvi, target, pname, [float(int(param))], True)


@command()
def glTexEnvfv(target, pname, params):
    _set_env(glTexEnvfv, target, pname, [float(x) for x in values(params)], False)


@command()
def glTexEnviv(target, pname, params):
    _set_env(glTexEnviv, target, pname, [float(x) for x in values(params, dtype=np.int64)],
             True)


def _get_env(op, target, pname, integer):
    ctx = _cx.get()
    target, pname = int(target), int(pname)
    unit = _env_unit(ctx)
    if target == C.GL_TEXTURE_FILTER_CONTROL and pname == C.GL_TEXTURE_LOD_BIAS:
        v = unit.lod_bias
        return np.int32(_int_of_float_param(pname, v)) if integer else np.float32(v)
    if target == C.GL_POINT_SPRITE and pname == C.GL_COORD_REPLACE:
        return np.int32(unit.coord_replace) if integer else np.float32(unit.coord_replace)
    if target != C.GL_TEXTURE_ENV:
        fail(GL_INVALID_ENUM, op, (target, pname))
        return None
    if pname == C.GL_TEXTURE_ENV_COLOR:
        if integer:
            return np.array([_sq._float_to_int_normalized(c) for c in unit.env_color], np.int32)
        return np.array(unit.env_color, np.float32)
    table = {C.GL_TEXTURE_ENV_MODE: unit.env_mode, C.GL_COMBINE_RGB: unit.combine_rgb,
             C.GL_COMBINE_ALPHA: unit.combine_alpha, C.GL_RGB_SCALE: unit.rgb_scale,
             C.GL_ALPHA_SCALE: unit.alpha_scale}
    for i in range(3):
        table[_SRC_RGB[i]] = unit.source_rgb[i]
        table[_SRC_ALPHA[i]] = unit.source_alpha[i]
        table[_OP_RGB[i]] = unit.operand_rgb[i]
        table[_OP_ALPHA[i]] = unit.operand_alpha[i]
    if pname not in table:
        fail(GL_INVALID_ENUM, op, (target, pname))
        return None
    v = table[pname]
    return np.int32(int(v)) if integer else np.float32(v)


@command(compiled=False)
def glGetTexEnviv(target, pname, params=None):
    return _out(_get_env(glGetTexEnviv, target, pname, True), params)


@command(compiled=False)
def glGetTexEnvfv(target, pname, params=None):
    return _out(_get_env(glGetTexEnvfv, target, pname, False), params)


__all__ += ["glTexEnvf", "glTexEnvi", "glTexEnvfv", "glTexEnviv", "glGetTexEnviv",
            "glGetTexEnvfv"]


# ------------------------------------------------------------------ glTexGen
_COORDS = {C.GL_S: 0, C.GL_T: 1, C.GL_R: 2, C.GL_Q: 3}
_GEN_MODES = (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR, C.GL_SPHERE_MAP, C.GL_NORMAL_MAP,
              C.GL_REFLECTION_MAP)


def _set_gen(op, coord, pname, vals):
    ctx = _cx.get()
    coord, pname = int(coord), int(pname)
    args = (coord, pname) + tuple(vals)
    if coord not in _COORDS:
        fail(GL_INVALID_ENUM, op, args)
        return
    c = _COORDS[coord]
    gen = _env_unit(ctx).gen[c]
    if pname == C.GL_TEXTURE_GEN_MODE:
        v = _enum_value(vals[0])
        if v not in _GEN_MODES or (v == C.GL_SPHERE_MAP and c >= 2) or (
                v in (C.GL_NORMAL_MAP, C.GL_REFLECTION_MAP) and c == 3):
            fail(GL_INVALID_ENUM, op, args)
            return
        gen.mode = v
    elif pname in (C.GL_OBJECT_PLANE, C.GL_EYE_PLANE):
        if len(vals) < 4:
            fail(GL_INVALID_ENUM, op, args)
            return
        p = np.array([float(x) for x in vals[:4]], np.float64)
        if pname == C.GL_OBJECT_PLANE:
            gen.object_plane = list(p)
        else:
            # (p1' p2' p3' p4') = (p1 p2 p3 p4) M^-1, M the modelview matrix now (§2.11.4)
            m = ctx.modelview.top
            try:
                inv = np.linalg.inv(m)
            except np.linalg.LinAlgError:
                inv = np.linalg.pinv(m)
            gen.eye_plane = [float(x) for x in p @ inv]
    else:
        fail(GL_INVALID_ENUM, op, args)
        return
    touch(ctx)


def _gen_scalar(name):
    def entry(coord, pname, param):
        if int(pname) != C.GL_TEXTURE_GEN_MODE:
            fail(GL_INVALID_ENUM, entry, (coord, pname, param))
            return
        _set_gen(entry, coord, pname, [float(param)])
    entry.__name__ = entry.__qualname__ = name
    return command()(entry)


def _gen_vector(name):
    def entry(coord, pname, params):
        _set_gen(entry, coord, pname, [float(x) for x in values(params)])
    entry.__name__ = entry.__qualname__ = name
    return command()(entry)


for _n in ("glTexGeni", "glTexGenf", "glTexGend"):
    globals()[_n] = _gen_scalar(_n)
    __all__.append(_n)
for _n in ("glTexGeniv", "glTexGenfv", "glTexGendv"):
    globals()[_n] = _gen_vector(_n)
    __all__.append(_n)


def _get_gen(op, coord, pname, dtype):
    ctx = _cx.get()
    coord, pname = int(coord), int(pname)
    if coord not in _COORDS:
        fail(GL_INVALID_ENUM, op, (coord, pname))
        return None
    gen = _env_unit(ctx).gen[_COORDS[coord]]
    if pname == C.GL_TEXTURE_GEN_MODE:
        return dtype(gen.mode)
    if pname == C.GL_OBJECT_PLANE:
        return np.array(gen.object_plane, dtype)
    if pname == C.GL_EYE_PLANE:
        return np.array(gen.eye_plane, dtype)
    fail(GL_INVALID_ENUM, op, (coord, pname))
    return None


def _get_gen_entry(name, dtype):
    def entry(coord, pname, params=None):
        r = _get_gen(entry, coord, pname, dtype)
        if dtype is np.int32 and r is not None and np.ndim(r):
            r = np.array([_int_of_float_param(0, float(x)) for x in r], np.int32)
        return _out(r, params)
    entry.__name__ = entry.__qualname__ = name
    return command(compiled=False)(entry)


glGetTexGeniv = _get_gen_entry("glGetTexGeniv", np.int32)
glGetTexGenfv = _get_gen_entry("glGetTexGenfv", np.float32)
glGetTexGendv = _get_gen_entry("glGetTexGendv", np.float64)
__all__ += ["glGetTexGeniv", "glGetTexGenfv", "glGetTexGendv"]


# ------------------------------------------------------------------ queries, aliases
_sq.register(C.GL_MAX_TEXTURE_MAX_ANISOTROPY, ("F", lambda c: [S.MAX_TEXTURE_MAX_ANISOTROPY]))

_ALIASES = {
    "glGenTexturesEXT": glGenTextures, "glBindTextureEXT": glBindTexture,
    "glDeleteTexturesEXT": glDeleteTextures, "glIsTextureEXT": glIsTexture,
    "glAreTexturesResidentEXT": glAreTexturesResident,
    "glPrioritizeTexturesEXT": glPrioritizeTextures,
    "glTexImage3DEXT": glTexImage3D, "glTexSubImage3DEXT": glTexSubImage3D,
    "glCopyTexSubImage3DEXT": glCopyTexSubImage3D,
}
for _alias, _f in _ALIASES.items():
    globals()[_alias] = _f
    __all__.append(_alias)
for _n in ("glCompressedTexImage1D", "glCompressedTexImage2D", "glCompressedTexImage3D",
           "glCompressedTexSubImage1D", "glCompressedTexSubImage2D", "glCompressedTexSubImage3D",
           "glGetCompressedTexImage"):
    globals()[_n + "ARB"] = globals()[_n]
    __all__.append(_n + "ARB")
__all__ = list(dict.fromkeys(__all__))
