"""Display lists (§5.4) and selection/feedback (§5.2-§5.3) entry points."""
import builtins

import numpy as np

from softgl.engine import context as _cx
from softgl.engine import display_list as _dl
from softgl.engine import immediate as _im
from softgl.engine import selection as _sel
from softgl.engine import state as S
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, command, fail, values)

__all__ = ["glNewList", "glEndList", "glCallList", "glCallLists", "glListBase", "glGenLists",
           "glDeleteLists", "glIsList", "glRenderMode", "glSelectBuffer", "glFeedbackBuffer",
           "glInitNames", "glLoadName", "glPushName", "glPopName", "glPassThrough"]


@command(compiled=False)
def glNewList(list, mode):
    ctx = _cx.get()
    name, mode = int(list), int(mode)
    if name == 0:
        fail(GL_INVALID_VALUE, glNewList, (list, mode))
        return
    if mode not in (C.GL_COMPILE, C.GL_COMPILE_AND_EXECUTE):
        fail(GL_INVALID_ENUM, glNewList, (list, mode))
        return
    if ctx.list_compiling is not None:
        fail(GL_INVALID_OPERATION, glNewList, (list, mode))
        return
    rec = _dl.DisplayListRecorder(name, mode == C.GL_COMPILE_AND_EXECUTE)
    ctx.list_compiling = rec
    _im.compiling = rec


@command(compiled=False)
def glEndList():
    ctx = _cx.get()
    rec = ctx.list_compiling
    if rec is None:
        fail(GL_INVALID_OPERATION, glEndList, ())
        return
    ctx.lists[rec.name] = rec.ops
    ctx.list_compiling = None
    _im.compiling = None


def _call_list(name, _depth=0):
    _dl.execute(_cx.get(), int(name), _depth)


@command(in_begin=True)
def glCallList(list, _depth=0):
    _call_list(list, _depth)


glCallList.__wrapped__._calls_list = True     # executed from a list: pass the nesting depth


_LIST_TYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
               C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
               C.GL_FLOAT: np.float32}


def _names_of(n, type_, lists):
    if isinstance(lists, str):
        lists = lists.encode("latin-1")
    if type_ in (C.GL_2_BYTES, C.GL_3_BYTES, C.GL_4_BYTES):
        k = type_ - C.GL_2_BYTES + 2
        b = np.frombuffer(bytes(lists), np.uint8)[:n * k].reshape(-1, k).astype(np.int64)
        return (b * (256 ** np.arange(k - 1, -1, -1))).sum(axis=1)
    if isinstance(lists, (bytes, bytearray)):
        return np.frombuffer(bytes(lists), _LIST_TYPES[type_])[:n].astype(np.int64)
    return np.asarray(values(lists, dtype=None)).astype(_LIST_TYPES[type_])[:n].astype(np.int64)


@command(in_begin=True)
def glCallLists(n, type=None, lists=None, _depth=0):
    """glCallLists(n, type, lists), or PyOpenGL's glCallLists(lists) with the count and
    type taken from the sequence or byte string."""
    ctx = _cx.get()
    if type is None and lists is None:
        lists = n
        if isinstance(lists, str):
            lists = lists.encode("latin-1")
        if isinstance(lists, (bytes, bytearray)):
            n, type = len(lists), C.GL_UNSIGNED_BYTE
        else:
            lists = np.asarray(lists)
            n, type = lists.size, C.GL_UNSIGNED_INT
    n, type = int(n), int(type)
    if n < 0:
        fail(GL_INVALID_VALUE, glCallLists, (n, type))
        return
    if type not in _LIST_TYPES and type not in (C.GL_2_BYTES, C.GL_3_BYTES, C.GL_4_BYTES):
        fail(GL_INVALID_ENUM, glCallLists, (n, type))
        return
    base = ctx.state.list_base
    for name in _names_of(n, type, lists):
        _call_list(base + int(name), _depth)


glCallLists.__wrapped__._calls_list = True


@command()
def glListBase(base):
    _cx.get().state.list_base = int(base)


@command(compiled=False)
def glGenLists(range):
    """The first of `range` consecutive unused list names (0 if there are none)."""
    ctx = _cx.get()
    r = int(range)
    if r < 0:
        fail(GL_INVALID_VALUE, glGenLists, (range,))
        return 0
    if r == 0:
        return 0
    used = sorted(ctx.lists)
    start = 1
    for u in used:
        if u >= start + r:
            break
        if u >= start:
            start = u + 1
    for i in builtins.range(start, start + r):
        ctx.lists[i] = []          # reserved: an empty list until compiled
    return start


@command(compiled=False)
def glDeleteLists(list, range):
    ctx = _cx.get()
    if int(range) < 0:
        fail(GL_INVALID_VALUE, glDeleteLists, (list, range))
        return
    for i in builtins.range(int(list), int(list) + int(range)):
        ctx.lists.pop(i, None)


@command(compiled=False)
def glIsList(list):
    return int(int(list) in _cx.get().lists)


# ------------------------------------------------------------------ selection
@command(compiled=False)
def glSelectBuffer(size, buffer=None):
    ctx = _cx.get()
    if int(size) < 0:
        fail(GL_INVALID_VALUE, glSelectBuffer, (size,))
        return None
    if ctx.state.render_mode == C.GL_SELECT:
        fail(GL_INVALID_OPERATION, glSelectBuffer, (size,))
        return None
    ctx.select_size = int(size)
    ctx.select_buffer = np.zeros(int(size), np.uint32) if buffer is None else buffer
    return ctx.select_buffer


@command(compiled=False)
def glFeedbackBuffer(size, type, buffer=None):
    ctx = _cx.get()
    if int(size) < 0:
        fail(GL_INVALID_VALUE, glFeedbackBuffer, (size, type))
        return None
    if int(type) not in (C.GL_2D, C.GL_3D, C.GL_3D_COLOR, C.GL_3D_COLOR_TEXTURE,
                         C.GL_4D_COLOR_TEXTURE):
        fail(GL_INVALID_ENUM, glFeedbackBuffer, (size, type))
        return None
    ctx.feedback_type = int(type)
    ctx.feedback_buffer = np.zeros(int(size), np.float32) if buffer is None else buffer
    return ctx.feedback_buffer


@command(compiled=False)
def glRenderMode(mode):
    """Switch render mode; returns the hit count (selection) when leaving GL_SELECT, as
    PyOpenGL does: the list of hit records (names, min z, max z) when it is a selection."""
    ctx = _cx.get()
    mode = int(mode)
    if mode not in (C.GL_RENDER, C.GL_SELECT, C.GL_FEEDBACK):
        fail(GL_INVALID_ENUM, glRenderMode, (mode,))
        return 0
    old = ctx.state.render_mode
    result = 0
    if old == C.GL_SELECT:
        _sel.flush_hit(ctx)
        hits = ctx.select_hits
        result = _write_hits(ctx, hits)
        ctx.select_hits = []
    elif old == C.GL_FEEDBACK:
        result = _write_feedback(ctx)
    if mode == C.GL_FEEDBACK:
        if ctx.feedback_buffer is None:
            fail(GL_INVALID_OPERATION, glRenderMode, (mode,))
            return 0
        ctx.feedback_records = []
        ctx.feedback_values = []
    if mode == C.GL_SELECT:
        if ctx.select_buffer is None:
            fail(GL_INVALID_OPERATION, glRenderMode, (mode,))
            return 0
        ctx.select_hits = []
        ctx.name_stack = []
        ctx.select_hit_pending = False
    ctx.state.render_mode = mode
    return result


def _write_hits(ctx, hits):
    from softgl.GL.selection_records import SelectionRecords
    flat = [v for rec in hits for v in rec]
    buf = ctx.select_buffer
    n = min(len(flat), ctx.select_size)
    overflow = len(flat) > ctx.select_size
    try:
        np.asarray(buf).reshape(-1)[:n] = flat[:n]
    except (TypeError, ValueError):
        pass
    if overflow:
        return -1
    return SelectionRecords(hits)


def _write_feedback(ctx):
    """Copy the feedback stream into the buffer; the parsed records (or -1 on overflow)."""
    vals = ctx.feedback_values
    buf = ctx.feedback_buffer
    size = np.asarray(buf).size
    try:
        np.asarray(buf).reshape(-1)[:min(len(vals), size)] = vals[:size]
    except (TypeError, ValueError):
        pass
    records = list(ctx.feedback_records)
    ctx.feedback_records, ctx.feedback_values = [], []
    if len(vals) > size:
        return -1
    return records


@command()
def glInitNames():
    ctx = _cx.get()
    if ctx.state.render_mode == C.GL_SELECT:
        _sel.flush_hit(ctx)
    ctx.name_stack = []


@command()
def glLoadName(name):
    ctx = _cx.get()
    if ctx.state.render_mode != C.GL_SELECT:
        return
    if not ctx.name_stack:
        fail(GL_INVALID_OPERATION, glLoadName, (name,))
        return
    _sel.flush_hit(ctx)
    ctx.name_stack[-1] = int(name)


@command()
def glPushName(name):
    ctx = _cx.get()
    if ctx.state.render_mode != C.GL_SELECT:
        return
    if len(ctx.name_stack) >= S.MAX_NAME_STACK_DEPTH:
        fail(GL_STACK_OVERFLOW, glPushName, (name,))
        return
    _sel.flush_hit(ctx)
    ctx.name_stack.append(int(name))


@command()
def glPopName():
    ctx = _cx.get()
    if ctx.state.render_mode != C.GL_SELECT:
        return
    if not ctx.name_stack:
        fail(GL_STACK_UNDERFLOW, glPopName, ())
        return
    _sel.flush_hit(ctx)
    ctx.name_stack.pop()


@command()
def glPassThrough(token):
    ctx = _cx.get()
    if ctx.state.render_mode == C.GL_FEEDBACK:
        _sel.emit_pass_through(ctx, token)
