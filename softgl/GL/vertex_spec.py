"""Vertex specification (§2.6-§2.8): glBegin/glEnd, glVertex, glColor, glNormal, glTexCoord,
glMultiTexCoord, glSecondaryColor, glFogCoord, glEdgeFlag, glIndex, glRect.

Every type-suffix variant exists (2/3/4 x b/s/i/f/d/ub/us/ui, and the v forms); integer
colours are normalised by Table 2.9.  The float variants are the immediate-mode recorder's
functions themselves (softgl.engine.immediate), because they run once per vertex.
"""
import softgl
from softgl.engine import context as _cx
from softgl.engine import display_list as _dl
from softgl.engine import immediate as _im
from softgl.engine import pipeline as _pipeline
from softgl.engine.assembly import ALL_MODES
from softgl.error import GLError
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, command, norm_byte,
                                norm_int, norm_short, norm_ubyte, norm_uint, norm_ushort)

__all__ = []


def _export(name, func):
    if func.__module__ == __name__:        # a variant made here: give it its GL name
        func.__name__ = name
        func.__qualname__ = name
    globals()[name] = func
    __all__.append(name)


# ------------------------------------------------------------------ glBegin / glEnd
def glBegin(mode):
    """Start a primitive.  Like PyOpenGL, errors of glBegin are reported at glEnd."""
    ctx = _cx.get()
    if _im.in_begin:
        ctx.record_error(GL_INVALID_OPERATION)
        return
    if int(mode) not in ALL_MODES:
        ctx.record_error(GL_INVALID_ENUM)
        return
    ctx.begin_mode = int(mode)
    _im.begin()


def glEnd():
    ctx = _cx.get()
    if not _im.in_begin:
        ctx.record_error(GL_INVALID_OPERATION)
    else:
        mode = ctx.begin_mode
        prim = _im.end()
        ctx.begin_mode = None
        rec = _dl.recording()
        if rec is not None:
            rec.record_primitive(mode, prim)
        if rec is None or rec.execute:
            _pipeline.draw(ctx, mode, prim.batch(ctx.state))
            prim.update_current(ctx.state)
    if softgl.ERROR_CHECKING and ctx.error_flag:
        raise GLError(err=ctx.take_error(), baseOperation=glEnd, cArguments=())


__all__ += ["glBegin", "glEnd"]


# ------------------------------------------------------------------ glVertex
_vertex_fast = {2: _im.vertex2, 3: _im.vertex3, 4: _im.vertex4}
_vertex_fast_v = {2: _im.vertex2v, 3: _im.vertex3v, 4: _im.vertex4v}
for _n in (2, 3, 4):
    for _t in ("s", "i", "f", "d"):
        _export("glVertex%d%s" % (_n, _t), _vertex_fast[_n])
        _export("glVertex%d%sv" % (_n, _t), _vertex_fast_v[_n])
# PyOpenGL also offers the untyped names
glVertex2 = _im.vertex2
glVertex3 = _im.vertex3
glVertex4 = _im.vertex4

# ------------------------------------------------------------------ glColor
_NORM = {"b": norm_byte, "s": norm_short, "i": norm_int, "ub": norm_ubyte,
         "us": norm_ushort, "ui": norm_uint}


def _color_variants():
    color3, color4 = _im.color3, _im.color4
    for t in ("f", "d"):
        _export("glColor3%s" % t, color3)
        _export("glColor4%s" % t, color4)
        _export("glColor3%sv" % t, lambda v: color3(v[0], v[1], v[2]))
        _export("glColor4%sv" % t, lambda v: color4(v[0], v[1], v[2], v[3]))
    for t, nf in _NORM.items():
        def c3(r, g, b, nf=nf):
            color3(nf(r), nf(g), nf(b))

        def c4(r, g, b, a, nf=nf):
            color4(nf(r), nf(g), nf(b), nf(a))

        def c3v(v, nf=nf):
            color3(nf(v[0]), nf(v[1]), nf(v[2]))

        def c4v(v, nf=nf):
            color4(nf(v[0]), nf(v[1]), nf(v[2]), nf(v[3]))
        _export("glColor3%s" % t, c3)
        _export("glColor4%s" % t, c4)
        _export("glColor3%sv" % t, c3v)
        _export("glColor4%sv" % t, c4v)


_color_variants()


def glColor(*args):
    """PyOpenGL's untyped glColor: 3 or 4 floats, or one sequence of them."""
    if len(args) == 1:
        args = tuple(args[0])
    if len(args) == 3:
        _im.color3(*args)
    else:
        _im.color4(*args)


glColor3 = _im.color3
glColor4 = _im.color4


# ------------------------------------------------------------------ glSecondaryColor
def _secondary_variants():
    sec = _im.secondary_color
    for t in ("f", "d"):
        _export("glSecondaryColor3%s" % t, sec)
        _export("glSecondaryColor3%sv" % t, lambda v: sec(v[0], v[1], v[2]))
    for t, nf in _NORM.items():
        def s3(r, g, b, nf=nf):
            sec(nf(r), nf(g), nf(b))

        def s3v(v, nf=nf):
            sec(nf(v[0]), nf(v[1]), nf(v[2]))
        _export("glSecondaryColor3%s" % t, s3)
        _export("glSecondaryColor3%sv" % t, s3v)


_secondary_variants()

# ------------------------------------------------------------------ glNormal
def _normal_variants():
    normal3 = _im.normal3
    for t in ("f", "d"):
        _export("glNormal3%s" % t, normal3)
        _export("glNormal3%sv" % t, lambda v: normal3(v[0], v[1], v[2]))
    for t in ("b", "s", "i"):
        nf = _NORM[t]

        def n3(x, y, z, nf=nf):
            normal3(nf(x), nf(y), nf(z))

        def n3v(v, nf=nf):
            normal3(nf(v[0]), nf(v[1]), nf(v[2]))
        _export("glNormal3%s" % t, n3)
        _export("glNormal3%sv" % t, n3v)


_normal_variants()
glNormal3 = _im.normal3


def glNormal(*args):
    if len(args) == 1:
        args = tuple(args[0])
    _im.normal3(*args)


# ------------------------------------------------------------------ glTexCoord / glMultiTexCoord
def _texcoord_variants():
    tc = _im.texcoord

    def make(n, unit_arg, vector):
        if vector:
            if unit_arg:
                def f(target, v):
                    w = list(v[:n]) + [0.0, 0.0, 1.0][n - 1:]
                    tc(int(target) - C.GL_TEXTURE0, w[0], w[1] if n > 1 else 0.0,
                       w[2] if n > 2 else 0.0, w[3] if n > 3 else 1.0)
            else:
                def f(v):
                    tc(0, v[0], v[1] if n > 1 else 0.0, v[2] if n > 2 else 0.0,
                       v[3] if n > 3 else 1.0)
        else:
            if unit_arg:
                def f(target, *c):
                    tc(int(target) - C.GL_TEXTURE0, c[0], c[1] if n > 1 else 0.0,
                       c[2] if n > 2 else 0.0, c[3] if n > 3 else 1.0)
            else:
                def f(*c):
                    tc(0, c[0], c[1] if n > 1 else 0.0, c[2] if n > 2 else 0.0,
                       c[3] if n > 3 else 1.0)
        return f
    for n in (1, 2, 3, 4):
        for t in ("s", "i", "f", "d"):
            _export("glTexCoord%d%s" % (n, t), _im.texcoord2 if n == 2 else make(n, False, False))
            _export("glTexCoord%d%sv" % (n, t), make(n, False, True))
            _export("glMultiTexCoord%d%s" % (n, t), make(n, True, False))
            _export("glMultiTexCoord%d%sv" % (n, t), make(n, True, True))
            _export("glMultiTexCoord%d%sARB" % (n, t), make(n, True, False))
            _export("glMultiTexCoord%d%svARB" % (n, t), make(n, True, True))


_texcoord_variants()
glTexCoord2 = _im.texcoord2


# ------------------------------------------------------------------ glFogCoord, glEdgeFlag, glIndex
def glFogCoordf(coord):
    _im.fog_coord(coord)


def glFogCoordfv(v):
    _im.fog_coord(v[0])


glFogCoordd = glFogCoordf
glFogCoorddv = glFogCoordfv


def glEdgeFlag(flag):
    _im.edge_flag(flag)


def glEdgeFlagv(flag):
    _im.edge_flag(flag[0])


def _index(c):
    ctx = _cx.get()
    ctx.state.current_index = float(c)


for _t in ("s", "i", "f", "d", "ub"):
    _export("glIndex%s" % _t, _index)
    _export("glIndex%sv" % _t, lambda v: _index(v[0]))

__all__ += ["glVertex2", "glVertex3", "glVertex4", "glColor", "glColor3", "glColor4",
            "glNormal", "glNormal3", "glTexCoord2", "glFogCoordf", "glFogCoordfv",
            "glFogCoordd", "glFogCoorddv", "glEdgeFlag", "glEdgeFlagv"]


# ------------------------------------------------------------------ glRect
@command(compiled=False)
def _rect(x1, y1, x2, y2):
    glBegin(C.GL_POLYGON)
    _im.vertex2(x1, y1)
    _im.vertex2(x2, y1)
    _im.vertex2(x2, y2)
    _im.vertex2(x1, y2)
    glEnd()


for _t in ("s", "i", "f", "d"):
    _export("glRect%s" % _t, lambda x1, y1, x2, y2: _rect(x1, y1, x2, y2))
    _export("glRect%sv" % _t, lambda v1, v2: _rect(v1[0], v1[1], v2[0], v2[1]))
