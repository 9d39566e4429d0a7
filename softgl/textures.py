"""Textures for the course's exercises: procedural solid textures (§6.3) and an image loader.

Solid textures are functions of the position in space, so an object cut from them looks
carved from the material rather than wrapped in it (Fig. 6.7).  Each generator has two
forms: `<name>_at(points)` evaluates the texture at points of the cube [-1, 1]^3 (float
RGB in [0, 1]), and `<name>(size)` samples it at the texel centres of a 3D texture,
returning a C-contiguous uint8 array of shape (depth, height, width, 3) ready for

    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, w, h, d, 0, GL_RGB, GL_UNSIGNED_BYTE, array)

Texel (k, j, i) of a (d, h, w) texture is the point x = 2 (i + 1/2) / w - 1,
y = 2 (j + 1/2) / h - 1, z = 2 (k + 1/2) / d - 1, i.e. texture coordinates
(s, t, r) = ((x + 1) / 2, (y + 1) / 2, (z + 1) / 2); with texgen OBJECT_LINEAR planes
s = (x + 1) / 2 etc. an object in [-1, 1]^3 shows the material where it is.

wood:    concentric cylinders of alternating light and dark wood around a slightly tilted,
         slightly off-centre axis (the course's "leicht exzentrisch ineinander
         geschachtelte Zylinder"), their radii perturbed by smooth noise:
             r = distance of p from the axis,  phase = rings * r + wobble * noise(p),
             g = ((1 - cos(2 pi phase)) / 2) ** sharpness,  colour = light + g (dark - light)
         so without wobble the rings repeat every 1 / rings in r and are darkest at
         r = (m + 1/2) / rings.
marble:  veins v = (1 + sin(pi (veins * (p . direction) + turbulence * fbm(p)))) / 2,
         colour = base + (1 - v) ** sharpness (vein - base).
checker: cells^3 cubes, colour a where floor(cells s) + floor(cells t) + floor(cells r) is
         even, b where it is odd.

noise(p) is smooth value noise in [-1, 1] (random values on an integer lattice, repeated
every 32 cells, interpolated with the smoothstep weights), seeded; fbm sums octaves.

load_texture(path) reads an image file with Pillow into a new (or given) texture object.
"""
import os

import numpy as np

LATTICE = 32                         # the noise lattice repeats every LATTICE cells

WOOD_LIGHT = (0.87, 0.72, 0.53)
WOOD_DARK = (0.50, 0.31, 0.14)
MARBLE_BASE = (0.93, 0.92, 0.88)
MARBLE_VEIN = (0.25, 0.27, 0.32)


# ----------------------------------------------------------------------------- helpers
def _points(points):
    p = np.asarray(points, np.float64)
    if p.shape[-1:] != (3,):
        raise ValueError("points must have shape (..., 3), not %s" % (p.shape,))
    p = np.nan_to_num(p, nan=0.0, posinf=0.0, neginf=0.0)
    return np.clip(p, -1e9, 1e9)                 # far beyond the cube; squares stay finite


def _colour(c, name):
    c = np.asarray(c, np.float64).reshape(-1)
    if c.shape != (3,) or not np.isfinite(c).all():
        raise ValueError("%s must be three finite numbers (RGB in [0, 1])" % name)
    return np.clip(c, 0.0, 1.0)


def _shape(size):
    if np.ndim(size) == 0:
        d = h = w = int(size)
    else:
        d, h, w = (int(v) for v in size)
    if min(d, h, w) < 1 or d * h * w > 512 ** 3:
        raise ValueError("texture size must be 1 .. 512 per side, not %r" % (size,))
    return d, h, w


def texel_centres(size):
    """The points of the texel centres of a (d, h, w) texture: (d, h, w, 3) of (x, y, z)."""
    d, h, w = _shape(size)
    z = 2.0 * (np.arange(d) + 0.5) / d - 1.0
    y = 2.0 * (np.arange(h) + 0.5) / h - 1.0
    x = 2.0 * (np.arange(w) + 0.5) / w - 1.0
    zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
    return np.stack([xx, yy, zz], axis=-1)


def to_uint8(rgb):
    """Float RGB in [0, 1] -> uint8 (rounded), C-contiguous."""
    v = np.clip(np.nan_to_num(np.asarray(rgb, np.float64), nan=0.0), 0.0, 1.0)
    return np.ascontiguousarray(np.floor(v * 255.0 + 0.5).astype(np.uint8))


def _lattice(seed):
    return np.random.default_rng(seed).uniform(-1.0, 1.0, (LATTICE, LATTICE, LATTICE))


def noise(points, frequency=1.0, seed=0):
    """Smooth value noise in [-1, 1] at points (..., 3), `frequency` lattice cells per unit."""
    table = _lattice(seed)
    p = _points(points) * float(frequency)
    p = np.mod(p, LATTICE)                          # periodic: huge coordinates stay defined
    i0 = np.floor(p).astype(np.int64)
    f = p - i0
    f = f * f * (3.0 - 2.0 * f)                     # smoothstep weights
    i0 %= LATTICE
    i1 = (i0 + 1) % LATTICE
    out = np.zeros(p.shape[:-1])
    for dx in (0, 1):
        wx = f[..., 0] if dx else 1.0 - f[..., 0]
        ix = i1[..., 0] if dx else i0[..., 0]
        for dy in (0, 1):
            wy = f[..., 1] if dy else 1.0 - f[..., 1]
            iy = i1[..., 1] if dy else i0[..., 1]
            for dz in (0, 1):
                wz = f[..., 2] if dz else 1.0 - f[..., 2]
                iz = i1[..., 2] if dz else i0[..., 2]
                out += wx * wy * wz * table[ix, iy, iz]
    return out


def fbm(points, frequency=1.0, octaves=4, seed=0):
    """Fractal sum of noise octaves (frequency doubling, amplitude halving), about [-1, 1]."""
    total = np.zeros(np.shape(points)[:-1])
    amp, freq, norm = 1.0, float(frequency), 0.0
    for k in range(max(1, int(octaves))):
        total += amp * noise(points, freq, seed + k)
        norm += amp
        amp *= 0.5
        freq *= 2.0
    return total / norm


# ----------------------------------------------------------------------------- wood
def wood_at(points, rings=6.0, axis=(0.12, 0.08, 1.0), center=(0.12, -0.18, 0.0),
            wobble=0.35, frequency=2.5, sharpness=2.0, light=WOOD_LIGHT, dark=WOOD_DARK,
            seed=0):
    """Wood grain at points (..., 3) of [-1, 1]^3: float RGB (..., 3) (module docstring).

    rings: rings per unit distance from the axis; axis, center: the tree's axis (a
    direction and a point on it); wobble: the noise's amplitude in ring widths (0: exact
    cylinders); frequency: noise lattice cells per unit; sharpness: exponent of the ring
    profile (larger: thinner dark rings)."""
    p = _points(points)
    a = np.asarray(axis, np.float64)
    norm = np.linalg.norm(a)
    if a.shape != (3,) or not np.isfinite(norm) or norm == 0.0:
        raise ValueError("axis must be a non-zero finite 3-vector")
    a = a / norm
    c = np.asarray(center, np.float64)
    if c.shape != (3,) or not np.isfinite(c).all():
        raise ValueError("center must be a finite 3-vector")
    for name, v in (("rings", rings), ("wobble", wobble), ("frequency", frequency),
                    ("sharpness", sharpness)):
        if not np.isfinite(v):
            raise ValueError("%s must be finite" % name)
    q = p - c
    along = q @ a
    radial = q - along[..., None] * a
    r = np.sqrt(np.sum(radial * radial, axis=-1))
    phase = float(rings) * r
    if wobble:
        phase = phase + float(wobble) * noise(p, frequency, seed)
    g = (0.5 - 0.5 * np.cos(2.0 * np.pi * phase)) ** max(float(sharpness), 0.0)
    lo, hi = _colour(light, "light"), _colour(dark, "dark")
    return lo + g[..., None] * (hi - lo)


def wood(size=64, **options):
    """A 3D wood texture: uint8 (d, h, w, 3) sampled from wood_at at the texel centres
    (size: an int or (d, h, w)); options as for wood_at."""
    return to_uint8(wood_at(texel_centres(size), **options))


# ----------------------------------------------------------------------------- marble
def marble_at(points, veins=3.0, direction=(1.0, 0.3, 0.2), turbulence=2.0, frequency=2.0,
              octaves=4, sharpness=3.0, base=MARBLE_BASE, vein=MARBLE_VEIN, seed=0):
    """Marble at points (..., 3): dark veins across `direction`, bent by fractal noise."""
    p = _points(points)
    dvec = np.asarray(direction, np.float64)
    n = np.linalg.norm(dvec)
    if dvec.shape != (3,) or not np.isfinite(n) or n == 0.0:
        raise ValueError("direction must be a non-zero finite 3-vector")
    phase = float(veins) * (p @ (dvec / n)) + float(turbulence) * fbm(p, frequency, octaves, seed)
    v = 0.5 + 0.5 * np.sin(np.pi * phase)
    g = (1.0 - v) ** max(float(sharpness), 0.0)
    lo, hi = _colour(base, "base"), _colour(vein, "vein")
    return lo + g[..., None] * (hi - lo)


def marble(size=64, **options):
    """A 3D marble texture, uint8 (d, h, w, 3); options as for marble_at."""
    return to_uint8(marble_at(texel_centres(size), **options))


# ----------------------------------------------------------------------------- checker
def checker_at(points, cells=4, a=(1.0, 1.0, 1.0), b=(0.15, 0.15, 0.15)):
    """A 3D checkerboard of cells^3 cubes over [-1, 1]^3."""
    p = _points(points)
    k = np.floor((p + 1.0) * 0.5 * int(cells)).astype(np.int64).sum(axis=-1)
    ca, cb = _colour(a, "a"), _colour(b, "b")
    return np.where((k % 2 == 0)[..., None], ca, cb)


def checker(size=64, **options):
    """A 3D checker texture, uint8 (d, h, w, 3); options as for checker_at."""
    return to_uint8(checker_at(texel_centres(size), **options))


# ----------------------------------------------------------------------------- loader
_MODES = {"L": "L", "LA": "LA", "RGB": "RGB", "RGBA": "RGBA", "1": "L", "I": "L",
          "I;16": "L", "I;16B": "L", "I;16L": "L", "F": "L", "P": None, "PA": "RGBA",
          "La": "LA", "RGBa": "RGBA", "RGBX": "RGB", "CMYK": "RGB", "YCbCr": "RGB",
          "LAB": "RGB", "HSV": "RGB"}


def read_image(path, flip=True):
    """An image file as a uint8 array (h, w, c) with c in 1, 2, 3, 4 (L, LA, RGB, RGBA),
    rows bottom-up as GL expects them when flip (the file's top row last)."""
    try:
        from PIL import Image, UnidentifiedImageError
    except ImportError as e:                                    # pragma: no cover
        raise ImportError("softgl.textures.load_texture needs Pillow (pip install pillow)") from e
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError("texture image not found: %s" % path)
    if os.path.isdir(path):
        raise IsADirectoryError("texture image is a directory: %s" % path)
    try:
        with Image.open(path) as im:
            im.load()
            mode = _MODES.get(im.mode, "RGBA")
            if mode is None:                                    # palette images
                mode = "RGBA" if "transparency" in im.info else "RGB"
            if im.mode in ("I", "I;16", "I;16B", "I;16L", "F"):
                a = np.asarray(im, np.float64)
                hi = a.max() if a.size and a.max() > 255 else 255.0
                arr = np.clip(a * (255.0 / hi), 0, 255).astype(np.uint8)
            else:
                arr = np.asarray(im.convert(mode) if im.mode != mode else im, np.uint8)
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as e:
        raise ValueError("cannot read texture image %s: %s" % (path, e)) from e
    if arr.ndim == 2:
        arr = arr[:, :, None]
    if arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError("texture image %s is empty" % path)
    if flip:
        arr = arr[::-1]
    return np.ascontiguousarray(arr)


def load_texture(path, target=None, mipmaps=True, texture=None, wrap=None, min_filter=None,
                 mag_filter=None, internal_format=None, flip=True):
    """Read an image file (any format Pillow reads) into a texture object of the current
    GL context and return the object's name; the object stays bound to `target`.

    target: GL_TEXTURE_2D (default) or GL_TEXTURE_1D (the image's top row).
    mipmaps: build all levels with gluBuild*DMipmaps (which scales the image to powers of
    two, as GLU does); else only level 0.  texture: an existing texture name to fill
    (default: a new one from glGenTextures).  wrap (default GL_REPEAT), min_filter (default
    GL_LINEAR_MIPMAP_LINEAR with mipmaps, else GL_LINEAR), mag_filter (default GL_LINEAR)
    are set as the object's parameters.  internal_format: default the image's own (L, LA,
    RGB or RGBA).  flip: turn the image bottom-up, GL's row order (t = 0 at the bottom).
    A missing file raises FileNotFoundError, an unreadable one ValueError."""
    from softgl import GL as gl
    from softgl import GLU as glu
    target = gl.GL_TEXTURE_2D if target is None else int(target)
    if target not in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D):
        raise ValueError("load_texture loads GL_TEXTURE_1D or GL_TEXTURE_2D textures")
    arr = read_image(path, flip)
    fmt = {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB, 4: gl.GL_RGBA}[arr.shape[2]]
    if target == gl.GL_TEXTURE_1D:
        arr = np.ascontiguousarray(arr[-1 if flip else 0])        # the file's top row
    ifmt = fmt if internal_format is None else internal_format
    name = int(gl.glGenTextures(1)) if texture is None else int(texture)
    gl.glBindTexture(target, name)
    alignment = int(gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    try:
        if target == gl.GL_TEXTURE_1D:
            w = arr.shape[0]
            if mipmaps:
                glu.gluBuild1DMipmaps(target, ifmt, w, fmt, gl.GL_UNSIGNED_BYTE, arr)
            else:
                gl.glTexImage1D(target, 0, ifmt, w, 0, fmt, gl.GL_UNSIGNED_BYTE, arr)
        else:
            h, w = arr.shape[:2]
            if mipmaps:
                glu.gluBuild2DMipmaps(target, ifmt, w, h, fmt, gl.GL_UNSIGNED_BYTE, arr)
            else:
                gl.glTexImage2D(target, 0, ifmt, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE, arr)
    finally:
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, alignment)
    wrap = gl.GL_REPEAT if wrap is None else wrap
    gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_S, wrap)
    if target == gl.GL_TEXTURE_2D:
        gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_T, wrap)
    if min_filter is None:
        min_filter = gl.GL_LINEAR_MIPMAP_LINEAR if mipmaps else gl.GL_LINEAR
    gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER,
                       gl.GL_LINEAR if mag_filter is None else mag_filter)
    return name
