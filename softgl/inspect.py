"""The pipeline inspector (beyond any GL): see the buffers, and why a pixel has its colour.

Buffers as pictures::

    import softgl.inspect as inspect
    inspect.buffer_image("depth")          # (H, W, 3) uint8, top row first: near is bright
    inspect.buffer_image("stencil")        # each stencil value its own colour, 0 black
    inspect.buffer_image("accum")          # the accumulation buffer as glAccum(GL_RETURN, 1)
    inspect.save_buffers("out/")           # color.png, depth.png, stencil.png, accum.png

The history of one pixel::

    inspect.watch_pixel(120, 80)           # window coordinates, (0, 0) bottom left
    ... draw a frame ...
    for f in inspect.fragments():          # every fragment that reached the pixel
        print(f)                           # draw call, primitive, outcome, colours, depth
    print(inspect.report())                # the same as a table

Watching costs nothing while no pixel is watched (see softgl.engine.inspector).  GLUT
programs start a new history at every frame; `inspect.fragments()` then gives the last
complete frame's, `inspect.fragments(current=True)` the frame being drawn.  From the
command line: ``softgl run prog.py --dump-buffers DIR --watch-pixel X,Y``.
"""
from dataclasses import dataclass

import numpy as np

from softgl.engine import accumulation
from softgl.engine import context as _cx
from softgl.engine import framebuffer as FB
from softgl.engine import inspector as _ins
from softgl.GL import constants as C

__all__ = ["buffer_values", "buffer_image", "save_buffers", "watch_pixel", "unwatch",
           "fragments", "report", "new_frame", "Fragment", "BUFFER_KINDS"]

BUFFER_KINDS = ("color", "front", "back", "front_left", "front_right", "back_left",
                "back_right", "left", "right", "depth", "stencil", "accum")
_COLOR_SLOTS = {"front": FB.FRONT_LEFT, "front_left": FB.FRONT_LEFT, "left": FB.FRONT_LEFT,
                "back": FB.BACK_LEFT, "back_left": FB.BACK_LEFT,
                "front_right": FB.FRONT_RIGHT, "right": FB.FRONT_RIGHT,
                "back_right": FB.BACK_RIGHT}


def _context(ctx):
    return _cx.get() if ctx is None else ctx


def _color_index(fb, kind, ctx):
    if kind == "color":
        bufs = fb.buffers_of(ctx.state.read_buffer) or []
        if not bufs:
            raise ValueError("the read buffer (glReadBuffer) names no colour buffer")
        return bufs[0]
    slot = _COLOR_SLOTS[kind]
    if slot not in fb.slot_index:
        raise ValueError("this framebuffer has no %s colour buffer" % kind.replace("_", " "))
    return fb.slot_index[slot]


def buffer_values(kind, ctx=None):
    """A buffer's raw contents, row 0 at the bottom (GL order): colour buffers (H, W, 4)
    uint8, "depth" (H, W) float64 in [0, 1], "stencil" (H, W) uint8, "accum" (H, W, 4)
    float32 in [-1, 1].  kind: one of BUFFER_KINDS ("color": the glReadBuffer buffer;
    "front", "left", "right": the front buffers, what a window shows)."""
    ctx = _context(ctx)
    fb = ctx.framebuffer
    if kind not in BUFFER_KINDS:
        raise ValueError("kind must be one of %s, not %r" % (", ".join(BUFFER_KINDS), kind))
    h, w = fb.height, fb.width
    if kind == "depth":
        if not fb.has_depth:
            raise ValueError("this framebuffer has no depth buffer")
        return fb.depth[:h, :w] / float(FB.DEPTH_MAX)
    if kind == "stencil":
        if not fb.has_stencil:
            raise ValueError("this framebuffer has no stencil buffer")
        return fb.stencil[:h, :w].copy()
    if kind == "accum":
        if not fb.has_accum:
            raise ValueError("this framebuffer has no accumulation buffer (GLUT_ACCUM)")
        return accumulation.values(fb)
    return fb.image(_color_index(fb, kind, ctx)).copy()


def _stencil_palette():
    """0 black, then well-separated hues (golden-angle steps), brighter for larger values."""
    import colorsys
    pal = np.zeros((256, 3), np.uint8)
    for v in range(1, 256):
        r, g, b = colorsys.hsv_to_rgb((v * 0.381966) % 1.0, 0.75, 0.55 + 0.45 * (v / 255.0))
        pal[v] = (round(255 * r), round(255 * g), round(255 * b))
    return pal


_PALETTE = None


def buffer_image(kind="depth", ctx=None, contrast=False):
    """A buffer as an (H, W, 3) uint8 picture, top row first (ready for PIL / imshow).

    depth: grey = 255 (1 - depth), so near is bright and the cleared far plane black; with
    contrast=True the depths in use (those < 1) are stretched over the whole grey range
    (perspective crowds them near 1).  stencil: a colour per value, 0 black.  accum: as
    glAccum(GL_RETURN, 1.0) would show it.  Colour buffers: their RGB."""
    global _PALETTE
    ctx = _context(ctx)
    v = buffer_values(kind, ctx)
    if kind == "depth":
        d = v
        if contrast:
            used = d[d < 1.0]
            if used.size:
                lo, hi = float(used.min()), float(used.max())
                span = max(hi - lo, 1e-12)
                d = np.where(d < 1.0, (d - lo) / span * 0.95, 1.0)
        grey = np.floor((1.0 - np.clip(d, 0.0, 1.0)) * 255.0 + 0.5).astype(np.uint8)
        img = np.repeat(grey[:, :, None], 3, axis=2)
    elif kind == "stencil":
        if _PALETTE is None:
            _PALETTE = _stencil_palette()
        img = _PALETTE[v]
    elif kind == "accum":
        a = np.clip(v[..., :3], 0.0, 1.0)
        units = np.floor(a * accumulation.SNORM_MAX + 0.5).astype(np.int64)
        if accumulation.LINEAR_LIGHT:
            img = accumulation.ENCODE[units]
        else:
            img = np.floor(a * 255.0 + 0.5).astype(np.uint8)
    else:
        img = v[..., :3]
    return np.ascontiguousarray(img[::-1])


def save_buffers(directory, ctx=None, prefix="", contrast=True, color="color"):
    """Write the colour buffer `color` (default the read buffer; stereo: "left" and
    "right"), and the depth, stencil and accumulation buffers the framebuffer has, as PNG
    files <prefix><kind>.png in directory; returns the paths."""
    from pathlib import Path
    from PIL import Image
    ctx = _context(ctx)
    fb = ctx.framebuffer
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    kinds = ["left", "right"] if fb.stereo else [color]
    kinds += [k for k, has in (("depth", fb.has_depth), ("stencil", fb.has_stencil),
                               ("accum", fb.has_accum)) if has]
    paths = []
    for kind in kinds:
        path = out / ("%s%s.png" % (prefix, kind))
        Image.fromarray(buffer_image(kind, ctx, contrast=contrast)).save(path)
        paths.append(path)
    return paths


# ------------------------------------------------------------------ pixel history
@dataclass
class Fragment:
    """One fragment that reached the watched pixel."""
    draw: int                 # draw call since the frame began (0 first)
    mode: str                 # GL_TRIANGLES, GL_LINES, glDrawPixels, ...
    kind: str                 # what the rasterizer drew: triangle, line, point, pixel
    primitive: int            # primitive of the draw call (polygon, segment, point index)
    outcome: str              # "written" or the stage that discarded it
    color: tuple              # RGBA in [0, 1] entering the per-fragment operations
    before: tuple             # the pixel's RGBA bytes before / after (first draw buffer)
    after: tuple
    depth: float              # the fragment's window depth
    depth_before: float       # the depth buffer before / after
    depth_after: float
    stencil_before: int
    stencil_after: int
    coverage: float           # antialiasing coverage (1 without)

    @property
    def passed(self):
        return self.outcome in ("written", _ins.OUTCOME_NAMES[_ins.NO_COLOR_WRITE])

    def __str__(self):
        c = ", ".join("%.3f" % v for v in self.color)
        s = ("draw %d (%s) %s %d: %s; colour (%s) -> pixel %s -> %s; depth %.6f vs %.6f"
             % (self.draw, self.mode, self.kind, self.primitive, self.outcome, c,
                self.before, self.after, self.depth, self.depth_before))
        if self.stencil_before != self.stencil_after:
            s += "; stencil %d -> %d" % (self.stencil_before, self.stencil_after)
        if self.coverage != 1.0:
            s += "; coverage %.3f" % self.coverage
        return s


_MODE_NAMES = {getattr(C, "GL_" + m): "GL_" + m for m in
               ("POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES", "TRIANGLE_STRIP",
                "TRIANGLE_FAN", "QUADS", "QUAD_STRIP", "POLYGON")}


def watch_pixel(x, y, ctx=None, capacity=256):
    """Record every fragment that reaches window pixel (x, y) from now on (at most
    `capacity` per frame).  Returns the Watch."""
    ctx = _context(ctx)
    w = _ins.Watch(x, y, capacity)
    ctx.inspector_watch = w
    return w


def unwatch(ctx=None):
    """Stop watching (rendering then runs without the inspector's checks)."""
    ctx = _context(ctx)
    ctx.inspector_watch = None


def new_frame(ctx=None):
    """Start a new history (GLUT does this before each frame's display callback)."""
    w = _ins.watch_of(_context(ctx))
    if w is not None:
        w.new_frame()


def _fragment(rec):
    mode = rec["mode"]
    return Fragment(
        draw=rec["draw"], mode=_MODE_NAMES.get(mode, str(mode)), kind=rec["kind"],
        primitive=rec["primitive"],
        outcome=_ins.OUTCOME_NAMES.get(rec["outcome"], "unknown"), color=rec["color"],
        before=rec["before"], after=rec["after"], depth=rec["z"] / FB.DEPTH_MAX,
        depth_before=rec["depth_before"] / FB.DEPTH_MAX,
        depth_after=rec["depth_after"] / FB.DEPTH_MAX,
        stencil_before=rec["stencil_before"], stencil_after=rec["stencil_after"],
        coverage=rec["coverage"])


def fragments(ctx=None, current=False):
    """The fragments that reached the watched pixel: in the last complete frame when GLUT
    drives the frames (or current=True: the frame being drawn), else since watch_pixel /
    new_frame.  A list of Fragment in drawing order."""
    w = _ins.watch_of(_context(ctx))
    if w is None:
        raise ValueError("no pixel is watched: call softgl.inspect.watch_pixel(x, y) first")
    recs = w.records if (current or not w.last_frame) else w.last_frame
    return [_fragment(r) for r in recs]


def report(ctx=None, current=False):
    """The watched pixel's history as a text table."""
    ctx = _context(ctx)
    w = _ins.watch_of(ctx)
    frs = fragments(ctx, current)
    lines = ["pixel (%d, %d): %d fragment%s" % (w.x, w.y, len(frs), "" if len(frs) == 1 else "s")]
    lines.append("%4s  %-16s %-9s %5s  %-26s %-22s %-18s %-18s %s" % (
        "draw", "mode", "kind", "prim", "outcome", "colour in (RGBA)", "pixel before",
        "pixel after", "depth frag/buffer"))
    for f in frs:
        lines.append("%4d  %-16s %-9s %5d  %-26s %-22s %-18s %-18s %.5f/%.5f" % (
            f.draw, f.mode, f.kind, f.primitive, f.outcome,
            "(" + ",".join("%.2f" % v for v in f.color) + ")",
            str(tuple(f.before)), str(tuple(f.after)), f.depth, f.depth_before))
    if w.overflow:
        lines.append("(more fragments than the capacity of %d were not recorded)" % w.capacity)
    return "\n".join(lines)
