"""Lighting (§2.14): the GL 1.x lighting equation, per vertex and (softgl extension) per
fragment.

For every vertex, with n the eye-space normal (the object normal times the inverse
transpose of the modelview matrix, then normalised or rescaled as GL_NORMALIZE /
GL_RESCALE_NORMAL say) and V its eye position:

    c = e_m + a_m a_s + sum over enabled lights i of
        att_i spot_i (a_m a_li + max(n.L, 0) d_m d_li + [n.L > 0] (n.h)^s_m s_m s_li)

L is the unit vector to the light (its direction for a light with w = 0), h the unit
half-way vector between L and the direction to the eye ((0, 0, 1) unless
GL_LIGHT_MODEL_LOCAL_VIEWER), att = 1 / (k_c + k_l d + k_q d^2) for positional lights
and spot = (-L.s)^e inside the cone, 0 outside.  The alpha of the result is the
material's diffuse alpha.  Back colours (two-sided lighting) use the back material and
the negated normal.  GL_COLOR_MATERIAL puts the vertex colour in place of the tracked
material parameter(s); glMaterial between glBegin and glEnd changes the material from
that vertex on.  With GL_SEPARATE_SPECULAR_COLOR the specular sum becomes the secondary
colour.

The arithmetic follows Mesa's fixed-function vertex program (the reference renderer):
float32 throughout, eye positions not divided by w, a vertex exactly on a spotlight's
cone (or on the axis of a 0-degree cone) unlit, attenuation only when the factors differ
from (1, 0, 0), and a specular factor of [n.L > 0] when the shininess of every face in
use is 0.

`light_point` evaluates the equation at one point; the vertex kernel `light_vertices`
and the per-fragment Phong stage (engine/phong.py) both call it, so the two shading
modes cannot drift apart.  Lights and materials reach the kernels packed into float32
arrays (layouts below).
"""
import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

_JIT = dict(cache=True, error_model="numpy", nogil=True)

# ---- one enabled light, packed (float32, LIGHT_SIZE values)
L_AMBIENT = 0            # 4
L_DIFFUSE = 4            # 4
L_SPECULAR = 8           # 4
L_POSITION = 12          # x, y, z in eye coordinates
L_POSITIONAL = 15        # 1: w != 0 (a point light), 0: directional
L_DIRECTION = 16         # unit vector to a directional light
L_HALF = 19              # its half-way vector for an infinite viewer
L_SPOT_DIRECTION = 22    # unit spot direction
L_COS_CUTOFF = 25
L_SPOT_EXPONENT = 26
L_SPOT = 27              # 1: cutoff != 180
L_ATTENUATION = 28       # k_c, k_l, k_q
L_ATTENUATED = 31        # 1: (k_c, k_l, k_q) != (1, 0, 0)
LIGHT_SIZE = 32

# ---- one face's material, packed (float32, MATERIAL_SIZE values)
M_AMBIENT = 0
M_DIFFUSE = 4
M_SPECULAR = 8
M_EMISSION = 12
M_SHININESS = 16
M_NO_SHINE = 17          # 1: the reference's specular factor [n.L > 0] (see zero_shininess)
MATERIAL_SIZE = 18

# ---- colour-material bits (which parameters the vertex colour replaces, per face)
CM_AMBIENT = 1
CM_DIFFUSE = 2
CM_SPECULAR = 4
CM_EMISSION = 8

# ---- mode bits
LOCAL_VIEWER = 1
TWO_SIDE = 2
SEPARATE_SPECULAR = 4
NORMALIZE = 8
RESCALE_NORMAL = 16
PHONG_REFLECTION = 32    # specular (R.V)^s instead of Blinn's (n.h)^s

# imported after the layout constants above: engine/phong.py reads them at import time,
# which can happen while softgl.GL (imported here) is still being initialised
from softgl.GL import constants as C  # noqa: E402

_CM_BITS = {C.GL_AMBIENT: CM_AMBIENT, C.GL_DIFFUSE: CM_DIFFUSE, C.GL_SPECULAR: CM_SPECULAR,
            C.GL_EMISSION: CM_EMISSION, C.GL_AMBIENT_AND_DIFFUSE: CM_AMBIENT | CM_DIFFUSE}
_MATERIAL_OFFSETS = {C.GL_AMBIENT: (M_AMBIENT,), C.GL_DIFFUSE: (M_DIFFUSE,),
                     C.GL_SPECULAR: (M_SPECULAR,), C.GL_EMISSION: (M_EMISSION,),
                     C.GL_AMBIENT_AND_DIFFUSE: (M_AMBIENT, M_DIFFUSE)}
_FACE_INDICES = {C.GL_FRONT: (0,), C.GL_BACK: (1,), C.GL_FRONT_AND_BACK: (0, 1)}


@dataclass
class LitColors:
    """Lit colours of a batch: (n, 4) float32 each, clamped to [0, 1]; back colours only
    with two-sided lighting, secondary colours only with GL_SEPARATE_SPECULAR_COLOR."""
    front: np.ndarray
    back: np.ndarray = None
    front_secondary: np.ndarray = None
    back_secondary: np.ndarray = None


# ------------------------------------------------------------------- the equation
@njit(inline="always", **_JIT)
def _positive(x):
    """max(x, 0) with NaN -> 0 (as the reference's MAX and LIT do)."""
    return x if x > np.float32(0.0) else np.float32(0.0)


@njit(inline="always", **_JIT)
def clamp01(x):
    """Clamp a colour component to [0, 1]; NaN becomes 0."""
    if x > np.float32(1.0):
        return np.float32(1.0)
    return x if x > np.float32(0.0) else np.float32(0.0)


@njit(inline="always", **_JIT)
def light_point(px, py, pz, nx, ny, nz, materials, row, face, cr, cg, cb, ca, cm, lights,
                ambient, mode):
    """The lighting equation at one point (float32 throughout).

    (px, py, pz): eye position (not divided by w); (nx, ny, nz): eye-space normal, as it
    is to be used (normalised or not, negated for a back face); materials[row, face]:
    the packed material (face 0 front, 1 back); (cr, cg, cb, ca): the vertex colour,
    used for the parameters in cm (CM_* bits); lights: (L, LIGHT_SIZE) enabled lights;
    ambient: the light model's ambient colour (4); mode: mode bits.

    Returns the unclamped (r, g, b, a) primary colour and (r, g, b) specular sum; without
    SEPARATE_SPECULAR the specular sum is already in the primary colour (and 0)."""
    f0 = np.float32(0.0)
    f1 = np.float32(1.0)
    # material, with the vertex colour in place of the tracked parameters
    mt = materials
    if cm & CM_AMBIENT:
        mar, mag, mab = cr, cg, cb
    else:
        mar = mt[row, face, M_AMBIENT]
        mag = mt[row, face, M_AMBIENT + 1]
        mab = mt[row, face, M_AMBIENT + 2]
    if cm & CM_DIFFUSE:
        mdr, mdg, mdb, mda = cr, cg, cb, ca
    else:
        mdr, mdg = mt[row, face, M_DIFFUSE], mt[row, face, M_DIFFUSE + 1]
        mdb, mda = mt[row, face, M_DIFFUSE + 2], mt[row, face, M_DIFFUSE + 3]
    if cm & CM_SPECULAR:
        msr, msg, msb = cr, cg, cb
    else:
        msr = mt[row, face, M_SPECULAR]
        msg = mt[row, face, M_SPECULAR + 1]
        msb = mt[row, face, M_SPECULAR + 2]
    if cm & CM_EMISSION:
        mer, meg, meb = cr, cg, cb
    else:
        mer = mt[row, face, M_EMISSION]
        meg = mt[row, face, M_EMISSION + 1]
        meb = mt[row, face, M_EMISSION + 2]
    shininess = materials[row, face, M_SHININESS]
    # the scene colour: emission + global ambient x material ambient
    r = ambient[0] * mar + mer
    g = ambient[1] * mag + meg
    b = ambient[2] * mab + meb
    sr = f0
    sg = f0
    sb = f0
    separate = (mode & SEPARATE_SPECULAR) != 0
    no_shine = materials[row, face, M_NO_SHINE] != f0
    local = (mode & LOCAL_VIEWER) != 0
    phong = (mode & PHONG_REFLECTION) != 0
    # unit vector to the eye, when it is needed
    ex, ey, ez = f0, f0, f1
    if local and not no_shine:
        e2 = px * px + py * py + pz * pz
        einv = f1 / np.float32(math.sqrt(e2))      # a vertex at the eye: inf -> NaN -> unlit
        ex, ey, ez = -px * einv, -py * einv, -pz * einv
    for i in range(lights.shape[0]):
        dist_inv = f0
        if lights[i, L_POSITIONAL] != f0:
            vx = lights[i, L_POSITION] - px
            vy = lights[i, L_POSITION + 1] - py
            vz = lights[i, L_POSITION + 2] - pz
            dist_inv = f1 / np.float32(math.sqrt(vx * vx + vy * vy + vz * vz))
            vx *= dist_inv
            vy *= dist_inv
            vz *= dist_inv
        else:
            vx = lights[i, L_DIRECTION]
            vy = lights[i, L_DIRECTION + 1]
            vz = lights[i, L_DIRECTION + 2]
        att = f1
        if lights[i, L_SPOT] != f0:
            spot = -(vx * lights[i, L_SPOT_DIRECTION] + vy * lights[i, L_SPOT_DIRECTION + 1]
                     + vz * lights[i, L_SPOT_DIRECTION + 2])
            if lights[i, L_COS_CUTOFF] < spot:
                att = np.float32(math.pow(abs(spot), lights[i, L_SPOT_EXPONENT]))
            else:
                att = f0
        if lights[i, L_ATTENUATED] != f0 and lights[i, L_POSITIONAL] != f0:
            d = f1 / dist_inv
            den = (lights[i, L_ATTENUATION] * (dist_inv * d) + lights[i, L_ATTENUATION + 1] * d
                   + lights[i, L_ATTENUATION + 2] * (d * d))
            att = att * (f1 / den)
        nl = nx * vx + ny * vy + nz * vz
        diffuse = _positive(nl) * att
        specular = f0
        if nl > f0:
            if no_shine:
                specular = att
            else:
                if phong:
                    # reflected light direction R = 2 (n.L) n - L against the eye direction
                    k = np.float32(2.0) * nl
                    cosine = ((k * nx - vx) * ex + (k * ny - vy) * ey + (k * nz - vz) * ez)
                else:
                    if local:
                        hx, hy, hz = vx + ex, vy + ey, vz + ez
                    elif lights[i, L_POSITIONAL] != f0:
                        hx, hy, hz = vx, vy, vz + f1
                    else:
                        hx, hy, hz = lights[i, L_HALF], lights[i, L_HALF + 1], lights[i, L_HALF + 2]
                    if local or lights[i, L_POSITIONAL] != f0:
                        hinv = f1 / np.float32(math.sqrt(hx * hx + hy * hy + hz * hz))
                        hx *= hinv
                        hy *= hinv
                        hz *= hinv
                    cosine = nx * hx + ny * hy + nz * hz
                if cosine > f0:
                    specular = np.float32(math.pow(cosine, shininess)) * att
        r += att * (lights[i, L_AMBIENT] * mar)
        g += att * (lights[i, L_AMBIENT + 1] * mag)
        b += att * (lights[i, L_AMBIENT + 2] * mab)
        r += diffuse * (lights[i, L_DIFFUSE] * mdr)
        g += diffuse * (lights[i, L_DIFFUSE + 1] * mdg)
        b += diffuse * (lights[i, L_DIFFUSE + 2] * mdb)
        if separate:
            sr += specular * (lights[i, L_SPECULAR] * msr)
            sg += specular * (lights[i, L_SPECULAR + 1] * msg)
            sb += specular * (lights[i, L_SPECULAR + 2] * msb)
        else:
            r += specular * (lights[i, L_SPECULAR] * msr)
            g += specular * (lights[i, L_SPECULAR + 1] * msg)
            b += specular * (lights[i, L_SPECULAR + 2] * msb)
    return r, g, b, mda, sr, sg, sb


@njit(inline="always", **_JIT)
def eye_normal(normal, j, nmat, scale, mode):
    """Row j of normal in eye coordinates: times the inverse transpose nmat, then
    normalised (NORMALIZE) or scaled (RESCALE_NORMAL)."""
    ox = np.float32(normal[j, 0])
    oy = np.float32(normal[j, 1])
    oz = np.float32(normal[j, 2])
    nx = nmat[0, 0] * ox + nmat[0, 1] * oy + nmat[0, 2] * oz
    ny = nmat[1, 0] * ox + nmat[1, 1] * oy + nmat[1, 2] * oz
    nz = nmat[2, 0] * ox + nmat[2, 1] * oy + nmat[2, 2] * oz
    if mode & NORMALIZE:
        inv = np.float32(1.0) / np.float32(math.sqrt(nx * nx + ny * ny + nz * nz))
        nx *= inv
        ny *= inv
        nz *= inv
    elif mode & RESCALE_NORMAL:
        nx *= scale
        ny *= scale
        nz *= scale
    return nx, ny, nz


@njit(cache=True, error_model="numpy", nogil=True, parallel=True)
def light_vertices(eye, normal, color, nmat, scale, lights, ambient, materials, mat_index,
                   cm_front, cm_back, mode, front, front_sec, back, back_sec):
    """Light n vertices into front (n, 4) [and front_sec, back, back_sec when their
    first dimension is n; pass (0, 4) arrays when unused].

    eye (n, 4) float64 eye coordinates; normal (n|1, 3), color (n|1, 4) float32;
    nmat (3, 3) float32 inverse transpose of the modelview; scale: the rescale factor;
    materials (M, 2, MATERIAL_SIZE) front/back material rows; mat_index (n|1) int32
    row of each vertex."""
    n = eye.shape[0]
    two = back.shape[0] == n
    sep = front_sec.shape[0] == n
    # a one-row attribute is the same for every vertex (the prange index is unsigned:
    # multiply rather than select, to keep integer types)
    nstep = 1 if normal.shape[0] > 1 else 0
    cstep = 1 if color.shape[0] > 1 else 0
    mstep = 1 if mat_index.shape[0] > 1 else 0
    for i in prange(n):
        px = np.float32(eye[i, 0])
        py = np.float32(eye[i, 1])
        pz = np.float32(eye[i, 2])
        nx, ny, nz = eye_normal(normal, i * nstep, nmat, scale, mode)
        ci = i * cstep
        cr, cg, cb, ca = color[ci, 0], color[ci, 1], color[ci, 2], color[ci, 3]
        m = mat_index[i * mstep]
        r, g, b, a, sr, sg, sb = light_point(px, py, pz, nx, ny, nz, materials, m, 0,
                                             cr, cg, cb, ca, cm_front, lights, ambient, mode)
        front[i, 0] = clamp01(r)
        front[i, 1] = clamp01(g)
        front[i, 2] = clamp01(b)
        front[i, 3] = clamp01(a)
        if sep:
            front_sec[i, 0] = clamp01(sr)
            front_sec[i, 1] = clamp01(sg)
            front_sec[i, 2] = clamp01(sb)
            front_sec[i, 3] = np.float32(1.0)
        if two:
            r, g, b, a, sr, sg, sb = light_point(px, py, pz, -nx, -ny, -nz, materials, m, 1,
                                                 cr, cg, cb, ca, cm_back, lights, ambient,
                                                 mode)
            back[i, 0] = clamp01(r)
            back[i, 1] = clamp01(g)
            back[i, 2] = clamp01(b)
            back[i, 3] = clamp01(a)
            if sep:
                back_sec[i, 0] = clamp01(sr)
                back_sec[i, 1] = clamp01(sg)
                back_sec[i, 2] = clamp01(sb)
                back_sec[i, 3] = np.float32(1.0)


# ------------------------------------------------------------------- packing the state
def _unit(v):
    """v / |v| in float32 (the zero vector stays zero)."""
    v = np.asarray(v, np.float32)
    n = np.float32(np.sqrt(np.dot(v, v)))
    return v / n if n > 0 else v


def pack_lights(state):
    """(L, LIGHT_SIZE) float32: the enabled lights, in order of their number."""
    rows = []
    for i, lt in enumerate(state.lights):
        if not state.enabled[C.GL_LIGHT0 + i]:
            continue
        row = np.zeros(LIGHT_SIZE, np.float32)
        row[L_AMBIENT:L_AMBIENT + 4] = lt.ambient
        row[L_DIFFUSE:L_DIFFUSE + 4] = lt.diffuse
        row[L_SPECULAR:L_SPECULAR + 4] = lt.specular
        pos = np.asarray(lt.position, np.float32)
        positional = pos[3] != 0
        if positional:
            # a point light's homogeneous position is divided by its w (the vertex's is not)
            pos[:3] *= np.float32(1.0) / pos[3]
        row[L_POSITION:L_POSITION + 3] = pos[:3]
        row[L_POSITIONAL] = 1.0 if positional else 0.0
        direction = _unit(pos[:3])
        row[L_DIRECTION:L_DIRECTION + 3] = direction
        row[L_HALF:L_HALF + 3] = _unit(direction + np.array([0, 0, 1], np.float32))
        row[L_SPOT_DIRECTION:L_SPOT_DIRECTION + 3] = _unit(lt.spot_direction)
        cutoff = float(np.float32(lt.spot_cutoff))       # a GLfloat, as the reference has it
        row[L_COS_CUTOFF] = max(0.0, math.cos(cutoff * math.pi / 180.0))
        row[L_SPOT_EXPONENT] = lt.spot_exponent
        row[L_SPOT] = 0.0 if np.float32(cutoff) == np.float32(180.0) else 1.0
        k = (lt.constant_attenuation, lt.linear_attenuation, lt.quadratic_attenuation)
        row[L_ATTENUATION:L_ATTENUATION + 3] = k
        row[L_ATTENUATED] = 0.0 if np.array_equal(np.float32(k), np.float32((1, 0, 0))) else 1.0
        rows.append(row)
    return np.array(rows, np.float32).reshape(-1, LIGHT_SIZE)


def pack_material(m, no_shine=False):
    """One face's Material as MATERIAL_SIZE float32 values."""
    row = np.empty(MATERIAL_SIZE, np.float32)
    row[M_NO_SHINE] = 1.0 if no_shine else 0.0
    row[M_AMBIENT:M_AMBIENT + 4] = m.ambient
    row[M_DIFFUSE:M_DIFFUSE + 4] = m.diffuse
    row[M_SPECULAR:M_SPECULAR + 4] = m.specular
    row[M_EMISSION:M_EMISSION + 4] = m.emission
    row[M_SHININESS] = m.shininess
    return row


def color_material_bits(state):
    """(front, back) CM_* bits of the parameters GL_COLOR_MATERIAL tracks (0 when off)."""
    if not state.enabled[C.GL_COLOR_MATERIAL]:
        return 0, 0
    bits = _CM_BITS[state.color_material_parameter]
    faces = _FACE_INDICES[state.color_material_face]
    return (bits if 0 in faces else 0), (bits if 1 in faces else 0)


def zero_shininess(state):
    """Whether the reference lights with the specular factor [n.L > 0] (its special case
    for a shininess of 0 on every face in use) rather than max(n.h, 0)^s, which differs
    where n.h <= 0 < n.L (0^0 is 0 there)."""
    return (state.materials[0].shininess == 0.0
            and (not state.light_model_two_side or state.materials[1].shininess == 0.0))


def material_table(state, changes, n):
    """Materials of a batch: ((M, 2, MATERIAL_SIZE) rows, (n|1) int32 row per vertex).

    changes: glMaterial calls between glBegin and glEnd, (vertex index, face, pname,
    values), each in effect from its vertex on; the state holds the material before.
    From the first shininess change on the shininess varies per vertex and the
    reference's [n.L > 0] special case no longer applies (its draw is split there)."""
    no_shine = zero_shininess(state)
    first = np.stack([pack_material(state.materials[0], no_shine),
                      pack_material(state.materials[1], no_shine)])
    if not changes:
        return first[None], np.zeros(1, np.int32)
    rows = [first]
    starts = [0]
    for vi, face, pname, vals in changes:
        if pname == C.GL_COLOR_INDEXES:
            continue
        vi = max(0, min(int(vi), n))
        if vi != starts[-1]:
            rows.append(rows[-1].copy())
            starts.append(vi)
        cur = rows[-1]
        for f in _FACE_INDICES[face]:
            if pname == C.GL_SHININESS:
                cur[f, M_SHININESS] = vals[0]
                cur[:, M_NO_SHINE] = 0.0
            else:
                for off in _MATERIAL_OFFSETS[pname]:
                    cur[f, off:off + 4] = vals[:4]
    index = (np.searchsorted(np.asarray(starts), np.arange(n), side="right") - 1).astype(np.int32)
    return np.stack(rows), index


def apply_material(state, face, pname, values):
    """Set material parameter pname of the face(s) in the state (validated values)."""
    for f in _FACE_INDICES[face]:
        m = state.materials[f]
        if pname == C.GL_AMBIENT_AND_DIFFUSE:
            m.ambient = list(values[:4])
            m.diffuse = list(values[:4])
        elif pname == C.GL_SHININESS:
            m.shininess = values[0]
        elif pname == C.GL_COLOR_INDEXES:
            m.color_indexes = list(values[:3])
        elif pname == C.GL_AMBIENT:
            m.ambient = list(values[:4])
        elif pname == C.GL_DIFFUSE:
            m.diffuse = list(values[:4])
        elif pname == C.GL_SPECULAR:
            m.specular = list(values[:4])
        elif pname == C.GL_EMISSION:
            m.emission = list(values[:4])


def apply_material_changes(state, changes):
    """After a primitive: its glMaterial calls (from inside glBegin/glEnd) become the
    current material, in order."""
    for _vi, face, pname, values in changes:
        apply_material(state, face, pname, values)


def track_color_material(state, color):
    """GL_COLOR_MATERIAL: the material parameters it tracks take the colour (§2.14.3)."""
    if not state.enabled[C.GL_COLOR_MATERIAL]:
        return
    c = [float(x) for x in np.asarray(color, np.float64).reshape(-1)[:4]]
    apply_material(state, state.color_material_face, state.color_material_parameter, c)


def normal_matrix(modelview):
    """(inverse transpose of the modelview's upper 3x3 as float32, rescale factor).

    As in the reference, the 3x3 comes from the inverse of the whole 4x4 matrix, a
    singular matrix has the identity as its inverse, and the rescale factor is
    1 / |third row of the inverse| (§2.11.3)."""
    m = np.asarray(modelview, np.float64)
    inv = None
    with np.errstate(all="ignore"):
        if np.isfinite(m).all():
            try:
                inv = np.linalg.inv(m)
            except np.linalg.LinAlgError:
                inv = None
    if inv is None or not np.isfinite(inv).all():
        inv = np.identity(4)
    f = float(inv[2, 0] ** 2 + inv[2, 1] ** 2 + inv[2, 2] ** 2)
    scale = 1.0 / math.sqrt(f) if f >= 1e-12 else 1.0
    return np.ascontiguousarray(inv[:3, :3].T, np.float32), np.float32(scale)


def mode_bits(state):
    """The mode bits of the current lighting state (see the constants above)."""
    en = state.enabled
    mode = 0
    if state.light_model_local_viewer:
        mode |= LOCAL_VIEWER
    two = bool(state.light_model_two_side)
    if two:
        mode |= TWO_SIDE
    if state.light_model_color_control == C.GL_SEPARATE_SPECULAR_COLOR:
        mode |= SEPARATE_SPECULAR
    if en[C.GL_NORMALIZE]:
        mode |= NORMALIZE
    elif en[C.GL_RESCALE_NORMAL]:
        mode |= RESCALE_NORMAL
    return mode


def _cached_lights(ctx):
    key = ctx.version
    cached = getattr(ctx, "_lighting_cache", None)
    if cached is not None and cached[0] == key:
        return cached[1], cached[2]
    st = ctx.state
    lights = pack_lights(st)
    ambient = np.asarray(st.light_model_ambient, np.float32)
    ctx._lighting_cache = (key, lights, ambient)
    return lights, ambient


_NONE4 = np.zeros((0, 4), np.float32)


def shade_vertices(ctx, batch, eye, modelview):
    """Lit colours of a batch (lighting is on): LitColors, clamped to [0, 1]."""
    st = ctx.state
    n = batch.count
    lights, ambient = _cached_lights(ctx)
    materials, mat_index = material_table(st, batch.material_changes, n)
    cm_front, cm_back = color_material_bits(st)
    mode = mode_bits(st)
    nmat, scale = normal_matrix(modelview)
    normal = np.ascontiguousarray(batch.normal, np.float32).reshape(-1, 3)
    color = np.ascontiguousarray(batch.color, np.float32).reshape(-1, 4)
    eye = np.ascontiguousarray(eye, np.float64)
    front = np.empty((n, 4), np.float32)
    two = bool(mode & TWO_SIDE)
    sep = bool(mode & SEPARATE_SPECULAR)
    back = np.empty((n, 4), np.float32) if two else _NONE4
    front_sec = np.empty((n, 4), np.float32) if sep else _NONE4
    back_sec = np.empty((n, 4), np.float32) if (two and sep) else _NONE4
    light_vertices(eye, normal, color, nmat, scale, lights, ambient, materials, mat_index,
                   np.int64(cm_front), np.int64(cm_back), np.int64(mode), front, front_sec,
                   back, back_sec)
    if cm_front or cm_back:
        # the tracked material parameters keep the last colour (§2.14.3)
        track_color_material(st, color[-1])
    return LitColors(front, back if two else None, front_sec if sep else None,
                     back_sec if (two and sep) else None)
