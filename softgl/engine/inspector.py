"""The pipeline inspector's engine side: the history of one watched pixel (beyond GL).

softgl.inspect.watch_pixel(x, y) asks for every fragment that reaches pixel (x, y): which
draw call and primitive made it, which per-fragment stage rejected it, its colour before
blending and the pixel's colour, depth and stencil before and after.  Nothing of this
costs anything while no pixel is watched:

* the packed fragment state of a draw (fragment_state.pack: fsi int32, fsf float32) is
  extended past FSI_SIZE / FSF_SIZE only while a pixel is watched, by a header (the watched
  position, the current primitive, the record count) and room for records;
* the fragment stage (fragment.shade_span) tests `fsi.shape[0] > FSI_SIZE` once per span,
  and records only when the span covers the pixel; the rasterizers, once per band, whether
  the band holds the watched row, and only then note the index of the primitive they are
  rasterizing, so exactly one thread ever writes the records;
* after the draw, `collect` turns the records into Python objects and translates the
  rasterizer's primitive numbers into the primitives of the draw call (polygons, line
  segments, points, as glBegin numbers them).
"""
import numpy as np
from numba import njit

from softgl.engine import fragment_state as F
from softgl.engine import fragment_tests as T

_JIT = dict(cache=True, error_model="numpy", nogil=True)

# header ints, relative to F.FSI_SIZE
H_X, H_Y, H_PRIM, H_CALL, H_COUNT, H_CAPACITY = 0, 1, 2, 3, 4, 5
HEADER = 8
# record ints
R_CALL, R_PRIM, R_OUTCOME, R_Z, R_DEPTH_BEFORE, R_DEPTH_AFTER = 0, 1, 2, 3, 4, 5
R_STENCIL_BEFORE, R_STENCIL_AFTER, R_FLAGS = 6, 7, 8
RECORD_INTS = 10
# record floats, relative to F.FSF_SIZE
RF_COLOR, RF_BEFORE, RF_AFTER, RF_COVERAGE = 0, 4, 8, 12
RECORD_FLOATS = 16

# outcomes: which stage the fragment ended in
PENDING, WRITTEN, STIPPLE, ALPHA, STENCIL, DEPTH, NO_COLOR_WRITE = -1, 0, 1, 2, 3, 4, 5
OUTCOME_NAMES = {WRITTEN: "written", STIPPLE: "polygon stipple", ALPHA: "alpha test",
                 STENCIL: "stencil test", DEPTH: "depth test",
                 NO_COLOR_WRITE: "passed (colour writes off)"}
# flags
FLAG_COVERAGE = 1


# ------------------------------------------------------------------ compiled side
@njit(inline="always", **_JIT)
def watching_rows(fsi, row0, row1):
    """Whether a pixel is watched in rows row0 <= y < row1."""
    if fsi.shape[0] <= F.FSI_SIZE:
        return False
    y = fsi[F.FSI_SIZE + H_Y]
    return row0 <= y < row1


@njit(inline="always", **_JIT)
def watched_row(fsi):
    """The watched pixel's row (when watching_rows says one is watched)."""
    return fsi[F.FSI_SIZE + H_Y]


@njit(inline="always", **_JIT)
def set_primitive(fsi, p):
    """The rasterizer is now drawing its primitive p (called only by the part that
    draws the watched pixel)."""
    fsi[F.FSI_SIZE + H_PRIM] = p


@njit(inline="always", **_JIT)
def watched_index(fsi, y, x0, n, mask):
    """Index in the span of the watched pixel's live fragment, else -1 (once per span)."""
    if fsi.shape[0] <= F.FSI_SIZE:
        return -1
    base = F.FSI_SIZE
    if y != fsi[base + H_Y]:
        return -1
    i = fsi[base + H_X] - x0
    if i < 0 or i >= n or mask[i] == 0:
        return -1
    return i


@njit(**_JIT)
def begin(fsi, fsf, i, y, x0, z, colors, depth, stencil, draw_bufs, use_cov, cov):
    """Open a record for fragment i of the span; returns its slot (-1 when full)."""
    base = F.FSI_SIZE
    k = fsi[base + H_COUNT]
    fsi[base + H_COUNT] = k + 1
    if k >= fsi[base + H_CAPACITY]:
        return -1
    x = x0 + i
    r = base + HEADER + k * RECORD_INTS
    fsi[r + R_CALL] = fsi[base + H_CALL]
    fsi[r + R_PRIM] = fsi[base + H_PRIM]
    fsi[r + R_OUTCOME] = PENDING
    fsi[r + R_Z] = np.int32(z[i])
    fsi[r + R_DEPTH_BEFORE] = np.int32(depth[y, x])
    fsi[r + R_STENCIL_BEFORE] = np.int32(stencil[y, x])
    fsi[r + R_FLAGS] = FLAG_COVERAGE if use_cov else 0
    f = F.FSF_SIZE + k * RECORD_FLOATS
    b = draw_bufs[0]
    for c in range(4):
        fsf[f + RF_BEFORE + c] = colors[b, y, x, c]
    fsf[f + RF_COVERAGE] = cov[i] if use_cov else 1.0
    return k


@njit(inline="always", **_JIT)
def note(fsi, k, alive, outcome):
    """The fragment was rejected by `outcome`'s stage if it is no longer alive."""
    if k < 0:
        return
    r = F.FSI_SIZE + HEADER + k * RECORD_INTS
    if not alive and fsi[r + R_OUTCOME] == PENDING:
        fsi[r + R_OUTCOME] = outcome


@njit(inline="always", **_JIT)
def note_color(fsf, k, rgba, i):
    """The fragment's colour as it enters the per-fragment operations."""
    if k < 0:
        return
    f = F.FSF_SIZE + k * RECORD_FLOATS
    for c in range(4):
        fsf[f + RF_COLOR + c] = rgba[c, i]


@njit(**_JIT)
def note_stencil_depth(fsi, k, alive):
    """After the stencil and depth tests: which of the two rejected the fragment."""
    if k < 0 or alive:
        return
    r = F.FSI_SIZE + HEADER + k * RECORD_INTS
    if fsi[r + R_OUTCOME] != PENDING:
        return
    if fsi[F.STENCIL_TEST]:
        vm = fsi[F.STENCIL_VALUE_MASK]
        s = fsi[r + R_STENCIL_BEFORE]
        if not T.compare(fsi[F.STENCIL_FUNC], fsi[F.STENCIL_REF] & vm, s & vm):
            fsi[r + R_OUTCOME] = STENCIL
            return
    fsi[r + R_OUTCOME] = DEPTH


@njit(**_JIT)
def end(fsi, fsf, k, y, x, colors, depth, stencil, draw_bufs, color_written):
    """Close the record: the pixel's values after the fragment."""
    if k < 0:
        return
    r = F.FSI_SIZE + HEADER + k * RECORD_INTS
    if fsi[r + R_OUTCOME] == PENDING:
        fsi[r + R_OUTCOME] = WRITTEN if color_written else NO_COLOR_WRITE
    fsi[r + R_DEPTH_AFTER] = np.int32(depth[y, x])
    fsi[r + R_STENCIL_AFTER] = np.int32(stencil[y, x])
    f = F.FSF_SIZE + k * RECORD_FLOATS
    b = draw_bufs[0]
    for c in range(4):
        fsf[f + RF_AFTER + c] = colors[b, y, x, c]


# ------------------------------------------------------------------ Python side
class Watch:
    """A watched pixel of one context and the fragments that reached it."""

    def __init__(self, x, y, capacity=256):
        self.x, self.y = int(x), int(y)
        self.capacity = max(1, int(capacity))
        self.records = []          # dicts, see collect()
        self.draws = 0             # draw calls since the frame began
        self.overflow = False
        self.last_frame = []

    def new_frame(self):
        """A frame begins: the history so far becomes the last frame's."""
        self.last_frame = self.records
        self.records = []
        self.draws = 0
        self.overflow = False


def watch_of(ctx):
    return getattr(ctx, "inspector_watch", None)


def extend(ctx, fsi, fsf):
    """The fragment state of a draw, with room for records when a pixel is watched."""
    w = watch_of(ctx)
    if w is None:
        return fsi, fsf
    head = np.zeros(HEADER + RECORD_INTS * w.capacity, np.int32)
    head[H_X], head[H_Y], head[H_CAPACITY] = w.x, w.y, w.capacity
    head[H_CALL] = -1
    return (np.concatenate([fsi, head]),
            np.concatenate([fsf, np.zeros(RECORD_FLOATS * w.capacity, np.float32)]))


class CallMaps:
    """Per draw: for each rasterizer call, how its primitive numbers map to the draw's."""

    def __init__(self):
        self.maps = []


def raster_call(fsi, maps, kind, prim_map=None):
    """Announce a rasterizer call of this draw (kind: 'triangle', 'line', 'point',
    'pixel'); prim_map[i] is the draw's primitive of the rasterizer's primitive i."""
    if fsi.shape[0] <= F.FSI_SIZE:
        return
    fsi[F.FSI_SIZE + H_CALL] = len(maps.maps)
    fsi[F.FSI_SIZE + H_PRIM] = 0
    maps.maps.append((kind, None if prim_map is None else np.asarray(prim_map)))


def collect(ctx, fsi, fsf, maps, mode):
    """After a draw: move its records into the context's watch (mode: the GL primitive
    mode, or a name such as 'glDrawPixels')."""
    w = watch_of(ctx)
    if w is None or fsi.shape[0] <= F.FSI_SIZE:
        return
    base = F.FSI_SIZE
    count = int(fsi[base + H_COUNT])
    draw = w.draws
    w.draws += 1
    room = max(0, w.capacity - len(w.records))          # the capacity is per frame
    if count > room:
        w.overflow = True
    for k in range(min(count, room)):
        r = base + HEADER + k * RECORD_INTS
        f = F.FSF_SIZE + k * RECORD_FLOATS
        call = int(fsi[r + R_CALL])
        prim = int(fsi[r + R_PRIM])
        kind = "fragment"
        if 0 <= call < len(maps.maps):
            kind, pm = maps.maps[call]
            if pm is not None and 0 <= prim < len(pm):
                prim = int(pm[prim])
        w.records.append({
            "draw": draw, "mode": mode, "kind": kind, "primitive": prim,
            "outcome": int(fsi[r + R_OUTCOME]),
            "z": int(np.uint32(fsi[r + R_Z])),
            "depth_before": int(np.uint32(fsi[r + R_DEPTH_BEFORE])),
            "depth_after": int(np.uint32(fsi[r + R_DEPTH_AFTER])),
            "stencil_before": int(fsi[r + R_STENCIL_BEFORE]),
            "stencil_after": int(fsi[r + R_STENCIL_AFTER]),
            "color": tuple(float(v) for v in fsf[f + RF_COLOR:f + RF_COLOR + 4]),
            "before": tuple(int(v) for v in fsf[f + RF_BEFORE:f + RF_BEFORE + 4]),
            "after": tuple(int(v) for v in fsf[f + RF_AFTER:f + RF_AFTER + 4]),
            "coverage": float(fsf[f + RF_COVERAGE]),
        })
