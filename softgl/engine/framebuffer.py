"""The framebuffer: colour buffers (FRONT/BACK x LEFT/RIGHT), depth, stencil, accumulation.

Rows are stored bottom-up as GL numbers them (row 0 is the bottom of the window), so that
glReadPixels is a plain copy.  Colour buffers are RGBA8 in one array `colors` of shape
(n, height, width, 4); `colors32` is the same memory seen as one uint32 per pixel, which
the rasterizer uses to write a whole pixel at once.  Depth is 24-bit fixed point stored in
uint32, as Mesa's Z24S8 buffers hold it; stencil is 8 bits.
"""
import numpy as np

from softgl.GL import constants as C
from softgl.engine import accumulation

DEPTH_BITS = 24
DEPTH_MAX = (1 << DEPTH_BITS) - 1
STENCIL_BITS = 8
ACCUM_BITS = 16        # signed normalized 16 bits per channel, as Mesa's (engine/accumulation.py)

# Slots of the physical colour buffers.
FRONT_LEFT, BACK_LEFT, FRONT_RIGHT, BACK_RIGHT = 0, 1, 2, 3
BUFFER_NAMES = {FRONT_LEFT: "front_left", BACK_LEFT: "back_left",
                FRONT_RIGHT: "front_right", BACK_RIGHT: "back_right"}

# Which physical buffers a glDrawBuffer/glReadBuffer name designates.
_NAMED = {
    C.GL_FRONT_LEFT: (FRONT_LEFT,), C.GL_FRONT_RIGHT: (FRONT_RIGHT,),
    C.GL_BACK_LEFT: (BACK_LEFT,), C.GL_BACK_RIGHT: (BACK_RIGHT,),
    C.GL_FRONT: (FRONT_LEFT, FRONT_RIGHT), C.GL_BACK: (BACK_LEFT, BACK_RIGHT),
    C.GL_LEFT: (FRONT_LEFT, BACK_LEFT), C.GL_RIGHT: (FRONT_RIGHT, BACK_RIGHT),
    C.GL_FRONT_AND_BACK: (FRONT_LEFT, BACK_LEFT, FRONT_RIGHT, BACK_RIGHT),
    C.GL_AUX0: (), C.GL_AUX1: (), C.GL_AUX2: (), C.GL_AUX3: (),
}
COLOR_BUFFER_NAMES = tuple(_NAMED)
MAX_FRAMEBUFFER_PIXELS = 1 << 27          # 128 Mpixel: a clear error beyond, not a swap storm


class Framebuffer:
    """The buffers of one window (or offscreen context), as glutInitDisplayMode asks."""

    def __init__(self, width, height, double=True, stereo=False, alpha=True, depth=True,
                 stencil=True, accum=False):
        width, height = int(width), int(height)
        if width < 0 or height < 0 or width * height > MAX_FRAMEBUFFER_PIXELS:
            raise ValueError("framebuffer size %dx%d is outside 0..%d pixels"
                             % (width, height, MAX_FRAMEBUFFER_PIXELS))
        self.double = bool(double)
        self.stereo = bool(stereo)
        self.has_alpha = bool(alpha)
        self.has_depth = bool(depth)
        self.has_stencil = bool(stencil)
        self.has_accum = bool(accum)
        # physical slot -> index into self.colors
        slots = [FRONT_LEFT]
        if self.double:
            slots.append(BACK_LEFT)
        if self.stereo:
            slots.append(FRONT_RIGHT)
            if self.double:
                slots.append(BACK_RIGHT)
        self.slot_index = {s: i for i, s in enumerate(slots)}
        self.resize(width, height)

    def resize(self, width, height):
        """Reallocate every buffer at a new size; contents become undefined (zero)."""
        self.width, self.height = int(width), int(height)
        h, w = max(self.height, 1), max(self.width, 1)
        self.colors = np.zeros((len(self.slot_index), h, w, 4), np.uint8)
        self.colors32 = self.colors.view(np.uint32).reshape(len(self.slot_index), h, w)
        self.depth = np.full((h, w), DEPTH_MAX if self.has_depth else 0, np.uint32)
        self.stencil = np.zeros((h, w), np.uint8)
        self.accum = accumulation.allocate(h, w) if self.has_accum else accumulation.allocate(1, 1)

    # -------------------------------------------------------------- buffer names
    def buffers_of(self, name):
        """Indices into self.colors designated by a draw/read buffer name (may be empty);
        None when the name is not a colour buffer name at all."""
        slots = _NAMED.get(int(name))
        if slots is None:
            return None
        return [self.slot_index[s] for s in slots if s in self.slot_index]

    def color_bits(self):
        return (8, 8, 8, 8 if self.has_alpha else 0)

    def image(self, index):
        """One colour buffer as an (H, W, 4) uint8 view, row 0 at the bottom."""
        return self.colors[index, :self.height, :self.width]
