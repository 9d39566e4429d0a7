"""The pipeline inspector (softgl.inspect): buffers as images and the history of a pixel."""
import numpy as np
import pytest

import softgl
import softgl.inspect as inspect
from conftest import pixel_ortho

N = 64


def quad(gl, x0, y0, x1, y1, color, depth=0.0):
    gl.glColor4f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, 1.0 - 2.0 * depth)
    gl.glEnd()


def read(gl):
    data = gl.glReadPixels(0, 0, N, N, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4).copy()


@pytest.fixture
def scene(gl):
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    yield gl
    inspect.unwatch()


def test_depth_test_history(scene):
    gl = scene
    gl.glEnable(gl.GL_DEPTH_TEST)
    inspect.watch_pixel(20, 30)
    quad(gl, 0, 0, 40, 40, (1, 0, 0, 1), 0.5)           # draw 0: written
    quad(gl, 10, 10, 50, 50, (0, 1, 0, 1), 0.75)        # draw 1: behind, depth test fails
    quad(gl, 50, 50, 60, 60, (0, 0, 1, 1), 0.1)         # draw 2: does not reach the pixel
    frs = inspect.fragments()
    assert [(f.draw, f.outcome) for f in frs] == [(0, "written"), (1, "depth test")]
    first, second = frs
    assert first.mode == "GL_QUADS" and first.kind == "triangle" and first.primitive == 0
    assert first.before == (0, 0, 0, 0) and first.after == (255, 0, 0, 255)
    assert first.color == (1.0, 0.0, 0.0, 1.0)
    assert abs(first.depth - 0.5) < 1e-6 and abs(first.depth_before - 1.0) < 1e-6
    assert abs(second.depth - 0.75) < 1e-6 and abs(second.depth_before - 0.5) < 1e-6
    assert second.after == (255, 0, 0, 255)
    assert "depth test" in inspect.report()


def test_each_rejecting_stage_is_named(scene):
    gl = scene
    inspect.watch_pixel(5, 5)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    quad(gl, 0, 0, 10, 10, (1, 1, 1, 0.25))
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_INCR, gl.GL_KEEP, gl.GL_KEEP)
    quad(gl, 0, 0, 10, 10, (1, 1, 1, 1))
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(bytes(128))                      # nothing passes
    quad(gl, 0, 0, 10, 10, (1, 1, 1, 1))
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glColorMask(False, False, False, False)
    quad(gl, 0, 0, 10, 10, (1, 1, 1, 1))
    gl.glColorMask(True, True, True, True)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    quad(gl, 0, 0, 10, 10, (1, 0.5, 0, 0.5))
    frs = inspect.fragments()
    assert [f.outcome for f in frs] == ["alpha test", "stencil test", "polygon stipple",
                                        "passed (colour writes off)", "written"]
    assert frs[1].stencil_before == 0 and frs[1].stencil_after == 1     # the sfail op ran
    blended = frs[4]
    assert blended.before == (0, 0, 0, 0)
    assert np.abs(np.array(blended.after) - [128, 64, 0, 64]).max() <= 1


def test_primitive_numbers_of_the_draw_call(scene):
    gl = scene
    inspect.watch_pixel(45, 12)
    gl.glBegin(gl.GL_QUADS)                              # three quads, the third covers it
    for x0 in (0, 15, 40):
        for x, y in ((x0, 0), (x0 + 10, 0), (x0 + 10, 20), (x0, 20)):
            gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)                              # segment 1 crosses the pixel
    gl.glVertex2f(0, 30.5)
    gl.glVertex2f(60, 30.5)
    gl.glVertex2f(45.5, 0)
    gl.glVertex2f(45.5, 60)
    gl.glEnd()
    gl.glPointSize(3)
    gl.glBegin(gl.GL_POINTS)                              # point 2
    for p in ((10, 10), (30, 40), (45.5, 12.5), (50, 50)):
        gl.glVertex2f(*p)
    gl.glEnd()
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glBegin(gl.GL_LINE_STRIP)                          # smooth strip, segment 2
    for p in ((0, 0), (20, 5), (30, 12.5), (60, 12.5)):
        gl.glVertex2f(*p)
    gl.glEnd()
    gl.glDisable(gl.GL_LINE_SMOOTH)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)   # outlined polygons: polygon 1
    gl.glBegin(gl.GL_TRIANGLES)
    for tri in (((0, 40), (10, 40), (5, 50)), ((40.5, 12.5), (50.5, 12.5), (45, 2))):
        for p in tri:
            gl.glVertex2f(*p)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glRasterPos2i(44, 10)
    gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_FLOAT, np.ones((4, 4, 4), np.float32))
    frs = inspect.fragments()
    got = [(f.draw, f.mode, f.kind, f.primitive) for f in frs]
    assert got == [(0, "GL_QUADS", "triangle", 2), (1, "GL_LINES", "line", 1),
                   (2, "GL_POINTS", "point", 2), (3, "GL_LINE_STRIP", "line", 2),
                   (4, "GL_TRIANGLES", "line", 1), (5, "glDrawPixels", "pixel", 0)]
    assert frs[3].coverage == 1.0 or 0 < frs[3].coverage <= 1


def test_watching_changes_no_pixel_and_unwatched_records_nothing(scene):
    gl = scene

    def draw():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        quad(gl, 3, 3, 50, 40, (1, 0.2, 0.1, 1), 0.4)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        quad(gl, 20, 10, 60, 60, (0.1, 0.5, 1, 0.5), 0.3)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_DEPTH_TEST)
        return read(gl)

    plain = draw()
    inspect.watch_pixel(25, 20)
    watched = draw()
    assert (plain == watched).all()
    assert len(inspect.fragments()) == 2
    inspect.unwatch()
    with pytest.raises(ValueError):
        inspect.fragments()


def test_capacity_and_frames(scene):
    gl = scene
    w = inspect.watch_pixel(1, 1, capacity=3)
    for _ in range(5):
        quad(gl, 0, 0, 4, 4, (1, 1, 1, 1))
    assert len(inspect.fragments()) == 3 and w.overflow
    assert "capacity" in inspect.report()
    inspect.new_frame()
    quad(gl, 0, 0, 4, 4, (0, 1, 1, 1))
    assert len(inspect.fragments()) == 3                  # the last complete frame
    assert [f.draw for f in inspect.fragments(current=True)] == [0]


def test_buffer_images(gl):
    softgl.offscreen(N, N, double=False, accum=True)
    pixel_ortho(gl)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT
               | gl.GL_ACCUM_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 3, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    quad(gl, 0, 0, 32, 16, (1, 0, 0, 1), 0.25)           # bottom-left block
    gl.glAccum(gl.GL_LOAD, 0.5)
    depth = inspect.buffer_image("depth")
    assert depth.shape == (N, N, 3) and depth.dtype == np.uint8
    assert (depth[-1, 0] == round(255 * 0.75)).all()     # top row first: bottom-left here
    assert (depth[0, 0] == 0).all() and (depth[-1, 40] == 0).all()
    assert (inspect.buffer_image("depth", contrast=True)[-1, 0] == 255).all()
    sten = inspect.buffer_image("stencil")
    assert (sten[-1, 0] != 0).any() and (sten[0, 0] == 0).all()
    assert (inspect.buffer_values("stencil")[0:16, 0:32] == 3).all()
    acc = inspect.buffer_values("accum")
    assert np.allclose(acc[0, 0], [0.5, 0, 0, 0.5], atol=1e-4)
    assert inspect.buffer_image("accum")[-1, 0, 0] > 150     # 0.5 linear, shown as RETURN
    assert (inspect.buffer_image("color")[-1, 0] == (255, 0, 0)).all()
    with pytest.raises(ValueError):
        inspect.buffer_image("nonsense")


def test_save_buffers(gl, tmp_path):
    from PIL import Image
    paths = inspect.save_buffers(tmp_path, prefix="f0_")
    names = sorted(p.name for p in paths)
    assert names == ["f0_color.png", "f0_depth.png", "f0_stencil.png"]
    assert Image.open(paths[1]).size == (N, N)
    softgl.offscreen(8, 8, depth=False, stencil=False)
    with pytest.raises(ValueError):
        inspect.buffer_image("depth")
