"""softgl.GLU quadrics: call streams identical to libGLU's, geometry against the analytic surfaces."""
import ast
import math
from pathlib import Path

import numpy as np
import pytest

import softgl.GLU as G
from softgl.GLU import _gltokens as T
from softgl.GLU._backend import RecordingGL, float_args

DATA = Path(__file__).parent / "data" / "glu_libglu_calls.npz"
OPS = {1: "glBegin", 2: "glEnd", 3: "glVertex3f", 4: "glNormal3f", 5: "glTexCoord2f",
       6: "glMultMatrixf", 7: "glMultMatrixd", 8: "glTranslated", 9: "glTranslatef",
       10: "glScalef", 11: "glOrtho"}
NARGS = {1: 1, 2: 0, 3: 3, 4: 3, 5: 2, 6: 16, 7: 16, 8: 3, 9: 3, 10: 3, 11: 6}


@pytest.fixture
def rec():
    r = RecordingGL()
    previous = G.use_gl(r)
    yield r
    G.use_gl(previous)


def decode(ops, vals):
    calls, k = [], 0
    for op in ops.tolist():
        n = NARGS[op]
        calls.append((OPS[op], tuple(vals[k:k + n].tolist())))
        k += n
    return calls


def quadric(style=G.GLU_FILL, normals=G.GLU_SMOOTH, orient=G.GLU_OUTSIDE, tex=False):
    q = G.gluNewQuadric()
    G.gluQuadricDrawStyle(q, style)
    G.gluQuadricNormals(q, normals)
    G.gluQuadricOrientation(q, orient)
    G.gluQuadricTexture(q, tex)
    return q


def test_call_streams_identical_to_libglu(rec):
    """Streams recorded from libGLU 9.0 by tools/check_glu_calls.py, compared bit for bit."""
    data = np.load(DATA)
    labels = data["labels"]
    assert len(labels) > 600
    for idx, label in enumerate(labels):
        fn, args, state = ast.literal_eval(str(label))
        if state is not None:
            getattr(G, fn)(quadric(*state[:3], tex=state[3]), *args)
        else:
            getattr(G, fn)(*args)
        mine = float_args(rec.take())
        ref = decode(data["ops_%d" % idx], data["args_%d" % idx])
        assert mine == ref, label


def vertices(calls):
    return np.array([a for n, a in calls if n == "glVertex3f"], dtype=np.float64)


def test_sphere_on_surface_with_radial_normals(rec):
    G.gluSphere(quadric(), 2.5, 16, 9)
    calls = float_args(rec.take())
    v = vertices(calls)
    assert np.allclose(np.linalg.norm(v, axis=1), 2.5, rtol=1e-6)
    normal = None
    for name, a in calls:          # each vertex's current normal is its direction
        if name == "glNormal3f":
            normal = np.array(a)
        elif name == "glVertex3f":
            assert np.allclose(normal, np.array(a) / 2.5, atol=1e-6)


def test_sphere_fill_structure_counts(rec):
    slices, stacks = 10, 6
    G.gluSphere(quadric(), 1.0, slices, stacks)
    begins = [a[0] for n, a in rec.take() if n == "glBegin"]
    assert begins == [T.GL_TRIANGLE_FAN] * 2 + [T.GL_QUAD_STRIP] * (stacks - 2)
    G.gluSphere(quadric(tex=True), 1.0, slices, stacks)   # texturing: no fans at the poles
    calls = rec.take()
    assert [a[0] for n, a in calls if n == "glBegin"] == [T.GL_QUAD_STRIP] * stacks
    assert len(vertices(calls)) == stacks * 2 * (slices + 1)


def test_sphere_texcoords_are_longitude_latitude(rec):
    G.gluSphere(quadric(tex=True, normals=G.GLU_NONE), 1.0, 8, 4)
    calls = float_args(rec.take())
    st = None
    for name, a in calls:
        if name == "glTexCoord2f":
            st = a
        elif name == "glVertex3f":
            x, y, z = a
            assert math.isclose(st[1], 1 - math.acos(max(-1, min(1, z))) / math.pi, abs_tol=1e-6)
            if math.hypot(x, y) > 1e-6 and 0.01 < st[0] < 0.99:
                # longitude measured from +y towards +x, s = 1 - angle / 2pi
                angle = math.atan2(x, y) % (2 * math.pi)
                assert math.isclose(st[0], 1 - angle / (2 * math.pi), abs_tol=1e-6)


def test_cylinder_radius_linear_in_height(rec):
    G.gluCylinder(quadric(), 2.0, 0.5, 3.0, 12, 5)
    v = vertices(rec.take())
    r = np.hypot(v[:, 0], v[:, 1])
    assert np.allclose(r, 2.0 + (0.5 - 2.0) * v[:, 2] / 3.0, atol=1e-6)
    assert set(np.round(v[:, 2], 6)) == {round(3.0 * j / 5, 6) for j in range(6)}


def test_cylinder_inside_reverses_winding_and_normals(rec):
    G.gluCylinder(quadric(), 1.0, 1.0, 1.0, 6, 1)
    out = float_args(rec.take())
    G.gluCylinder(quadric(orient=G.GLU_INSIDE), 1.0, 1.0, 1.0, 6, 1)
    ins = float_args(rec.take())
    vo, vi = vertices(out), vertices(ins)
    assert np.array_equal(vo[0::2], vi[1::2]) and np.array_equal(vo[1::2], vi[0::2])
    no = np.array([a for n, a in out if n == "glNormal3f"])
    ni = np.array([a for n, a in ins if n == "glNormal3f"])
    assert np.allclose(no[:, :2], -ni[:, :2])


def test_disk_texcoords_map_the_unit_square(rec):
    G.gluDisk(quadric(tex=True), 0.5, 2.0, 10, 3)
    calls = float_args(rec.take())
    st = None
    for name, a in calls:
        if name == "glTexCoord2f":
            st = a
        elif name == "glVertex3f":
            assert np.allclose(st, (0.5 + a[0] / 4.0, 0.5 + a[1] / 4.0), atol=1e-6)
    assert calls[0] == ("glNormal3f", (0.0, 0.0, 1.0))


def test_partial_disk_spans_the_sweep(rec):
    G.gluQuadricDrawStyle(q := quadric(), G.GLU_POINT)
    G.gluPartialDisk(q, 1.0, 2.0, 4, 1, 90.0, 90.0)
    v = vertices(rec.take())
    angles = np.degrees(np.arctan2(v[:, 0], v[:, 1])) % 360     # clockwise from +y
    assert np.allclose(sorted(set(np.round(angles, 4))), [90.0, 112.5, 135.0, 157.5, 180.0])


def test_invalid_values_report_through_callback_and_draw_nothing(rec):
    q = quadric()
    errors = []
    G.gluQuadricCallback(q, G.GLU_ERROR, errors.append)
    G.gluSphere(q, -1.0, 10, 10)
    G.gluCylinder(q, 1.0, 1.0, 1.0, 1, 1)
    G.gluDisk(q, 2.0, 1.0, 10, 1)
    G.gluCylinder(q, 0.0, 0.0, 0.0, 8, 2)        # zero length
    G.gluQuadricDrawStyle(q, 12345)
    assert errors == [G.GLU_INVALID_VALUE] * 4 + [G.GLU_INVALID_ENUM]
    assert rec.take() == []
    with pytest.raises(ValueError):
        G.gluQuadricCallback(q, G.GLU_TESS_VERTEX, errors.append)


def test_nan_and_huge_inputs_do_not_hang(rec):
    q = quadric()
    errors = []
    G.gluQuadricCallback(q, G.GLU_ERROR, errors.append)
    G.gluSphere(q, float("nan"), 8, 4)
    G.gluPartialDisk(q, 0.0, 1.0, 8, 2, float("inf"), 90.0)
    G.gluCylinder(q, 1.0, 1.0, 1.0, 10, 10 ** 9)
    assert errors == [G.GLU_OUT_OF_MEMORY]
    G.gluSphere(q, 1.0, 10 ** 6, 10 ** 6)        # clamped to libGLU's 239 x 239
    begins = [a for n, a in rec.take() if n == "glBegin"]
    assert len(begins) > 239
