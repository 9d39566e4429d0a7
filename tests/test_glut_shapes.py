"""GLUT geometric shapes (softgl.GLUT.shapes): geometry against math and against freeglut.

The freeglut oracle is tests/data/glut_freeglut_reference.npz, written by
tools/check_glut_shapes.py --write-reference: freeglut 3.4's own glutSolid*/glutWire*
captured on Mesa through GL feedback in object coordinates (every triangle and every line
segment, in order).  These tests only compute geometry; they draw nothing with softgl.GL
(a recording stand-in checks the GL calls).
"""
import ast
import math
from pathlib import Path

import numpy as np
import pytest

from softgl.GLUT import shapes as S

REFERENCE = Path(__file__).parent / "data" / "glut_freeglut_reference.npz"

GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = 1, 2, 3
GL_TRIANGLES, GL_TRIANGLE_STRIP = 4, 5
LINE_TOKEN, LINE_RESET_TOKEN, POLYGON_TOKEN = 0x0702, 0x0707, 0x0703


@pytest.fixture(scope="module")
def reference():
    with np.load(REFERENCE) as data:
        return {k: data[k] for k in data.files}


def parse_feedback(fb):
    """GL_3D feedback of the capture setup -> ('tri', (3,3)) / ('line', (2,3)) in object
    coordinates (x, y one to one; z from the [-4, 4] depth range)."""
    out, i = [], 0
    while i < len(fb):
        tok = int(fb[i])
        if tok == POLYGON_TOKEN:
            n = int(fb[i + 1])
            v = fb[i + 2:i + 2 + 3 * n].reshape(n, 3).astype(np.float64)
            out.append(("tri", v))
            i += 2 + 3 * n
        elif tok in (LINE_TOKEN, LINE_RESET_TOKEN):
            out.append(("line", fb[i + 1:i + 7].reshape(2, 3).astype(np.float64)))
            i += 7
        else:
            raise AssertionError("unexpected feedback token %r" % tok)
    for kind, v in out:
        v[:, 2] = -4.0 * (2.0 * v[:, 2] - 1.0)
    return out


def expand(geom):
    """The primitives GL assembles from a Geometry's draw calls, per the GL spec."""
    out = []
    v = geom.vertices.astype(np.float64)
    for mode, idx in geom.primitives():
        if mode == GL_TRIANGLES:
            for k in range(0, len(idx) - 2, 3):
                out.append(("tri", v[idx[k:k + 3]]))
        elif mode == GL_TRIANGLE_STRIP:
            for k in range(len(idx) - 2):
                tri = [idx[k], idx[k + 1], idx[k + 2]] if k % 2 == 0 else \
                      [idx[k + 1], idx[k], idx[k + 2]]
                out.append(("tri", v[tri]))
        elif mode in (GL_LINE_STRIP, GL_LINE_LOOP):
            seq = list(idx) + ([idx[0]] if mode == GL_LINE_LOOP else [])
            for a, b in zip(seq[:-1], seq[1:]):
                out.append(("line", v[[a, b]]))
        elif mode == GL_LINES:
            for k in range(0, len(idx) - 1, 2):
                out.append(("line", v[idx[k:k + 2]]))
        else:
            raise AssertionError(mode)
    return out


def geometry_for(name, args):
    wire = name.startswith("glutWire")
    base = name[len("glutWire"):] if wire else name[len("glutSolid"):]
    table = {"Cube": lambda: S.cube_geometry(*args, wire=wire),
             "Sphere": lambda: S.sphere_geometry(*args, wire=wire),
             "Cone": lambda: S.cone_geometry(*args, wire=wire),
             "Cylinder": lambda: S.cylinder_geometry(*args, wire=wire),
             "Torus": lambda: S.torus_geometry(*args, wire=wire),
             "SierpinskiSponge": lambda: S.sierpinski_sponge_geometry(*args, wire=wire),
             "Teapot": lambda: S.teaset_geometry("teapot", *args, wire=wire),
             "Teacup": lambda: S.teaset_geometry("teacup", *args, wire=wire),
             "Teaspoon": lambda: S.teaset_geometry("teaspoon", *args, wire=wire)}
    if base in table:
        return table[base]()
    return S.polyhedron_geometry(base.lower(), wire=wire)


def reference_cases():
    with np.load(REFERENCE) as data:
        keys = [k for k in data.files if k.startswith("shape:")]
    return [(k.split(":")[1], ast.literal_eval(k.split(":", 2)[2]), k) for k in keys]


@pytest.mark.parametrize("name,args,key", reference_cases(),
                         ids=[c[2][6:] for c in reference_cases()])
def test_primitives_match_freeglut(reference, name, args, key):
    """Same primitives, same order, same vertices as freeglut 3.4 (feedback on Mesa)."""
    theirs = parse_feedback(reference[key])
    mine = expand(geometry_for(name, args))
    assert [k for k, _ in mine] == [k for k, _ in theirs]
    err = np.max([np.abs(a - b).max(axis=0) for (_, a), (_, b) in zip(mine, theirs)], axis=0)
    # x and z come back from feedback exactly (to float rounding); Mesa computes window y
    # as (window height - y), which rounds at the window's magnitude (ulp(640) = 6e-5)
    assert err[0] < 1e-6 and err[2] < 1e-6 and err[1] < 4e-5


def test_reference_covers_every_shape(reference):
    names = {k.split(":")[1] for k in reference if k.startswith("shape:")}
    for shape in ("Cube", "Sphere", "Cone", "Cylinder", "Torus", "Tetrahedron", "Octahedron",
                  "Dodecahedron", "Icosahedron", "RhombicDodecahedron", "Teapot", "Teacup",
                  "Teaspoon"):
        assert {"glutSolid" + shape, "glutWire" + shape} <= names
    assert "glutSolidSierpinskiSponge" in names


# --------------------------------------------------------------------------- math
def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@pytest.mark.parametrize("slices,stacks", [(3, 2), (8, 6), (17, 9)])
def test_sphere_surface_counts_and_normals(slices, stacks):
    r = 1.7
    g = S.sphere_geometry(r, slices, stacks)
    assert len(g.vertices) == slices * (stacks - 1) + 2
    assert np.allclose(np.linalg.norm(g.vertices, axis=1), r, atol=2e-6)
    assert np.allclose(np.linalg.norm(g.normals, axis=1), 1, atol=2e-7)
    assert np.allclose(g.normals, g.vertices / r, atol=2e-6)          # outward radial
    # one triangle strip per stack, each 2*(slices+1) indices
    assert [(d[1], len(d[2])) for d in g.draws] == [(GL_TRIANGLE_STRIP, 2 * (slices + 1))] * stacks
    # the strips wind counter-clockwise seen from outside
    for _, tri in expand(g):
        n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
        if np.linalg.norm(n) > 1e-9:
            assert np.dot(n, tri.mean(axis=0)) > 0
    w = S.sphere_geometry(r, slices, stacks, wire=True)
    modes = [d[1] for d in w.draws]
    assert modes == [GL_LINE_STRIP] * slices + [GL_LINE_LOOP] * (stacks - 1)


def test_sphere_parallels_are_at_equal_polar_angles():
    g = S.sphere_geometry(1.0, 6, 5)
    z = g.vertices[1:-1, 2].reshape(4, 6)
    assert np.allclose(z, np.cos(np.arange(1, 5) * np.pi / 5)[:, None], atol=1e-6)
    azimuth = np.arctan2(g.vertices[1:7, 1], g.vertices[1:7, 0])
    assert np.allclose(np.unwrap(-azimuth), np.arange(6) * 2 * np.pi / 6, atol=1e-6)


@pytest.mark.parametrize("sides,rings", [(3, 3), (10, 16), (7, 5)])
def test_torus_surface_and_normals(sides, rings):
    ri, ro = 0.3, 1.1
    g = S.torus_geometry(ri, ro, sides, rings)
    assert len(g.vertices) == sides * rings
    v = g.vertices.astype(np.float64)
    rho = np.hypot(v[:, 0], v[:, 1])
    assert np.allclose(np.hypot(rho - ro, v[:, 2]), ri, atol=2e-6)      # on the tube
    centre = np.stack([v[:, 0] * ro / rho, v[:, 1] * ro / rho, 0 * rho], axis=1)
    assert np.allclose(g.normals, unit(v - centre), atol=2e-6)          # outward from tube
    assert len(g.draws) == sides
    assert all(len(d[2]) == 2 * (rings + 1) for d in g.draws)


def test_cone_surface_and_normals():
    base, height, slices, stacks = 0.8, 1.6, 12, 5
    g = S.cone_geometry(base, height, slices, stacks)
    assert len(g.vertices) == slices * (stacks + 2) + 1
    side = g.vertices[1 + slices:].astype(np.float64)
    rho = np.hypot(side[:, 0], side[:, 1])
    assert np.allclose(rho, base * (1 - side[:, 2] / height), atol=2e-6)
    n = g.normals[1 + slices:].astype(np.float64)
    assert np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-6)
    # perpendicular to the slant line, pointing away from the axis
    slant = np.stack([-side[:, 0] / np.maximum(rho, 1e-12) * base,
                      -side[:, 1] / np.maximum(rho, 1e-12) * base,
                      np.full(len(side), height)], axis=1)
    ok = rho > 1e-6
    assert np.allclose(np.einsum("ij,ij->i", n[ok], slant[ok]), 0, atol=1e-5)
    assert np.all(n[:, 2] > 0)
    assert np.all(g.normals[:1 + slices] == (0, 0, -1))                 # base disc
    assert len(g.draws) == stacks + 1


def test_cylinder_surface_caps_and_counts():
    r, h, slices, stacks = 0.7, 1.4, 10, 4
    g = S.cylinder_geometry(r, h, slices, stacks)
    assert len(g.vertices) == slices * (stacks + 3) + 2
    side = g.vertices[1 + slices:1 + slices * (stacks + 2)]
    assert np.allclose(np.hypot(side[:, 0], side[:, 1]), r, atol=1e-6)
    assert np.allclose(np.unique(np.round(side[:, 2], 5)), np.linspace(0, h, stacks + 1))
    assert np.all(g.normals[:1 + slices] == (0, 0, -1))
    assert np.all(g.normals[-1 - slices:] == (0, 0, 1))
    assert g.vertices[-1].tolist() == [0, 0, np.float32(h)]
    assert len(g.draws) == stacks + 2
    w = S.cylinder_geometry(r, h, slices, stacks, wire=True)
    assert [d[1] for d in w.draws] == [GL_LINES] + [GL_LINE_LOOP] * (stacks + 1)


def face_normal_check(g):
    """Every triangle's geometric normal agrees with the stored (face) normal."""
    idx_tris = []
    for mode, idx in g.primitives():
        assert mode == GL_TRIANGLES
        idx_tris += [idx[k:k + 3] for k in range(0, len(idx), 3)]
    for tri in idx_tris:
        p = g.vertices[tri].astype(np.float64)
        n = unit(np.cross(p[1] - p[0], p[2] - p[0]))
        stored = g.normals[tri].astype(np.float64)
        assert np.allclose(stored, stored[0])
        assert np.dot(n, unit(stored[0])) > 0.9999
        assert np.dot(n, p.mean(axis=0)) > 0                              # outward


# freeglut's normal tables are unit length except the icosahedron's (0.9574541) and the
# rhombic dodecahedron's eight slanted faces (sqrt(1/2)); with GL_NORMALIZE off that shows
# in the lighting, so softgl keeps those lengths.
@pytest.mark.parametrize("name,n_vertices,n_faces,per_face,radius,normal_length", [
    ("tetrahedron", 4, 4, 3, 1.0, 1.0), ("octahedron", 6, 8, 3, 1.0, 1.0),
    ("cube", 8, 6, 4, math.sqrt(0.75), 1.0), ("dodecahedron", 20, 12, 5, math.sqrt(3.0), 1.0),
    ("icosahedron", 12, 20, 3, 1.0, 0.9574541), ("rhombicdodecahedron", 14, 12, 4, None,
                                                 math.sqrt(0.5))])
def test_polyhedra_vertex_sets_faces_and_normals(name, n_vertices, n_faces, per_face, radius,
                                                 normal_length):
    g = S.polyhedron_geometry(name)
    verts = np.unique(np.round(g.vertices.astype(np.float64), 6), axis=0)
    assert len(verts) == n_vertices
    assert len(g.vertices) == n_faces * per_face
    if radius is not None:
        assert np.allclose(np.linalg.norm(verts, axis=1), radius, atol=1e-6)
    lengths = np.linalg.norm(g.normals, axis=1).reshape(n_faces, per_face)[:, 0]
    if name == "rhombicdodecahedron":
        assert np.allclose(np.sort(lengths), [normal_length] * 8 + [1.0] * 4, atol=1e-6)
    else:
        assert np.allclose(lengths, normal_length, atol=1e-6)
    face_normal_check(g)
    wire = S.polyhedron_geometry(name, wire=True)
    assert wire.draws == [("arrays", GL_LINE_LOOP, i * per_face, per_face)
                          for i in range(n_faces)]


def test_platonic_solids_are_regular():
    for name, neighbours in (("tetrahedron", 3), ("octahedron", 4), ("icosahedron", 5),
                             ("dodecahedron", 3)):
        v = np.unique(np.round(S.polyhedron_geometry(name).vertices.astype(np.float64), 6),
                      axis=0)
        d = np.linalg.norm(v[:, None] - v[None], axis=-1)
        edge = np.min(d[d > 1e-6])
        assert np.all(np.sum(np.abs(d - edge) < 1e-5, axis=1) == neighbours)


def test_cube_size_and_vertex_table():
    g = S.cube_geometry(2.5)
    assert set(np.unique(g.vertices)) == {-1.25, 1.25}
    assert np.array_equal(S.cube_geometry(1).vertices, S.polyhedron_geometry("cube").vertices)
    face_normal_check(g)


def test_rhombic_dodecahedron_faces_are_rhombi():
    g = S.polyhedron_geometry("rhombicdodecahedron")
    for face in g.vertices.reshape(12, 4, 3).astype(np.float64):
        sides = np.linalg.norm(face - np.roll(face, 1, axis=0), axis=1)
        assert np.allclose(sides, sides[0], atol=1e-6)
        assert abs(np.dot(np.cross(face[1] - face[0], face[2] - face[0]), face[3] - face[0])) < 1e-6


def test_sierpinski_sponge_counts_and_corners():
    for levels in range(4):
        g = S.sierpinski_sponge_geometry(levels, (0.5, -1.0, 2.0), 2.0)
        assert len(g.vertices) == 12 * 4 ** levels
    g = S.sierpinski_sponge_geometry(2, (0.5, -1.0, 2.0), 2.0)
    corners = 2.0 * S.polyhedron_geometry("tetrahedron").vertices.astype(np.float64)
    hull = np.unique(np.round(corners + (0.5, -1.0, 2.0), 5), axis=0)
    got = np.round(g.vertices.astype(np.float64), 5)
    for corner in hull:                                  # the big tetrahedron's corners
        assert np.any(np.all(got == corner, axis=1))
    # every small tetrahedron has edge 2 * sqrt(8/3) / 4
    tet = g.vertices[:12].astype(np.float64)
    assert np.isclose(np.linalg.norm(tet[0] - tet[1]), 2 * math.sqrt(8 / 3) / 4, atol=1e-6)
    assert S.sierpinski_sponge_geometry(-1, (0, 0, 0), 1).draws == []


# --------------------------------------------------------------------------- teapot
def bernstein(t):
    t = np.asarray(t, np.float64)
    return np.stack([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t ** 2 * (1 - t), t ** 3], axis=-1)


def bernstein_d(t):
    t = np.asarray(t, np.float64)
    return np.stack([-3 * (1 - t) ** 2, 3 * (1 - t) ** 2 - 6 * t * (1 - t),
                     6 * t * (1 - t) - 3 * t ** 2, 3 * t ** 2], axis=-1)


def test_bernstein_tables_match_formula():
    for n in (8, 10):
        b0, b1 = S.bernstein_tables(n)
        t = np.arange(n) / (n - 1)
        assert np.allclose(b0, bernstein(t), atol=3e-7)
        assert np.allclose(b1, bernstein_d(t), atol=2e-6)
        assert np.allclose(b0.sum(axis=1), 1, atol=3e-7)


@pytest.mark.parametrize("wire", [False, True])
def test_teapot_patches_against_bernstein_formula(wire):
    """Every first copy of a patch equals the tensor-product Bernstein formula (float64)
    of its control points after GLUT's rotation, scaling and centring."""
    size = 1.3
    n = S.WIRE_SUBDIVISIONS if wire else S.SOLID_SUBDIVISIONS
    g = S.teaset_geometry("teapot", size, wire=wire)
    cp, patches = S._teaset_control_points("teapot")
    cp = cp.astype(np.float64)
    t = np.arange(n) / (n - 1)
    B, dB = bernstein(t), bernstein_d(t)
    block = 0
    for p, row in enumerate(patches):
        pts = cp[row].reshape(4, 4, 3)
        ctrl = np.stack([pts[..., 0], pts[..., 2] - 1.575, -pts[..., 1]], axis=-1) * size / 2
        expect = np.einsum("ui,vj,ijk->uvk", B, B, ctrl)
        got = g.vertices[block * n * n:(block + 1) * n * n].reshape(n, n, 3)
        assert np.allclose(got, expect, atol=1e-5)
        du = np.einsum("ui,vj,ijk->uvk", dB, B, ctrl)
        dv = np.einsum("ui,vj,ijk->uvk", B, dB, ctrl)
        normal = np.cross(dv, du)
        length = np.linalg.norm(normal, axis=-1)
        ok = length > 1e-3
        if p in (3, 5):                  # rows freeglut replaces by (0, +-1, 0)
            ok[0] = False
        got_n = g.normals[block * n * n:(block + 1) * n * n].reshape(n, n, 3)
        cosines = np.einsum("uvk,uvk->uv", got_n, normal / np.maximum(length, 1e-30)[..., None])
        assert np.all(cosines[ok] > 0.99999)
        block += 4 if p < 6 else 2
    assert block == 32
    assert len(g.vertices) == 32 * n * n


def test_teapot_rotated_and_mirrored_copies():
    g = S.teaset_geometry("teapot", 1.0)
    n = S.SOLID_SUBDIVISIONS
    body = g.vertices.reshape(32, n, n, 3)
    x, y, z = body[0][..., 0], body[0][..., 1], body[0][..., 2]
    assert np.array_equal(body[1], np.stack([z, y, -x], axis=-1))          # 90 degrees
    assert np.array_equal(body[2], np.stack([-x, y, -z], axis=-1))         # 180
    assert np.array_equal(body[3], np.stack([-z, y, x], axis=-1))          # 270
    handle, mirror = body[24], body[25]
    assert np.array_equal(mirror[::-1][..., :2], handle[..., :2])
    assert np.array_equal(mirror[::-1][..., 2], -handle[..., 2])
    # lid top and bottom centre have the fixed normals
    nrm = g.normals.reshape(32, n, n, 3)
    assert np.all(nrm[12, 0] == (0, 1, 0)) and np.all(nrm[20, 0] == (0, -1, 0))
    # texture coordinates: the (u, v) grid, repeated per patch
    tex = g.texcoords.reshape(32, n, n, 2)
    assert np.allclose(tex[5, :, :, 0], (np.arange(n) / (n - 1))[:, None])
    assert np.allclose(tex[5, :, :, 1], (np.arange(n) / (n - 1))[None, :])


def test_teapot_extent_and_counts():
    g = S.teaset_geometry("teapot", 1.0)
    assert len(g.draws) == 1 and len(g.draws[0][2]) == 32 * 49 * 2 * 3
    lo, hi = g.vertices.min(axis=0), g.vertices.max(axis=0)
    assert np.allclose([lo[1], hi[1]], [-0.7875, 0.7875], atol=1e-6)         # centred on y
    assert np.isclose(lo[0], -1.5, atol=1e-6)                                # handle
    assert 1.7 < hi[0] < 1.7625                                              # spout tip
    assert np.allclose([lo[2], hi[2]], [-1.0, 1.0], atol=1e-6)               # body
    w = S.teaset_geometry("teapot", 1.0, wire=True)
    assert len(w.draws) == 32 * 10 * 2 and all(len(d[2]) == 10 for d in w.draws)


def test_teacup_and_teaspoon_shapes():
    cup = S.teaset_geometry("teacup", 2.5)
    assert len(cup.vertices) == 26 * 64
    spoon = S.teaset_geometry("teaspoon", 2.5)
    assert len(spoon.vertices) == 16 * 64
    extent = spoon.vertices.max(axis=0) - spoon.vertices.min(axis=0)
    assert 2.1 < extent[2] < 2.2 and extent[0] < 0.6                   # a long, thin spoon


def test_teaset_normals_are_kept_from_the_first_call(monkeypatch):
    """freeglut computes the teapot's normals once, at the first call's size."""
    seen = []
    monkeypatch.setattr(S, "_TEASET_NORMALS", {})
    monkeypatch.setattr(S, "draw_geometry", lambda g: seen.append(g))
    S.glutSolidTeapot(1.0)
    S.glutSolidTeapot(3.0)
    fresh = S.teaset_geometry("teapot", 3.0)
    assert np.allclose(seen[1].vertices, fresh.vertices)
    assert np.array_equal(seen[1].normals, S.teaset_geometry("teapot", 1.0).normals)


# --------------------------------------------------------------------------- GL calls
class RecordingGL:
    """Stands in for a GL module: records the calls the shapes make."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        def call(*args):
            self.calls.append((name, args))
        return call


@pytest.fixture
def recording(monkeypatch):
    rec = RecordingGL()
    monkeypatch.setattr(S, "_gl_module", rec)
    return rec


def test_solid_shapes_use_client_arrays_and_unsigned_short_elements(recording):
    S.glutSolidSphere(1.0, 8, 4)
    names = [c[0] for c in recording.calls]
    assert names[:4] == ["glEnableClientState", "glEnableClientState", "glVertexPointer",
                         "glNormalPointer"]
    assert names[-2:] == ["glDisableClientState", "glDisableClientState"]
    draws = [c for c in recording.calls if c[0] == "glDrawElements"]
    assert len(draws) == 4
    for _, (mode, count, typ, idx) in draws:
        assert mode == GL_TRIANGLE_STRIP and count == 18 and typ == 0x1403
        assert idx.dtype == np.uint16
    vp = [c for c in recording.calls if c[0] == "glVertexPointer"][0][1]
    assert vp[:3] == (3, 0x1406, 0) and vp[3].dtype == np.float32


def test_teapot_enables_texture_coordinates_and_polyhedra_draw_arrays(recording):
    S.glutSolidTeapot(1.0)
    names = [c[0] for c in recording.calls]
    assert "glTexCoordPointer" in names
    assert ("glDisableClientState", (0x8078,)) in recording.calls
    recording.calls.clear()
    S.glutSolidIcosahedron()
    assert [c for c in recording.calls if c[0].startswith("glDraw")] == [
        ("glDrawArrays", (GL_TRIANGLES, 0, 60))]
    recording.calls.clear()
    S.glutWireCube(1.0)
    assert [c[1] for c in recording.calls if c[0] == "glDrawArrays"] == [
        (GL_LINE_LOOP, 4 * i, 4) for i in range(6)]


def test_degenerate_and_bad_arguments(recording):
    for call in (lambda: S.glutSolidSphere(1, 0, 5), lambda: S.glutSolidSphere(1, 5, 1),
                 lambda: S.glutWireSphere(1, -3, 5), lambda: S.glutSolidCone(1, 1, 0, 3),
                 lambda: S.glutSolidCylinder(1, 1, 4, 0), lambda: S.glutSolidTorus(1, 2, 1, 9),
                 lambda: S.glutSolidSierpinskiSponge(-2, (0, 0, 0), 1)):
        call()
    assert recording.calls == []                        # nothing drawn, as in freeglut
    S.glutSolidSphere(float("nan"), 4, 3)               # NaN flows to GL, no crash
    assert any(c[0] == "glDrawElements" for c in recording.calls)
    with pytest.raises(ValueError):
        S.glutSolidSphere(1.0, 10 ** 9, 10 ** 9)
    with pytest.raises(ValueError):
        S.glutSolidSphere("big", 4, 4)
    with pytest.raises(ValueError):
        S.glutSolidTorus(0.2, 1.0, float("inf"), 4)
    with pytest.raises(ValueError):
        S.glutSolidSierpinskiSponge(2, (0, 0), 1)


def test_index_arrays_wrap_like_glushort():
    g = S.torus_geometry(0.1, 1.0, 300, 300)            # 90000 vertices > 65535
    assert all(d[2].dtype == np.uint16 for d in g.draws)
    assert int(max(d[2].max() for d in g.draws)) <= 0xFFFF


def test_float_literals_round_once():
    assert S.f32_literal("0.1") == np.float32(0.1)
    # 1 + 2**-24 + 2**-60 lies just above a float32 midpoint: exact rounding goes up,
    # rounding via the nearest double (1 + 2**-24, a tie) would go to even (down).
    text = repr(1 + 2 ** -24) + "000000001"
    assert S.f32_literal(text) == np.nextafter(np.float32(1), np.float32(2))


def test_normal_visualisation_option(recording, monkeypatch):
    """glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, 1): solids also draw GL_LINES from
    each vertex to vertex + normal/4 in the complementary colour (freeglut)."""
    from softgl.GLUT import window
    monkeypatch.setitem(window._options, 517, 1)
    recording.glGetFloatv = lambda pname: np.array([0.25, 0.5, 0.75, 1.0], np.float32)
    S.glutSolidCube(2.0)
    calls = recording.calls
    colours = [c[1] for c in calls if c[0] == "glColor4f"]
    assert colours == [(0.75, 0.5, 0.25, 1.0), (0.25, 0.5, 0.75, 1.0)]
    assert calls[-3][0] == "glDrawArrays" and calls[-3][1] == (GL_LINES, 0, 48)
    lines = S.normal_lines(S.cube_geometry(2.0))
    g = S.cube_geometry(2.0)
    assert np.array_equal(lines[0::2], g.vertices)
    assert np.allclose(lines[1::2] - lines[0::2], g.normals / 4)
    recording.calls.clear()
    S.glutWireCube(2.0)                                  # wire shapes show no normals
    assert not any(c[0] == "glColor4f" for c in recording.calls)
