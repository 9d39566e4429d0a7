"""Bump mapping (§6.4 of the course notes, Blinn 1978): a softgl extension.

A height field T(s, t) over the texture coordinates perturbs the normal of every fragment
before it is lit per fragment (engine/phong.py), so a smooth surface looks rough without
any change to its geometry.  With O(s, t) the surface and N = O_s x O_t its normal, the
surface displaced along the unit normal n, O' = O + T n, has the normal

    N' = O'_s x O'_t = N + T_s (n x O_t) + T_t (O_s x n)     (+ terms that vanish, §6.4)

Per fragment softgl takes n from the interpolated (Phong) normal and the tangents
O_s = dP/ds, O_t = dP/dt from the primitive: the window-space derivatives of the eye
position P and of (s, t) are exact for a triangle (both are affine over it), and

    [dP/dx dP/dy] = [O_s O_t] J,   J = [[ds/dx, ds/dy], [dt/dx, dt/dy]]

gives O_s, O_t = [dP/dx dP/dy] J^-1.  Dividing by sigma = (O_s x O_t) . n / |n| instead of
|N| keeps the parameterisation's scale out and makes a mirrored one (O_s x O_t against n)
come out right:

    n' = n + |n| / ((O_s x O_t) . n) * (T_s (n x O_t) + T_t (O_s x n)),

which is renormalised by the lighting stage.  T_s, T_t come from a gradient map computed
once per height map (central differences on the texel grid, one-sided at clamped edges),
interpolated bilinearly at (s, t): a flat map gives the unperturbed normal exactly, a
linear ramp its exact slope.  Where the tangents are undefined (points, lines, a primitive
whose texture coordinates do not span a plane, non-finite values) the normal is left as it
is.  Heights are in eye-space units: texel value 1 lifts the surface by `scale`.

    softgl.set_bump_map(heights, scale=0.05)     # 2-D array, rows bottom-up (t up)
    softgl.set_bump_map(texture_name, scale)     # a GL_TEXTURE_2D object: its luminance
    softgl.set_bump_map(None)                    # off

While a bump map is set, lit smooth-shaded primitives are lit per fragment (as with
softgl.set_phong_shading).  The bump map reads the texture coordinates of its unit (after
glTexGen and the texture matrix) whether or not that unit has a texture enabled.

The gradient map travels to the fragment kernels appended to fsf (after the inspector's
records), at fsi[fragment_state.BUMP_MAP]: a header (varying slot of (s, t, r, q), width,
height, wrap mode) and then (T_s, T_t) per texel, rows bottom-up.
"""
import numpy as np
from numba import njit

from softgl.GL import constants as C
from softgl.engine import fragment_state as F
from softgl.engine import phong as PH

_JIT = dict(cache=True, error_model="numpy", nogil=True)

H_SLOT, H_WIDTH, H_HEIGHT, H_WRAP = 0, 1, 2, 3
HEADER = 4
WRAP_REPEAT, WRAP_CLAMP = 0, 1
WRAPS = {"repeat": WRAP_REPEAT, "clamp": WRAP_CLAMP}
MAX_SIZE = 2048                      # texels per side
GRADIENT_LIMIT = 1e30                # gradients beyond this are clamped (float32 range)
_TEXTURE_GRADIENTS = {}              # (texture, image version, ...) -> (texture, gradients)


class BumpMap:
    """A height map and how it applies: scale, texture unit, wrap mode.  The source is a
    height array or a texture object (re-read when its image changes)."""

    def __init__(self, heights, scale, unit, wrap, texture=None):
        self.scale = scale
        self.unit = unit
        self.wrap = wrap
        self.texture = texture               # TextureObject or None
        self._source_version = None
        self._heights = heights
        self._gradients = None
        self.version = 0
        self._cache = None                   # (key, fsf-with-block) for a plain fsf

    def gradients(self):
        """float32 (h, w, 2): scale * (dT/ds, dT/dt) per texel."""
        obj = self.texture
        if obj is not None and self._source_version != obj.image_version:
            # a texture's gradients are kept across set_bump_map calls (one per frame is
            # the usual pattern) until its image changes
            key = (id(obj), obj.image_version, obj.base_level, self.scale, self.wrap)
            hit = _TEXTURE_GRADIENTS.get(key)
            if hit is None or hit[0] is not obj:
                hit = (obj, gradient_map(texture_heights(obj), self.scale, self.wrap))
                if len(_TEXTURE_GRADIENTS) >= 8:
                    _TEXTURE_GRADIENTS.clear()
                _TEXTURE_GRADIENTS[key] = hit
            self._gradients = hit[1]
            self._source_version = obj.image_version
            self.version += 1
        if self._gradients is None:
            self._gradients = gradient_map(self._heights, self.scale, self.wrap)
            self.version += 1
        return self._gradients


def texture_heights(obj):
    """The heights of a 2D texture object's base level: the mean of R, G, B in [0, 1]."""
    if obj.target != C.GL_TEXTURE_2D:
        raise ValueError("a bump map texture must be a GL_TEXTURE_2D texture")
    img = obj.images[0].get(obj.base_level)
    if img is None or img.texels.ndim != 4:
        raise ValueError("texture %d has no colour image at its base level" % obj.name)
    b = img.border
    t = img.texels[0]
    if b:
        t = t[b:-b, b:-b]
    if t.size == 0:
        raise ValueError("texture %d has an empty base level" % obj.name)
    return t[..., :3].astype(np.float64).mean(axis=2) / 255.0


def gradient_map(heights, scale, wrap):
    """scale * (dT/ds, dT/dt) on the texel grid of a (h, w) height field whose texel (j, i)
    sits at s = (i + 1/2) / w, t = (j + 1/2) / h: central differences, wrapped around for
    "repeat", one-sided at the edges for "clamp".  Non-finite heights count as 0."""
    h = np.nan_to_num(np.asarray(heights, np.float64), nan=0.0, posinf=0.0, neginf=0.0)
    rows, cols = h.shape
    out = np.zeros((rows, cols, 2), np.float64)
    with np.errstate(all="ignore"):
        for axis, size, k in ((1, cols, 0), (0, rows, 1)):
            if size < 2:
                continue                   # a single texel along the axis: no slope
            if wrap == WRAP_REPEAT:
                d = (np.roll(h, -1, axis) - np.roll(h, 1, axis)) * (size / 2.0)
            else:
                d = np.gradient(h, 1.0 / size, axis=axis)
            out[..., k] = d * scale
    out = np.nan_to_num(out, nan=0.0, posinf=GRADIENT_LIMIT, neginf=-GRADIENT_LIMIT)
    return np.clip(out, -GRADIENT_LIMIT, GRADIENT_LIMIT).astype(np.float32)


def set_bump_map(source, scale=0.05, unit=0, wrap="repeat", ctx=None):
    """Set (or with source None clear) the current context's bump map.

    source: a 2-D array-like of heights (row 0 at t = 0, as glTexImage2D reads images),
    or the name of a GL_TEXTURE_2D texture object, whose base level's luminance (mean of
    R, G, B) is the height; its wrap modes then apply (REPEAT, else clamped).
    scale: the height, in eye-space units, of the value 1.  unit: the texture unit whose
    coordinates address the map.  wrap: "repeat" or "clamp" for an array."""
    from softgl.engine import context
    ctx = ctx or context.get()
    if source is None:
        ctx.state.bump_map = None
        ctx.version += 1
        return
    scale = float(scale)
    if not np.isfinite(scale):
        raise ValueError("bump map scale must be finite, not %r" % (scale,))
    unit = int(unit)
    if not 0 <= unit < len(ctx.state.texture_units):
        raise ValueError("texture unit %d out of range 0..%d" % (unit, len(ctx.state.texture_units) - 1))
    if isinstance(source, (int, np.integer)) and not isinstance(source, bool):
        name = int(source)
        obj = ctx.textures.get(name) if name else None
        if obj is None:
            raise ValueError("%d is not a texture object of the current context" % name)
        w = WRAP_REPEAT if (obj.wrap_s == C.GL_REPEAT and obj.wrap_t == C.GL_REPEAT) else WRAP_CLAMP
        bm = BumpMap(None, scale, unit, w, texture=obj)
    else:
        if wrap not in WRAPS:
            raise ValueError("wrap must be 'repeat' or 'clamp', not %r" % (wrap,))
        try:
            heights = np.array(source, np.float64)
        except (TypeError, ValueError) as e:
            raise ValueError("bump map heights must be a 2-D array of numbers: %s" % e)
        if heights.ndim != 2 or heights.size == 0:
            raise ValueError("bump map heights must be a non-empty 2-D array, not shape %s"
                             % (heights.shape,))
        bm = BumpMap(heights, scale, unit, WRAPS[wrap])
    if max(bm.gradients().shape[:2]) > MAX_SIZE:
        raise ValueError("bump map larger than %d texels per side" % MAX_SIZE)
    ctx.state.bump_map = bm
    ctx.version += 1


def current(ctx):
    """The context's BumpMap, or None."""
    return getattr(ctx.state, "bump_map", None)


def extend(ctx, layout, fsi, fsf):
    """fsf with the bump map's block appended and fsi[BUMP_MAP] pointing at it, when the
    batch carries bump coordinates (layout.bump >= 0) and is lit per fragment."""
    slot = getattr(layout, "bump", -1)
    bm = current(ctx)
    if slot < 0 or bm is None or layout.phong < 0:
        return fsf
    grads = bm.gradients()
    rows, cols = grads.shape[:2]
    start = fsf.shape[0]
    fsi[F.BUMP_MAP] = start
    plain = start == F.FSF_SIZE              # no inspector records: the result can be cached
    key = (bm.version, slot)
    if plain and bm._cache is not None and bm._cache[0] == key and np.array_equal(
            bm._cache[1][:start], fsf):
        return bm._cache[1]
    out = np.empty(start + HEADER + grads.size, np.float32)
    out[:start] = fsf
    out[start + H_SLOT] = slot
    out[start + H_WIDTH] = cols
    out[start + H_HEIGHT] = rows
    out[start + H_WRAP] = bm.wrap
    out[start + HEADER:] = grads.reshape(-1)
    if plain:
        bm._cache = (key, out)
    return out


# ----------------------------------------------------------------------------- kernel
@njit(inline="always", **_JIT)
def _wrap_index(i, size, wrap):
    if wrap == WRAP_REPEAT:
        i = i % size
        return i + size if i < 0 else i
    return min(max(i, 0), size - 1)


@njit(**_JIT)
def sample_gradient(fsf, base, s, t):
    """scale * (dT/ds, dT/dt) at (s, t): the gradient map interpolated bilinearly."""
    w = np.int64(fsf[base + H_WIDTH])
    h = np.int64(fsf[base + H_HEIGHT])
    wrap = np.int64(fsf[base + H_WRAP])
    if wrap == WRAP_REPEAT:
        s = s - np.floor(s)
        t = t - np.floor(t)
    else:
        s = min(max(s, 0.0), 1.0)
        t = min(max(t, 0.0), 1.0)
    u = s * w - 0.5
    v = t * h - 0.5
    i0 = np.int64(np.floor(u))
    j0 = np.int64(np.floor(v))
    fu = u - i0
    fv = v - j0
    ia = _wrap_index(i0, w, wrap)
    ib = _wrap_index(i0 + 1, w, wrap)
    ja = _wrap_index(j0, h, wrap)
    jb = _wrap_index(j0 + 1, h, wrap)
    g = base + HEADER
    out0 = 0.0
    out1 = 0.0
    for k in range(2):
        a = fsf[g + (ja * w + ia) * 2 + k]
        b = fsf[g + (ja * w + ib) * 2 + k]
        c = fsf[g + (jb * w + ia) * 2 + k]
        d = fsf[g + (jb * w + ib) * 2 + k]
        val = (1.0 - fv) * ((1.0 - fu) * a + fu * b) + fv * ((1.0 - fu) * c + fu * d)
        if k == 0:
            out0 = val
        else:
            out1 = val
    return out0, out1


@njit(inline="always", **_JIT)
def _derivative(planes, k, i, W, qx, qy):
    """(d/dx, d/dy) of the perspective-correct varying k = A / W at fragment i."""
    a = (planes[k, 0] + planes[k, 1] * i) / W
    return (planes[k, 1] - a * qx) / W, (planes[k, 2] - a * qy) / W


@njit(inline="always", **_JIT)
def _finite(x):
    return x - x == 0.0


@njit(**_JIT)
def perturb_normals(n, var, planes, mask, fsi, fsf):
    """Replace the Phong normal of each live fragment of a span by n' (module docstring).

    var (K, n): the span's varyings; planes (K + 1, 3): per varying the plane of a/w at the
    span's first pixel (value, d/dx, d/dy), last the plane of 1/w."""
    base = fsi[F.BUMP_MAP]
    ps = fsi[F.PHONG_SLOT]
    K = planes.shape[0] - 1
    slot = np.int64(fsf[base + H_SLOT])
    e = ps + PH.EYE
    nrm = ps + PH.NORMAL
    q0, qx, qy = planes[K, 0], planes[K, 1], planes[K, 2]
    for i in range(n):
        if not mask[i]:
            continue
        # 1/w and (q/w) at the fragment; the eye position and (s, t) and their derivatives
        W = q0 + qx * i
        Q = planes[slot + 3, 0] + planes[slot + 3, 1] * i
        if W == 0.0 or Q == 0.0 or not (_finite(W) and _finite(Q)):
            continue
        px0, py0 = _derivative(planes, e, i, W, qx, qy)
        px1, py1 = _derivative(planes, e + 1, i, W, qx, qy)
        px2, py2 = _derivative(planes, e + 2, i, W, qx, qy)
        Qx = planes[slot + 3, 1]
        Qy = planes[slot + 3, 2]
        s = (planes[slot, 0] + planes[slot, 1] * i) / Q
        t = (planes[slot + 1, 0] + planes[slot + 1, 1] * i) / Q
        sx = (planes[slot, 1] - s * Qx) / Q
        sy = (planes[slot, 2] - s * Qy) / Q
        tx = (planes[slot + 1, 1] - t * Qx) / Q
        ty = (planes[slot + 1, 2] - t * Qy) / Q
        det = sx * ty - sy * tx
        if det == 0.0 or not (_finite(det) and _finite(s) and _finite(t)):
            continue
        gs, gt = sample_gradient(fsf, base, s, t)
        if gs == 0.0 and gt == 0.0:
            continue                        # flat here: the normal exactly as it was
        # the tangents O_s, O_t = [dP/dx dP/dy] J^-1
        os0 = (px0 * ty - py0 * tx) / det
        os1 = (px1 * ty - py1 * tx) / det
        os2 = (px2 * ty - py2 * tx) / det
        ot0 = (py0 * sx - px0 * sy) / det
        ot1 = (py1 * sx - px1 * sy) / det
        ot2 = (py2 * sx - px2 * sy) / det
        # the front normal (a back face carries it negated, engine/phong.py)
        sign = -1.0 if var[ps + PH.FACE, i] > 0.5 else 1.0
        n0 = sign * var[nrm, i]
        n1 = sign * var[nrm + 1, i]
        n2 = sign * var[nrm + 2, i]
        nlen = np.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        # sigma |n| = (O_s x O_t) . n
        c0 = os1 * ot2 - os2 * ot1
        c1 = os2 * ot0 - os0 * ot2
        c2 = os0 * ot1 - os1 * ot0
        sig = c0 * n0 + c1 * n1 + c2 * n2
        if sig == 0.0 or not _finite(sig) or not _finite(nlen):
            continue
        f = nlen / sig
        # D = f (T_s (n x O_t) + T_t (O_s x n))
        d0 = f * (gs * (n1 * ot2 - n2 * ot1) + gt * (os1 * n2 - os2 * n1))
        d1 = f * (gs * (n2 * ot0 - n0 * ot2) + gt * (os2 * n0 - os0 * n2))
        d2 = f * (gs * (n0 * ot1 - n1 * ot0) + gt * (os0 * n1 - os1 * n0))
        m0 = n0 + d0
        m1 = n1 + d1
        m2 = n2 + d2
        if not (_finite(m0) and _finite(m1) and _finite(m2)):
            continue
        # only the direction counts (the lighting stage normalises): scaled to max 1 it
        # stays within float32's range
        big = max(abs(m0), abs(m1), abs(m2))
        if big == 0.0:
            continue
        m0 /= big
        m1 /= big
        m2 /= big
        var[nrm, i] = np.float32(sign * m0)
        var[nrm + 1, i] = np.float32(sign * m1)
        var[nrm + 2, i] = np.float32(sign * m2)
