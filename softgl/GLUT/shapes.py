"""softgl.GLUT.shapes: GLUT's geometric shapes, tessellated exactly as freeglut 3.4 does.

Every shape is generated as freeglut 3.4 generates it (fg_geometry.c, fg_teapot.c): the same
vertex positions and normals, computed with the same single-precision arithmetic in the
same order, the same vertex order, primitive types and index arrays, and drawn the same way
through GL vertex arrays (glVertexPointer / glNormalPointer / glTexCoordPointer with
glDrawArrays / glDrawElements on GL_UNSIGNED_SHORT indices).  A program therefore puts the
same pixels on the screen with softgl as with freeglut on a conforming GL.

The geometry is computed by the *_geometry() functions, which return a `Geometry` (arrays
plus the list of draw calls); the glut* entry points draw it through the GL module that
`use_gl` selects (softgl.GL unless a tool points it at another module with the same API,
such as PyOpenGL's OpenGL.GL).

Facts used (freeglut 3.4): polyhedra come from fixed vertex / normal / face tables; faces
with 4 or 5 edges are split into triangles (0,1,2, 0,2,3) and (0,1,2, 0,2,4, 4,2,3) and
drawn with one glDrawElements(GL_TRIANGLES); triangle-faced solids use
glDrawArrays(GL_TRIANGLES); wire polyhedra draw one GL_LINE_LOOP per face.  Round shapes
use sin/cos tables of float angles, one GL_TRIANGLE_STRIP per stack (ring, side) for
solids and GL_LINE_STRIP / GL_LINES / GL_LINE_LOOP index lists for wires.  The teapot,
teacup and teaspoon evaluate Newell's bicubic Bezier patches on an 8x8 (solid) or 10x10
(wire) grid with analytic normals.
"""
import math
from fractions import Fraction

import numpy as np

from softgl.GLUT import teaset_data as _teaset

__all__ = [
    "glutSolidCube", "glutWireCube", "glutSolidSphere", "glutWireSphere",
    "glutSolidCone", "glutWireCone", "glutSolidCylinder", "glutWireCylinder",
    "glutSolidTorus", "glutWireTorus", "glutSolidTetrahedron", "glutWireTetrahedron",
    "glutSolidOctahedron", "glutWireOctahedron", "glutSolidDodecahedron",
    "glutWireDodecahedron", "glutSolidIcosahedron", "glutWireIcosahedron",
    "glutSolidRhombicDodecahedron", "glutWireRhombicDodecahedron",
    "glutSolidSierpinskiSponge", "glutWireSierpinskiSponge",
    "glutSolidTeapot", "glutWireTeapot", "glutSolidTeacup", "glutWireTeacup",
    "glutSolidTeaspoon", "glutWireTeaspoon",
]

F32 = np.float32

# GL enums (values from the Khronos headers; identical in every GL module).
_GL_LINES, _GL_LINE_LOOP, _GL_LINE_STRIP = 0x0001, 0x0002, 0x0003
_GL_TRIANGLES, _GL_TRIANGLE_STRIP = 0x0004, 0x0005
_GL_FLOAT, _GL_UNSIGNED_SHORT = 0x1406, 0x1403
_GL_VERTEX_ARRAY, _GL_NORMAL_ARRAY, _GL_TEXTURE_COORD_ARRAY = 0x8074, 0x8075, 0x8078

# More vertices than this is a mistake, not a shape (freeglut would allocate gigabytes).
MAX_VERTICES = 1 << 24

_gl_module = None


def use_gl(module):
    """Draw the shapes through `module` (an OpenGL.GL-like module); None means softgl.GL."""
    global _gl_module
    _gl_module = module


def _gl():
    global _gl_module
    if _gl_module is None:
        import softgl.GL as gl_module
        _gl_module = gl_module
    return _gl_module


# --------------------------------------------------------------------------- helpers
def f32_literal(text):
    """The float32 nearest to the decimal `text`, as a C compiler converts `1.234f`.

    Going through a double first can round twice; this rounds once, exactly."""
    exact = Fraction(text)
    cand = F32(float(exact))
    best = cand
    for other in (np.nextafter(cand, F32(-np.inf)), np.nextafter(cand, F32(np.inf))):
        d_best, d_other = abs(Fraction(float(best)) - exact), abs(Fraction(float(other)) - exact)
        if d_other < d_best or (d_other == d_best and int(other.view(np.uint32)) % 2 == 0):
            best = other
    return best


def _table(text, width):
    """Parse a whitespace/comma separated table of C float literals into float32 rows."""
    values = [f32_literal(tok.rstrip("f")) for tok in text.replace(",", " ").split()]
    return np.array(values, F32).reshape(-1, width)


def _c_sin_cos(angles32):
    """float32(sin(double(a))), float32(cos(double(a))) with the C library's sin and cos."""
    vals = angles32.astype(np.float64).tolist()
    return (np.array([math.sin(a) for a in vals], np.float64).astype(F32),
            np.array([math.cos(a) for a in vals], np.float64).astype(F32))


def circle_table(n, half_circle):
    """freeglut's fghCircleTable: |n|+1 samples of sin and cos (float32).

    The angle step is the float (1 or 2)*pi/n; a negative n runs the circle backwards;
    the last entry closes the loop (or is exactly (0,-1) for a half circle)."""
    size = abs(int(n))
    angle = F32(F32((1 if half_circle else 2) * F32(math.pi)) / F32(n if n != 0 else 1))
    sint = np.empty(size + 1, F32)
    cost = np.empty(size + 1, F32)
    sint[0], cost[0] = 0.0, 1.0
    if size > 1:
        steps = np.arange(1, size, dtype=F32)
        sint[1:size], cost[1:size] = _c_sin_cos(angle * steps)
    if half_circle:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _count(value, what):
    """An int subdivision count; a clear error for what is not a finite number."""
    try:
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError
        return int(value)
    except (TypeError, ValueError, OverflowError):
        raise ValueError("%s must be an integer, not %r" % (what, value)) from None


def _check_size(n_vertices, what):
    if n_vertices > MAX_VERTICES:
        raise ValueError("%s: %d vertices requested, more than the %d this GLUT draws"
                         % (what, n_vertices, MAX_VERTICES))


def _float(value, what):
    try:
        return F32(float(value))
    except (TypeError, ValueError):
        raise ValueError("%s must be a number, not %r" % (what, value)) from None


def _ushort(indices):
    """freeglut's index arrays are GLushort: larger indices wrap, as they do there."""
    return (np.asarray(indices, np.int64) & 0xFFFF).astype(np.uint16)


class Geometry:
    """Arrays of one shape plus the draw calls freeglut issues for it.

    vertices, normals: (n, 3) float32; texcoords: (n, 2) float32 or None.
    draws: list of ("arrays", mode, first, count) or ("elements", mode, uint16 indices).
    """

    def __init__(self, vertices, normals, draws, texcoords=None):
        self.vertices = np.ascontiguousarray(vertices, F32).reshape(-1, 3)
        self.normals = np.ascontiguousarray(normals, F32).reshape(-1, 3)
        self.texcoords = None if texcoords is None else np.ascontiguousarray(texcoords, F32)
        self.draws = draws

    def primitives(self):
        """The vertex index sequence of every draw call: [(mode, int64 indices), ...]."""
        out = []
        for d in self.draws:
            if d[0] == "arrays":
                out.append((d[1], np.arange(d[2], d[2] + d[3])))
            else:
                out.append((d[1], d[2].astype(np.int64)))
        return out


_EMPTY = Geometry(np.zeros((0, 3), F32), np.zeros((0, 3), F32), [])


_GLUT_GEOMETRY_VISUALIZE_NORMALS = 517
_GL_CURRENT_COLOR = 0x0B00


def glut_option(what):
    """A glutSetOption value of softgl.GLUT's window module (0 when it is not loaded)."""
    import sys
    window = sys.modules.get("softgl.GLUT.window")
    options = getattr(window, "_options", None)
    return int(options.get(what, 0)) if isinstance(options, dict) else 0


def normal_lines(geom):
    """freeglut's normal visualisation: a line from every vertex to vertex + normal / 4."""
    tips = (geom.vertices + (geom.normals / F32(4)).astype(F32)).astype(F32)
    return np.ascontiguousarray(np.stack([geom.vertices, tips], axis=1).reshape(-1, 3))


def _draw_normals(gl, geom):
    colour = np.asarray(gl.glGetFloatv(_GL_CURRENT_COLOR), np.float64).reshape(-1)[:4]
    lines = normal_lines(geom)
    gl.glColor4f(1 - colour[0], 1 - colour[1], 1 - colour[2], colour[3])
    gl.glEnableClientState(_GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, _GL_FLOAT, 0, lines)
    gl.glDrawArrays(_GL_LINES, 0, len(lines))
    gl.glDisableClientState(_GL_VERTEX_ARRAY)
    gl.glColor4f(*colour)


def draw_geometry(geom, solid=None):
    """Draw `geom` as freeglut's fghDrawGeometry{Solid,Wire}11 do, with client arrays.

    Solid shapes also show their normals while glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS)
    is on, as in freeglut."""
    if not geom.draws:
        return
    if solid is None:
        solid = geom.draws[0][1] in (_GL_TRIANGLES, _GL_TRIANGLE_STRIP)
    gl = _gl()
    gl.glEnableClientState(_GL_VERTEX_ARRAY)
    gl.glEnableClientState(_GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, _GL_FLOAT, 0, geom.vertices)
    gl.glNormalPointer(_GL_FLOAT, 0, geom.normals)
    if geom.texcoords is not None:
        gl.glEnableClientState(_GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, _GL_FLOAT, 0, geom.texcoords)
    try:
        for d in geom.draws:
            if d[0] == "arrays":
                gl.glDrawArrays(d[1], d[2], d[3])
            else:
                gl.glDrawElements(d[1], len(d[2]), _GL_UNSIGNED_SHORT, d[2])
    finally:
        gl.glDisableClientState(_GL_VERTEX_ARRAY)
        gl.glDisableClientState(_GL_NORMAL_ARRAY)
        if geom.texcoords is not None:
            gl.glDisableClientState(_GL_TEXTURE_COORD_ARRAY)
    if solid and glut_option(_GLUT_GEOMETRY_VISUALIZE_NORMALS):
        _draw_normals(gl, geom)


def _split(indices, n_parts, per_part, mode):
    idx = _ushort(indices).reshape(n_parts, per_part)
    return [("elements", mode, idx[i]) for i in range(n_parts)]


# --------------------------------------------------------------------------- polyhedra
_CUBE_V = _table("""
     .5  .5  .5   -.5  .5  .5   -.5 -.5  .5    .5 -.5  .5
     .5 -.5 -.5    .5  .5 -.5   -.5  .5 -.5   -.5 -.5 -.5""", 3)
_CUBE_N = _table("0 0 1  1 0 0  0 1 0  -1 0 0  0 -1 0  0 0 -1", 3)
_CUBE_VI = [0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5]

_DODECA_V = _table("""
    0.0 1.61803398875 0.61803398875    -1.0 1.0 1.0
    -0.61803398875 0.0 1.61803398875    0.61803398875 0.0 1.61803398875
    1.0 1.0 1.0    0.0 1.61803398875 -0.61803398875
    1.0 1.0 -1.0    0.61803398875 0.0 -1.61803398875
    -0.61803398875 0.0 -1.61803398875    -1.0 1.0 -1.0
    0.0 -1.61803398875 0.61803398875    1.0 -1.0 1.0
    -1.0 -1.0 1.0    0.0 -1.61803398875 -0.61803398875
    -1.0 -1.0 -1.0    1.0 -1.0 -1.0
    1.61803398875 -0.61803398875 0.0    1.61803398875 0.61803398875 0.0
    -1.61803398875 0.61803398875 0.0    -1.61803398875 -0.61803398875 0.0""", 3)
_DODECA_N = _table("""
    0.0 0.525731112119 0.850650808354    0.0 0.525731112119 -0.850650808354
    0.0 -0.525731112119 0.850650808354    0.0 -0.525731112119 -0.850650808354
    0.850650808354 0.0 0.525731112119    -0.850650808354 0.0 0.525731112119
    0.850650808354 0.0 -0.525731112119    -0.850650808354 0.0 -0.525731112119
    0.525731112119 0.850650808354 0.0    0.525731112119 -0.850650808354 0.0
    -0.525731112119 0.850650808354 0.0    -0.525731112119 -0.850650808354 0.0""", 3)
_DODECA_VI = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15,
              3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9,
              17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12]

_ICOSA_V = _table("""
    1.0 0.0 0.0    0.447213595500 0.894427191000 0.0
    0.447213595500 0.276393202252 0.850650808354    0.447213595500 -0.723606797748 0.525731112119
    0.447213595500 -0.723606797748 -0.525731112119    0.447213595500 0.276393202252 -0.850650808354
    -0.447213595500 -0.894427191000 0.0    -0.447213595500 -0.276393202252 0.850650808354
    -0.447213595500 0.723606797748 0.525731112119    -0.447213595500 0.723606797748 -0.525731112119
    -0.447213595500 -0.276393202252 -0.850650808354    -1.0 0.0 0.0""", 3)
_ICOSA_N = _table("""
    0.760845213037948 0.470228201835026 0.341640786498800
    0.760845213036861 -0.179611190632978 0.552786404500000
    0.760845213033849 -0.581234022404097 0.0
    0.760845213036861 -0.179611190632978 -0.552786404500000
    0.760845213037948 0.470228201835026 -0.341640786498800
    0.179611190628666 0.760845213037948 0.552786404498399
    0.179611190634277 -0.290617011204044 0.894427191000000
    0.179611190633958 -0.940456403667806 0.0
    0.179611190634278 -0.290617011204044 -0.894427191000000
    0.179611190628666 0.760845213037948 -0.552786404498399
    -0.179611190633958 0.940456403667806 0.0
    -0.179611190634277 0.290617011204044 0.894427191000000
    -0.179611190628666 -0.760845213037948 0.552786404498399
    -0.179611190628666 -0.760845213037948 -0.552786404498399
    -0.179611190634277 0.290617011204044 -0.894427191000000
    -0.760845213036861 0.179611190632978 -0.552786404500000
    -0.760845213033849 0.581234022404097 0.0
    -0.760845213036861 0.179611190632978 0.552786404500000
    -0.760845213037948 -0.470228201835026 0.341640786498800
    -0.760845213037948 -0.470228201835026 -0.341640786498800""", 3)
_ICOSA_VI = [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4,
             4, 10, 5, 5, 9, 1, 1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9,
             11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11, 10, 6]

_OCTA_V = _table("1 0 0  0 1 0  0 0 1  -1 0 0  0 -1 0  0 0 -1", 3)
_S3 = "0.577350269189"
_OCTA_N = _table(" ".join("%s%s %s%s %s%s" % (a, _S3, b, _S3, c, _S3)
                          for a, b, c in ["   ", "  -", " - ", " --", "-  ", "- -", "-- ",
                                          "---"]), 3)
_OCTA_VI = [0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4]

_RHOMBIC_V = _table("""
    0.0 0.0 1.0    0.707106781187 0.0 0.5    0.0 0.707106781187 0.5
    -0.707106781187 0.0 0.5    0.0 -0.707106781187 0.5    0.707106781187 0.707106781187 0.0
    -0.707106781187 0.707106781187 0.0    -0.707106781187 -0.707106781187 0.0
    0.707106781187 -0.707106781187 0.0    0.707106781187 0.0 -0.5    0.0 0.707106781187 -0.5
    -0.707106781187 0.0 -0.5    0.0 -0.707106781187 -0.5    0.0 0.0 -1.0""", 3)
_RHOMBIC_N = _table("""
    0.353553390594 0.353553390594 0.5    -0.353553390594 0.353553390594 0.5
    -0.353553390594 -0.353553390594 0.5    0.353553390594 -0.353553390594 0.5
    0.0 1.0 0.0    -1.0 0.0 0.0    0.0 -1.0 0.0    1.0 0.0 0.0
    0.353553390594 0.353553390594 -0.5    -0.353553390594 0.353553390594 -0.5
    -0.353553390594 -0.353553390594 -0.5    0.353553390594 -0.353553390594 -0.5""", 3)
_RHOMBIC_VI = [0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3,
               7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12,
               8, 12, 13, 9]

_TETRA_V = _table("""
    1.0 0.0 0.0    -0.333333333333 0.942809041582 0.0
    -0.333333333333 -0.471404520791 0.816496580928
    -0.333333333333 -0.471404520791 -0.816496580928""", 3)
_TETRA_N = _table("""
    -1.0 0.0 0.0    0.333333333333 -0.942809041582 0.0
    0.333333333333 0.471404520791 -0.816496580928
    0.333333333333 0.471404520791 0.816496580928""", 3)
_TETRA_VI = [1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2]

# name -> (vertices, face normals, face vertex indices, edges per face)
POLYHEDRA = {
    "cube": (_CUBE_V, _CUBE_N, _CUBE_VI, 4),
    "dodecahedron": (_DODECA_V, _DODECA_N, _DODECA_VI, 5),
    "icosahedron": (_ICOSA_V, _ICOSA_N, _ICOSA_VI, 3),
    "octahedron": (_OCTA_V, _OCTA_N, _OCTA_VI, 3),
    "rhombicdodecahedron": (_RHOMBIC_V, _RHOMBIC_N, _RHOMBIC_VI, 4),
    "tetrahedron": (_TETRA_V, _TETRA_N, _TETRA_VI, 3),
}
# triangle decomposition of a quad and of a pentagon (counter-clockwise kept)
_DECOMPOSE = {4: [0, 1, 2, 0, 2, 3], 5: [0, 1, 2, 0, 2, 4, 4, 2, 3]}


def polyhedron_geometry(name, wire=False):
    """One of freeglut's polyhedra ("cube" has edge 1) as a Geometry."""
    verts, face_normals, vi, per_face = POLYHEDRA[name]
    n_faces = len(vi) // per_face
    vertices = verts[np.asarray(vi)]                      # one vertex per face corner
    normals = np.repeat(face_normals, per_face, axis=0)
    if wire:
        draws = [("arrays", _GL_LINE_LOOP, i * per_face, per_face) for i in range(n_faces)]
    elif per_face == 3:
        draws = [("arrays", _GL_TRIANGLES, 0, len(vertices))]
    else:
        tri = (np.arange(n_faces)[:, None] * per_face + np.asarray(_DECOMPOSE[per_face])).ravel()
        draws = [("elements", _GL_TRIANGLES, _ushort(tri))]
    return Geometry(vertices, normals, draws)


def cube_geometry(size, wire=False):
    """freeglut's cube of edge `size`: the unit cube's vertices times float(size)."""
    size = _float(size, "size")
    geom = polyhedron_geometry("cube", wire)
    if size != F32(1):
        geom.vertices = (size * geom.vertices).astype(F32)
    return geom


def sierpinski_sponge_geometry(levels, offset=(0.0, 0.0, 0.0), scale=1.0, wire=False):
    """freeglut's Sierpinski sponge: 4**levels tetrahedra, recursively halved.

    Offsets accumulate in double, the per-level scale is a float halved each level,
    and the final vertices are float(offset) + scale * tetrahedron vertex, as there."""
    levels = _count(levels, "num_levels")
    try:
        offset = np.array([float(v) for v in offset], np.float64)
    except (TypeError, ValueError):
        raise ValueError("offset must be three numbers, not %r" % (offset,)) from None
    if offset.shape != (3,):
        raise ValueError("offset must be three numbers, not %r" % (offset,))
    scale = _float(scale, "scale")
    if levels < 0:
        return _EMPTY
    _check_size(12 * 4 ** min(levels, 20), "glutSierpinskiSponge")
    offsets = offset[None, :]
    for _ in range(levels):
        scale = F32(np.float64(scale) / 2.0)
        steps = (scale * _TETRA_V).astype(F32).astype(np.float64)      # 4 children
        offsets = (offsets[:, None, :] + steps[None, :, :]).reshape(-1, 3)
    corners = _TETRA_V[np.asarray(_TETRA_VI)]                           # (12, 3)
    vertices = (offsets.astype(F32)[:, None, :]
                + (scale * corners).astype(F32)[None, :, :]).astype(F32).reshape(-1, 3)
    normals = np.tile(np.repeat(_TETRA_N, 3, axis=0), (len(offsets), 1))
    n = len(vertices)
    if wire:
        draws = [("arrays", _GL_LINE_LOOP, 3 * i, 3) for i in range(n // 3)]
    else:
        draws = [("arrays", _GL_TRIANGLES, 0, n)]
    return Geometry(vertices, normals, draws)


# --------------------------------------------------------------------------- round shapes
def sphere_geometry(radius, slices, stacks, wire=False):
    """freeglut's sphere: top and bottom poles plus (stacks-1) rings of `slices` vertices."""
    radius = _float(radius, "radius")
    slices, stacks = _count(slices, "slices"), _count(stacks, "stacks")
    if slices < 1 or stacks < 2:
        return _EMPTY
    n_vert = slices * (stacks - 1) + 2
    _check_size(n_vert, "glutSphere")
    sint1, cost1 = circle_table(-slices, False)
    sint2, cost2 = circle_table(stacks, True)
    x = (cost1[None, :slices] * sint2[1:stacks, None]).astype(F32)
    y = (sint1[None, :slices] * sint2[1:stacks, None]).astype(F32)
    z = np.broadcast_to(cost2[1:stacks, None], x.shape).astype(F32)
    ring_n = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = np.concatenate([[[0, 0, 1]], ring_n, [[0, 0, -1]]]).astype(F32)
    vertices = np.concatenate([[[0, 0, radius]], (ring_n * radius).astype(F32),
                               [[0, 0, -radius]]]).astype(F32)
    last = n_vert - 1
    j = np.arange(slices)
    if wire:
        slice_idx = np.empty((slices, stacks + 1), np.int64)
        slice_idx[:, 0] = 0
        slice_idx[:, 1:stacks] = 1 + j[:, None] + np.arange(stacks - 1)[None, :] * slices
        slice_idx[:, stacks] = last
        stack_idx = 1 + np.arange(stacks - 1)[:, None] * slices + j[None, :]
        draws = (_split(slice_idx, slices, stacks + 1, _GL_LINE_STRIP)
                 + _split(stack_idx, stacks - 1, slices, _GL_LINE_LOOP))
        return Geometry(vertices, normals, draws)
    strips = np.empty((stacks, slices + 1, 2), np.int64)
    strips[0, :slices, 0], strips[0, :slices, 1] = j + 1, 0
    strips[0, slices] = (1, 0)
    for i in range(stacks - 2):                    # middle stacks
        off = 1 + i * slices
        strips[i + 1, :slices, 0], strips[i + 1, :slices, 1] = off + j + slices, off + j
        strips[i + 1, slices] = (off + slices, off)
    off = 1 + (stacks - 2) * slices                # bottom stack
    strips[stacks - 1, :slices, 0], strips[stacks - 1, :slices, 1] = last, off + j
    strips[stacks - 1, slices] = (last, off)
    draws = _split(strips, stacks, (slices + 1) * 2, _GL_TRIANGLE_STRIP)
    return Geometry(vertices, normals, draws)


def _accumulate(start, step, n):
    """start, start+step, start+2 step, ... as freeglut's float running sum (n values)."""
    vals = np.full(n, step, F32)
    vals[0] = start
    return np.add.accumulate(vals, dtype=F32)


def _rings(cost, sint, slices, radii, zs):
    """Rings of `slices` vertices: (cos*r, sin*r, z) per ring, float32."""
    x = (cost[None, :slices] * radii[:, None]).astype(F32)
    y = (sint[None, :slices] * radii[:, None]).astype(F32)
    z = np.broadcast_to(zs[:, None], x.shape)
    return np.stack([x, y, z], axis=-1).reshape(-1, 3).astype(F32)


def _side_draws(slices, stacks_drawn, first_offset_ring):
    """Triangle-strip indices between consecutive side rings (cone, cylinder middles)."""
    j = np.arange(slices)
    out = np.empty((stacks_drawn, slices + 1, 2), np.int64)
    for i in range(stacks_drawn):
        off = 1 + (i + first_offset_ring) * slices
        out[i, :slices, 0], out[i, :slices, 1] = off + j, off + j + slices
        out[i, slices] = (off, off + slices)
    return out


def cone_geometry(base, height, slices, stacks, wire=False):
    """freeglut's cone: base disc at z=0 (normals -z), stacks+1 side rings to the tip."""
    base, height = _float(base, "base"), _float(height, "height")
    slices, stacks = _count(slices, "slices"), _count(stacks, "stacks")
    if slices < 1 or stacks < 1:
        return _EMPTY
    n_vert = slices * (stacks + 2) + 1
    _check_size(n_vert, "glutCone")
    z_step = F32(height / F32(stacks))
    r_step = F32(base / F32(stacks))
    hyp = math.sqrt(float(F32(height * height) + F32(base * base)))
    cosn, sinn = F32(float(height) / hyp), F32(float(base) / hyp)
    sint, cost = circle_table(-slices, False)
    zs = _accumulate(F32(0), z_step, stacks + 1)
    rs = _accumulate(base, -r_step, stacks + 1)
    bottom = _rings(cost, sint, slices, np.array([base], F32), np.array([0], F32))
    side = _rings(cost, sint, slices, rs, zs)
    vertices = np.concatenate([[[0, 0, 0]], bottom, side]).astype(F32)
    side_n = np.empty((stacks + 1, slices, 3), F32)
    side_n[..., 0] = (cost[:slices] * cosn).astype(F32)
    side_n[..., 1] = (sint[:slices] * cosn).astype(F32)
    side_n[..., 2] = sinn
    normals = np.concatenate([np.tile([[0, 0, -1]], (slices + 1, 1)),
                              side_n.reshape(-1, 3)]).astype(F32)
    j = np.arange(slices)
    if wire:
        stack_idx = 1 + (np.arange(stacks)[:, None] + 1) * slices + j[None, :]
        slice_idx = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], axis=1)
        draws = (_split(slice_idx, 1, slices * 2, _GL_LINES)
                 + _split(stack_idx, stacks, slices, _GL_LINE_LOOP))
        return Geometry(vertices, normals, draws)
    strips = np.empty((stacks + 1, slices + 1, 2), np.int64)
    strips[0, :slices, 0], strips[0, :slices, 1] = 0, j + 1
    strips[0, slices] = (0, 1)
    strips[1:] = _side_draws(slices, stacks, 1)
    return Geometry(vertices, normals, _split(strips, stacks + 1, (slices + 1) * 2,
                                              _GL_TRIANGLE_STRIP))


def cylinder_geometry(radius, height, slices, stacks, wire=False):
    """freeglut's cylinder: caps at z=0 (normal -z) and z=height (+z), stacks+1 side rings."""
    radius, height = _float(radius, "radius"), _float(height, "height")
    slices, stacks = _count(slices, "slices"), _count(stacks, "stacks")
    if slices < 1 or stacks < 1:
        return _EMPTY
    n_vert = slices * (stacks + 3) + 2
    _check_size(n_vert, "glutCylinder")
    z_step = F32(height / F32(stacks))
    sint, cost = circle_table(-slices, False)
    zs = _accumulate(F32(0), z_step, stacks + 2)       # the loop leaves z one step past
    z_top = F32(zs[stacks + 1] - z_step)
    radii = np.full(1, radius, F32)
    cap0 = _rings(cost, sint, slices, radii, np.zeros(1, F32))
    side = _rings(cost, sint, slices, np.full(stacks + 1, radius, F32), zs[:stacks + 1])
    cap1 = _rings(cost, sint, slices, radii, np.array([z_top], F32))
    vertices = np.concatenate([[[0, 0, 0]], cap0, side, cap1, [[0, 0, height]]]).astype(F32)
    side_n = np.zeros((stacks + 1, slices, 3), F32)
    side_n[..., 0], side_n[..., 1] = cost[:slices], sint[:slices]
    normals = np.concatenate([np.tile([[0, 0, -1]], (slices + 1, 1)), side_n.reshape(-1, 3),
                              np.tile([[0, 0, 1]], (slices + 1, 1))]).astype(F32)
    j = np.arange(slices)
    last = n_vert - 1
    if wire:
        stack_idx = 1 + (np.arange(stacks + 1)[:, None] + 1) * slices + j[None, :]
        slice_idx = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], axis=1)
        draws = (_split(slice_idx, 1, slices * 2, _GL_LINES)
                 + _split(stack_idx, stacks + 1, slices, _GL_LINE_LOOP))
        return Geometry(vertices, normals, draws)
    strips = np.empty((stacks + 2, slices + 1, 2), np.int64)
    strips[0, :slices, 0], strips[0, :slices, 1] = 0, j + 1
    strips[0, slices] = (0, 1)
    strips[1:stacks + 1] = _side_draws(slices, stacks, 1)
    off = 1 + (stacks + 2) * slices
    strips[stacks + 1, :slices, 0], strips[stacks + 1, :slices, 1] = off + j, last
    strips[stacks + 1, slices] = (off, last)
    return Geometry(vertices, normals, _split(strips, stacks + 2, (slices + 1) * 2,
                                              _GL_TRIANGLE_STRIP))


def torus_geometry(inner_radius, outer_radius, sides, rings, wire=False):
    """freeglut's torus: `rings` rings around z of `sides` vertices around the tube."""
    iradius, oradius = _float(inner_radius, "innerRadius"), _float(outer_radius, "outerRadius")
    n_sides, n_rings = _count(sides, "nsides"), _count(rings, "rings")
    if n_sides < 2 or n_rings < 2:
        return _EMPTY
    n_vert = n_sides * n_rings
    _check_size(n_vert, "glutTorus")
    spsi, cpsi = circle_table(n_rings, False)
    sphi, cphi = circle_table(-n_sides, False)
    cpsi, spsi = cpsi[:n_rings, None], spsi[:n_rings, None]
    cphi, sphi = cphi[None, :n_sides], sphi[None, :n_sides]
    tube = (oradius + (cphi * iradius).astype(F32)).astype(F32)
    vx = (cpsi * tube).astype(F32)
    vy = (spsi * tube).astype(F32)
    vz = np.broadcast_to((sphi * iradius).astype(F32), vx.shape)
    vertices = np.stack([vx, vy, vz], axis=-1).reshape(-1, 3)
    nx = (cpsi * cphi).astype(F32)
    ny = (spsi * cphi).astype(F32)
    nz = np.broadcast_to(sphi, nx.shape)
    normals = np.stack([nx, ny, nz], axis=-1).reshape(-1, 3)
    grid = np.arange(n_vert).reshape(n_rings, n_sides)          # [ring j, side i]
    if wire:
        draws = (_split(grid, n_rings, n_sides, _GL_LINE_LOOP)
                 + _split(grid.T, n_sides, n_rings, _GL_LINE_LOOP))
        return Geometry(vertices, normals, draws)
    strips = np.empty((n_sides, n_rings + 1, 2), np.int64)
    i = np.arange(n_sides)
    ioff = np.where(i == n_sides - 1, -i, 1)
    strips[:, :n_rings, 0] = grid.T
    strips[:, :n_rings, 1] = grid.T + ioff[:, None]
    strips[:, n_rings, 0], strips[:, n_rings, 1] = i, i + ioff
    return Geometry(vertices, normals, _split(strips, n_sides, (n_rings + 1) * 2,
                                              _GL_TRIANGLE_STRIP))


# --------------------------------------------------------------------------- teaset
SOLID_SUBDIVISIONS = 8
WIRE_SUBDIVISIONS = 10


def bernstein_tables(n):
    """freeglut's pregenBernstein: the cubic Bernstein basis and its derivative at
    x = s/(n-1), s = 0..n-1, in float32 with freeglut's operation order; shape (n, 4)."""
    x = (np.arange(n, dtype=F32) / F32(n - 1.0)).astype(F32)
    inv = (F32(1) - x).astype(F32)
    b0 = np.empty((n, 4), F32)
    b1 = np.empty((n, 4), F32)
    t = (inv * inv).astype(F32)
    b0[:, 0] = inv * t
    b1[:, 0] = F32(-3) * t
    b0[:, 1] = (F32(3) * x).astype(F32) * t
    b1[:, 1] = (F32(3) * t).astype(F32) - ((F32(6) * x).astype(F32) * inv).astype(F32)
    t = (x * x).astype(F32)
    b0[:, 2] = (F32(3) * t).astype(F32) * inv
    b1[:, 2] = ((F32(6) * x).astype(F32) * inv).astype(F32) - (F32(3) * t).astype(F32)
    b0[:, 3] = x * t
    b1[:, 3] = F32(3) * t
    return b0, b1


def _eval_patches(cp, n, with_normals):
    """Evaluate bicubic patches cp (P, 4, 4, 3) on an n x n grid as evalBezierWithNorm:
    positions (P, n, n, 3) and unit normals, accumulated in float32 in freeglut's order."""
    b0, b1 = bernstein_tables(n)
    p = cp.shape[0]
    verts = np.zeros((p, n, n, 3), F32)
    tan1 = np.zeros((p, n, n, 3), F32)
    tan2 = np.zeros((p, n, n, 3), F32)
    for i in range(4):
        v0 = np.zeros((p, n, 3), F32)          # along v, for every patch: [p, v, xyz]
        v1 = np.zeros((p, n, 3), F32)
        for j in range(4):
            v0 += (b0[None, :, j, None] * cp[:, None, i, j, :]).astype(F32)
            v1 += (b1[None, :, j, None] * cp[:, None, i, j, :]).astype(F32)
        bu0 = b0[None, :, i, None, None]       # [1, u, 1, 1]
        verts += (bu0 * v0[:, None, :, :]).astype(F32)
        if with_normals:
            tan1 += (bu0 * v1[:, None, :, :]).astype(F32)
            tan2 += (b1[None, :, i, None, None] * v0[:, None, :, :]).astype(F32)
    if not with_normals:
        return verts, None
    nx = (tan1[..., 1] * tan2[..., 2]).astype(F32) - (tan1[..., 2] * tan2[..., 1]).astype(F32)
    ny = (tan1[..., 2] * tan2[..., 0]).astype(F32) - (tan1[..., 0] * tan2[..., 2]).astype(F32)
    nz = (tan1[..., 0] * tan2[..., 1]).astype(F32) - (tan1[..., 1] * tan2[..., 0]).astype(F32)
    norms = np.stack([nx, ny, nz], axis=-1).astype(F32)
    sq = ((nx * nx).astype(F32) + (ny * ny).astype(F32)).astype(F32) + (nz * nz).astype(F32)
    length = np.sqrt(sq.astype(np.float64)).astype(F32)
    with np.errstate(invalid="ignore", divide="ignore"):
        norms = (norms / length[..., None]).astype(F32)
    return verts, norms


def _copies(vals, flag):
    """rotOrReflect: the patch itself, then 3 rotations about y (flag 4) or its mirror
    across the x-y plane with the rows reversed (flag 2).  vals: (n, n, 3)."""
    out = [vals]
    x, y, z = vals[..., 0], vals[..., 1], vals[..., 2]
    if flag == 4:
        out.append(np.stack([z, y, -x], axis=-1))
        out.append(np.stack([-x, y, -z], axis=-1))
        out.append(np.stack([-z, y, x], axis=-1))
    elif flag == 2:
        flipped = vals[::-1].copy()
        flipped[..., 2] = -flipped[..., 2]
        out.append(flipped)
    return out


TEASET = {
    # name: (cpdata, patchdata, needs the lid/bottom normal fix, rotate/flip, z offset,
    #        scale divisor)
    "teapot": (_teaset.CPDATA_TEAPOT, _teaset.PATCHDATA_TEAPOT, True, True, "1.575", None),
    "teacup": (_teaset.CPDATA_TEACUP, _teaset.PATCHDATA_TEACUP, False, True, "1.5121", "2.5"),
    "teaspoon": (_teaset.CPDATA_TEASPOON, _teaset.PATCHDATA_TEASPOON, False, False, "-0.0315",
                 "2.5"),
}
_TEASET_CP = {}
# freeglut computes a teaset's normals once, at the first call with the then current
# size, and afterwards only the vertices: the cache reproduces that.
_TEASET_NORMALS = {}


def _teaset_control_points(name):
    if name not in _TEASET_CP:
        cp_text, patch_text, *_ = TEASET[name]
        _TEASET_CP[name] = (_table(cp_text, 3), np.array(patch_text.split(), int).reshape(-1, 16))
    return _TEASET_CP[name]


def teaset_geometry(name, size, wire=False, normal_scale=None):
    """freeglut's teapot, teacup or teaspoon of the given size.

    normal_scale: the size whose normals to use (freeglut reuses the normals computed at
    the first call); None computes them at `size`."""
    cpdata, patchdata = _teaset_control_points(name)
    _, _, normal_fix, rot_flip, z_offset, divisor = TEASET[name]
    def object_scale(value):
        value = _float(value, "size")
        return value if divisor is None else F32(value / f32_literal(divisor))

    scale = object_scale(size)
    n = WIRE_SUBDIVISIONS if wire else SOLID_SUBDIVISIONS
    z_off = f32_literal(z_offset)
    half = F32(2)

    def patches_at(s):
        pts = cpdata[patchdata]                                 # (P, 16, 3)
        cp = np.empty_like(pts)
        cp[..., 0] = ((pts[..., 0] * s).astype(F32) / half).astype(F32)
        cp[..., 1] = (((pts[..., 2] - z_off).astype(F32) * s).astype(F32) / half).astype(F32)
        cp[..., 2] = (((-pts[..., 1]) * s).astype(F32) / half).astype(F32)
        return cp.reshape(-1, 4, 4, 3)

    verts, norms = _eval_patches(patches_at(scale), n, True)
    if normal_scale is not None and object_scale(normal_scale) != scale:
        _, norms = _eval_patches(patches_at(object_scale(normal_scale)), n, True)
    if normal_fix:                      # lid top (patch 3) and bottom centre (patch 5)
        norms[3, 0] = (0, 1, 0)
        norms[5, 0] = (0, -1, 0)
    all_v, all_n = [], []
    for p in range(len(patchdata)):
        flag = (4 if p < 6 else 2) if rot_flip else 1
        all_v += _copies(verts[p], flag)
        all_n += _copies(norms[p], flag)
    n_patches = len(all_v)
    vertices = np.concatenate([v.reshape(-1, 3) for v in all_v]).astype(F32)
    normals = np.concatenate([v.reshape(-1, 3) for v in all_n]).astype(F32)
    grid = np.arange(n * n).reshape(n, n)                       # [r (u), c (v)]
    base = (np.arange(n_patches) * n * n)[:, None, None]
    if wire:
        along_u = (base + grid.T[None]).reshape(-1)             # for c: for r
        along_v = (base + grid[None]).reshape(-1)               # for r: for c
        idx = np.concatenate([along_u, along_v])
        draws = _split(idx, n_patches * n * 2, n, _GL_LINE_STRIP)
        return Geometry(vertices, normals, draws)
    row1 = grid[:-1, :-1]
    row2 = row1 + n
    quad = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=-1).reshape(-1)
    idx = (base.reshape(-1, 1) + quad[None, :]).reshape(-1)
    t = (np.arange(n, dtype=F32) / F32(n - 1.0)).astype(F32)
    tex = np.stack(np.broadcast_arrays(t[:, None], t[None, :]), axis=-1).reshape(-1, 2)
    texcoords = np.tile(tex, (n_patches, 1)).astype(F32)
    return Geometry(vertices, normals, [("elements", _GL_TRIANGLES, _ushort(idx))], texcoords)


def _draw_teaset(name, size, wire):
    key = (name, wire)
    scale = float(_float(size, "size"))
    if key not in _TEASET_NORMALS:
        _TEASET_NORMALS[key] = scale
    draw_geometry(teaset_geometry(name, size, wire, normal_scale=_TEASET_NORMALS[key]))


# --------------------------------------------------------------------------- entry points
def glutSolidCube(size):
    """A solid cube of edge `size` centred at the origin."""
    draw_geometry(cube_geometry(size, False))


def glutWireCube(size):
    """A wireframe cube of edge `size` centred at the origin."""
    draw_geometry(cube_geometry(size, True))


def glutSolidSphere(radius, slices, stacks):
    """A solid sphere around the z axis, `slices` around and `stacks` from pole to pole."""
    draw_geometry(sphere_geometry(radius, slices, stacks, False))


def glutWireSphere(radius, slices, stacks):
    """A wireframe sphere (meridians as line strips, parallels as line loops)."""
    draw_geometry(sphere_geometry(radius, slices, stacks, True))


def glutSolidCone(base, height, slices, stacks):
    """A solid cone on the z=0 plane with its tip at z=height, base disc included."""
    draw_geometry(cone_geometry(base, height, slices, stacks, False))


def glutWireCone(base, height, slices, stacks):
    """A wireframe cone (generators as lines, stacks as loops)."""
    draw_geometry(cone_geometry(base, height, slices, stacks, True))


def glutSolidCylinder(radius, height, slices, stacks):
    """A solid capped cylinder from z=0 to z=height (freeglut)."""
    draw_geometry(cylinder_geometry(radius, height, slices, stacks, False))


def glutWireCylinder(radius, height, slices, stacks):
    """A wireframe cylinder from z=0 to z=height (freeglut)."""
    draw_geometry(cylinder_geometry(radius, height, slices, stacks, True))


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    """A solid torus around z: tube radius innerRadius, centre-line radius outerRadius."""
    draw_geometry(torus_geometry(innerRadius, outerRadius, nsides, rings, False))


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    """A wireframe torus (ring loops, then side loops)."""
    draw_geometry(torus_geometry(innerRadius, outerRadius, nsides, rings, True))


def _polyhedron_pair(name, label):
    def solid():
        draw_geometry(polyhedron_geometry(name, False))

    def wire():
        draw_geometry(polyhedron_geometry(name, True))
    solid.__name__, wire.__name__ = "glutSolid" + label, "glutWire" + label
    solid.__doc__ = "A solid %s centred at the origin (freeglut's vertex tables)." % name
    wire.__doc__ = "A wireframe %s centred at the origin (one line loop per face)." % name
    return solid, wire


glutSolidTetrahedron, glutWireTetrahedron = _polyhedron_pair("tetrahedron", "Tetrahedron")
glutSolidOctahedron, glutWireOctahedron = _polyhedron_pair("octahedron", "Octahedron")
glutSolidDodecahedron, glutWireDodecahedron = _polyhedron_pair("dodecahedron", "Dodecahedron")
glutSolidIcosahedron, glutWireIcosahedron = _polyhedron_pair("icosahedron", "Icosahedron")
glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = _polyhedron_pair(
    "rhombicdodecahedron", "RhombicDodecahedron")


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    """freeglut's solid Sierpinski sponge of 4**num_levels tetrahedra."""
    draw_geometry(sierpinski_sponge_geometry(num_levels, offset, scale, False))


def glutWireSierpinskiSponge(num_levels, offset, scale):
    """freeglut's wireframe Sierpinski sponge."""
    draw_geometry(sierpinski_sponge_geometry(num_levels, offset, scale, True))


def glutSolidTeapot(size):
    """The Utah teapot (Newell's patches), solid, with texture coordinates."""
    _draw_teaset("teapot", size, False)


def glutWireTeapot(size):
    """The Utah teapot as a wireframe of patch iso-lines."""
    _draw_teaset("teapot", size, True)


def glutSolidTeacup(size):
    """Newell's teacup, solid (freeglut extension)."""
    _draw_teaset("teacup", size, False)


def glutWireTeacup(size):
    """Newell's teacup, wireframe (freeglut extension)."""
    _draw_teaset("teacup", size, True)


def glutSolidTeaspoon(size):
    """Newell's teaspoon, solid (freeglut extension)."""
    _draw_teaset("teaspoon", size, False)


def glutWireTeaspoon(size):
    """Newell's teaspoon, wireframe (freeglut extension)."""
    _draw_teaset("teaspoon", size, True)
