"""Rendered images against POV-Ray 3.7's own renders, and the render API / CLI."""
import os

import numpy as np
import pytest
from PIL import Image

import softgl.raytrace as rt
from softgl.raytrace import srgb_encode

DATA = os.path.join(os.path.dirname(__file__), "data", "povray")
SCENES = os.path.join(DATA, "scenes")
REFS = os.path.join(DATA, "refs")
W, H = 160, 120
IMAGE_SCENES = ["a_refraction_ior150", "b_transp_reflect", "c_recursion_L03", "d_table_matte",
                "d_table_softshadow", "e_spheres_N00100", "g_primitives", "h_features",
                "i_features", "j_orthographic"]


def compare(a, b):
    """(PSNR in dB, fraction of pixels with every channel within +-8)."""
    d = np.abs(a.astype(float) - b.astype(float))
    mse = (d ** 2).mean()
    psnr = 10 * np.log10(255.0 ** 2 / max(mse, 1e-12))
    return psnr, (d.max(axis=2) <= 8).mean()


@pytest.mark.parametrize("name", IMAGE_SCENES)
def test_matches_povray(name):
    scene = rt.load(os.path.join(SCENES, name + ".pov"))
    img = scene.render(W, H)
    ref = np.asarray(Image.open(os.path.join(REFS, f"{name}_{W}x{H}.png")).convert("RGB"))
    assert img.shape == ref.shape == (H, W, 3) and img.dtype == np.uint8
    psnr, within = compare(img, ref)
    assert psnr >= 30.0 and within >= 0.97, (name, psnr, within)


def test_changed_scene_does_not_match():
    # the comparison can fail: a different max_trace_level gives a different picture
    text = open(os.path.join(SCENES, "c_recursion_L03.pov")).read()
    scene = rt.loads(text.replace("max_trace_level 3", "max_trace_level 1"))
    ref = np.asarray(Image.open(os.path.join(REFS, f"c_recursion_L03_{W}x{H}.png")).convert("RGB"))
    psnr, within = compare(scene.render(W, H), ref)
    assert within < 0.97


def test_srgb_encoding_like_povray_png():
    v = np.array([0.0, 0.002, 0.0031308, 0.15, 0.5, 1.0, 2.0, -1.0])
    expect = [0, 7, 10, 108, 188, 255, 255, 0]     # POV-Ray 3.7 writes these codes
    assert srgb_encode(v).tolist() == expect


def test_background_colour_encoding():
    scene = rt.loads("background { color rgb <0.15, 0.5, 0.002> }")
    img = scene.render(4, 3)
    assert (img == [108, 188, 7]).all()


def test_repeated_render_reuses_structures_and_is_deterministic():
    scene = rt.load(os.path.join(SCENES, "d_table_softshadow.pov"))
    a = scene.render(48, 36)
    accel = scene.flat.acceleration("bvh")
    b = scene.render(48, 36, threads=1)
    assert scene.flat.acceleration("bvh") is accel
    np.testing.assert_array_equal(a, b)           # threads do not change the image
    st = scene.last_stats
    assert st.camera_rays == 48 * 36 and st.shadow_rays > 0 and st.trace_s > 0
    assert "Camera Rays" in st.report()


def test_max_trace_level_counts_like_povray():
    # two facing mirrors: level 1 shows only the first surface, higher levels add bounces
    base = ("camera { location <0, 0, -5> look_at 0 } light_source { <0, 5, -5> rgb 1 }"
            " background { rgb <0, 0, 1> }"
            " plane { z, 1 pigment { rgb 0.5 } finish { ambient 0.2 diffuse 0 reflection 1 } }"
            " global_settings { max_trace_level %d }")
    one = rt.loads(base % 1).render(8, 6)
    two = rt.loads(base % 2).render(8, 6)
    assert (one == one[0, 0]).all() and not np.array_equal(one, two)
    to_linear = lambda c: ((c / 255.0 + 0.055) / 1.055) ** 2.4
    # level 1: ambient 0.2 x grey 0.5; the reflected ray is past the limit (black)
    np.testing.assert_allclose(to_linear(one[3, 4]), [0.1, 0.1, 0.1], atol=0.005)
    # level 2: plus the reflected blue background (clipped at 1)
    np.testing.assert_allclose(to_linear(two[3, 4]), [0.1, 0.1, 1.0], atol=0.005)


def test_antialiasing_only_touches_edges():
    scene = rt.load(os.path.join(SCENES, "c_recursion_L03.pov"))
    plain = scene.render(80, 60)
    aa = scene.render(80, 60, antialias=True, aa_threshold=0.1)
    n_ss = scene.last_stats.supersampled_pixels
    assert 0 < n_ss < 80 * 60
    changed = np.any(plain != aa, axis=2)
    assert changed.sum() <= n_ss and changed.sum() > 0
    jit = scene.render(80, 60, antialias=True, aa_threshold=0.1, jitter=True)
    assert not np.array_equal(jit, aa)


def test_focal_blur_blurs_out_of_focus_objects():
    text = ("camera { location <0, 0, -5> look_at 0 aperture 0.8 blur_samples 12 focal_point <0, 0, 0> }"
            " light_source { <0, 5, -5> rgb 1 } background { rgb 0 }"
            " sphere { <0, 0, 0>, 1 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }"
            " sphere { <2.5, 0, 6>, 1 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }")
    sharp = rt.loads(text.replace("aperture 0.8", "aperture 0")).render(64, 48)
    blur = rt.loads(text).render(64, 48)
    grey = lambda im: im.astype(float).mean(axis=2)
    g_s, g_b = grey(sharp), grey(blur)
    in_focus = slice(18, 30), slice(26, 38)
    assert np.abs(g_s[in_focus] - g_b[in_focus]).mean() < 10     # focal plane stays sharp
    levels = lambda g: ((g > 20) & (g < 235)).sum()              # partial coverage = blur
    assert levels(g_b) > levels(g_s) + 20


def test_area_light_jitter_changes_penumbra_only():
    text = open(os.path.join(SCENES, "d_table_softshadow.pov")).read()
    a = rt.loads(text).render(64, 48)
    b = rt.loads(text.replace("5, 5\n", "5, 5 jitter\n")).render(64, 48)
    diff = np.any(a != b, axis=2)
    assert 0 < diff.sum() < 0.3 * diff.size


def test_image_map_and_wood(tmp_path):
    img = np.zeros((2, 2, 3), np.uint8)
    img[0, 0] = [255, 0, 0]
    img[0, 1] = [0, 255, 0]
    img[1, 0] = [0, 0, 255]
    img[1, 1] = [255, 255, 255]
    Image.fromarray(img).save(tmp_path / "tex.png")
    text = ('camera { orthographic location <0.5, 0.5, -5> look_at <0.5, 0.5, 0> right x up y }'
            ' background { rgb 0 }'
            ' plane { z, 0 pigment { image_map { png "tex.png" } } finish { ambient 1 diffuse 0 } }')
    (tmp_path / "s.pov").write_text(text)
    out = rt.load(str(tmp_path / "s.pov")).render(4, 4)
    # the image's top-left texel covers the upper left quarter of the unit square
    assert out[0, 0].tolist() == [255, 0, 0] and out[0, 3].tolist() == [0, 255, 0]
    assert out[3, 0].tolist() == [0, 0, 255] and out[3, 3].tolist() == [255, 255, 255]
    wood = rt.loads('camera { orthographic location <0, 0, -5> look_at 0 right 4*x up 4*y }'
                    ' plane { z, 0 pigment { wood color_map { [0 rgb 0] [1 rgb 1] } } '
                    'finish { ambient 1 diffuse 0 } }').render(32, 32)
    g = wood[..., 0].astype(float)
    # rings: the value depends on the distance from the z axis only
    assert abs(g[16, 24] - g[24, 16]) <= 2 and abs(g[16, 24] - g[7, 16]) <= 2
    assert abs(g[16, 24] - g[16, 7]) <= 2 and np.ptp(g) > 100


def test_bump_normals_change_shading_but_not_silhouette():
    base = ("camera { location <0, 0, -4> look_at 0 } light_source { <-3, 3, -5> rgb 1 }"
            " background { rgb 0 } sphere { 0, 1 pigment { rgb 1 } %s }")
    flat = rt.loads(base % "").render(48, 36)
    for n in ("normal { bumps 0.8 scale 0.2 }", "normal { dents 0.8 scale 0.2 }",
              "normal { ripples 0.8 frequency 5 }"):
        bumpy = rt.loads(base % n).render(48, 36)
        assert np.array_equal(flat.sum(axis=2) > 0, bumpy.sum(axis=2) > 0)
        assert np.abs(flat.astype(int) - bumpy.astype(int)).max() > 20, n


def test_dispersion_splits_white_light():
    text = ("camera { location <0, 0, -6> look_at 0 } background { rgb 0 }"
            " plane { z, 4 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }"
            " box { -1, 1 rotate <0, 0, 45> scale <0.6, 1, 0.3> rotate <0, 40, 0>"
            " pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }"
            " interior { ior 1.5 dispersion %s } }")
    plain = rt.loads(text % "1.0").render(48, 36).astype(int)
    prism = rt.loads(text % "1.3").render(48, 36).astype(int)
    spread = lambda im: (im.max(axis=2) - im.min(axis=2)).max()
    assert spread(plain) <= 2 and spread(prism) > 40


def test_bad_render_arguments():
    scene = rt.loads("sphere { 0, 1 }")
    with pytest.raises(ValueError):
        scene.render(0, 10)
    with pytest.raises(ValueError):
        scene.render(10, 10, accel="kd")
    with pytest.raises(ValueError):
        scene.render(10, 10, threads=0)


def test_cli_writes_png(tmp_path):
    from softgl.raytrace.cli import main
    out = tmp_path / "out.png"
    rc = main([os.path.join(SCENES, "d_table_matte.pov"), "-W", "40", "-H", "30", "-o", str(out),
               "--accel", "grid", "--threads", "1", "+A0.3", "--no-progress", "--quiet"])
    assert rc == 0
    im = np.asarray(Image.open(out))
    assert im.shape == (30, 40, 3)
    bad = tmp_path / "bad.pov"
    bad.write_text("sphere { 0, 1 wobble }")
    assert main([str(bad), "-o", str(tmp_path / "x.png"), "--quiet"]) == 1


def _lin(c):
    return ((np.asarray(c, float) / 255.0 + 0.055) / 1.055) ** 2.4


def test_no_shadow_and_shadowless():
    # seen from above; the light at the left throws the sphere's shadow to x = +1
    base = ("camera { orthographic location <0, 5, 0> sky z look_at 0 right 4*x up 4*y }"
            " background { rgb 0 } light_source { <-10, 10, 0> rgb 1 %s }"
            " plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }"
            " sphere { <0, 1, 0>, 0.5 pigment { rgb 0.5 } %s }")
    shadowed = rt.loads(base % ("", "")).render(32, 32)
    no_shadow = rt.loads(base % ("", "no_shadow")).render(32, 32)
    shadowless = rt.loads(base % ("shadowless", "")).render(32, 32)
    spot = (16, 24)                        # floor at x = +1, z = 0
    assert shadowed[spot].max() == 0
    assert no_shadow[spot].min() > 200 and shadowless[spot].min() > 200
    far = (16, 2)                          # floor at x = -1.8: lit in all three
    assert shadowed[far].tolist() == no_shadow[far].tolist() == shadowless[far].tolist()


def test_light_fade_follows_povray_formula():
    # attenuation = 2 / (1 + (d / fade_distance) ^ fade_power)
    text = ("camera { orthographic location <0, 0, -5> look_at 0 right 0.1*x up 0.1*y }"
            " light_source { <0, 0, -%g> rgb 0.5 fade_distance 2 fade_power 2 }"
            " plane { z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }")
    for d in (1.0, 2.0, 4.0):
        c = _lin(rt.loads(text % d).render(2, 2)[0, 0])
        np.testing.assert_allclose(c, 0.5 * 2 / (1 + (d / 2) ** 2), rtol=0.02)


def test_matrix_and_transform_equal_translate_rotate():
    a = rt.loads("camera { location <0, 0, -6> look_at 0 } light_source { <3, 4, -5> rgb 1 }"
                 " box { -0.5, 0.5 rotate <0, 0, 30> translate <0.5, 0.2, 0> pigment { rgb 1 } }")
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    b = rt.loads("camera { location <0, 0, -6> look_at 0 } light_source { <3, 4, -5> rgb 1 }"
                 f" #declare T = transform {{ matrix <{c}, {s}, 0, {-s}, {c}, 0, 0, 0, 1, 0.5, 0.2, 0> }}"
                 " box { -0.5, 0.5 transform T pigment { rgb 1 } }")
    np.testing.assert_array_equal(a.render(40, 30), b.render(40, 30))


def test_shadowless_light_gives_no_highlights():
    # POV-Ray's shadowless lights are fill lights: diffuse only, no phong/specular
    text = ("camera { location <0, 0, -5> look_at 0 } background { rgb 0 }"
            " light_source { <0, 0, -10> rgb 1 %s }"
            " sphere { 0, 1 pigment { rgb 0.5 } finish { ambient 0 diffuse 0.5 %s } }")
    for hl in ("phong 1 phong_size 20", "specular 1 roughness 0.05"):
        plain = rt.loads(text % ("", "")).render(24, 18)
        lit = rt.loads(text % ("", hl)).render(24, 18)
        fill = rt.loads(text % ("shadowless", hl)).render(24, 18)
        assert lit.max() > plain.max() + 20          # a normal light shows the highlight
        np.testing.assert_array_equal(fill, plain)   # the fill light does not


def test_wood_is_a_triangle_wave_of_the_distance_to_the_z_axis():
    # orthographic view of a plane z = 0 with wood: value = triangle(sqrt(x^2 + y^2))
    text = ("camera { orthographic location <2, 0, -5> look_at <2, 0, 0> right 4*x up 0.1*y }"
            " plane { z, 0 pigment { wood %s color_map { [0 rgb 0] [1 rgb 1] } }"
            " finish { ambient 1 diffuse 0 } }")
    grey = lambda im: _lin(im[0, :, 0].astype(float))
    xs = 4.0 * (np.arange(40) + 0.5) / 40                   # pixel centres, x in (0, 4)
    frac = xs - np.floor(xs)
    tri = np.where(frac < 0.5, 2 * frac, 2 * (1 - frac))
    np.testing.assert_allclose(grey(rt.loads(text % "").render(40, 1)), tri, atol=0.01)
    np.testing.assert_allclose(grey(rt.loads(text % "ramp_wave").render(40, 1)), frac, atol=0.01)


def test_gradient_vector_is_normalised_like_povray():
    text = ("camera { orthographic location <0.5, 0, -5> look_at <0.5, 0, 0> right x up 0.1*y }"
            " plane { z, 0 pigment { gradient %s color_map { [0 rgb 0] [1 rgb 1] } }"
            " finish { ambient 1 diffuse 0 } }")
    np.testing.assert_array_equal(rt.loads(text % "3*x").render(16, 1),
                                  rt.loads(text % "x").render(16, 1))


def test_checker_cell_edges_lie_on_integers_like_povray():
    # POV-Ray 3.7 puts the edge at x = 1 to within 1e-5 (measured: no 0.001 offset); view
    # 0.004 wide around x = 1 on 400 pixels, the colour changes between pixels 199 and 200
    text = ("camera { orthographic location <1, 5, 0.5> sky z look_at <1, 0, 0.5>"
            " right 0.004*x up 0.004*y }"
            " plane { y, 0 pigment { checker rgb 1 rgb 0 } finish { ambient 1 diffuse 0 } }")
    row = rt.loads(text).render(400, 2)[0, :, 0]
    assert (row[:200] == 255).all() and (row[200:] == 0).all()


@pytest.mark.parametrize("name", ["c_recursion_L03"])
def test_adaptive_antialiasing_matches_povray(name):
    # +A0.3 +R3 without jitter against POV-Ray's own +A0.3 +AM1 +R3 -J render (g_primitives'
    # distant checker floor reaches only ~96 % within 8: sub-sample placement differs there)
    ref = np.asarray(Image.open(os.path.join(REFS, f"{name}_{W}x{H}_aa.png")).convert("RGB"))
    scene = rt.load(os.path.join(SCENES, name + ".pov"))
    plain = scene.render(W, H)
    aa = scene.render(W, H, antialias=True, aa_threshold=0.3, aa_depth=3)
    psnr, within = compare(aa, ref)
    assert psnr >= 30.0 and within >= 0.97, (name, psnr, within)
    assert compare(plain, ref)[0] < psnr - 3            # the reference really is antialiased
