"""Lighting scenarios whose lit vertex colours are compared with Mesa's.

Each case is plain data (JSON): lights, light model, materials, colour material, normal
handling, the modelview operations, and vertices with normals, colours and positions
(w included), optionally with glMaterial calls between them.  `run_case(gl, case)` draws
it in feedback mode (GL_3D_COLOR) with the GL module it is given and returns the colour
of every vertex that comes back, so the same code runs on softgl (tests/test_lighting_mesa.py)
and on Mesa (tools/mesa_lighting_feedback.py, which stores Mesa's colours in
tests/references/lighting_feedback.json).  Feedback reports the primary colour, after
lighting and clamping, of the face the polygon shows (back colours for back-facing
polygons under two-sided lighting).
"""
import math

import numpy as np

SEED = 20091
CASE_COUNT = 160


def _color(rng, scale=1.0, alpha=1.0):
    c = [float(x) for x in rng.random(3) * scale]
    return c + [float(alpha)]


def _light(rng, index, kind):
    pos = [float(x) for x in rng.uniform(-4, 4, 3)]
    light = {"index": index,
             "ambient": _color(rng, 0.25), "diffuse": _color(rng, 0.6),
             "specular": _color(rng, 0.6),
             "position": pos + [0.0 if kind == "directional" else float(rng.choice([1.0, 0.5, 2.0]))]}
    if kind == "spot":
        light["spot_direction"] = [float(x) for x in rng.normal(size=3)]
        light["spot_cutoff"] = float(rng.choice([15.0, 30.0, 45.0, 60.0, 90.0, 0.0, 89.5]))
        light["spot_exponent"] = float(rng.choice([0.0, 1.0, 4.5, 20.0, 128.0]))
    if kind != "directional" and rng.random() < 0.6:
        light["attenuation"] = [float(rng.uniform(0.3, 1.5)), float(rng.uniform(0, 0.3)),
                                float(rng.uniform(0, 0.1))]
    return light


def _ops(rng, nonuniform):
    ops = []
    for _ in range(int(rng.integers(1, 4))):
        kind = rng.choice(["rotate", "translate", "scale"] if nonuniform else ["rotate", "translate"])
        if kind == "rotate":
            ops.append(["rotate", float(rng.uniform(-180, 180))] + [float(x) for x in rng.normal(size=3)])
        elif kind == "translate":
            ops.append(["translate"] + [float(x) for x in rng.uniform(-2, 2, 3)])
        else:
            ops.append(["scale"] + [float(x) for x in rng.uniform(0.4, 2.5, 3)])
    return ops


def make_cases():
    """The generated cases (deterministic), then the hand-picked edge cases."""
    rng = np.random.default_rng(SEED)
    cases = []
    for k in range(CASE_COUNT):
        nlights = int(rng.choice([1, 1, 2, 3, 8]))
        kinds = [str(rng.choice(["directional", "point", "spot"])) for _ in range(nlights)]
        shininess = float(rng.choice([0.0, 1.0, 7.5, 30.0, 128.0]))
        case = {
            "name": "random_%03d" % k,
            "lights": [_light(rng, i, kinds[i]) for i in range(nlights)],
            "light_ops": _ops(rng, False),
            "ops": _ops(rng, rng.random() < 0.4),
            "model": {"ambient": _color(rng, 0.3),
                      "local_viewer": bool(rng.random() < 0.4),
                      "two_side": bool(rng.random() < 0.4),
                      "separate_specular": bool(rng.random() < 0.25)},
            "materials": [
                ["GL_FRONT_AND_BACK", "GL_AMBIENT", _color(rng, 0.5)],
                ["GL_FRONT", "GL_DIFFUSE", _color(rng, 0.8, float(rng.uniform(0.2, 1)))],
                ["GL_FRONT", "GL_SPECULAR", _color(rng, 0.7)],
                ["GL_FRONT", "GL_EMISSION", _color(rng, 0.15)],
                ["GL_FRONT", "GL_SHININESS", [shininess]],
                ["GL_BACK", "GL_DIFFUSE", _color(rng, 0.8, float(rng.uniform(0.2, 1)))],
                ["GL_BACK", "GL_SPECULAR", _color(rng, 0.7)],
                ["GL_BACK", "GL_SHININESS", [float(rng.choice([0.0, shininess, 12.0]))]],
            ],
            "color_material": None,
            "normals": str(rng.choice(["none", "normalize", "rescale"])),
            "primitive": "triangles" if rng.random() < 0.5 else "points",
            "vertices": [],
        }
        if rng.random() < 0.3:
            case["color_material"] = [str(rng.choice(["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])),
                                      str(rng.choice(["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR",
                                                      "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"]))]
        nverts = 12 if case["primitive"] == "triangles" else 10
        for v in range(nverts):
            normal = rng.normal(size=3)
            if case["normals"] == "none" and rng.random() < 0.7:
                normal /= np.linalg.norm(normal)
            vertex = {"normal": [float(x) for x in normal],
                      "color": _color(rng, 1.0, float(rng.uniform(0.3, 1))),
                      "position": [float(x) for x in rng.uniform(-3, 3, 3)]
                      + [float(rng.choice([1.0, 1.0, 1.0, 0.5, 2.0]))]}
            if v and rng.random() < 0.1:
                vertex["material"] = [str(rng.choice(["GL_FRONT", "GL_FRONT_AND_BACK"])),
                                      str(rng.choice(["GL_DIFFUSE", "GL_EMISSION", "GL_SHININESS"])),
                                      None]
                vertex["material"][2] = ([float(rng.uniform(1, 60))]
                                         if vertex["material"][1] == "GL_SHININESS"
                                         else _color(rng, 0.5))
            case["vertices"].append(vertex)
        _avoid_mesa_bugs(case)
        cases.append(case)
    cases.extend(edge_cases())
    return cases


def _avoid_mesa_bugs(case):
    """Keep the generated cases off two places where Mesa 22.3 departs from the GL spec
    (softgl follows the spec there; tests/test_lighting.py checks those values by hand):

    * back colours (two-sided lighting) from a back material that varies per vertex:
      GL_COLOR_MATERIAL on GL_BACK alone tracking the ambient, diffuse or specular
      colour, or glMaterial of those between glBegin and glEnd: Mesa's green and blue
      come out wrong;
    * shininess 0 on a face in use, lit by a spotlight or an attenuated light: Mesa's
      specular factor is (n.L)^(n.L) there instead of 1 (its LIT instruction reads the
      exponent from a register that holds n.L when the shininess is known to be 0)."""
    cm = case["color_material"]
    if (cm and cm[0] == "GL_BACK" and cm[1] != "GL_EMISSION"
            and case["model"]["two_side"]):
        cm[0] = "GL_FRONT_AND_BACK"
    if case["model"]["two_side"]:
        for vertex in case["vertices"]:
            if "material" in vertex and vertex["material"][1] != "GL_SHININESS":
                vertex["material"][0] = "GL_FRONT"
    shaded = any("spot_cutoff" in lt or "attenuation" in lt for lt in case["lights"])
    if shaded:
        for entry in case["materials"]:
            if entry[1] == "GL_SHININESS" and entry[2][0] == 0.0:
                entry[2] = [1.0]


def _plain_case(name, lights, vertices, **extra):
    case = {"name": name, "lights": lights, "light_ops": [], "ops": [],
            "model": {"ambient": [0.0, 0.0, 0.0, 1.0], "local_viewer": False,
                      "two_side": False, "separate_specular": False},
            "materials": [["GL_FRONT_AND_BACK", "GL_AMBIENT", [0.0, 0.0, 0.0, 1.0]],
                          ["GL_FRONT_AND_BACK", "GL_DIFFUSE", [0.5, 0.5, 0.5, 1.0]],
                          ["GL_FRONT_AND_BACK", "GL_SPECULAR", [0.5, 0.5, 0.5, 1.0]],
                          ["GL_FRONT_AND_BACK", "GL_SHININESS", [0.0]]],
            "color_material": None, "normals": "none", "primitive": "points",
            "vertices": vertices}
    case.update(extra)
    return case


def _v(normal, position):
    return {"normal": list(normal), "color": [1.0, 1.0, 1.0, 1.0], "position": list(position)}


def edge_cases():
    """Boundaries where an implementation can easily differ from the reference."""
    white = [1.0, 1.0, 1.0, 1.0]
    black = [0.0, 0.0, 0.0, 1.0]
    cases = []
    # spot cone boundaries: exactly on the 45-degree cone, just inside, just outside,
    # on the axis of a 0-degree cone, and the 90-degree cone
    spot = {"index": 0, "ambient": black, "diffuse": white, "specular": black,
            "position": [0.0, 0.0, 0.0, 1.0], "spot_direction": [0.0, 0.0, -1.0],
            "spot_cutoff": 45.0, "spot_exponent": 0.0}
    cases.append(_plain_case("spot_cone_edge", [spot], [
        _v((0, 0, 1), (x, 0.0, -1.0, 1.0)) for x in (0.999, 1.0, 1.001, 0.0, -1.0, 0.5)]))
    cases.append(_plain_case("spot_cutoff_0", [dict(spot, spot_cutoff=0.0)], [
        _v((0, 0, 1), (0.0, 0.0, -1.0, 1.0)), _v((0, 0, 1), (1e-4, 0.0, -1.0, 1.0))]))
    cases.append(_plain_case("spot_cutoff_90", [dict(spot, spot_cutoff=90.0)], [
        _v((0, 0, 1), (1.0, 0.0, z, 1.0)) for z in (-1e-3, 0.0, 1e-3, -1.0)]))
    # N.L at and around 0 with shininess 0 (the specular factor is [N.L > 0] then) and
    # shininess 5 with N.H <= 0 < N.L
    spec = {"index": 0, "ambient": black, "diffuse": black, "specular": white,
            "position": [0.1, 0.0, -1.0, 0.0]}
    verts = [_v(n, (0, 0, 0, 1)) for n in ((0.05, 0, -1), (0.06, 0, -1), (0.04, 0, -1),
                                              (1, 0, 0.1), (0, 1, 0), (0, 0, 1))]
    cases.append(_plain_case("specular_shininess_0", [spec], verts))
    shiny = _plain_case("specular_shininess_5", [spec], verts)
    shiny["materials"] = shiny["materials"][:3] + [["GL_FRONT_AND_BACK", "GL_SHININESS", [5.0]]]
    cases.append(shiny)
    two = _plain_case("specular_front_0_back_5", [spec], verts)
    two["materials"] = two["materials"][:3] + [["GL_FRONT", "GL_SHININESS", [0.0]],
                                               ["GL_BACK", "GL_SHININESS", [5.0]]]
    two["model"] = dict(two["model"], two_side=True)
    cases.append(two)
    # a vertex at the eye with a local viewer; w != 1 under a translation
    point = {"index": 0, "ambient": black, "diffuse": white, "specular": white,
             "position": [0.0, 1.0, 1.0, 1.0]}
    local = _plain_case("local_viewer_at_eye", [point], [
        _v((0, 0, 1), (0, 0, 0, 1)), _v((0, 0, 1), (0, -1, 0, 1))],
        model={"ambient": black, "local_viewer": True, "two_side": False,
               "separate_specular": False})
    local["materials"] = local["materials"][:3] + [["GL_FRONT_AND_BACK", "GL_SHININESS", [4.0]]]
    cases.append(local)
    cases.append(_plain_case("homogeneous_w", [dict(point, position=[0.0, 0.0, 5.0, 1.0])], [
        _v((0, 0, 1), p) for p in ((0, 0, 0, 2), (1, 0, 0, 2), (2, 0, 2, 2), (1, 1, 1, 0.5))],
        ops=[["translate", 1.0, 0.0, 0.0]]))
    # normals under a non-uniform scale, without and with GL_NORMALIZE / GL_RESCALE_NORMAL
    head = {"index": 0, "ambient": black, "diffuse": white, "specular": black,
            "position": [0.0, 0.0, 1.0, 0.0]}
    for mode in ("none", "normalize", "rescale"):
        cases.append(_plain_case("scaled_normals_" + mode, [head], [
            _v(n, (0, 0, 0, 1)) for n in ((0, 1, 1), (1, 0, 1), (0.3, 0.3, 0.3))],
            ops=[["scale", 1.0, 2.0, 0.5]], normals=mode))
        cases.append(_plain_case("uniform_scale_" + mode, [head], [
            _v(n, (0, 0, 0, 1)) for n in ((0, 0, 1), (0, 0.6, 0.8))],
            ops=[["scale", 2.0, 2.0, 2.0]], normals=mode))
    return cases


# ---------------------------------------------------------------------------- replay
DEFAULT_MATERIAL = [("GL_AMBIENT", [0.2, 0.2, 0.2, 1.0]), ("GL_DIFFUSE", [0.8, 0.8, 0.8, 1.0]),
                    ("GL_SPECULAR", [0.0, 0.0, 0.0, 1.0]), ("GL_EMISSION", [0.0, 0.0, 0.0, 1.0]),
                    ("GL_SHININESS", [0.0])]


def _enum(gl, name):
    return getattr(gl, name)


def _apply_ops(gl, ops):
    for op in ops:
        if op[0] == "rotate":
            gl.glRotatef(*op[1:])
        elif op[0] == "translate":
            gl.glTranslatef(*op[1:])
        else:
            gl.glScalef(*op[1:])


def run_case(gl, case):
    """Draw the case in feedback mode; (n, 4) colours of the vertices fed back."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-100, 100, -100, 100, -100, 100)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(8):
        gl.glDisable(gl.GL_LIGHT0 + i)
    _apply_ops(gl, case["light_ops"])
    for light in case["lights"]:
        L = gl.GL_LIGHT0 + light["index"]
        gl.glEnable(L)
        gl.glLightfv(L, gl.GL_AMBIENT, light["ambient"])
        gl.glLightfv(L, gl.GL_DIFFUSE, light["diffuse"])
        gl.glLightfv(L, gl.GL_SPECULAR, light["specular"])
        gl.glLightfv(L, gl.GL_POSITION, light["position"])
        gl.glLightfv(L, gl.GL_SPOT_DIRECTION, light.get("spot_direction", [0.0, 0.0, -1.0]))
        gl.glLightf(L, gl.GL_SPOT_CUTOFF, light.get("spot_cutoff", 180.0))
        gl.glLightf(L, gl.GL_SPOT_EXPONENT, light.get("spot_exponent", 0.0))
        kc, kl, kq = light.get("attenuation", (1.0, 0.0, 0.0))
        gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, kc)
        gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, kl)
        gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, kq)
    gl.glLoadIdentity()
    _apply_ops(gl, case["ops"])
    model = case["model"]
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, model["ambient"])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(model["local_viewer"]))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(model["two_side"]))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                     gl.GL_SEPARATE_SPECULAR_COLOR if model["separate_specular"]
                     else gl.GL_SINGLE_COLOR)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    for pname, values in DEFAULT_MATERIAL:
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, _enum(gl, pname), values)
    for face, pname, values in case["materials"]:
        gl.glMaterialfv(_enum(gl, face), _enum(gl, pname), values)
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_RESCALE_NORMAL)
    if case["normals"] == "normalize":
        gl.glEnable(gl.GL_NORMALIZE)
    elif case["normals"] == "rescale":
        gl.glEnable(gl.GL_RESCALE_NORMAL)
    if case["color_material"]:
        face, mode = case["color_material"]
        gl.glColorMaterial(_enum(gl, face), _enum(gl, mode))
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glFeedbackBuffer(100000, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glBegin(gl.GL_TRIANGLES if case["primitive"] == "triangles" else gl.GL_POINTS)
    for vertex in case["vertices"]:
        if "material" in vertex:
            face, pname, values = vertex["material"]
            gl.glMaterialfv(_enum(gl, face), _enum(gl, pname), values)
        gl.glColor4f(*vertex["color"])
        gl.glNormal3f(*vertex["normal"])
        gl.glVertex4f(*vertex["position"])
    gl.glEnd()
    records = gl.glRenderMode(gl.GL_RENDER)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    colors = []
    for record in records:
        for item in record[1:]:
            for v in (item if isinstance(item, (list, tuple)) else [item]):
                colors.append([float(c) for c in v.color])
    return np.array(colors, np.float64).reshape(-1, 4)


def expected_count(case):
    """How many vertices feedback returns (nothing is clipped by construction)."""
    return len(case["vertices"])


def is_finite_case(case):
    return all(math.isfinite(x) for v in case["vertices"] for x in v["position"])
