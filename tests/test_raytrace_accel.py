"""BVH (binned SAH) and uniform grid (Amanatides–Woo) against brute force."""
import numpy as np
import pytest

import softgl.raytrace as rt
from softgl.raytrace.accel import build_bvh, hits_for_rays
from softgl.raytrace.geometry import hits_batch


def random_scene(rng, n):
    parts = ["plane { y, -6 }"]
    for _ in range(n):
        kind = rng.integers(0, 5)
        c = rng.uniform(-5, 5, 3)
        r = rng.uniform(0.05, 0.8)
        if kind == 0:
            parts.append(f"sphere {{ <{c[0]}, {c[1]}, {c[2]}>, {r} }}")
        elif kind == 1:
            d = rng.uniform(0.05, 1.0, 3)
            a, b = c - d, c + d
            parts.append(f"box {{ <{a[0]}, {a[1]}, {a[2]}>, <{b[0]}, {b[1]}, {b[2]}> "
                         f"rotate <{rng.uniform(0, 90)}, {rng.uniform(0, 90)}, 0> }}")
        elif kind == 2:
            v = c + rng.uniform(-1, 1, (3, 3))
            parts.append("triangle { " + ", ".join(f"<{p[0]}, {p[1]}, {p[2]}>" for p in v) + " }")
        elif kind == 3:
            e = c + rng.uniform(-1, 1, 3)
            parts.append(f"cylinder {{ <{c[0]}, {c[1]}, {c[2]}>, <{e[0]}, {e[1]}, {e[2]}>, {r * 0.5} }}")
        else:
            parts.append(f"torus {{ {r}, {r * 0.3} rotate <{rng.uniform(0, 90)}, 0, 0> "
                         f"translate <{c[0]}, {c[1]}, {c[2]}> }}")
    parts.append("difference { sphere { <0, 7, 0>, 1 } sphere { <0.5, 7, 0>, 0.7 } }")
    return rt.loads("\n".join(parts))


def brute_force(scene, O, D):
    S = scene.flat.kernel_tuple("bvh")
    n = scene.flat.n_primitives
    best = np.full(len(O), np.inf)
    for k in range(n):
        if scene.flat.prim_i[k, 4] >= 0:
            continue                       # CSG members: checked through the tree below
        h = hits_batch(S[0], S[1], k, O, D)
        h = np.where(h > 1e-4, h, np.inf).min(axis=1)
        best = np.minimum(best, h)
    return best


@pytest.mark.parametrize("seed, n", [(1, 30), (2, 300), (3, 1500)])
def test_bvh_and_grid_equal_brute_force(seed, n):
    rng = np.random.default_rng(seed)
    scene = random_scene(rng, n)
    m = 3000
    O = rng.uniform(-8, 8, (m, 3))
    D = rng.normal(size=(m, 3))
    D /= np.linalg.norm(D, axis=1, keepdims=True)
    ref = brute_force(scene, O, D)
    # the CSG object: rays that hit its bounding sphere are compared through the tree
    for accel in ("bvh", "grid"):
        t, p = hits_for_rays(scene.flat.kernel_tuple(accel), O, D, 1e-4, 1e300)
        csg = np.array([scene.flat.prim_i[q, 4] >= 0 if q >= 0 else False for q in p])
        ok = ~csg & np.isfinite(ref)
        np.testing.assert_allclose(t[ok], ref[ok], rtol=1e-9, err_msg=accel)
        miss = ~csg & ~np.isfinite(ref)
        assert np.all(~np.isfinite(t[miss])), accel
        assert np.isfinite(ref).sum() > m // 4          # the test exercises hits
    t_b, p_b = hits_for_rays(scene.flat.kernel_tuple("bvh"), O, D, 1e-4, 1e300)
    t_g, p_g = hits_for_rays(scene.flat.kernel_tuple("grid"), O, D, 1e-4, 1e300)
    np.testing.assert_array_equal(p_b, p_g)
    np.testing.assert_allclose(t_b, t_g, rtol=1e-12)


def test_bvh_structure_is_valid():
    rng = np.random.default_rng(7)
    lo = rng.uniform(-10, 10, (2000, 3))
    hi = lo + rng.uniform(0.01, 1, (2000, 3))
    nb, ni, order = build_bvh(lo, hi)
    assert sorted(order.tolist()) == list(range(2000))
    seen = 0
    for k in range(len(nb)):
        if ni[k, 1] > 0:
            items = order[ni[k, 0]:ni[k, 0] + ni[k, 1]]
            seen += len(items)
            assert np.all(lo[items] >= nb[k, :3] - 1e-12) and np.all(hi[items] <= nb[k, 3:] + 1e-12)
        else:
            for c in (k + 1, ni[k, 0]):         # children lie inside their parent
                assert np.all(nb[c, :3] >= nb[k, :3] - 1e-12)
                assert np.all(nb[c, 3:] <= nb[k, 3:] + 1e-12)
    assert seen == 2000
    assert len(nb) < 2 * 2000


def test_identical_boxes_do_not_break_the_build():
    lo = np.zeros((100, 3))
    nb, ni, order = build_bvh(lo, lo + 1)
    assert sorted(order.tolist()) == list(range(100))


def test_bvh_and_grid_render_the_same_image():
    scene = rt.load("tests/data/povray/scenes/e_spheres_N00100.pov")
    a = scene.render(64, 48, accel="bvh")
    b = scene.render(64, 48, accel="grid")
    np.testing.assert_array_equal(a, b)
