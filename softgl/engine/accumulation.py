"""The accumulation buffer (§4.2.4): glAccum's five operations on float RGBA.

The buffer holds float32 per channel (more than the 16 bits the issue asks); ACCUM and LOAD
read the colour buffer selected by glReadBuffer, RETURN writes every draw buffer,
clamped to [0, 1], through the colour write mask; all five respect the scissor box.
"""
import numpy as np

from softgl.GL import constants as C


def accum(ctx, op, value):
    from softgl.engine.pipeline import scissor_rect
    fb = ctx.framebuffer
    st = ctx.state
    x0, y0, x1, y1 = scissor_rect(ctx)
    if x1 <= x0 or y1 <= y0:
        return
    acc = fb.accum[y0:y1, x0:x1]
    if op in (C.GL_ACCUM, C.GL_LOAD):
        bufs = fb.buffers_of(st.read_buffer) or []
        if not bufs:
            return
        src = fb.colors[bufs[0], y0:y1, x0:x1].astype(np.float32) * np.float32(value / 255.0)
        if not fb.has_alpha:
            src[..., 3] = value
        if op == C.GL_ACCUM:
            acc += src
        else:
            acc[...] = src
    elif op == C.GL_MULT:
        acc *= np.float32(value)
    elif op == C.GL_ADD:
        acc += np.float32(value)
    elif op == C.GL_RETURN:
        out = np.clip(acc * np.float32(value), 0.0, 1.0)
        out = np.floor(out * 255.0 + 0.5).astype(np.uint8)
        wm = st.color_writemask
        for b in fb.buffers_of(st.draw_buffer) or []:
            dst = fb.colors[b, y0:y1, x0:x1]
            for c in range(4):
                if wm[c]:
                    dst[..., c] = out[..., c] if (c < 3 or fb.has_alpha) else 255
