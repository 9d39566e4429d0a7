"""Whole-framebuffer operations (§4.2-§4.2.4): buffer selection, clearing, the
accumulation buffer, flush/finish."""
import numpy as np

from softgl.engine import accumulation
from softgl.engine import context as _cx
from softgl.engine import framebuffer as FB
from softgl.engine import pipeline
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                command, fail, touch)

__all__ = ["glClear", "glClearColor", "glClearDepth", "glClearDepthf", "glClearStencil",
           "glClearAccum", "glClearIndex", "glDrawBuffer", "glReadBuffer", "glAccum",
           "glFlush", "glFinish"]

_CLEAR_BITS = (C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT | C.GL_STENCIL_BUFFER_BIT
               | C.GL_ACCUM_BUFFER_BIT)


@command()
def glClearColor(red, green, blue, alpha):
    ctx = _cx.get()
    ctx.state.color_clear_value = [min(1.0, max(0.0, float(c))) for c in (red, green, blue, alpha)]


@command()
def glClearDepth(depth):
    _cx.get().state.depth_clear_value = min(1.0, max(0.0, float(depth)))


glClearDepthf = glClearDepth


@command()
def glClearStencil(s):
    _cx.get().state.stencil_clear_value = int(s)


@command()
def glClearAccum(red, green, blue, alpha):
    _cx.get().state.accum_clear_value = [min(1.0, max(-1.0, float(c)))
                                         for c in (red, green, blue, alpha)]


@command()
def glClearIndex(c):
    _cx.get().state.index_clear_value = float(c)


@command()
def glClear(mask):
    ctx = _cx.get()
    mask = int(mask)
    if mask & ~_CLEAR_BITS:
        fail(GL_INVALID_VALUE, glClear, (mask,))
        return
    st = ctx.state
    fb = ctx.framebuffer
    x0, y0, x1, y1 = pipeline.scissor_rect(ctx)
    if x1 <= x0 or y1 <= y0:
        return
    if mask & C.GL_COLOR_BUFFER_BIT:
        bufs = fb.buffers_of(st.draw_buffer) or []
        rgba = [int(np.rint(np.float32(c) * np.float32(255.0))) for c in st.color_clear_value]
        if not fb.has_alpha:
            rgba[3] = 255
        wm = st.color_writemask
        for b in bufs:
            if all(wm):
                packed = rgba[0] | (rgba[1] << 8) | (rgba[2] << 16) | (rgba[3] << 24)
                fb.colors32[b, y0:y1, x0:x1] = packed
            else:
                for c in range(4):
                    if wm[c]:
                        fb.colors[b, y0:y1, x0:x1, c] = rgba[c]
    if mask & C.GL_DEPTH_BUFFER_BIT and fb.has_depth and st.depth_writemask:
        fb.depth[y0:y1, x0:x1] = int(np.floor(st.depth_clear_value * FB.DEPTH_MAX + 0.5))
    if mask & C.GL_STENCIL_BUFFER_BIT and fb.has_stencil:
        wm = st.stencil_writemask & 0xFF
        value = st.stencil_clear_value & 0xFF
        if wm == 0xFF:
            fb.stencil[y0:y1, x0:x1] = value
        elif wm:
            region = fb.stencil[y0:y1, x0:x1]
            region[...] = (region & (~wm & 0xFF)) | (value & wm)
    if mask & C.GL_ACCUM_BUFFER_BIT and fb.has_accum:
        accumulation.clear(fb, (x0, y0, x1, y1), st.accum_clear_value)


def _buffer_name_ok(ctx, name, op, args):
    bufs = ctx.framebuffer.buffers_of(name)
    if bufs is None:
        fail(GL_INVALID_ENUM, op, args)
        return False
    if not bufs:
        fail(GL_INVALID_OPERATION, op, args)
        return False
    return True


@command()
def glDrawBuffer(mode):
    ctx = _cx.get()
    mode = int(mode)
    if mode == C.GL_NONE:
        ctx.state.draw_buffer = mode
        touch(ctx)
        return
    if not _buffer_name_ok(ctx, mode, glDrawBuffer, (mode,)):
        return
    ctx.state.draw_buffer = mode
    touch(ctx)


@command()
def glReadBuffer(mode):
    ctx = _cx.get()
    mode = int(mode)
    if mode == C.GL_NONE:
        ctx.state.read_buffer = mode        # then glReadPixels of colour is INVALID_OPERATION
        return
    if mode == C.GL_FRONT_AND_BACK:
        fail(GL_INVALID_ENUM, glReadBuffer, (mode,))
        return
    if not _buffer_name_ok(ctx, mode, glReadBuffer, (mode,)):
        return
    ctx.state.read_buffer = mode


_ACCUM_OPS = (C.GL_ACCUM, C.GL_LOAD, C.GL_RETURN, C.GL_MULT, C.GL_ADD)


@command()
def glAccum(op, value):
    ctx = _cx.get()
    op = int(op)
    if op not in _ACCUM_OPS:
        fail(GL_INVALID_ENUM, glAccum, (op, value))
        return
    if not ctx.framebuffer.has_accum:
        fail(GL_INVALID_OPERATION, glAccum, (op, value))
        return
    accumulation.accum(ctx, op, float(value))


@command(compiled=False)
def glFlush():
    ctx = _cx.get()
    if ctx.on_flush is not None:
        ctx.on_flush(ctx)


@command(compiled=False)
def glFinish():
    glFlush()
