"""The lighting equation (§2.14) against values computed by hand, term by term.

Colours are read back in feedback mode (GL_3D_COLOR), which reports each vertex's lit,
clamped colour as a float, so the tests see the equation's value itself rather than
8-bit pixels.  Each test sets one term up in isolation (the others zero) and compares
with the formula written out with NumPy.
"""
import math

import numpy as np
import pytest

import softgl
from softgl.GL import *
from softgl.GLU import *
from softgl.error import GLError

BLACK = [0.0, 0.0, 0.0, 1.0]
WHITE = [1.0, 1.0, 1.0, 1.0]
TOL = 2e-6


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


@pytest.fixture(autouse=True)
def context():
    """A fresh context with lighting on, everything but the term under test zero."""
    ctx = softgl.offscreen(64, 64)
    glMatrixMode(GL_PROJECTION)
    glOrtho(-10, 10, -10, 10, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, BLACK)
    for pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION):
        glMaterialfv(GL_FRONT_AND_BACK, pname, BLACK)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, BLACK)
    glLightfv(GL_LIGHT0, GL_SPECULAR, BLACK)
    return ctx


def lit(vertices, mode=GL_POINTS):
    """Colours of the vertices [(normal, position(3|4)), ...], fed back."""
    glFeedbackBuffer(10000, GL_3D_COLOR)
    glRenderMode(GL_FEEDBACK)
    glBegin(mode)
    for normal, position in vertices:
        glNormal3f(*normal)
        if len(position) == 4:
            glVertex4f(*position)
        else:
            glVertex3f(*position)
    glEnd()
    out = []
    for record in glRenderMode(GL_RENDER):
        for item in record[1:]:
            for v in (item if isinstance(item, (list, tuple)) else [item]):
                out.append(v.color)
    return np.array(out, float)


def one(normal=(0, 0, 1), position=(0, 0, 0)):
    return lit([(normal, position)])[0]


# ---------------------------------------------------------------------------- defaults
def test_defaults_of_the_state_tables():
    softgl.offscreen(8, 8)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), WHITE)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_SPECULAR), WHITE)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT1, GL_DIFFUSE), BLACK)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT7, GL_SPECULAR), BLACK)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT3, GL_AMBIENT), BLACK)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT2, GL_POSITION), [0, 0, 1, 0])
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION), [0, 0, -1])
    assert glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF) == 180.0
    assert glGetLightfv(GL_LIGHT2, GL_CONSTANT_ATTENUATION) == 1.0
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_AMBIENT), [0.2, 0.2, 0.2, 1])
    np.testing.assert_allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), [0.8, 0.8, 0.8, 1])
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_SPECULAR), BLACK)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_EMISSION), BLACK)
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 0.0
    np.testing.assert_allclose(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), [0.2, 0.2, 0.2, 1])
    assert glGetIntegerv(GL_MAX_LIGHTS) >= 8
    # LIGHT0 alone, default material, normal towards the default light (0, 0, 1, 0):
    # 0.2 * 0.2 (global ambient) + 0.8 * 1 (diffuse)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    np.testing.assert_allclose(one(), [0.84, 0.84, 0.84, 1.0], atol=TOL)


# ---------------------------------------------------------------------------- terms
def test_emission_and_global_ambient():
    glDisable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_EMISSION, [0.1, 0.2, 0.3, 1])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.5, 0.4, 0.2, 1])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.4, 0.5, 1.0, 1])
    np.testing.assert_allclose(one()[:3], [0.1 + 0.2, 0.2 + 0.2, 0.3 + 0.2], atol=TOL)
    # independent of the normal
    np.testing.assert_allclose(one(normal=(0, 0, -1))[:3], [0.3, 0.4, 0.5], atol=TOL)


def test_light_ambient_does_not_depend_on_the_normal():
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.5, 0.25, 1.0, 1])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.4, 0.4, 0.2, 1])
    for n in ((0, 0, 1), (0, 0, -1), (1, 0, 0)):
        np.testing.assert_allclose(one(normal=n)[:3], [0.2, 0.1, 0.2], atol=TOL)


@pytest.mark.parametrize("angle", [0.0, 30.0, 60.0, 89.0, 91.0, 150.0])
def test_diffuse_is_lambert(angle):
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 0.5, 0.25, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.8, 0.8, 1])
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 5, 0])     # directional: its length is irrelevant
    a = math.radians(angle)
    n_dot_l = max(math.cos(a), 0.0)
    got = one(normal=(math.sin(a), 0, math.cos(a)))
    np.testing.assert_allclose(got[:3], 0.8 * n_dot_l * np.array([1.0, 0.5, 0.25]), atol=TOL)


def test_alpha_is_the_diffuse_alpha():
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 0.3])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0, 0, 0, 0.9])
    glMaterialfv(GL_FRONT, GL_EMISSION, [0, 0, 0, 0.7])
    assert abs(one()[3] - 0.3) < TOL


def specular_setup(shininess):
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 0.5, 0.25, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.8, 0.8, 0.8, 1])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess)


def test_specular_blinn_infinite_viewer():
    specular_setup(10.0)
    light = unit([0, 1, 1])
    glLightfv(GL_LIGHT0, GL_POSITION, list(light) + [0])
    h = unit(light + [0, 0, 1])
    for n in (unit([0, 0.2, 1]), unit([0, 1, 0.1]), unit([0.3, 0.4, 0.5])):
        expected = 0.8 * max(n @ h, 0) ** 10 * np.array([1.0, 0.5, 0.25])
        np.testing.assert_allclose(one(normal=n)[:3], expected, atol=1e-5)


def test_specular_local_viewer():
    specular_setup(20.0)
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 2, 3, 1])
    p = np.array([1.0, -1.0, -4.0])
    n = unit([0.1, 0.3, 1])
    to_light = unit(np.array([0, 2, 3]) - p)
    to_eye = unit(-p)
    h = unit(to_light + to_eye)
    expected = 0.8 * (n @ h) ** 20 * np.array([1.0, 0.5, 0.25])
    np.testing.assert_allclose(one(normal=n, position=p)[:3], expected, atol=1e-5)
    # the infinite viewer gives another value here
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE)
    assert abs(one(normal=n, position=p)[0] - expected[0]) > 1e-3


def test_no_specular_when_facing_away_from_the_light():
    """n.L <= 0 removes the specular term even where n.h > 0."""
    specular_setup(1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 1, -0.2, 0])       # just below the horizon
    n = np.array([0.0, 0.0, 1.0])
    assert n @ unit(unit([0, 1, -0.2]) + [0, 0, 1]) > 0.5
    np.testing.assert_allclose(one(normal=n)[:3], 0.0, atol=TOL)


def test_shininess_zero_gives_the_full_specular_colour():
    specular_setup(0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 1, 1, 0])
    for n in ((0, 0, 1), (0, 0.9, 0.1), unit([0, 1, -0.9])):
        np.testing.assert_allclose(one(normal=n)[:3], [0.8, 0.4, 0.2], atol=TOL)
    # ... and nothing when n.L <= 0
    np.testing.assert_allclose(one(normal=(0, -1, 0))[:3], 0.0, atol=TOL)


def test_shininess_zero_with_a_spotlight_follows_the_spec():
    """(n.h)^0 = 1 also under a spotlight (where Mesa 22 computes (n.L)^(n.L))."""
    specular_setup(0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 3, 1])
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0, 0, -1])
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0)
    n = unit([0.0, 0.8, 0.5])                      # n.L = 0.53, far from 1
    np.testing.assert_allclose(one(normal=n)[:3], [0.8, 0.4, 0.2], atol=TOL)


def test_specular_alone_with_separate_specular_colour_leaves_the_primary():
    specular_setup(5.0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    np.testing.assert_allclose(one()[:3], 0.25, atol=TOL)      # the specular went elsewhere
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR)
    np.testing.assert_allclose(one()[:3], [1.0, 0.65, 0.45], atol=TOL)


def test_separate_specular_is_added_after_texturing():
    """Rendered: a black texture (GL_MODULATE) leaves only the secondary colour."""
    ctx = softgl.offscreen(8, 8)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.4, 0.2, 0.0, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 1.0)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, b"\0\0\0\0")
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    pixels = []
    for control in (GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR):
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control)
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_QUADS)
        glNormal3f(0, 0, 1)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            glTexCoord2f(0, 0)
            glVertex2f(x, y)
        glEnd()
        pixels.append(np.frombuffer(glReadPixels(4, 4, 1, 1, GL_RGB, GL_UNSIGNED_BYTE),
                                    np.uint8))
    assert list(pixels[0]) == [0, 0, 0]
    assert list(pixels[1]) == [102, 51, 0]           # 0.4 and 0.2 of the specular, n.h = 1


# ---------------------------------------------------------------------------- light kinds
def test_positional_light_direction():
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, WHITE)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 2, 1])
    for p in ((0, 0, 0), (2, 0, 0), (-1, 3, -1)):
        expected = unit(np.array([0, 0, 2]) - p)[2]
        assert abs(one(position=p)[0] - expected) < TOL


def test_light_position_in_homogeneous_coordinates():
    """A light at (x, y, z, w) is at (x, y, z) / w; a vertex's w is not divided out."""
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 10, 2])
    assert abs(one(position=(3, 0, 0))[0] - 0.5 * unit([-3, 0, 5])[2]) < TOL
    # vertex (1, 0, 1, 2): the light direction is taken from (1, 0, 1), not (0.5, 0, 0.5)
    assert abs(one(position=(1, 0, 1, 2))[0] - 0.5 * unit([-1, 0, 4])[2]) < TOL


@pytest.mark.parametrize("k", [(1, 0, 0), (0.5, 0, 0), (0, 1, 0), (0, 0, 1), (0.2, 0.3, 0.05)])
def test_attenuation(k):
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.25, 0.25, 0.25, 1])
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 4, 1])
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k[0])
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k[1])
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k[2])
    p = np.array([3.0, 0.0, 0.0])
    d = 5.0
    att = 1.0 / (k[0] + k[1] * d + k[2] * d * d)
    # the ambient term is attenuated too
    expected = att * (0.5 * 0.25 + 0.5 * unit(np.array([0, 0, 4]) - p)[2])
    assert abs(min(one(position=p)[0], 1.0) - min(expected, 1.0)) < 1e-5


def test_directional_lights_are_not_attenuated():
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 4, 0])
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 7.0)
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 3.0)
    assert abs(one(position=(5, 5, -5))[0] - 0.5) < TOL


def spot_setup(cutoff, exponent=0.0):
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.2, 0.2, 0.2, 1])
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 0, 1])
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0, 0, -2])          # need not be unit length
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent)


@pytest.mark.parametrize("exponent", [0.0, 1.0, 8.0, 128.0])
def test_spotlight_inside_the_cone(exponent):
    spot_setup(45.0, exponent)
    p = np.array([0.5, 0.0, -1.0])
    to_light = unit(-p)
    spot = (-to_light) @ np.array([0, 0, -1.0])
    expected = spot ** exponent * (0.5 * 0.2 + 0.5 * to_light[2])
    assert abs(one(position=p)[0] - expected) < 1e-5


def test_spotlight_outside_the_cone_gives_nothing_not_even_ambient():
    spot_setup(30.0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [1, 1, 1, 1])
    assert abs(one(position=(1.0, 0.0, -1.0))[0] - 0.1) < TOL       # 45 degrees off the axis


def test_spot_cutoff_boundaries():
    """Just inside the cone lit, just outside unlit, and -- as in Mesa -- a vertex exactly
    on the cone (or on the axis of a 0-degree cone) unlit; cutoff 180 is no spotlight."""
    spot_setup(45.0)
    inside, edge, outside = (one(position=(x, 0.0, -1.0))[0] for x in (0.999, 1.0, 1.001))
    assert inside > 0.3 and edge == 0.0 and outside == 0.0
    spot_setup(0.0)
    assert one(position=(0.0, 0.0, -1.0))[0] == 0.0
    spot_setup(90.0)
    assert one(normal=(-1, 0, 0), position=(1.0, 0.0, -1e-3))[0] > 0.0
    assert one(normal=(-1, 0, 0), position=(1.0, 0.0, 1e-3))[0] == 0.0
    spot_setup(180.0)
    behind = one(normal=(0, 0, -1), position=(0.0, 0.0, 1.0))[0]
    assert abs(behind - (0.1 + 0.5)) < TOL


def test_invalid_spot_and_attenuation_values_are_errors():
    for pname, value in ((GL_SPOT_CUTOFF, 91.0), (GL_SPOT_CUTOFF, -1.0),
                         (GL_SPOT_EXPONENT, 129.0), (GL_SPOT_EXPONENT, -0.5),
                         (GL_CONSTANT_ATTENUATION, -1.0), (GL_QUADRATIC_ATTENUATION, -0.1)):
        with pytest.raises(GLError):
            glLightf(GL_LIGHT0, pname, value)
    assert glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF) == 180.0
    with pytest.raises(GLError):
        glMaterialf(GL_FRONT, GL_SHININESS, 128.5)
    with pytest.raises(GLError):
        glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, WHITE)
    with pytest.raises(GLError):
        glMaterialfv(GL_FRONT, GL_POSITION, WHITE)


def test_eight_lights_add_up():
    glMaterialfv(GL_FRONT, GL_DIFFUSE, WHITE)
    total = 0.0
    for i in range(8):
        light = GL_LIGHT0 + i
        glEnable(light)
        d = unit([math.cos(i), math.sin(i), 2.0])
        glLightfv(light, GL_POSITION, list(d) + [0])
        glLightfv(light, GL_DIFFUSE, [0.02 * (i + 1)] * 3 + [1])
        total += 0.02 * (i + 1) * d[2]
    assert 0.5 < total < 1.0
    assert abs(one()[0] - total) < 1e-5
    glDisable(GL_LIGHT5)
    assert abs(one()[0] - (total - 0.12 * unit([math.cos(5), math.sin(5), 2.0])[2])) < 1e-5


def test_light_position_uses_the_modelview_matrix_at_the_call():
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, WHITE)
    glLoadIdentity()
    glRotatef(90, 0, 1, 0)                      # object z -> eye -x... for the light only
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 1, 0])
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), [1, 0, 0, 0], atol=1e-6)
    glLoadIdentity()
    assert abs(one(normal=(1, 0, 0))[0] - 1.0) < TOL
    assert one(normal=(0, 0, 1))[0] < 1e-6
    # a headlight: given with the identity, it stays with the eye whatever comes later
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 1, 0])
    glRotatef(90, 1, 0, 0)
    assert abs(one(normal=(0, 1, 0))[0] - 1.0) < 1e-6      # this normal now faces the eye


def test_spot_direction_uses_the_modelview_matrix_at_the_call():
    glLoadIdentity()
    glRotatef(90, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0, 0, -1])
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION), [-1, 0, 0],
                               atol=1e-6)


# ---------------------------------------------------------------------------- faces
def two_sided_setup():
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 1, 0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.25, 0.0, 0.9])
    glMaterialfv(GL_BACK, GL_DIFFUSE, [0.0, 0.25, 0.75, 0.4])


BACK_FACING = [((0, 0, -1), (0, 0, 0)), ((0, 0, -1), (0, 1, 0)), ((0, 0, -1), (1, 0, 0))]
FRONT_FACING = [((0, 0, 1), (0, 0, 0)), ((0, 0, 1), (1, 0, 0)), ((0, 0, 1), (0, 1, 0))]


def test_two_sided_lighting_uses_back_material_and_flipped_normal():
    two_sided_setup()
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    np.testing.assert_allclose(lit(BACK_FACING, GL_TRIANGLES), [[0.0, 0.25, 0.75, 0.4]] * 3,
                               atol=TOL)
    np.testing.assert_allclose(lit(FRONT_FACING, GL_TRIANGLES), [[0.5, 0.25, 0.0, 0.9]] * 3,
                               atol=TOL)


def test_one_sided_lighting_lights_back_faces_like_front_faces():
    two_sided_setup()
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE)
    # the normal points away from the light and is not flipped: only alpha remains
    np.testing.assert_allclose(lit(BACK_FACING, GL_TRIANGLES), [[0.0, 0.0, 0.0, 0.9]] * 3,
                               atol=TOL)


def test_two_sided_back_faces_with_their_own_specular_and_shininess():
    two_sided_setup()
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_SPECULAR, WHITE)
    glLightfv(GL_LIGHT0, GL_POSITION, list(unit([0, 1, 1])) + [0])
    glMaterialfv(GL_BACK, GL_DIFFUSE, BLACK)
    glMaterialfv(GL_BACK, GL_SPECULAR, [0.5, 0.5, 0.5, 1])
    glMaterialf(GL_BACK, GL_SHININESS, 3.0)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1])
    n = np.array([0.0, 0.0, -1.0])                # flipped: (0, 0, 1), towards eye and light
    h = unit(unit([0, 1, 1]) + [0, 0, 1])
    expected = 0.5 * (-n @ h) ** 3
    got = lit([(n, p) for _, p in BACK_FACING], GL_TRIANGLES)
    np.testing.assert_allclose(got[:, 0], expected, atol=1e-6)


def test_back_colour_material_on_back_faces():
    """GL_COLOR_MATERIAL on GL_BACK alone (Mesa 22 gets green and blue wrong here)."""
    two_sided_setup()
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glColorMaterial(GL_BACK, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glColor4f(0.2, 0.4, 0.6, 0.5)
    np.testing.assert_allclose(lit(BACK_FACING, GL_TRIANGLES), [[0.2, 0.4, 0.6, 0.5]] * 3,
                               atol=TOL)
    # the front material is untouched
    np.testing.assert_allclose(lit(FRONT_FACING, GL_TRIANGLES), [[0.5, 0.25, 0.0, 0.9]] * 3,
                               atol=TOL)


# ---------------------------------------------------------------------------- colour material
COLOR = np.array([0.2, 0.4, 0.6])


# light: ambient 0.5, diffuse and specular 1; material: ambient and diffuse 0.1, no
# specular or emission, shininess 1; n = h = L, so every term is its colour product
@pytest.mark.parametrize("mode, expected", [
    (GL_AMBIENT, 0.5 * COLOR + 0.1),
    (GL_DIFFUSE, 0.5 * 0.1 + COLOR),
    (GL_AMBIENT_AND_DIFFUSE, 0.5 * COLOR + COLOR),
    (GL_SPECULAR, 0.5 * 0.1 + 0.1 + COLOR),
    (GL_EMISSION, COLOR + 0.5 * 0.1 + 0.1),
])
def test_color_material_tracks_the_colour(mode, expected):
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.5, 0.5, 0.5, 1])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glLightfv(GL_LIGHT0, GL_SPECULAR, WHITE)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.1, 0.1, 0.1, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.1, 0.1, 0.1, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 1.0)
    glColorMaterial(GL_FRONT, mode)
    glEnable(GL_COLOR_MATERIAL)
    glColor4f(0.2, 0.4, 0.6, 0.5)
    got = one()
    glDisable(GL_COLOR_MATERIAL)
    np.testing.assert_allclose(got[:3], expected, atol=1e-6)
    if mode in (GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE):
        assert abs(got[3] - 0.5) < TOL          # the alpha comes with the diffuse colour


def test_color_material_per_vertex_colours():
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glFeedbackBuffer(100, GL_3D_COLOR)
    glRenderMode(GL_FEEDBACK)
    glBegin(GL_POINTS)
    glNormal3f(0, 0, 1)
    for c in ((1, 0, 0), (0, 1, 0), (0, 0, 0.5)):
        glColor3f(*c)
        glVertex3f(0, 0, 0)
    glEnd()
    got = np.array([r[1].color for r in glRenderMode(GL_RENDER)])
    np.testing.assert_allclose(got[:, :3], [(1, 0, 0), (0, 1, 0), (0, 0, 0.5)], atol=TOL)


def test_color_material_state_follows_the_colour():
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glColor4f(0.3, 0.6, 0.9, 1.0)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.3, 0.6, 0.9, 1], atol=1e-6)
    np.testing.assert_allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), BLACK)
    one()                                        # a draw with the colour
    glDisable(GL_COLOR_MATERIAL)
    glColor4f(1, 1, 1, 1)
    # the material keeps the last colour it tracked
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.3, 0.6, 0.9, 1], atol=1e-6)
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_DIFFUSE
    assert glGetIntegerv(GL_COLOR_MATERIAL_FACE) == GL_FRONT


# ---------------------------------------------------------------------------- normals
def diffuse_only():
    glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.25, 0.25, 0.25, 1])
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 1, 0])


def test_normals_use_the_inverse_transpose_under_non_uniform_scaling():
    diffuse_only()
    glScalef(1.0, 2.0, 0.5)
    n = np.array([0.0, 1.0, 1.0])
    m = np.diag([1.0, 2.0, 0.5])
    eye_n = np.linalg.inv(m).T @ n                 # (0, 0.5, 2): not normalised
    assert abs(one(normal=n)[0] - min(0.25 * eye_n[2], 1.0)) < TOL
    glEnable(GL_NORMALIZE)
    assert abs(one(normal=n)[0] - 0.25 * unit(eye_n)[2]) < TOL
    glDisable(GL_NORMALIZE)
    # GL_RESCALE_NORMAL scales by 1 / |third row of M^-1| = 2, which is not a
    # normalisation under a non-uniform scale
    glEnable(GL_RESCALE_NORMAL)
    assert abs(one(normal=n)[0] - 0.25 * eye_n[2] / 2.0) < TOL


def test_rescale_normal_restores_unit_normals_under_uniform_scaling():
    diffuse_only()
    glScalef(3.0, 3.0, 3.0)
    n = unit([0, 0.6, 0.8])
    assert abs(one(normal=n)[0] - 0.25 * 0.8 / 3.0) < TOL        # shrunk by 1/3
    glEnable(GL_RESCALE_NORMAL)
    assert abs(one(normal=n)[0] - 0.25 * 0.8) < TOL
    glDisable(GL_RESCALE_NORMAL)
    glEnable(GL_NORMALIZE)
    assert abs(one(normal=n)[0] - 0.25 * 0.8) < TOL


def test_normals_under_rotation():
    diffuse_only()
    glRotatef(90, 1, 0, 0)                       # object +y -> eye +z
    assert abs(one(normal=(0, 1, 0))[0] - 0.25) < TOL
    assert one(normal=(0, 0, 1))[0] < 1e-6


def test_unnormalised_normals_are_used_as_they_are():
    diffuse_only()
    assert abs(one(normal=(0, 0, 2))[0] - 0.5) < TOL
    glEnable(GL_NORMALIZE)
    assert abs(one(normal=(0, 0, 2))[0] - 0.25) < TOL


# ---------------------------------------------------------------------------- materials
def test_material_inside_begin_end_applies_from_the_next_vertex():
    diffuse_only()
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.1, 0.1, 0.1, 1])

    def draw():
        glBegin(GL_POINTS)
        glNormal3f(0, 0, 1)
        glVertex3f(0, 0, 0)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
        glVertex3f(0, 0, 0)
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, [0.7, 0.7, 0.7, 1])
        glVertex3f(0, 0, 0)
        glEnd()

    glFeedbackBuffer(100, GL_3D_COLOR)
    glRenderMode(GL_FEEDBACK)
    draw()
    got = [r[1].color[0] for r in glRenderMode(GL_RENDER)]
    np.testing.assert_allclose(got, [0.1, 0.5, 0.7], atol=TOL)
    # afterwards the last values are the current material
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.7, 0.7, 0.7, 1])
    np.testing.assert_allclose(glGetMaterialfv(GL_BACK, GL_AMBIENT), [0.7, 0.7, 0.7, 1])
    # the same from a display list, compiled without executing
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.1, 0.1, 0.1, 1])
    glNewList(5, GL_COMPILE)
    draw()
    glEndList()
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.1, 0.1, 0.1, 1])
    glFeedbackBuffer(100, GL_3D_COLOR)
    glRenderMode(GL_FEEDBACK)
    glCallList(5)
    got = [r[1].color[0] for r in glRenderMode(GL_RENDER)]
    np.testing.assert_allclose(got, [0.1, 0.5, 0.7], atol=TOL)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.7, 0.7, 0.7, 1])


def test_material_outside_begin_in_a_display_list():
    diffuse_only()
    glNewList(6, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.6, 0.6, 0.6, 1])
    glEndList()
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.25, 0.25, 0.25, 1])
    glCallList(6)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.6, 0.6, 0.6, 1])


def test_light_calls_inside_begin_end_are_errors():
    raised = 0
    glBegin(GL_POINTS)
    try:
        glLightfv(GL_LIGHT0, GL_DIFFUSE, WHITE)
    except GLError:
        raised += 1
    finally:
        try:
            glEnd()
        except GLError:
            raised += 1
    assert raised >= 1
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), BLACK)


def test_lighting_attributes_are_pushed_and_popped():
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.3, 0.3, 0.3, 1])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.4, 0.4, 0.4, 1])
    glPushAttrib(GL_LIGHTING_BIT)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.9, 0.9, 1])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.8, 0.8, 0.8, 1])
    glDisable(GL_LIGHT0)
    glPopAttrib()
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.3, 0.3, 0.3, 1])
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [0.4, 0.4, 0.4, 1])
    assert glIsEnabled(GL_LIGHT0)


# ---------------------------------------------------------------------------- robustness
def test_clamping_and_bad_numbers():
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [5, 5, 5, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [1, 1, 1, 2])
    np.testing.assert_allclose(one(), [1, 1, 1, 1])
    got = lit([((float("nan"), 0, 1), (0, 0, 0)), ((1e30, 1e30, 1e30), (0, 0, 0)),
               ((0, 0, 0), (0, 0, 0))])
    assert np.isfinite(got).all() and (got >= 0).all() and (got <= 1).all()
    glEnable(GL_NORMALIZE)
    got = lit([((0, 0, 0), (0, 0, 0)), ((float("inf"), 0, 0), (0, 0, 0))])
    assert np.isfinite(got).all()


def test_lit_triangle_renders_the_lit_colour():
    """Through the rasterizer: a smooth-shaded triangle with equal vertex colours."""
    ctx = softgl.offscreen(16, 16)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glBegin(GL_TRIANGLES)
    glNormal3f(0, 0, 1)
    for x, y in ((-1, -1), (3, -1), (-1, 3)):
        glVertex2f(x, y)
    glEnd()
    px = np.frombuffer(glReadPixels(8, 8, 1, 1, GL_RGB, GL_UNSIGNED_BYTE), np.uint8)
    assert list(px) == [214, 214, 214]          # 0.84 * 255 = 214.2
