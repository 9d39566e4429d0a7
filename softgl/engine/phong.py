"""Per-fragment Phong shading (§5.3.2 of the course notes): a softgl extension.

Fixed-function GL lights each vertex and interpolates the colours (Gouraud shading,
§5.3.1), so a highlight inside a large triangle is lost and highlights on coarse meshes
show the mesh.  With Phong shading the eye position and the normal are interpolated
instead, and the lighting equation is evaluated for every fragment with the
renormalised normal.  It is switched on with

    glEnable(softgl.GL.SOFTGL_PHONG_SHADING)             # or softgl.set_phong_shading(True)
    softgl.set_phong_shading(True, reflection="phong")   # Phong's (R.V)^s, not Blinn's

and applies while lighting is enabled and the shade model is GL_SMOOTH (GL_FLAT stays
flat).  It evaluates exactly the per-vertex equation (engine/lighting.light_point): same
lights, materials, colour material (the interpolated vertex colour stands in for the
tracked parameters), two-sided lighting, local viewer and separate specular colour.  A
batch with glMaterial calls between glBegin and glEnd, whose material varies from vertex
to vertex, is lit per vertex, and so is everything in feedback and selection mode.

Varyings (VaryingLayout.phong, PHONG_SLOTS slots): eye x, y, z, normal x, y, z and a
face flag, 0 in the front values and 1 in the back values (two-sided lighting), so that
a back-facing polygon gets the back material and the negated normal.  The lights and
materials travel in the fragment kernels' float array fsf, from
fragment_state.LIGHTING_BASE on, in the layout below.
"""
import numpy as np
from numba import njit, prange

from softgl.GL import constants as C
from softgl.engine import fragment_state as F
from softgl.engine import lighting as LT
from softgl.engine import state as S

_JIT = dict(cache=True, error_model="numpy", nogil=True)

PHONG_SLOTS = 7
EYE, NORMAL, FACE = 0, 3, 6          # offsets within the slots

# the lighting block in fsf, relative to fragment_state.LIGHTING_BASE
B_AMBIENT = 0                                    # 4: light model ambient
B_MATERIALS = 4                                  # 2 x MATERIAL_SIZE: front, back
B_LIGHTS = B_MATERIALS + 2 * LT.MATERIAL_SIZE    # up to MAX_LIGHTS x LIGHT_SIZE
BLOCK_SIZE = B_LIGHTS + S.MAX_LIGHTS * LT.LIGHT_SIZE

REFLECTIONS = {"blinn": 0, "phong": 1}


def set_phong_shading(enabled=True, reflection="blinn", ctx=None):
    """Switch per-fragment Phong shading on or off for the current context.

    reflection: "blinn" (the specular term (n.h)^s of GL) or "phong" (Phong's original
    (R.V)^s with R the reflected light direction)."""
    from softgl.engine import context
    if reflection not in REFLECTIONS:
        raise ValueError("reflection must be 'blinn' or 'phong', not %r" % (reflection,))
    ctx = ctx or context.get()
    ctx.state.enabled[S.SOFTGL_PHONG_SHADING] = bool(enabled)
    ctx.state.phong_reflection = REFLECTIONS[reflection]
    ctx.version += 1


def active(ctx, batch):
    """Whether a lit batch is shaded per fragment."""
    st = ctx.state
    per_fragment = st.enabled[S.SOFTGL_PHONG_SHADING] or getattr(st, "bump_map", None) is not None
    return (per_fragment and st.shade_model == C.GL_SMOOTH
            and not batch.material_changes and st.render_mode == C.GL_RENDER)


def vertex_varyings(ctx, batch, eye, modelview, var, layout):
    """Fill the colour and Phong slots of var (n, K); returns the back values (n, nb)
    for two-sided lighting, else None."""
    n = batch.count
    s = layout.phong
    var[:, 0:4] = np.clip(np.broadcast_to(batch.color, (n, 4)), 0.0, 1.0)
    if layout.secondary >= 0:
        var[:, layout.secondary:layout.secondary + 4] = 0.0
    var[:, s + EYE:s + EYE + 3] = eye[:, :3]
    nmat, _ = LT.normal_matrix(modelview)
    unit_eye_normals(np.ascontiguousarray(batch.normal, np.float32).reshape(-1, 3), nmat,
                     var, s + NORMAL)
    var[:, s + FACE] = 0.0
    if not ctx.state.light_model_two_side:
        return None
    back = var[:, :s + PHONG_SLOTS].copy()
    back[:, s + NORMAL:s + NORMAL + 3] *= -1.0
    back[:, s + FACE] = 1.0
    return back


@njit(parallel=True, **_JIT)
def unit_eye_normals(normal, nmat, var, col):
    """var[:, col:col + 3] = the unit eye-space normals nmat n / |nmat n|, in parallel over
    the vertices (one normal row: the same for all).  (NumPy's matmul here went to a BLAS
    whose threads kept spinning on the cores after it, slowing the rasterizer after it.)"""
    n = var.shape[0]
    last = normal.shape[0] - 1
    for i in prange(n):
        nx, ny, nz = LT.eye_normal(normal, min(np.int64(i), last), nmat, np.float32(1.0),
                                   LT.NORMALIZE)
        var[i, col] = nx
        var[i, col + 1] = ny
        var[i, col + 2] = nz


def pack(ctx, layout, fsi, fsf):
    """Put the Phong stage's state into fsi / fsf (layout.phong >= 0)."""
    st = ctx.state
    lights = LT.pack_lights(st)
    base = F.LIGHTING_BASE
    fsf[base + B_AMBIENT:base + B_AMBIENT + 4] = st.light_model_ambient
    no_shine = LT.zero_shininess(st)
    fsf[base + B_MATERIALS:base + B_MATERIALS + LT.MATERIAL_SIZE] = LT.pack_material(
        st.materials[0], no_shine)
    fsf[base + B_MATERIALS + LT.MATERIAL_SIZE:base + B_LIGHTS] = LT.pack_material(
        st.materials[1], no_shine)
    fsf[base + B_LIGHTS:base + B_LIGHTS + lights.size] = lights.reshape(-1)
    cm_front, cm_back = LT.color_material_bits(st)
    mode = LT.mode_bits(st)
    if getattr(st, "phong_reflection", 0):
        mode |= LT.PHONG_REFLECTION
    fsi[F.PHONG_SLOT] = layout.phong
    fsi[F.PHONG_LIGHTS] = lights.shape[0]
    fsi[F.PHONG_MODE] = mode
    fsi[F.PHONG_COLOR_MATERIAL] = cm_front | (cm_back << 4)


@njit(**_JIT)
def shade_fragments(n, rgba, var, mask, fsi, fsf):
    """The lighting equation for each live fragment of a span: rgba (4, n) holds the
    interpolated vertex colour on entry and the lit colour on return; with a separate
    specular colour the specular sum goes to the secondary colour's slots of var."""
    slot = fsi[F.PHONG_SLOT]
    count = np.int64(fsi[F.PHONG_LIGHTS])
    mode = np.int64(fsi[F.PHONG_MODE])
    cm = fsi[F.PHONG_COLOR_MATERIAL]
    base = F.LIGHTING_BASE
    ambient = fsf[base + B_AMBIENT:base + B_AMBIENT + 4]
    materials = fsf[base + B_MATERIALS:base + B_LIGHTS].reshape((1, 2, LT.MATERIAL_SIZE))
    lights = fsf[base + B_LIGHTS:base + B_LIGHTS + count * LT.LIGHT_SIZE].reshape(
        (count, LT.LIGHT_SIZE))
    separate = (mode & LT.SEPARATE_SPECULAR) != 0
    sec = fsi[F.SECONDARY_SLOT]
    f1 = np.float32(1.0)
    for i in range(n):
        if not mask[i]:
            continue
        nx = var[slot + NORMAL, i]
        ny = var[slot + NORMAL + 1, i]
        nz = var[slot + NORMAL + 2, i]
        inv = f1 / np.float32(np.sqrt(nx * nx + ny * ny + nz * nz))
        face = 1 if var[slot + FACE, i] > np.float32(0.5) else 0
        r, g, b, a, sr, sg, sb = LT.light_point(
            var[slot + EYE, i], var[slot + EYE + 1, i], var[slot + EYE + 2, i],
            nx * inv, ny * inv, nz * inv, materials, 0, face,
            rgba[0, i], rgba[1, i], rgba[2, i], rgba[3, i], (cm >> (4 * face)) & 15,
            lights, ambient, mode)
        rgba[0, i] = LT.clamp01(r)
        rgba[1, i] = LT.clamp01(g)
        rgba[2, i] = LT.clamp01(b)
        rgba[3, i] = LT.clamp01(a)
        if separate:
            var[sec, i] = LT.clamp01(sr)
            var[sec + 1, i] = LT.clamp01(sg)
            var[sec + 2, i] = LT.clamp01(sb)
