"""Texture coordinate generation (§2.11.4) and the texture matrix against the formulas,
read back through feedback mode (GL_4D_COLOR_TEXTURE reports each vertex's coordinates
after texgen and the GL_TEXTURE matrix), and through rendering:

  OBJECT_LINEAR   g = p . (x_o, y_o, z_o, w_o)
  EYE_LINEAR      g = (p M^-1) . (x_e, y_e, z_e, w_e), M the modelview at glTexGen time
  SPHERE_MAP      u = e / |e|, r = u - 2 n (n . u), m = 2 sqrt(r_x² + r_y² + (r_z + 1)²),
                  (s, t) = (r_x / m + 1/2, r_y / m + 1/2)
  NORMAL_MAP      (s, t, r) = n          REFLECTION_MAP  (s, t, r) = r
with e the eye position and n the eye normal (the inverse transpose of the modelview,
normalized under GL_NORMALIZE).
"""
import math

import numpy as np
import pytest

from conftest import pixel_ortho

RNG = np.random.default_rng(41)
POINTS = np.column_stack([RNG.uniform(-2, 2, (12, 3)), np.ones(12)])
POINTS[3, 3] = 2.0                                       # one vertex with w != 1
POINTS[3, :3] *= 2.0
NORMALS = RNG.normal(size=(12, 3))
NORMALS /= np.linalg.norm(NORMALS, axis=1, keepdims=True)
TEXCOORD = (0.25, -0.5, 0.75, 1.5)


def rotation(deg, axis):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    x, y, z = a
    r = np.array([[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                  [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                  [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]])
    m = np.identity(4)
    m[:3, :3] = r
    return m


def translation(x, y, z):
    m = np.identity(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x, y, z):
    return np.diag([x, y, z, 1.0])


MV1 = translation(0.5, -0.3, -6.0) @ rotation(35, (1, 2, 3))
MV2 = translation(-0.4, 0.2, -5.0) @ rotation(-50, (2, -1, 0.5))


def load(gl, mode, m):
    gl.glMatrixMode(mode)
    gl.glLoadMatrixd(np.asarray(m, float).T.ravel())    # column-major


def feedback_texcoords(gl, modelview, normals=True, texture_matrix=None):
    """The texture coordinates of POINTS drawn as GL_POINTS under `modelview` (eye
    coordinates stay inside the big orthographic volume)."""
    gl.glViewport(0, 0, 64, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-20, 20, -20, 20, -20, 20)
    if texture_matrix is not None:
        load(gl, gl.GL_TEXTURE, texture_matrix)
    load(gl, gl.GL_MODELVIEW, modelview)
    gl.glFeedbackBuffer(10000, gl.GL_4D_COLOR_TEXTURE)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glTexCoord4f(*TEXCOORD)
    gl.glBegin(gl.GL_POINTS)
    for p, n in zip(POINTS, NORMALS):
        if normals:
            gl.glNormal3f(*n)
        gl.glVertex4f(*p)
    gl.glEnd()
    records = gl.glRenderMode(gl.GL_RENDER)
    assert len(records) == len(POINTS)
    assert gl.glGetError() == gl.GL_NO_ERROR
    return np.array([v.texture for _, v in records], float)


def gen_mode(gl, coords, mode):
    for c in coords:
        gl.glTexGeni(getattr(gl, "GL_" + c), gl.GL_TEXTURE_GEN_MODE, getattr(gl, "GL_" + mode))
        gl.glEnable(getattr(gl, "GL_TEXTURE_GEN_" + c))


def eye_normals(modelview, normalize=False):
    n = NORMALS @ np.linalg.inv(modelview[:3, :3])      # n' = n M^-1 (row vector)
    if normalize:
        n = n / np.linalg.norm(n, axis=1, keepdims=True)
    return n


def reflections(modelview, normalize=False):
    e = POINTS @ modelview.T
    u = e[:, :3] / np.linalg.norm(e[:, :3], axis=1, keepdims=True)
    n = eye_normals(modelview, normalize)
    return u - 2 * n * np.sum(n * u, axis=1, keepdims=True)


def test_object_linear(gl):
    planes = {"S": (0.5, -1.0, 0.25, 0.1), "T": (0.0, 2.0, 0.0, -1.0),
              "R": (1.0, 1.0, 1.0, 0.0), "Q": (0.0, 0.0, 0.5, 2.0)}
    for c, p in planes.items():
        gl.glTexGenfv(getattr(gl, "GL_" + c), gl.GL_OBJECT_PLANE, p)
    gen_mode(gl, "STRQ", "OBJECT_LINEAR")
    got = feedback_texcoords(gl, MV2)
    want = POINTS @ np.array([planes[c] for c in "STRQ"]).T
    np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-5)


def test_eye_linear_plane_is_taken_through_the_modelview_at_texgen_time(gl):
    """The plane given under MV1 is stored as p MV1^-1; drawing under MV2 then gives
    (p MV1^-1) . (MV2 x_o)."""
    planes = {"S": (1.0, 0.0, 0.0, 0.5), "T": (0.3, -0.7, 0.2, 0.0),
              "R": (0.0, 0.0, 1.0, 3.0), "Q": (0.1, 0.2, 0.3, 1.0)}
    load(gl, gl.GL_MODELVIEW, MV1)
    for c, p in planes.items():
        gl.glTexGendv(getattr(gl, "GL_" + c), gl.GL_EYE_PLANE, p)
    gen_mode(gl, "STRQ", "EYE_LINEAR")
    got = feedback_texcoords(gl, MV2)
    stored = np.array([planes[c] for c in "STRQ"]) @ np.linalg.inv(MV1)
    want = (POINTS @ MV2.T) @ stored.T
    np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-5)
    # the stored plane is what glGetTexGen reports
    np.testing.assert_allclose(gl.glGetTexGendv(gl.GL_T, gl.GL_EYE_PLANE), stored[1], rtol=1e-9)


def test_eye_linear_default_planes_under_identity(gl):
    """Default EYE_PLANE of s is (1, 0, 0, 0), of t (0, 1, 0, 0): s = x_e, t = y_e."""
    gen_mode(gl, "ST", "EYE_LINEAR")
    got = feedback_texcoords(gl, MV2)
    e = POINTS @ MV2.T
    np.testing.assert_allclose(got[:, :2], e[:, :2], rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(got[:, 2:], np.tile(TEXCOORD[2:], (len(POINTS), 1)), atol=1e-6)


@pytest.mark.parametrize("normalize", [False, True])
def test_sphere_map(gl, normalize):
    mv = MV2 @ (scaling(1.5, 0.5, 2.0) if normalize else np.identity(4))
    if normalize:
        gl.glEnable(gl.GL_NORMALIZE)
    gen_mode(gl, "ST", "SPHERE_MAP")
    got = feedback_texcoords(gl, mv)
    r = reflections(mv, normalize)
    m = 2 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1) ** 2)
    np.testing.assert_allclose(got[:, 0], r[:, 0] / m + 0.5, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(got[:, 1], r[:, 1] / m + 0.5, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(got[:, 2:], np.tile(TEXCOORD[2:], (len(POINTS), 1)), atol=1e-6)


@pytest.mark.parametrize("normalize", [False, True])
def test_normal_map_and_reflection_map(gl, normalize):
    mv = MV1 @ (scaling(2.0, 1.0, 0.5) if normalize else np.identity(4))
    if normalize:
        gl.glEnable(gl.GL_NORMALIZE)
    gen_mode(gl, "STR", "NORMAL_MAP")
    got = feedback_texcoords(gl, mv)
    np.testing.assert_allclose(got[:, :3], eye_normals(mv, normalize), rtol=1e-5, atol=1e-5)
    assert np.allclose(got[:, 3], TEXCOORD[3])
    gen_mode(gl, "STR", "REFLECTION_MAP")
    got = feedback_texcoords(gl, mv)
    np.testing.assert_allclose(got[:, :3], reflections(mv, normalize), rtol=1e-5, atol=1e-5)


def test_mixed_modes_and_ungenerated_coordinates(gl):
    """Each coordinate on its own: s object-linear, t reflection-map, r not generated
    (the current coordinate), q eye-linear."""
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.0, 1.0, 0.0, 0.0))
    gen_mode(gl, "S", "OBJECT_LINEAR")
    gen_mode(gl, "T", "REFLECTION_MAP")
    gl.glTexGenfv(gl.GL_Q, gl.GL_EYE_PLANE, (0.0, 0.0, -1.0, 0.0))   # under identity
    gen_mode(gl, "Q", "EYE_LINEAR")
    got = feedback_texcoords(gl, MV1)
    np.testing.assert_allclose(got[:, 0], POINTS[:, 1], rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(got[:, 1], reflections(MV1)[:, 1], rtol=1e-5, atol=1e-5)
    assert np.allclose(got[:, 2], TEXCOORD[2])
    np.testing.assert_allclose(got[:, 3], -(POINTS @ MV1.T)[:, 2], rtol=1e-5, atol=1e-5)


def test_texture_matrix_applies_after_generation(gl):
    T = translation(0.1, 0.2, 0.3) @ rotation(20, (0, 0, 1)) @ scaling(2.0, 0.5, 1.0)
    T[3] = (0.1, 0.0, 0.2, 1.0)                     # a projective row too
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (1.0, 0.0, 0.0, 0.0))
    gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (0.0, 0.0, 1.0, 0.5))
    gen_mode(gl, "ST", "OBJECT_LINEAR")
    got = feedback_texcoords(gl, MV2, texture_matrix=T)
    st = np.column_stack([POINTS[:, 0], POINTS[:, 2] + 0.5 * POINTS[:, 3],
                          np.full(len(POINTS), TEXCOORD[2]), np.full(len(POINTS), TEXCOORD[3])])
    np.testing.assert_allclose(got, st @ T.T, rtol=1e-5, atol=1e-5)


def test_texture_matrix_stack_per_unit(gl):
    """Each unit has its own GL_TEXTURE stack (glActiveTexture selects it); feedback
    reports unit 0, whose matrix the other unit's does not disturb."""
    gl.glActiveTexture(gl.GL_TEXTURE1)
    load(gl, gl.GL_TEXTURE, scaling(9.0, 9.0, 9.0))
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glPushMatrix()
    gl.glTranslatef(1.0, 2.0, 3.0)
    got = feedback_texcoords(gl, MV2)
    want = np.array(TEXCOORD) + np.array([1.0, 2.0, 3.0, 0.0]) * TEXCOORD[3]
    np.testing.assert_allclose(got, np.tile(want, (len(POINTS), 1)), rtol=1e-6)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glPopMatrix()
    got = feedback_texcoords(gl, MV2)
    np.testing.assert_allclose(got, np.tile(TEXCOORD, (len(POINTS), 1)), rtol=1e-6)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    m = np.array(gl.glGetDoublev(gl.GL_TEXTURE_MATRIX)).reshape(4, 4)
    assert np.allclose(np.diag(m), [9, 9, 9, 1])


def ramp_texture(gl):
    """A 64-texel 1D texture whose texel i has red = 4 i (NEAREST, REPLACE)."""
    tex = np.zeros((64, 4), np.uint8)
    tex[:, 0] = np.arange(64) * 4
    tex[:, 3] = 255
    gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 64, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex)
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_1D, p, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_1D)


def rendered_red(gl):
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 3)[:, :, 0].astype(int)


@pytest.mark.parametrize("mode", ["OBJECT_LINEAR", "EYE_LINEAR"])
def test_generated_coordinates_are_rasterized(gl, mode):
    """s = x / 64 (+ y / 1024) generated per vertex and interpolated: pixel (x, y) shows
    texel floor(s 64), i.e. red = 4 floor(x + 1/2 + (y + 1/2) / 16)."""
    ramp_texture(gl)
    pixel_ortho(gl)
    plane = (1 / 64, 1 / 1024, 0.0, 0.0)
    gl.glTexGenfv(gl.GL_S, getattr(gl, "GL_" + ("OBJECT" if mode == "OBJECT_LINEAR" else "EYE")
                                    + "_PLANE"), plane)
    gen_mode(gl, "S", mode)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (64, 0), (64, 64), (0, 64)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    ys, xs = np.mgrid[0:64, 0:64] + 0.5
    u = xs + ys / 16
    ok = (np.abs(u - np.round(u)) > 0.01) & (u < 64)
    want = 4 * np.floor(u)
    got = rendered_red(gl)
    assert (got[ok] == want[ok]).all()


def test_texture_matrix_scales_rasterized_coordinates(gl):
    """The GL_TEXTURE matrix scales s by 1/2 and shifts it by 1/4: texel floor(x/2 + 16)."""
    ramp_texture(gl)
    pixel_ortho(gl)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.25, 0.0, 0.0)
    gl.glScalef(0.5, 1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (64, 0), (64, 64), (0, 64)):
        gl.glTexCoord1f(x / 64 + 0.001)
        gl.glVertex2f(x, y)
    gl.glEnd()
    xs = np.arange(64) + 0.5
    want = 4 * np.floor(((xs / 64 + 0.001) * 0.5 + 0.25) * 64)
    got = rendered_red(gl)
    assert (got == want[None, :]).all()
