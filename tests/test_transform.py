"""Coordinate transformations (§2.11) against the formulas: glTranslate/Rotate/Scale,
glOrtho/glFrustum, glLoadMatrix/glMultMatrix (column-major), GLU projections, viewport."""
import math

import numpy as np
import pytest


def model(gl):
    return np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).T      # mathematical M


def test_rotate_matches_the_rodrigues_formula(gl):
    rng = np.random.default_rng(3)
    for _ in range(20):
        angle = rng.uniform(-360, 360)
        axis = rng.normal(size=3)
        gl.glLoadIdentity()
        gl.glRotated(angle, *axis)
        k = axis / np.linalg.norm(axis)
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        a = math.radians(angle)
        R = np.identity(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K
        assert np.allclose(model(gl)[:3, :3], R, atol=1e-12)


def test_composition_order_is_post_multiplication(gl):
    gl.glTranslatef(1, 0, 0)
    gl.glRotatef(90, 0, 0, 1)
    gl.glScalef(2, 3, 4)
    p = model(gl) @ np.array([1, 1, 1, 1.0])
    # scale first, then rotate, then translate
    assert np.allclose(p, [1 - 3, 2, 4, 1])


def test_load_and_mult_matrix_are_column_major(gl):
    m = np.arange(16, dtype=float) + 1
    gl.glLoadMatrixf(m)
    assert np.allclose(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).reshape(-1), m)
    gl.glLoadIdentity()
    gl.glMultMatrixd(m)
    assert np.allclose(model(gl), m.reshape(4, 4).T)
    gl.glLoadTransposeMatrixf(m)
    assert np.allclose(model(gl), m.reshape(4, 4))


def test_ortho_and_frustum_formulas(gl):
    gl.glOrtho(-2, 6, -1, 3, 0.5, 10)
    M = model(gl)
    assert np.allclose(M @ [-2, -1, -0.5, 1], [-1, -1, -1, 1])
    assert np.allclose(M @ [6, 3, -10, 1], [1, 1, 1, 1])
    gl.glLoadIdentity()
    n, f = 1.0, 20.0
    gl.glFrustum(-1, 1, -0.5, 0.5, n, f)
    M = model(gl)
    near = M @ [1, 0.5, -n, 1]
    far = M @ [f, 0.5 * f, -f, 1]
    assert np.allclose(near[:3] / near[3], [1, 1, -1])
    assert np.allclose(far[:3] / far[3], [1, 1, 1])


def test_glu_perspective_and_lookat(gl):
    from softgl import GLU
    GLU.gluPerspective(90.0, 2.0, 1.0, 100.0)
    M = model(gl)
    p = M @ [2.0, 1.0, -1.0, 1.0]                  # on the corner of the near plane
    assert np.allclose(p[:3] / p[3], [1, 1, -1], atol=1e-6)
    gl.glLoadIdentity()
    GLU.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    assert np.allclose(model(gl) @ [0, 0, 0, 1], [0, 0, -5, 1], atol=1e-6)


def test_viewport_and_depth_range_map_ndc_to_window(gl):
    gl.glViewport(10, 20, 40, 20)
    gl.glDepthRange(0.25, 0.75)
    gl.glRasterPos3f(0.5, -0.5, 0.5)
    x, y, z, w = gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)
    assert (x, y) == pytest.approx((10 + 0.75 * 40, 20 + 0.25 * 20))
    assert z == pytest.approx(0.25 + 0.75 * 0.5)


def test_clip_plane_is_stored_in_eye_coordinates(gl):
    gl.glTranslatef(0, 0, -5)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, [0, 0, 1, 0])     # z >= 0 in object space
    eq = gl.glGetClipPlane(gl.GL_CLIP_PLANE0)
    assert np.allclose(eq, [0, 0, 1, 5])                 # z_eye >= -5
