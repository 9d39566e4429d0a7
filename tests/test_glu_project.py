"""softgl.GLU projection helpers against the formulas and round trips."""
import math

import numpy as np
import pytest

import softgl.GLU as G
from softgl.GLU import _gltokens as T
from softgl.GLU._backend import RecordingGL


@pytest.fixture
def rec():
    r = RecordingGL()
    previous = G.use_gl(r)
    yield r
    G.use_gl(previous)


def column_major(m):
    return np.asarray(m, dtype=np.float64).reshape(4, 4).T      # -> row-major math matrix


def test_perspective_matrix_formula(rec):
    G.gluPerspective(60.0, 1.5, 0.5, 20.0)
    (name, (m,)), = rec.take()
    assert name == "glMultMatrixd"
    f = 1 / math.tan(math.radians(30.0))
    expect = np.array([[f / 1.5, 0, 0, 0], [0, f, 0, 0],
                       [0, 0, (20.0 + 0.5) / (0.5 - 20.0), 2 * 20.0 * 0.5 / (0.5 - 20.0)],
                       [0, 0, -1, 0]])
    assert np.allclose(column_major(m), expect, rtol=1e-14, atol=1e-15)


def test_perspective_degenerate_does_nothing(rec):
    G.gluPerspective(60.0, 1.0, 1.0, 1.0)
    G.gluPerspective(0.0, 1.0, 1.0, 2.0)
    G.gluPerspective(60.0, 0.0, 1.0, 2.0)
    assert rec.take() == []


def look_at_reference(eye, center, up):
    f = np.subtract(center, eye) / np.linalg.norm(np.subtract(center, eye))
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    rot = np.eye(4)
    rot[0, :3], rot[1, :3], rot[2, :3] = s, u, -f
    trans = np.eye(4)
    trans[:3, 3] = -np.asarray(eye)
    return rot @ trans


def test_look_at_matches_the_viewing_transform(rec):
    rng = np.random.default_rng(1)
    for _ in range(20):
        eye, center = rng.normal(size=3) * 5, rng.normal(size=3)
        up = rng.normal(size=3)
        G.gluLookAt(*eye, *center, *up)
        (n1, (m,)), (n2, t) = rec.take()
        assert (n1, n2) == ("glMultMatrixf", "glTranslated")
        trans = np.eye(4)
        trans[:3, 3] = t
        got = column_major(m) @ trans
        assert np.allclose(got, look_at_reference(eye, center, up), atol=2e-5)
        # the eye maps to the origin, the centre onto the -z axis
        c = got @ np.append(center, 1.0)
        assert abs(c[0]) < 1e-4 and abs(c[1]) < 1e-4 and c[2] < 0


def test_pick_matrix_maps_region_to_whole_viewport(rec):
    vp = (10, 20, 300, 200)
    G.gluPickMatrix(100.0, 80.0, 6.0, 4.0, vp)
    (n1, t), (n2, s) = rec.take()
    assert (n1, n2) == ("glTranslatef", "glScalef")
    m = np.diag([s[0], s[1], s[2], 1.0])
    m[:3, 3] = t
    # NDC of the pick centre goes to 0, the region's edges to +-1
    ndc = lambda x, y: (2 * (x - vp[0]) / vp[2] - 1, 2 * (y - vp[1]) / vp[3] - 1)
    for (x, y), target in [((100, 80), (0, 0)), ((103, 82), (1, 1)), ((97, 78), (-1, -1))]:
        p = m @ np.array([*ndc(x, y), 0, 1])
        assert np.allclose(p[:2], target, atol=1e-5)
    G.gluPickMatrix(1, 1, 0, 5, vp)
    assert rec.take() == []


def test_ortho2d(rec):
    G.gluOrtho2D(0, 640, 0, 480)
    assert rec.take() == [("glOrtho", (0.0, 640.0, 0.0, 480.0, -1.0, 1.0))]


def random_setup(rng):
    model = np.eye(4)
    model[:3, :3] = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    model[:3, 3] = rng.normal(size=3) - [0, 0, 8]
    f = 1 / math.tan(math.radians(25))
    n, fa = 0.5, 50.0
    proj = np.array([[f, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (fa + n) / (n - fa), 2 * fa * n / (n - fa)], [0, 0, -1, 0]])
    return model.T.reshape(16), proj.T.reshape(16), (5, 7, 320, 240)


def test_project_matches_pipeline_and_unproject_inverts_it():
    rng = np.random.default_rng(7)
    for _ in range(50):
        model, proj, vp = random_setup(rng)
        obj = rng.normal(size=3)
        win = G.gluProject(*obj, model, proj, vp)
        clip = column_major(proj) @ column_major(model) @ np.append(obj, 1)
        ndc = clip[:3] / clip[3]
        expect = (vp[0] + vp[2] * (ndc[0] + 1) / 2, vp[1] + vp[3] * (ndc[1] + 1) / 2,
                  (ndc[2] + 1) / 2)
        assert np.allclose(win, expect, rtol=1e-12)
        back = G.gluUnProject(*win, model, proj, vp)
        assert np.allclose(back, obj, atol=1e-9)
        x, y, z, w = G.gluUnProject4(*win, 1.0, model, proj, vp, 0.0, 1.0)
        assert np.all(np.isfinite([x, y, z, w]))


def test_project_reads_current_matrices_when_omitted(rec):
    rng = np.random.default_rng(3)
    model, proj, vp = random_setup(rng)
    rec.state = {T.GL_MODELVIEW_MATRIX: model.reshape(4, 4), T.GL_PROJECTION_MATRIX:
                 proj.reshape(4, 4), T.GL_VIEWPORT: np.array(vp)}
    assert G.gluProject(0.1, 0.2, 0.3) == G.gluProject(0.1, 0.2, 0.3, model, proj, vp)
    assert G.gluUnProject(10, 20, 0.5) == G.gluUnProject(10, 20, 0.5, model, proj, vp)
    assert [n for n, a in rec.take()][:3] == ["glGetDoublev", "glGetDoublev", "glGetIntegerv"]


def test_projection_failure_raises_value_error():
    zero = [0.0] * 16
    with pytest.raises(ValueError):
        G.gluProject(1, 2, 3, np.eye(4).reshape(16), zero, (0, 0, 10, 10))
    with pytest.raises(ValueError):
        G.gluUnProject(1, 2, 0.5, np.eye(4).reshape(16), zero, (0, 0, 10, 10))


def test_error_strings_and_get_string():
    assert G.gluErrorString(G.GLU_INVALID_ENUM) == b"invalid enumerant"
    assert G.gluErrorString(0x0505) == b"out of memory"
    assert G.gluErrorString(G.GLU_TESS_MISSING_BEGIN_POLYGON).startswith(b"gluTessBeginPolygon")
    assert G.gluErrorString(G.GLU_NURBS_ERROR1) == b"spline order un-supported"
    assert G.gluErrorString(123) is None
    assert G.gluGetString(G.GLU_VERSION) == b"1.3"
    assert G.gluCheckExtension(b"GLU_EXT_nurbs_tessellator", G.gluGetString(G.GLU_EXTENSIONS))
    assert not G.gluCheckExtension(b"GLU_EXT_nurbs", G.gluGetString(G.GLU_EXTENSIONS))
    assert str(G.GLU_FILL) == "GLU_FILL" and G.GLU_FILL == 100012
