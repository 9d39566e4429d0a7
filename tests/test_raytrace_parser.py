"""POV-Ray SDL subset: tokenizer, expressions, directives, errors with positions."""
import numpy as np
import pytest

from softgl.raytrace import SceneError, parse_string
from softgl.raytrace.parser import MAX_NESTING


def parse(text, **kw):
    return parse_string(text, **kw)


def declared(text, name):
    """Value of a #declare'd identifier (parsing the text plus a probe sphere)."""
    from softgl.raytrace.parser import Parser
    from softgl.raytrace.lexer import Source
    p = Parser(Source(text, "<t>"), ".")
    p.parse_scene()
    return p.symbols[name][1]


def error_of(text, **kw):
    with pytest.raises(SceneError) as e:
        parse(text, **kw)
    return e.value


# ---------------------------------------------------------------- expressions

@pytest.mark.parametrize("expr, value", [
    ("1 + 2 * 3", 7.0), ("(1 + 2) * 3", 9.0), ("-2 * -3", 6.0), ("10 / 4", 2.5),
    ("2 < 3", 1.0), ("2 = 3", 0.0), ("2 != 3", 1.0), ("1 & 0", 0.0), ("1 | 0", 1.0),
    ("!0", 1.0), ("1 > 0 ? 5 : 6", 5.0), ("pow(2, 10)", 1024.0), ("sqrt(16)", 4.0),
    ("abs(-3)", 3.0), ("min(4, 2, 8)", 2.0), ("max(4, 2, 8)", 8.0), ("mod(7, 3)", 1.0),
    ("int(-2.7)", -2.0), ("sin(pi / 2)", 1.0), ("cos(0)", 1.0), ("vlength(<3, 4, 0>)", 5.0),
    ("vdot(<1, 2, 3>, <4, 5, 6>)", 32.0), ("<1, 2, 3>.y", 2.0), ("1e2", 100.0),
])
def test_float_expressions(expr, value):
    assert declared(f"#declare V = {expr};", "V") == pytest.approx(value)


def test_vector_expressions():
    assert declared("#declare V = <1, 2, 3> * 2 + x;", "V") == (3.0, 4.0, 6.0)
    assert declared("#declare V = vcross(x, y);", "V") == (0.0, 0.0, 1.0)
    v = declared("#declare V = vnormalize(<3, 0, 4>);", "V")
    assert v == pytest.approx((0.6, 0.0, 0.8))
    # a comparison inside parentheses works inside a vector literal
    assert declared("#declare V = <(2 > 1), 0, 0>;", "V") == (1.0, 0.0, 0.0)


def test_rand_is_seeded_and_reproducible():
    a = declared("#declare S = seed(42); #declare R = rand(S);", "R")
    b = declared("#declare S = seed(42); #declare R = rand(S);", "R")
    c = declared("#declare S = seed(43); #declare R = rand(S);", "R")
    assert a == b and a != c and 0.0 <= a < 1.0


def test_clock_value():
    from softgl.raytrace.parser import Parser
    from softgl.raytrace.lexer import Source
    p = Parser(Source("#declare C = clock * 2;", "<t>"), ".", clock=0.25)
    p.parse_scene()
    assert p.symbols["C"][1] == 0.5


# ---------------------------------------------------------------- directives

def test_while_and_if_build_objects():
    scene = parse("""
        #declare I = 0;
        #while (I < 10)
          #if (mod(I, 2) = 0) sphere { <I, 0, 0>, 0.5 } #else box { <I, 0, 0>, <I + 1, 1, 1> } #end
          #declare I = I + 1;
        #end""")
    kinds = [o.kind for o in scene.objects]
    assert kinds == ["sphere", "box"] * 5
    assert scene.objects[4].params["center"] == (4.0, 0.0, 0.0)


def test_nested_if_else_skipping():
    scene = parse("""
        #if (0)
          #if (1) sphere { 0, 1 } #end
          #while (1) #end
        #else
          box { 0, 1 }
        #end""")
    assert [o.kind for o in scene.objects] == ["box"]


def test_declared_objects_and_textures():
    scene = parse("""
        #declare T = texture { pigment { color rgb <1, 0, 0> } finish { phong 0.5 } }
        #declare B = sphere { 0, 1 texture { T } }
        object { B translate <1, 2, 3> }
        object { B }""")
    assert len(scene.objects) == 2
    assert scene.objects[0].texture.pigment.color[:3] == (1.0, 0.0, 0.0)
    assert scene.objects[0].texture.finish.phong == 0.5
    np.testing.assert_allclose(scene.objects[0].transform[:3, 3], [1, 2, 3])
    np.testing.assert_allclose(scene.objects[1].transform[:3, 3], [0, 0, 0])


def test_standard_includes():
    scene = parse('#include "colors.inc"\n#include "textures.inc"\n#include "shapes.inc"\n'
                  "sphere { 0, 1 pigment { color Orange } }\n"
                  "object { Cube texture { Polished_Chrome } }")
    assert scene.objects[0].texture.pigment.color[:3] == (1.0, 0.5, 0.0)
    assert scene.objects[1].kind == "box"


def test_colour_forms():
    scene = parse("sphere { 0, 1 pigment { color red 1 green 0.5 } }\n"
                  "sphere { 0, 1 pigment { rgbft <0.1, 0.2, 0.3, 0.4, 0.5> } }\n"
                  "sphere { 0, 1 pigment { color rgbt <1, 1, 1, 0.25> } }\n"
                  "sphere { 0, 1 pigment { rgb 0.5 } }")
    cols = [o.texture.pigment.color for o in scene.objects]
    assert cols == [(1.0, 0.5, 0.0, 0.0, 0.0), (0.1, 0.2, 0.3, 0.4, 0.5),
                    (1.0, 1.0, 1.0, 0.0, 0.25), (0.5, 0.5, 0.5, 0.0, 0.0)]


def test_camera_look_at_and_angle():
    scene = parse("camera { location <0, 0, -10> up y right x*4/3 angle 90 look_at <0, 0, 0> }")
    cam = scene.camera
    np.testing.assert_allclose(cam.right, [4 / 3, 0, 0], atol=1e-12)
    np.testing.assert_allclose(cam.up, [0, 1, 0], atol=1e-12)
    # direction length = |right| / 2 / tan(angle / 2)
    np.testing.assert_allclose(cam.direction, [0, 0, 2 / 3], atol=1e-12)


def test_rotate_is_x_then_y_then_z():
    scene = parse("sphere { <1, 0, 0>, 1 rotate <0, 0, 90> }\nsphere { <1, 0, 0>, 1 rotate <90, 0, 90> }")
    m = scene.objects[0].transform
    np.testing.assert_allclose(m[:3, :3] @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    m = scene.objects[1].transform
    np.testing.assert_allclose(m[:3, :3] @ [0, 1, 0], [0, 0, 1], atol=1e-12)


def test_texture_declared_before_transform_moves_with_object():
    scene = parse("sphere { 0, 1 pigment { checker } scale 2 }\nsphere { 0, 1 scale 2 pigment { checker } }")
    np.testing.assert_allclose(np.diag(scene.objects[0].texture.pigment.transform)[:3], 2)
    np.testing.assert_allclose(np.diag(scene.objects[1].texture.pigment.transform)[:3], 1)


# ---------------------------------------------------------------- errors with positions

def test_error_has_file_line_column():
    e = error_of("sphere { 0, 1 }\n\nbox { <0,0,0>, <1,1,1>\n  frobnicate 3\n}", filename="s.pov")
    assert (e.filename, e.line, e.column) == ("s.pov", 4, 3)
    assert str(e).startswith("s.pov:4:3: ") and "frobnicate" in str(e)


@pytest.mark.parametrize("text, line, col, words", [
    ("sphere { 0, 1 }\nfog { distance 3 }", 2, 1, "fog"),
    ("sphere { 0, 1 pigment { bozo } }", 1, 25, "bozo"),
    ("#declare X = 1;\n#declare Y = X +;", 2, 17, "expression"),
    ("sphere { <0, 0, 0>, 1", 1, 22, "end of file"),
    ("#declare A = undefined_thing * 2;", 1, 14, "undeclared"),
    ("#macro M() #end", 1, 1, "macro"),
    ("sphere { 0, 1 }\n#end", 2, 1, "#end"),
    ("#if (1)\nsphere { 0, 1 }", 1, 1, "#end"),
    ('#declare S = "abc', 1, 14, "string"),
    ("sphere { 0, 1 } @", 1, 17, "character"),
    ("#declare V = 1 / 0;", 1, 16, "division by zero"),
    ("sphere { 0, -1 }", 1, 1, "radius"),
])
def test_errors_name_location(text, line, col, words):
    e = error_of(text)
    assert (e.line, e.column) == (line, col), str(e)
    assert words.lower() in str(e).lower()


# ---------------------------------------------------------------- hostile input

def test_unterminated_comment():
    e = error_of("sphere { 0, 1 }\n/* a comment\n that never ends")
    assert (e.line, e.column) == (2, 1) and "unterminated comment" in str(e)


def test_nested_comments_are_fine():
    assert len(parse("/* a /* nested */ comment */ sphere { 0, 1 }").objects) == 1


def test_deep_nesting_is_an_error_not_a_crash():
    e = error_of("#declare X = " + "(" * 5000 + "1" + ")" * 5000 + ";")
    assert "nesting too deep" in str(e)
    e = error_of("union { " * (MAX_NESTING + 10) + "}" * (MAX_NESTING + 10))
    assert "nesting too deep" in str(e)


def test_endless_loop_is_stopped(monkeypatch):
    import softgl.raytrace.parser as P
    assert P.MAX_LOOP_ITERATIONS >= 100_000       # real scenes loop a lot
    monkeypatch.setattr(P, "MAX_LOOP_ITERATIONS", 2000)   # keep the test fast
    e = error_of("#declare I = 0;\n#while (1)\n  #declare I = I + 1;\n#end")
    assert (e.line, e.column) == (2, 1)
    assert "exceeded 2000" in str(e)


def test_include_outside_scene_folder_is_refused(tmp_path):
    scene_dir = tmp_path / "scene"
    scene_dir.mkdir()
    secret = tmp_path / "secret.inc"
    secret.write_text("sphere { 0, 1 }")
    (scene_dir / "ok.inc").write_text("box { 0, 1 }")
    e = error_of('#include "../secret.inc"', scene_dir=str(scene_dir))
    assert "outside" in str(e) and (e.line, e.column) == (1, 10)
    e = error_of(f'#include "{secret}"', scene_dir=str(scene_dir))
    assert "outside" in str(e)
    e = error_of('#include "/etc/passwd"', scene_dir=str(scene_dir))
    assert "outside" in str(e)
    assert [o.kind for o in parse('#include "ok.inc"', scene_dir=str(scene_dir)).objects] == ["box"]


def test_recursive_include_is_bounded(tmp_path):
    (tmp_path / "self.inc").write_text('#include "self.inc"\n')
    e = error_of('#include "self.inc"', scene_dir=str(tmp_path))
    assert "nested more than" in str(e)


def test_error_inside_include_names_the_include(tmp_path):
    (tmp_path / "bad.inc").write_text("sphere { 0, 1 }\nsphere { 0, 1 wobble }\n")
    e = error_of('#include "bad.inc"', scene_dir=str(tmp_path))
    assert e.filename.endswith("bad.inc") and e.line == 2


def test_huge_and_non_finite_values_are_rejected():
    e = error_of("sphere { <1e300 * 1e300, 0, 0>, 1 }")
    assert "non-finite" in str(e) or "huge" in str(e)
    e = error_of("global_settings { max_trace_level 1e9 }")
    assert "max_trace_level" in str(e)


def test_nothing_is_evaluated_as_python():
    # Python syntax is not part of the language
    e = error_of('#declare X = __import__("os");')
    assert isinstance(e, SceneError)


def test_checker_with_two_rgb_colours_without_color_keyword():
    pig = parse_string("plane { y, 0 pigment { checker rgb 0.8 rgb <0.1, 0.2, 0.3> } }"
                       ).objects[0].texture.pigment
    assert pig.kind == "checker"
    assert pig.colors[0][:3] == (0.8, 0.8, 0.8) and pig.colors[1][:3] == (0.1, 0.2, 0.3)
    # a colour's components may still follow its rgb vector
    pig = parse_string("plane { y, 0 pigment { color rgb 0.5 green 1 filter 0.2 } }"
                       ).objects[0].texture.pigment
    assert pig.color == (0.5, 1.0, 0.5, 0.2, 0.0)


@pytest.mark.parametrize("items", [
    "location <1, 2, -6> look_at <0, 1, 0> right x*4/3 up y angle 40",
    "look_at <0, 1, 0> angle 40 up y right x*4/3 location <1, 2, -6>",
    "perspective angle 40 look_at <0, 1, 0> location <1, 2, -6> right x*4/3",
])
def test_camera_items_apply_in_povray_order(items):
    # POV-Ray 3.5+: right, direction, angle, up, sky, location, look_at - whatever the order
    cam = parse_string("camera { %s }" % items).camera
    d = np.array([-1.0, -1.0, 6.0]) / np.sqrt(38.0)
    assert np.allclose(cam.direction / np.linalg.norm(cam.direction), d)
    assert np.isclose(np.linalg.norm(cam.direction), 0.5 * (4 / 3) / np.tan(np.radians(20)))
    assert np.isclose(np.linalg.norm(cam.right), 4 / 3) and np.isclose(np.linalg.norm(cam.up), 1)
    assert abs(np.dot(cam.up, cam.direction)) < 1e-9 and abs(np.dot(cam.right, cam.direction)) < 1e-9


def test_orthographic_without_up_right_shows_the_perspective_area():
    # POV-Ray scales right and up by |look_at - location| / |direction|
    cam = parse_string("camera { orthographic location <0, 0, -8> look_at 0 }").camera
    assert np.isclose(np.linalg.norm(cam.up), 8.0) and np.isclose(np.linalg.norm(cam.right), 8 * 1.33)
    cam = parse_string("camera { orthographic location <0, 0, -8> look_at 0 up 3*y right 4*x }"
                   ).camera
    assert np.isclose(np.linalg.norm(cam.up), 3.0) and np.isclose(np.linalg.norm(cam.right), 4.0)


def test_unsupported_expression_keywords_are_named_with_location():
    e = error_of("#declare F =\n  function(x) { x * 2 }")
    assert str(e).startswith("<string>:2:3:") and "'function' is not supported" in str(e)
    assert "undeclared identifier 'Foo'" in str(error_of("#declare A = Foo + 1;"))
