"""Occlusion queries (GL 1.5 §4.1.6A, ARB_occlusion_query): glGenQueries, glDeleteQueries,
glIsQuery, glBeginQuery, glEndQuery, glGetQueryiv, glGetQueryObjectiv/uiv.

GL_SAMPLES_PASSED counts the fragments that pass the stencil and depth tests (of every
primitive and pixel rectangle drawn meanwhile); softgl renders synchronously, so a result
is available as soon as its query has ended.  Return values are PyOpenGL's: glGenQueries
gives an array of names, the getters a number.  Errors follow Mesa (compatibility profile:
glBeginQuery accepts a name glGenQueries did not return).
"""
import numpy as np

from softgl.engine import context as _cx
from softgl.engine import queries as Q
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                command, fail, values)

__all__ = ["glGenQueries", "glDeleteQueries", "glIsQuery", "glBeginQuery", "glEndQuery",
           "glGetQueryiv", "glGetQueryObjectiv", "glGetQueryObjectuiv"]

TARGETS = (C.GL_SAMPLES_PASSED,)
COUNTER_BITS = 64


@command(compiled=False)
def glGenQueries(n, ids=None):
    """n new query names (a uint32 array; also written to ids when given)."""
    ctx = _cx.get()
    n = int(n)
    if n < 0:
        fail(GL_INVALID_VALUE, glGenQueries, (n,))
        return None
    names = np.array(Q.generate(ctx, n), np.uint32)
    if ids is not None:
        np.asarray(ids).reshape(-1)[:n] = names
    return names


@command(compiled=False)
def glDeleteQueries(n, ids=None):
    """glDeleteQueries(n, ids) or glDeleteQueries(ids); deleting the active query ends it."""
    ctx = _cx.get()
    if ids is None:
        ids, n = n, None
    names = values(ids, dtype=np.int64)
    n = names.size if n is None else int(n)
    if n < 0:
        fail(GL_INVALID_VALUE, glDeleteQueries, (n,))
        return
    Q.delete(ctx, [int(x) for x in names[:n]])


@command(compiled=False)
def glIsQuery(id):
    return int(Q.is_query(_cx.get(), int(id)))


@command()
def glBeginQuery(target, id):
    ctx = _cx.get()
    target, id = int(target), int(id)
    if target not in TARGETS:
        fail(GL_INVALID_ENUM, glBeginQuery, (target, id))
        return
    qs = Q.of(ctx)
    if id == 0 or target in qs.active or any(q.name == id for q in qs.active.values()):
        fail(GL_INVALID_OPERATION, glBeginQuery, (target, id))
        return
    Q.begin(ctx, target, id)


@command()
def glEndQuery(target):
    ctx = _cx.get()
    target = int(target)
    if target not in TARGETS:
        fail(GL_INVALID_ENUM, glEndQuery, (target,))
        return
    if target not in Q.of(ctx).active:
        fail(GL_INVALID_OPERATION, glEndQuery, (target,))
        return
    Q.end(ctx, target)


@command(compiled=False)
def glGetQueryiv(target, pname):
    ctx = _cx.get()
    target, pname = int(target), int(pname)
    if target not in TARGETS:
        fail(GL_INVALID_ENUM, glGetQueryiv, (target, pname))
        return 0
    if pname == C.GL_CURRENT_QUERY:
        q = Q.of(ctx).active.get(target)
        return np.int32(0 if q is None else q.name)
    if pname == C.GL_QUERY_COUNTER_BITS:
        return np.int32(COUNTER_BITS)
    fail(GL_INVALID_ENUM, glGetQueryiv, (target, pname))
    return 0


def _query_object(op, id, pname, limit, dtype):
    ctx = _cx.get()
    id, pname = int(id), int(pname)
    q = Q.of(ctx).objects.get(id)
    if q is None or q.active or not q.ever_bound:
        fail(GL_INVALID_OPERATION, op, (id, pname))
        return dtype(0)
    if pname == C.GL_QUERY_RESULT:
        return dtype(min(q.result, limit))
    if pname == C.GL_QUERY_RESULT_AVAILABLE:
        return dtype(1)
    fail(GL_INVALID_ENUM, op, (id, pname))
    return dtype(0)


@command(compiled=False)
def glGetQueryObjectiv(id, pname):
    return _query_object(glGetQueryObjectiv, id, pname, 2 ** 31 - 1, np.int32)


@command(compiled=False)
def glGetQueryObjectuiv(id, pname):
    return _query_object(glGetQueryObjectuiv, id, pname, 2 ** 32 - 1, np.uint32)
