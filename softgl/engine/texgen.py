"""Texture coordinates of the vertices (§2.11.4): generation and the texture matrix.

For every coordinate (s, t, r, q) with GL_TEXTURE_GEN_* enabled on the unit, glTexGen's
mode replaces the vertex's coordinate:

  OBJECT_LINEAR   g = p_o . (x_o, y_o, z_o, w_o)                    (object coordinates)
  EYE_LINEAR      g = p_e . (x_e, y_e, z_e, w_e), p_e = p M^-1 at glTexGen time
  SPHERE_MAP      u = unit vector to the vertex (eye), n the eye normal,
                  r = u - 2 n (n . u), m = 2 sqrt(r_x^2 + r_y^2 + (r_z + 1)^2),
                  s = r_x / m + 1/2, t = r_y / m + 1/2            (§6.2.4's environment map)
  NORMAL_MAP      (s, t, r) = n                                     (cube maps, GL 1.3)
  REFLECTION_MAP  (s, t, r) = r

n is the normal transformed to eye coordinates as lighting uses it (inverse transpose of
the modelview, then GL_NORMALIZE or GL_RESCALE_NORMAL).  Then the unit's GL_TEXTURE
matrix multiplies (s, t, r, q).  Vectorised with NumPy over the whole batch; the products
with matrices and planes compiled (rows_times).
"""
import numpy as np
from numba import njit, prange

from softgl.GL import constants as C
from softgl.engine import lighting

GEN_CAPS = (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)
_IDENTITY = np.identity(4)


@njit(cache=True, error_model="numpy", nogil=True, parallel=True)
def rows_times(a, m):
    """a @ m.T for an (n, k) array of rows and an (r, k) matrix, compiled and parallel over
    the rows.  (NumPy's matmul would call a BLAS whose threads keep spinning on the cores
    after it, slowing the rasterizer that follows.)"""
    n = a.shape[0]
    out = np.empty((n, m.shape[0]), np.float64)
    for i in prange(n):
        for r in range(m.shape[0]):
            s = 0.0
            for c in range(m.shape[1]):
                s += m[r, c] * a[i, c]
            out[i, r] = s
    return out


def _plane(p):
    return np.asarray(p, np.float64).reshape(1, 4)


def eye_normals(ctx, batch, modelview):
    """(n, 3) eye-space normals of a batch, normalised or rescaled as the state says."""
    n = batch.count
    nmat, scale = lighting.normal_matrix(modelview)
    normal = np.broadcast_to(np.asarray(batch.normal, np.float64).reshape(-1, 3), (n, 3))
    ne = rows_times(normal, nmat.astype(np.float64))
    en = ctx.state.enabled
    if en[C.GL_NORMALIZE]:
        with np.errstate(all="ignore"):
            ne = ne / np.linalg.norm(ne, axis=1, keepdims=True)
    elif en[C.GL_RESCALE_NORMAL]:
        ne = ne * float(scale)
    return ne


def reflection_vectors(eye, ne):
    """r = u - 2 n (n . u) with u the unit vector from the eye to the vertex."""
    p = eye[:, :3]
    with np.errstate(all="ignore"):
        u = p / np.linalg.norm(p, axis=1, keepdims=True)
    u = np.nan_to_num(u)
    return u - 2.0 * ne * np.sum(ne * u, axis=1, keepdims=True)


def sphere_map(r):
    """(s, t) of the sphere map for reflection vectors r (n, 3)."""
    m = 2.0 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2)
    with np.errstate(all="ignore"):
        s = np.where(m > 0, r[:, 0] / m, 0.0) + 0.5
        t = np.where(m > 0, r[:, 1] / m, 0.0) + 0.5
    return s, t


def texture_coordinates(ctx, unit, batch, eye, modelview):
    """(n, 4) float64 texture coordinates of unit `unit` for a batch (after texgen and the
    texture matrix)."""
    n = batch.count
    en = ctx.state.enabled
    tc = np.array(np.broadcast_to(np.asarray(batch.texcoord[unit], np.float64), (n, 4)))
    gens = [en[(cap, unit)] for cap in GEN_CAPS]
    if any(gens):
        tu = ctx.state.texture_units[unit]
        ne = refl = sphere = None
        for i in range(4):
            if not gens[i]:
                continue
            g = tu.gen[i]
            mode = g.mode
            if mode == C.GL_OBJECT_LINEAR:
                tc[:, i] = rows_times(batch.position, _plane(g.object_plane))[:, 0]
            elif mode == C.GL_EYE_LINEAR:
                tc[:, i] = rows_times(eye, _plane(g.eye_plane))[:, 0]
            else:
                if ne is None:
                    ne = eye_normals(ctx, batch, modelview)
                if mode == C.GL_NORMAL_MAP:
                    if i < 3:
                        tc[:, i] = ne[:, i]
                    continue
                if refl is None:
                    refl = reflection_vectors(eye, ne)
                if mode == C.GL_REFLECTION_MAP:
                    if i < 3:
                        tc[:, i] = refl[:, i]
                elif mode == C.GL_SPHERE_MAP and i < 2:
                    if sphere is None:
                        sphere = sphere_map(refl)
                    tc[:, i] = sphere[i]
    m = ctx.texture_matrix[unit].top
    if not np.array_equal(m, _IDENTITY):
        tc = rows_times(tc, np.asarray(m, np.float64))
    return tc
