"""Occlusion queries (GL 1.5 §4.1.6A): counting the fragments that pass the depth and
stencil tests while a GL_SAMPLES_PASSED query is active.

The count is taken in the fragment stage (fragment.shade_span) after the stencil and depth
tests, where the live-fragment mask holds exactly the samples that passed.  The compiled
kernels keep their argument types: while a query is active, the packed integer state of a
draw (fsi) gets one counter per framebuffer row appended, and fsi[SAMPLE_COUNTER] tells
the kernel where they start (0: no query, nothing counted, nothing paid).  Rows are never
shared between the threads of a draw (the rasterizers split the window into bands of whole
rows), so per-row counters need no atomics and the sum is deterministic.  The counters of
a draw are added to the query when the next draw starts or the query ends (draws are
synchronous).  Results are therefore always available at once.
"""
import numpy as np

from softgl.engine import fragment_state as F
from softgl.engine import inspector
from softgl.GL import constants as C


class QueryObject:
    """A query object: its target, last result, and whether it was ever begun."""

    def __init__(self, name):
        self.name = name
        self.target = 0
        self.result = 0
        self.active = False
        self.ever_bound = False


class QueryState:
    """The query objects of a context, the active query per target, pending counters."""

    def __init__(self):
        self.objects = {}
        self.max_name = 0
        self.active = {}                # target -> QueryObject
        self.pending = None             # (query, fsi, first counter, rows) of the last draw


def of(ctx):
    qs = getattr(ctx, "query_state", None)
    if qs is None:
        qs = ctx.query_state = QueryState()
    return qs


def generate(ctx, n):
    """n unused names (after the largest name ever used, as Mesa hands them out)."""
    qs = of(ctx)
    names = list(range(qs.max_name + 1, qs.max_name + 1 + n))
    for name in names:
        qs.objects[name] = QueryObject(name)
    if names:
        qs.max_name = names[-1]
    return names


def delete(ctx, names):
    qs = of(ctx)
    for name in names:
        q = qs.objects.pop(int(name), None)
        if q is not None and q.active:
            end(ctx, q.target)


def is_query(ctx, name):
    q = of(ctx).objects.get(int(name))
    return q is not None and q.ever_bound


def begin(ctx, target, name):
    qs = of(ctx)
    q = qs.objects.get(name)
    if q is None:
        q = qs.objects[name] = QueryObject(name)       # compatibility profile: any name
        qs.max_name = max(qs.max_name, name)
    q.target = target
    q.result = 0
    q.active = True
    q.ever_bound = True
    qs.active[target] = q


def end(ctx, target):
    qs = of(ctx)
    q = qs.active.pop(target, None)
    if q is None:
        return
    fold(qs)
    q.active = False


def fold(qs):
    """Add the counters of the last draw to its query."""
    if qs.pending is not None:
        q, fsi, first, rows = qs.pending
        q.result += int(fsi[first:first + rows].astype(np.int64).sum())
        qs.pending = None


def extend(ctx, fsi):
    """The packed integer state of a draw, with per-row sample counters while a
    GL_SAMPLES_PASSED query is active (else fsi unchanged)."""
    qs = getattr(ctx, "query_state", None)
    if qs is None or not qs.active:
        return fsi
    q = qs.active.get(C.GL_SAMPLES_PASSED)
    if q is None:
        return fsi
    fold(qs)
    parts = [fsi]
    if fsi.shape[0] == F.FSI_SIZE:
        # the inspector reads an extension of fsi as its header: one that watches pixel
        # (-1, -1), which no fragment has, keeps it idle
        parts.append(np.full(inspector.HEADER, -1, np.int32))
    rows = ctx.framebuffer.height
    first = sum(p.shape[0] for p in parts)
    parts.append(np.zeros(rows, np.int32))
    out = np.concatenate(parts)
    out[F.SAMPLE_COUNTER] = first
    qs.pending = (q, out, first, rows)
    return out
