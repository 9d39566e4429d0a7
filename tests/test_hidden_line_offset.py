"""Polygon offset removes stitching in a hidden-line scene (§4.2.4, Aufgabe 3.3 / 4.4).

A mesh is drawn twice with the depth test: filled (in the background colour) and as
outlines (glPolygonMode GL_LINE).  Lines and polygons are rasterized differently, so along
every edge the outline's depth and the filled polygon's depth differ by up to half a pixel's
depth slope either way, and with GL_LESS a tie is lost too: part of the outline disappears
(stitching).  glPolygonOffset(1, 1) on the filled pass moves it back by m + r (m the largest
depth slope, r the depth resolution), more than any such difference: every outline pixel
shows, while lines that are really behind another surface stay hidden.

The expected pixel sets are computed from separate renderings of the same geometry (the
outlines alone, the fill alone), never pasted.
"""
import math

import numpy as np
import pytest

import softgl
from softgl import GL as gl

SIZE = 96
BACKGROUND = (1.0, 1.0, 1.0)
LINE = (0.0, 0.0, 0.0)
FRONT_LINE = (1.0, 0.0, 0.0)


def setup():
    softgl.offscreen(SIZE, SIZE, double=False)
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(*BACKGROUND, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)


def surface_quads(n=6):
    """A curved, sloped surface in front of the eye (a patch of a cylinder, tilted), as
    n x n quads: every quad at another depth slope, none hiding another."""
    quads = []

    def point(i, j):
        u = -1.0 + 2.0 * i / n
        v = -1.0 + 2.0 * j / n
        x = 1.3 * u
        y = 1.5 * v * math.cos(math.radians(55.0)) - 0.3
        z = -4.0 + 1.5 * v * math.sin(math.radians(55.0)) - 0.35 * u * u
        return (x, y, z)

    for i in range(n):
        for j in range(n):
            quads.append((point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)))
    return quads


def front_quad():
    """A quad in front of every point of the surface (which comes no nearer than z = -2.77),
    tilted the other way."""
    return (((-0.3, -0.3, -2.2), (0.3, -0.25, -2.25), (0.25, 0.2, -2.35), (-0.25, 0.15, -2.3)),)


def draw(quads, mode, colour, offset=False):
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
    if offset:
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(1.0, 1.0)
    gl.glColor3f(*colour)
    for quad in quads:
        gl.glBegin(gl.GL_QUADS)
        for corner in quad:
            gl.glVertex3f(*corner)
        gl.glEnd()
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)


def frame():
    data = gl.glReadPixels(0, 0, SIZE, SIZE, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(SIZE, SIZE, 3)


def mask_of(image, colour):
    return np.all(image == np.round(np.asarray(colour) * 255).astype(np.uint8), axis=2)


def hidden_line_picture(layers, offset, lines_first):
    """Each layer (quads, line colour) drawn as hidden-line picture: fill in the background
    colour (offset or not) and outlines, in the given order."""
    setup()
    for quads, colour in layers:
        passes = [lambda: draw(quads, gl.GL_FILL, BACKGROUND, offset),
                  lambda: draw(quads, gl.GL_LINE, colour)]
        for step in (passes[::-1] if lines_first else passes):
            step()
    return frame()


def outline_pixels(quads):
    setup()
    draw(quads, gl.GL_LINE, LINE)
    return mask_of(frame(), LINE)


def fill_pixels(quads):
    setup()
    draw(quads, gl.GL_FILL, LINE)
    return mask_of(frame(), LINE)


@pytest.mark.parametrize("lines_first", [False, True], ids=["fill-then-lines",
                                                             "lines-then-fill"])
def test_offset_removes_stitching(lines_first):
    quads = surface_quads()
    outlines = outline_pixels(quads)
    filled = fill_pixels(quads)
    assert outlines.sum() > 300 and filled.sum() > 2000          # the scene is on screen

    stitched = mask_of(hidden_line_picture([(quads, LINE)], False, lines_first), LINE)
    lost = outlines & ~stitched
    # without offset: outline pixels are lost, and only where a filled polygon competes
    assert not (stitched & ~outlines).any()
    assert lost.sum() >= 0.05 * outlines.sum(), (lost.sum(), outlines.sum())
    assert not (lost & ~filled).any()

    # with glPolygonOffset(1, 1) on the fill: every outline pixel shows
    cured = mask_of(hidden_line_picture([(quads, LINE)], True, lines_first), LINE)
    np.testing.assert_array_equal(cured, outlines)


def test_offset_keeps_hidden_lines_hidden():
    back = surface_quads()
    front = front_quad()
    back_lines = outline_pixels(back)
    front_lines = outline_pixels(front)
    front_fill = fill_pixels(front)
    covered = front_fill & ~front_lines
    nearest_back = max(corner[2] for quad in back for corner in quad)
    assert nearest_back < min(corner[2] for corner in front[0])   # front is really in front
    assert (back_lines & covered).sum() > 20        # some back lines run behind the front

    picture = hidden_line_picture([(back, LINE), (front, FRONT_LINE)], True, False)
    shown_back = mask_of(picture, LINE)
    shown_front = mask_of(picture, FRONT_LINE)
    # the front quad's outline is complete, it hides the back lines inside it ...
    np.testing.assert_array_equal(shown_front, front_lines)
    assert not (shown_back & front_fill).any()
    # ... and every back line pixel outside it (and not under its outline) shows, unbroken
    np.testing.assert_array_equal(shown_back, back_lines & ~front_fill & ~front_lines)
