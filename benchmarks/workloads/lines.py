"""Line workloads at 1024x768 with a pixel-exact glOrtho: lines_thin (100k random 1-pixel
lines), lines_smooth (10k random width-3 GL_LINE_SMOOTH lines, alpha 0.8, blended) and
lines (both, thin first).  Vertex + colour arrays, glDrawArrays(GL_LINES).  Plain PyOpenGL."""
import numpy as np
from OpenGL.GL import *

THIN_COUNT, THIN_SEED = 100_000, 12345
SMOOTH_COUNT, SMOOTH_SEED, SMOOTH_WIDTH, SMOOTH_ALPHA = 10_000, 777, 3.0, 0.8


def random_segments(seed, count, width, height):
    """count segments from uniform start points in the window, uniform directions and
    lengths 4..60 px (end points clamped into the window), random opaque colours 0.2..1
    per vertex.  Returns (vertices float32 (2*count, 2), colours float32 (2*count, 4),
    summed major-axis extent, summed Euclidean length)."""
    rng = np.random.default_rng(seed)
    start = rng.uniform([0, 0], [width, height], size=(count, 2))
    direction = rng.uniform(0, 2 * np.pi, count)
    length = rng.uniform(4.0, 60.0, count)
    end = start + length[:, None] * np.column_stack([np.cos(direction), np.sin(direction)])
    end = np.clip(end, 0, [width - 1e-3, height - 1e-3])
    vertices = np.column_stack([start, end]).reshape(-1, 2).astype(np.float32)
    colors = rng.uniform(0.2, 1.0, size=(2 * count, 4)).astype(np.float32)
    colors[:, 3] = 1.0
    extent = np.abs(end - start)
    return vertices, colors, float(extent.max(axis=1).sum()), float(np.hypot(*extent.T).sum())


def draw_segments(vertices, colors):
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, vertices)
    glColorPointer(4, GL_FLOAT, 0, colors)
    glDrawArrays(GL_LINES, 0, len(vertices))
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)


class RandomLines:
    size = (1024, 768)
    accum = False

    def __init__(self, thin=True, smooth=True):
        self.thin, self.smooth = thin, smooth
        self.counts = {}

    def setup(self, width, height):
        glViewport(0, 0, width, height)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(0.0, width, 0.0, height, -1.0, 1.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glDisable(GL_DEPTH_TEST)
        glDisable(GL_LIGHTING)
        glClearColor(0.0, 0.0, 0.0, 1.0)
        glHint(GL_LINE_SMOOTH_HINT, GL_NICEST)
        lines = fragments = 0
        if self.thin:
            v, c, extent, _ = random_segments(THIN_SEED, THIN_COUNT, width, height)
            self.thin_arrays = (v, c)
            lines += THIN_COUNT
            fragments += extent                    # a 1-pixel line lights ~ its major extent
        if self.smooth:
            v, c, _, length = random_segments(SMOOTH_SEED, SMOOTH_COUNT, width, height)
            c[:, 3] = SMOOTH_ALPHA
            self.smooth_arrays = (v, c)
            lines += SMOOTH_COUNT
            fragments += SMOOTH_WIDTH * length     # nominal covered area
        self.counts = {"lines": lines, "vertices": 2 * lines, "fragments": fragments}

    def frame(self):
        glClear(GL_COLOR_BUFFER_BIT)
        if self.thin:
            glLineWidth(1.0)
            glDisable(GL_LINE_SMOOTH)
            glDisable(GL_BLEND)
            draw_segments(*self.thin_arrays)
        if self.smooth:
            glLineWidth(SMOOTH_WIDTH)
            glEnable(GL_LINE_SMOOTH)
            glEnable(GL_BLEND)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
            draw_segments(*self.smooth_arrays)
            glDisable(GL_LINE_SMOOTH)
            glDisable(GL_BLEND)
