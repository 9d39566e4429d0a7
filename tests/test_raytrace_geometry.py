"""Ray/primitive intersections against analytic values, normals, Snell's law."""
import math

import numpy as np
import pytest

import softgl.raytrace as rt
from softgl.raytrace.geometry import hits_batch, prim_inside, prim_normal
from softgl.raytrace.shading import refract_dir


def hits(scene_text, origins, directions, k=0):
    s = rt.loads(scene_text)
    S = s.flat.kernel_tuple()
    return hits_batch(S[0], S[1], k, np.asarray(origins, float), np.asarray(directions, float))


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def test_sphere_quadratic():
    # |O + tD - C|^2 = r^2 solved by hand for three rays
    h = hits("sphere { <1, 2, 3>, 2 }", [[1, 2, -10], [1, 3, -10], [10, 2, 3]],
             [[0, 0, 1], [0, 0, 1], [-1, 0, 0]])
    np.testing.assert_allclose(h[0, :2], [11, 15])
    np.testing.assert_allclose(h[1, :2], [13 - math.sqrt(3), 13 + math.sqrt(3)])
    np.testing.assert_allclose(h[2, :2], [7, 11])
    assert np.isinf(hits("sphere { 0, 1 }", [[0, 2, -5]], [[0, 0, 1]])).all()


def test_scaled_sphere_is_an_ellipsoid():
    h = hits("sphere { 0, 1 scale <2, 1, 0.5> translate <0, 0, 4> }", [[0, 0, 0], [-10, 0, 4]],
             [[0, 0, 1], [1, 0, 0]])
    np.testing.assert_allclose(h[0, :2], [3.5, 4.5])
    np.testing.assert_allclose(h[1, :2], [8, 12])


def test_plane():
    h = hits("plane { <0, 1, 0>, -2 }", [[0, 5, 0], [0, 5, 0]], [unit([0, -1, 0]), unit([1, -1, 0])])
    np.testing.assert_allclose(h[:, 0], [7, 7 * math.sqrt(2)])
    assert np.isinf(hits("plane { y, 0 }", [[0, 1, 0]], [[1, 0, 0]])).all()


def test_box_and_rotated_box():
    h = hits("box { <-1, -2, -3>, <1, 2, 3> }", [[-5, 0, 0], [0, 0, -10]], [[1, 0, 0], [0, 0, 1]])
    np.testing.assert_allclose(h[0, :2], [4, 6])
    np.testing.assert_allclose(h[1, :2], [7, 13])
    # rotated 45 degrees about y: the diagonal of the unit cube faces the ray
    h = hits("box { -1, 1 rotate <0, 45, 0> }", [[0, 0, -10]], [[0, 0, 1]])
    np.testing.assert_allclose(h[0, :2], [10 - math.sqrt(2), 10 + math.sqrt(2)])


def test_cylinder_side_and_caps():
    scene = "cylinder { <0, -1, 0>, <0, 1, 0>, 0.5 }"
    h = hits(scene, [[-5, 0, 0], [0, 5, 0], [-5, 0.9, 0.3]], [[1, 0, 0], [0, -1, 0], [1, 0, 0]])
    np.testing.assert_allclose(h[0, :2], [4.5, 5.5])
    np.testing.assert_allclose(h[1, :2], [4, 6])          # through both caps
    np.testing.assert_allclose(h[2, :2], [5 - 0.4, 5 + 0.4])
    h = hits("cylinder { <0, -1, 0>, <0, 1, 0>, 0.5 open }", [[0, 5, 0]], [[0, -1, 0]])
    assert np.isinf(h).all()                               # open: no caps


def test_cone():
    scene = "cone { <0, 0, 0>, 1, <0, 2, 0>, 0 }"
    # at height y the radius is 1 - y / 2
    h = hits(scene, [[-5, 1, 0], [0, 5, 0]], [[1, 0, 0], [0, -1, 0]])
    np.testing.assert_allclose(h[0, :2], [4.5, 5.5])
    down = h[1][np.isfinite(h[1])]                        # apex (a double root), base cap
    np.testing.assert_allclose([down.min(), down.max()], [3, 5])


def test_torus_quartic():
    scene = "torus { 2, 0.5 }"
    h = hits(scene, [[0, 0, -10], [-10, 0, 0], [2, 10, 0]], [[0, 0, 1], [1, 0, 0], [0, -1, 0]])
    np.testing.assert_allclose(h[0], [7.5, 8.5, 11.5, 12.5], atol=1e-9)
    np.testing.assert_allclose(h[1], [7.5, 8.5, 11.5, 12.5], atol=1e-9)
    np.testing.assert_allclose(h[2, :2], [9.5, 10.5], atol=1e-9)
    # grazing above the tube misses
    assert np.isinf(hits(scene, [[-10, 0.6, 0]], [[1, 0, 0]])).all()


def test_disc_with_hole():
    scene = "disc { <0, 0, 0>, <0, 0, 1>, 2, 1 }"
    h = hits(scene, [[1.5, 0, -3], [0.5, 0, -3], [2.5, 0, -3]], [[0, 0, 1]] * 3)
    np.testing.assert_allclose(h[0, 0], 3)
    assert np.isinf(h[1]).all() and np.isinf(h[2]).all()


def test_triangle_inside_test():
    scene = "triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }"
    h = hits(scene, [[0.2, 0.2, -1], [0.6, 0.6, -1], [0.5, 0.0, -1]], [[0, 0, 1]] * 3)
    np.testing.assert_allclose(h[0, 0], 1)
    assert np.isinf(h[1]).all()
    np.testing.assert_allclose(h[2, 0], 1)                # on the edge counts


def test_mesh_triangles_are_primitives():
    s = rt.loads("mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <0,0,1>, <1,0,1>, <0,1,1> } }")
    assert s.flat.n_primitives == 2


def normal_at(scene_text, point, k=0):
    s = rt.loads(scene_text)
    S = s.flat.kernel_tuple()
    return np.array(prim_normal(S[0], S[1], k, *point, 0))


@pytest.mark.parametrize("scene, point, normal", [
    ("sphere { <1, 0, 0>, 2 }", (1, 2, 0), (0, 1, 0)),
    ("sphere { 0, 1 scale <2, 1, 1> }", (2, 0, 0), (1, 0, 0)),
    ("plane { <1, 1, 0>, 0 }", (0, 0, 0), (math.sqrt(0.5), math.sqrt(0.5), 0)),
    ("torus { 2, 0.5 }", (2.5, 0, 0), (1, 0, 0)),
    ("torus { 2, 0.5 }", (2, 0.5, 0), (0, 1, 0)),
    ("cylinder { <0, -1, 0>, <0, 1, 0>, 0.5 }", (0.5, 0, 0), (1, 0, 0)),
    ("cone { <0, 0, 0>, 1, <0, 1, 0>, 0 }", (0.5, 0.5, 0), (math.sqrt(0.5), math.sqrt(0.5), 0)),
    ("disc { 0, z, 1 }", (0.5, 0, 0), (0, 0, 1)),
    ("triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }", (0.2, 0.2, 0), (0, 0, 1)),
])
def test_normals(scene, point, normal):
    np.testing.assert_allclose(normal_at(scene, point), normal, atol=1e-9)


def test_smooth_triangle_interpolates_vertex_normals():
    scene = ("smooth_triangle { <0, 0, 0>, <-1, 0, 1>, <1, 0, 0>, <1, 0, 1>, "
             "<0, 1, 0>, <0, 0, 1> }")
    np.testing.assert_allclose(normal_at(scene, (0, 0, 0)), unit([-1, 0, 1]), atol=1e-9)
    np.testing.assert_allclose(normal_at(scene, (0.5, 0, 0)), [0, 0, 1], atol=1e-9)


def test_inside_tests_and_inverse():
    s = rt.loads("sphere { 0, 1 } sphere { 0, 1 inverse } box { 0, 1 } torus { 2, 0.5 }")
    S = s.flat.kernel_tuple()
    assert prim_inside(S[0], S[1], 0, 0.5, 0, 0) and not prim_inside(S[0], S[1], 0, 1.5, 0, 0)
    assert not prim_inside(S[0], S[1], 1, 0.5, 0, 0) and prim_inside(S[0], S[1], 1, 1.5, 0, 0)
    assert prim_inside(S[0], S[1], 2, 0.5, 0.5, 0.5)
    assert prim_inside(S[0], S[1], 3, 2.2, 0, 0) and not prim_inside(S[0], S[1], 3, 0, 0, 0)


@pytest.mark.parametrize("theta_deg", [0, 10, 30, 45, 60, 80])
@pytest.mark.parametrize("eta", [1 / 1.5, 1.5 / 1.0, 1 / 1.33])
def test_refraction_follows_snell(theta_deg, eta):
    th = math.radians(theta_deg)
    d = (math.sin(th), -math.cos(th), 0.0)       # going down onto the surface y = 0
    ok, rx, ry, rz = refract_dir(*d, 0.0, 1.0, 0.0, eta)
    sin_t = eta * math.sin(th)
    if sin_t > 1.0:
        assert not ok                            # total internal reflection
        return
    assert ok
    assert math.hypot(rx, ry) == pytest.approx(1.0)
    assert rx == pytest.approx(sin_t, abs=1e-12)  # n1 sin(t1) = n2 sin(t2)
    assert ry < 0 and rz == 0.0


def test_total_internal_reflection_at_the_critical_angle():
    eta = 1.5                                     # from glass (1.5) into air
    crit = math.asin(1 / eta)
    for th, expect in [(crit - 1e-6, True), (crit + 1e-6, False)]:
        ok, *_ = refract_dir(math.sin(th), -math.cos(th), 0.0, 0.0, 1.0, 0.0, eta)
        assert ok is expect
    # normal pointing the other way gives the same result
    ok, rx, ry, rz = refract_dir(math.sin(0.3), -math.cos(0.3), 0.0, 0.0, -1.0, 0.0, 1 / 1.5)
    assert ok and rx == pytest.approx(math.sin(0.3) / 1.5)


def test_csg_difference_and_intersection_surfaces():
    from softgl.raytrace.accel import hits_for_rays
    s = rt.loads("difference { box { -1, 1 } sphere { 0, 0.5 } }")
    S = s.flat.kernel_tuple()
    t, p = hits_for_rays(S, np.array([[0.0, 0, -5], [0.9, 0, -5]]), np.array([[0, 0, 1.0]] * 2),
                         1e-4, 1e300)
    np.testing.assert_allclose(t, [4, 4])
    # from inside the box the hole's wall is the first surface
    t, p = hits_for_rays(S, np.array([[0.0, 0, -0.8]]), np.array([[0, 0, 1.0]]), 1e-4, 1e300)
    np.testing.assert_allclose(t, [0.3])
    s = rt.loads("intersection { sphere { 0, 1 } sphere { <1, 0, 0>, 1 } }")
    t, p = hits_for_rays(s.flat.kernel_tuple(), np.array([[-5.0, 0, 0]]), np.array([[1.0, 0, 0]]),
                         1e-4, 1e300)
    np.testing.assert_allclose(t, [5])            # the lens starts at x = 0
    s = rt.loads("merge { sphere { 0, 1 } sphere { <1, 0, 0>, 1 } }")
    t, p = hits_for_rays(s.flat.kernel_tuple(), np.array([[0.5, 0, 0]]), np.array([[1.0, 0, 0]]),
                         1e-4, 1e300)
    np.testing.assert_allclose(t, [1.5])          # no inner surface inside a merge
