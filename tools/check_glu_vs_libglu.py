#!/usr/bin/env python3
"""Render with Mesa's libGLU and with softgl.GLU on the same Mesa GL, compare pixel for pixel.

Both GLUs drive one Mesa context (EGL surfaceless pbuffer, llvmpipe): libGLU through
PyOpenGL's OpenGL.GLU, softgl.GLU through `softgl.GLU.use_gl(OpenGL.GL)`. Compared:

* lit, textured quadric scenes (gluPerspective + gluLookAt + gluSphere / gluCylinder /
  gluDisk / gluPartialDisk in every draw style, normal mode, orientation): glReadPixels;
* gluBuild2DMipmaps / gluBuild1DMipmaps for many sizes, formats and types: every level read
  back with glGetTexImage;
* gluScaleImage outputs (bytes).

Needs Mesa and a virtualenv with PyOpenGL and numba:

    python -m venv .mesa-venv && .mesa-venv/bin/pip install pyopengl numpy pillow numba
    .mesa-venv/bin/python tools/check_glu_vs_libglu.py [--write]

--write stores libGLU's mipmap levels and gluScaleImage outputs of the cases whose Mesa
texture storage is lossless as tests/data/glu_libglu_images.npz (test data for
tests/test_glu_mipmap.py, which then needs neither Mesa nor PyOpenGL).
"""
import argparse
import ctypes
import itertools
import os
import sys
from pathlib import Path

os.environ.setdefault("EGL_PLATFORM", "surfaceless")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

import numpy as np  # noqa: E402
from OpenGL import EGL, GL  # noqa: E402
from OpenGL import GLU as LIBGLU  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
import softgl.GLU as SGLU  # noqa: E402
import softgl.GLU.mipmap  # noqa: E402,F401

DATA = ROOT / "tests" / "data" / "glu_libglu_images.npz"
W = H = 96


def make_context(width, height):
    dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
        raise SystemExit("eglInitialize failed")
    attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8,
             EGL.EGL_BLUE_SIZE, 8, EGL.EGL_ALPHA_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24,
             EGL.EGL_STENCIL_SIZE, 8, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE]
    config, n = EGL.EGLConfig(), EGL.EGLint()
    EGL.eglChooseConfig(dpy, (EGL.EGLint * len(attrs))(*attrs), ctypes.pointer(config), 1,
                        ctypes.pointer(n))
    if n.value < 1:
        raise SystemExit("no EGL config")
    surf = EGL.eglCreatePbufferSurface(
        dpy, config, (EGL.EGLint * 5)(EGL.EGL_WIDTH, width, EGL.EGL_HEIGHT, height, EGL.EGL_NONE))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    ctx = EGL.eglCreateContext(dpy, config, EGL.EGL_NO_CONTEXT, None)
    EGL.eglMakeCurrent(dpy, surf, surf, ctx)
    return GL.glGetString(GL.GL_RENDERER).decode()


def checker_texture():
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    img = np.zeros((16, 16, 3), np.uint8)
    yy, xx = np.mgrid[0:16, 0:16]
    img[((xx // 2 + yy // 2) % 2) == 0] = (250, 200, 40)
    img[((xx // 2 + yy // 2) % 2) == 1] = (30, 80, 220)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB8, 16, 16, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
    return tex


def render(glu, shape, args, style, normals, orient, tex):
    """One frame drawn with the given GLU module; returns the RGBA pixels."""
    GL.glViewport(0, 0, W, H)
    GL.glClearColor(0.1, 0.1, 0.1, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    glu.gluPerspective(40.0, 1.0, 0.5, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    glu.gluLookAt(2.2, 3.1, 4.3, 0.0, 0.0, 0.3, 0.0, 0.0, 1.0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glNormal3f(0.3, 0.3, 0.9)
    GL.glTexCoord2f(0.25, 0.25)
    if tex:
        GL.glEnable(GL.GL_TEXTURE_2D)
    else:
        GL.glDisable(GL.GL_TEXTURE_2D)
    q = glu.gluNewQuadric()
    glu.gluQuadricDrawStyle(q, style)
    glu.gluQuadricNormals(q, normals)
    glu.gluQuadricOrientation(q, orient)
    glu.gluQuadricTexture(q, tex)
    getattr(glu, shape)(q, *args)
    glu.gluDeleteQuadric(q)
    GL.glFinish()
    return np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8).copy()


def compare_quadrics():
    C = SGLU
    shapes = [("gluSphere", (1.2, 24, 12)), ("gluSphere", (1.0, 7, 4)),
              ("gluCylinder", (1.0, 0.4, 1.8, 20, 4)), ("gluCylinder", (0.0, 1.0, 1.0, 9, 2)),
              ("gluDisk", (0.3, 1.3, 18, 3)), ("gluDisk", (0.0, 1.2, 11, 2)),
              ("gluPartialDisk", (0.2, 1.4, 14, 3, 20.0, 250.0))]
    styles = [C.GLU_FILL, C.GLU_LINE, C.GLU_SILHOUETTE, C.GLU_POINT]
    normals = [C.GLU_SMOOTH, C.GLU_FLAT, C.GLU_NONE]
    same = differ = 0
    for (shape, args), st, nm, o, tex in itertools.product(
            shapes, styles, normals, (C.GLU_OUTSIDE, C.GLU_INSIDE), (0, 1)):
        if nm == C.GLU_FLAT and st in (C.GLU_POINT, C.GLU_SILHOUETTE) and "Disk" not in shape:
            continue            # libGLU reads uninitialised normals there
        ref = render(LIBGLU, shape, args, st, nm, o, tex)
        mine = render(SGLU, shape, args, st, nm, o, tex)
        if np.array_equal(ref, mine):
            same += 1
        else:
            differ += 1
            n = int(np.count_nonzero(np.any(ref.reshape(-1, 4) != mine.reshape(-1, 4), axis=1)))
            print("quadric DIFFERS %s%s style=%d normals=%d orient=%d tex=%d: %d pixels"
                  % (shape, args, st, nm, o, tex, n))
    print("quadric scenes: %d identical, %d differ (%dx%d, %s)" % (same, differ, W, H, "llvmpipe"))
    return differ


# ---------------------------------------------------------------------------------------------
# mipmaps

T = GL
MIPMAP_TYPES = [  # (format, type, internal format, lossless in Mesa's storage)
    (T.GL_RGB, T.GL_UNSIGNED_BYTE, T.GL_RGB8, True),
    (T.GL_RGBA, T.GL_UNSIGNED_BYTE, T.GL_RGBA8, True),
    (T.GL_LUMINANCE, T.GL_UNSIGNED_BYTE, T.GL_LUMINANCE8, True),
    (T.GL_LUMINANCE_ALPHA, T.GL_UNSIGNED_BYTE, T.GL_LUMINANCE8_ALPHA8, True),
    (T.GL_BGRA, T.GL_UNSIGNED_BYTE, T.GL_RGBA8, True),
    (T.GL_RGBA, T.GL_UNSIGNED_SHORT, T.GL_RGBA16, True),
    (T.GL_RGB, T.GL_FLOAT, T.GL_RGB32F, True),
    (T.GL_RGBA, T.GL_BYTE, T.GL_RGBA8_SNORM, False),
    (T.GL_RGB, T.GL_SHORT, T.GL_RGB16_SNORM, False),
    (T.GL_RGBA, T.GL_UNSIGNED_INT, T.GL_RGBA16, False),
    (T.GL_RGB, T.GL_INT, T.GL_RGB16_SNORM, False),
    (T.GL_RGB, T.GL_UNSIGNED_SHORT_5_6_5, T.GL_RGB8, True),
    (T.GL_RGBA, T.GL_UNSIGNED_SHORT_4_4_4_4, T.GL_RGBA8, True),
    (T.GL_RGBA, T.GL_UNSIGNED_SHORT_5_5_5_1, T.GL_RGBA8, True),
    (T.GL_RGBA, T.GL_UNSIGNED_INT_8_8_8_8, T.GL_RGBA8, True),
    (T.GL_RGB, T.GL_UNSIGNED_BYTE_3_3_2, T.GL_RGB8, True),
    (T.GL_BGRA, T.GL_UNSIGNED_INT_2_10_10_10_REV, T.GL_RGB10_A2, True),
]
SIZES = [(8, 8), (16, 4), (1, 8), (7, 5), (12, 3), (5, 13), (3, 3), (6, 1), (33, 17)]
NCOMP = {T.GL_RGB: 3, T.GL_RGBA: 4, T.GL_BGRA: 4, T.GL_LUMINANCE: 1, T.GL_LUMINANCE_ALPHA: 2}
DTYPE = {T.GL_UNSIGNED_BYTE: np.uint8, T.GL_BYTE: np.int8, T.GL_UNSIGNED_SHORT: np.uint16,
         T.GL_SHORT: np.int16, T.GL_UNSIGNED_INT: np.uint32, T.GL_INT: np.int32,
         T.GL_FLOAT: np.float32, T.GL_UNSIGNED_SHORT_5_6_5: np.uint16,
         T.GL_UNSIGNED_SHORT_4_4_4_4: np.uint16, T.GL_UNSIGNED_SHORT_5_5_5_1: np.uint16,
         T.GL_UNSIGNED_INT_8_8_8_8: np.uint32, T.GL_UNSIGNED_BYTE_3_3_2: np.uint8,
         T.GL_UNSIGNED_INT_2_10_10_10_REV: np.uint32}
PACKED = {T.GL_UNSIGNED_SHORT_5_6_5, T.GL_UNSIGNED_SHORT_4_4_4_4, T.GL_UNSIGNED_SHORT_5_5_5_1,
          T.GL_UNSIGNED_INT_8_8_8_8, T.GL_UNSIGNED_BYTE_3_3_2, T.GL_UNSIGNED_INT_2_10_10_10_REV}


def random_image(rng, w, h, fmt, typ):
    n = w * h * (1 if typ in PACKED else NCOMP[fmt])
    dt = np.dtype(DTYPE[typ])
    if dt.kind == "f":
        return rng.random(n).astype(np.float32)
    info = np.iinfo(dt)
    return rng.integers(info.min, info.max, n, endpoint=True, dtype=dt)


def read_levels(target, fmt, typ):
    levels = []
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    for level in range(20):
        w = GL.glGetTexLevelParameteriv(target, level, GL.GL_TEXTURE_WIDTH)
        if not w:
            break
        levels.append(np.frombuffer(bytes(GL.glGetTexImage(target, level, fmt, typ)), np.uint8).copy())
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
    return levels


def build(glu, one_d, internal, w, h, fmt, typ, data):
    target = GL.GL_TEXTURE_1D if one_d else GL.GL_TEXTURE_2D
    tex = GL.glGenTextures(1)
    GL.glBindTexture(target, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
    if one_d:
        rc = glu.gluBuild1DMipmaps(target, internal, w, fmt, typ, data)
    else:
        rc = glu.gluBuild2DMipmaps(target, internal, w, h, fmt, typ, data)
    levels = read_levels(target, fmt, typ)
    GL.glDeleteTextures([tex])
    return rc, levels


def padded(data, w, h, fmt, typ, alignment=4):
    """The image with its rows padded to the unpack alignment (as GL reads it)."""
    raw = np.ascontiguousarray(data).view(np.uint8)
    row = raw.size // h
    pad = (-row) % alignment
    if pad == 0:
        return raw
    out = np.zeros((h, row + pad), np.uint8)
    out[:, :row] = raw.reshape(h, row)
    return out.reshape(-1)


def libglu_bug(one_d, w, h, fmt, typ):
    """Cases where libGLU hands GL a buffer it has not filled (nothing to compare with)."""
    group = (np.dtype(DTYPE[typ]).itemsize if typ in PACKED
             else NCOMP[fmt] * np.dtype(DTYPE[typ]).itemsize)
    pw = SGLU.mipmap.nearest_power(w)
    if one_d and typ in PACKED and pw != w:
        return "libGLU scales packed 1D images as one component per pixel"
    if not one_d:
        first_w = max(w // 2, 1) if (pw == w and SGLU.mipmap.nearest_power(h) == h) else pw
        if (first_w * group) % 4:
            return "libGLU uploads its first generated level without row padding"
    return None


def compare_mipmaps(store):
    rng = np.random.default_rng(2024)
    same = differ = known = 0
    case = 0
    libglu = ctypes.CDLL("libGLU.so.1")
    libglu.gluScaleImage.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_int, ctypes.c_uint,
                                     ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_uint,
                                     ctypes.c_void_p]
    for (fmt, typ, internal, lossless), (w, h) in itertools.product(MIPMAP_TYPES, SIZES):
        for one_d in (False, True):
            if one_d and h != 1 and (w, h) != (7, 5):
                continue
            hh = 1 if one_d else h
            data = random_image(rng, w, hh, fmt, typ)
            raw = padded(data, w, hh, fmt, typ)
            rc_ref, ref = build(LIBGLU, one_d, internal, w, hh, fmt, typ, raw)
            SGLU.use_gl(GL)
            rc_mine, mine = build(SGLU, one_d, internal, w, hh, fmt, typ, raw)
            ok = rc_ref == rc_mine and len(ref) == len(mine) and all(
                np.array_equal(a, b) for a, b in zip(ref, mine))
            label = "%s %dx%d fmt=0x%X type=0x%X" % ("1D" if one_d else "2D", w, hh, fmt, typ)
            bug = libglu_bug(one_d, w, hh, fmt, typ)
            if bug:
                known += 1
                print("mipmap %s %s: %s" % ("identical" if ok else "differs (expected)", label, bug))
                continue
            if ok:
                same += 1
            else:
                differ += 1
                bad = [k for k, (a, b) in enumerate(zip(ref, mine)) if not np.array_equal(a, b)]
                print("mipmap DIFFERS %s: levels %s" % (label, bad))
            if lossless and store is not None and not one_d:
                store["mip_in_%d" % case] = raw
                store["mip_meta_%d" % case] = np.array([one_d, internal, w, hh, fmt, typ])
                for k, lv in enumerate(ref):
                    store["mip_out_%d_%d" % (case, k)] = lv
                case += 1
    print("mipmaps: %d builds identical, %d differ (all levels via glGetTexImage); "
          "%d cases hit a libGLU bug and are not compared" % (same, differ, known))
    # gluScaleImage, byte for byte
    s_same = s_diff = 0
    sc = 0
    for (fmt, typ, _, _), (w, h), (wo, ho), typeout in itertools.product(
            MIPMAP_TYPES[:8], [(7, 5), (16, 16), (3, 9)], [(4, 4), (11, 3), (8, 8)],
            (GL.GL_UNSIGNED_BYTE, GL.GL_FLOAT, GL.GL_UNSIGNED_SHORT)):
        data = padded(random_image(rng, w, h, fmt, typ), w, h, fmt, typ)
        size_out = (ho * (wo * NCOMP[fmt] * np.dtype(DTYPE[typeout]).itemsize + 3) // 4 * 4) + 16
        out_ref = (ctypes.c_ubyte * size_out)()
        inbuf = (ctypes.c_ubyte * data.size).from_buffer_copy(data.tobytes())
        rc = libglu.gluScaleImage(fmt, w, h, typ, inbuf, wo, ho, typeout, out_ref)
        out_mine = bytearray(size_out)
        SGLU.use_gl(GL)
        rc2 = SGLU.gluScaleImage(fmt, w, h, typ, data, wo, ho, typeout, out_mine)
        if rc == rc2 and bytes(out_ref) == bytes(out_mine):
            s_same += 1
        else:
            s_diff += 1
            print("gluScaleImage DIFFERS fmt=0x%X %dx%d type=0x%X -> %dx%d type=0x%X"
                  % (fmt, w, h, typ, wo, ho, typeout))
        if store is not None and sc < 60:
            store["scale_meta_%d" % sc] = np.array([fmt, w, h, typ, wo, ho, typeout, size_out])
            store["scale_in_%d" % sc] = data
            store["scale_out_%d" % sc] = np.frombuffer(bytes(out_ref), np.uint8)
            sc += 1
    print("gluScaleImage: %d identical, %d differ" % (s_same, s_diff))
    return differ + s_diff


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    renderer = make_context(W, H)
    print("GL_RENDERER:", renderer)
    SGLU.use_gl(GL)
    checker_texture()
    bad = compare_quadrics()
    store = {} if args.write else None
    bad += compare_mipmaps(store)
    if store is not None:
        DATA.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(DATA, **store)
        print("wrote", DATA.relative_to(ROOT))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
