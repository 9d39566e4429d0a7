"""Stereo and double buffering (§4.1): the four colour buffers, glDrawBuffer/glReadBuffer on
all their names, headless GLUT output of stereo frames (pairs and anaglyphs), and the
launcher's pipeline-inspector options (--dump-buffers, --watch-pixel)."""
import contextlib
import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import softgl
from softgl import GL
from softgl.color.anaglyph import make_anaglyph
from softgl.launcher import main, run_program

ROOT = Path(__file__).resolve().parent.parent
STEREO_EXAMPLE = ROOT / "examples" / "stereo_pair.py"

SLOTS = {"FRONT_LEFT": (255, 0, 0), "BACK_LEFT": (0, 255, 0), "FRONT_RIGHT": (0, 0, 255),
         "BACK_RIGHT": (255, 255, 0)}


def fill_each(gl):
    for name, rgb in SLOTS.items():
        gl.glDrawBuffer(getattr(gl, "GL_" + name))
        gl.glClearColor(*(c / 255.0 for c in rgb), 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)


def read(gl, name):
    gl.glReadBuffer(getattr(gl, "GL_" + name))
    data = gl.glReadPixels(1, 1, 1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    return tuple(np.frombuffer(data, np.uint8)[:3])


@pytest.fixture
def stereo():
    saved = softgl.ERROR_CHECKING
    softgl.ERROR_CHECKING = False
    softgl.offscreen(8, 8, double=True, stereo=True)
    yield GL
    softgl.ERROR_CHECKING = saved


def test_four_buffers_and_their_names(stereo):
    gl = stereo
    assert gl.glGetBooleanv(gl.GL_STEREO) and gl.glGetBooleanv(gl.GL_DOUBLEBUFFER)
    fill_each(gl)
    for name, rgb in SLOTS.items():
        assert read(gl, name) == rgb
    # names that designate several buffers write all of them ...
    groups = {"FRONT": ("FRONT_LEFT", "FRONT_RIGHT"), "BACK": ("BACK_LEFT", "BACK_RIGHT"),
              "LEFT": ("FRONT_LEFT", "BACK_LEFT"), "RIGHT": ("FRONT_RIGHT", "BACK_RIGHT"),
              "FRONT_AND_BACK": tuple(SLOTS)}
    for group, members in groups.items():
        fill_each(gl)
        gl.glDrawBuffer(getattr(gl, "GL_" + group))
        gl.glClearColor(1, 1, 1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        for name, rgb in SLOTS.items():
            assert read(gl, name) == ((255, 255, 255) if name in members else rgb), group
    # ... and read the left one of them
    fill_each(gl)
    assert read(gl, "LEFT") == SLOTS["FRONT_LEFT"] and read(gl, "RIGHT") == SLOTS["FRONT_RIGHT"]
    assert read(gl, "BACK") == SLOTS["BACK_LEFT"]
    gl.glReadBuffer(gl.GL_FRONT_AND_BACK)              # not a read buffer
    assert gl.glGetError() == gl.GL_INVALID_ENUM


def test_mono_window_has_no_right_buffers():
    saved = softgl.ERROR_CHECKING
    softgl.ERROR_CHECKING = False
    try:
        softgl.offscreen(8, 8, double=False)
        assert not GL.glGetBooleanv(GL.GL_STEREO)
        GL.glDrawBuffer(GL.GL_BACK_RIGHT)
        assert GL.glGetError() == GL.GL_INVALID_OPERATION
        GL.glDrawBuffer(GL.GL_RIGHT)
        assert GL.glGetError() == GL.GL_INVALID_OPERATION
        GL.glDrawBuffer(GL.GL_FRONT_AND_BACK)         # exists: the front left buffer
        assert GL.glGetError() == GL.GL_NO_ERROR
    finally:
        softgl.ERROR_CHECKING = saved


def test_glut_stereo_frames_as_pairs_and_anaglyphs(tmp_path):
    (pair,) = run_program(STEREO_EXAMPLE, stereo="pair")
    left, right = pair
    assert left.shape == right.shape == (160, 240, 3)
    assert (left != right).any()                        # two points of view
    (default,) = run_program(STEREO_EXAMPLE)            # collected: the left eye
    assert (default == left).all()
    (ana,) = run_program(STEREO_EXAMPLE, stereo="anaglyph")
    want = np.floor(make_anaglyph(left, right, "red-cyan") * 255 + 0.5)
    assert np.abs(ana.astype(int) - want).max() <= 1
    (colour,) = run_program(STEREO_EXAMPLE, stereo="anaglyph-color")
    assert (colour[..., 0] == left[..., 0]).all() and (colour[..., 1:] == right[..., 1:]).all()
    # written as files: a -left / -right pair per frame, or one anaglyph
    run_program(STEREO_EXAMPLE, output=str(tmp_path / "f%03d.png"), collect=False, frames=2)
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "f000-left.png", "f000-right.png", "f001-left.png", "f001-right.png"]
    img = np.asarray(Image.open(tmp_path / "f000-right.png"))
    assert (img == right).all()
    out = tmp_path / "ana"
    out.mkdir()
    assert main([str(STEREO_EXAMPLE), "--stereo", "anaglyph", "--output",
                 str(out / "a.png")]) == 0
    assert [p.name for p in out.iterdir()] == ["a.png"]


SCENE = '''
from OpenGL.GL import *
from OpenGL.GLUT import *
def display():
    glClearColor(0, 0, 0, 0)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 2, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColor3f(1, 0, 0)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glColor3f(0, 1, 0)
    glBegin(GL_TRIANGLES)
    glVertex3f(-1, -1, 0.5); glVertex3f(1, -1, 0.5); glVertex3f(0, 1, 0.5)
    glEnd()
    glutSwapBuffers()
glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(32, 32)
glutCreateWindow(b"scene")
glutDisplayFunc(display)
glutMainLoop()
'''


def test_launcher_dumps_buffers_and_watches_a_pixel(tmp_path):
    prog = tmp_path / "scene.py"
    prog.write_text(SCENE)
    dump = tmp_path / "buffers"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main([str(prog), "--frames", "2", "--output", "-", "--dump-buffers", str(dump),
                     "--watch-pixel", "16,16"]) == 0
    names = sorted(p.name for p in dump.iterdir())
    assert names == ["frame000_depth.png", "frame000_front.png", "frame000_stencil.png",
                     "frame001_depth.png", "frame001_front.png", "frame001_stencil.png",
                     "pixel.txt"]
    front = np.asarray(Image.open(dump / "frame001_front.png"))
    assert tuple(front[16, 16]) == (255, 0, 0)          # the rectangle in front (z = 0)
    depth = np.asarray(Image.open(dump / "frame001_depth.png"))
    assert depth[16, 16, 0] == 255 and depth[0, 0, 0] == 0     # contrast: nearest white
    sten = np.asarray(Image.open(dump / "frame001_stencil.png"))
    assert sten[16, 16].any() and not sten[0, 0].any()
    text = out.getvalue()
    assert "pixel (16, 16): 2 fragments" in text        # the last frame only
    assert "written" in text and "depth test" in text
    assert (dump / "pixel.txt").read_text().strip() == text.strip()
    assert main([str(prog), "--watch-pixel", "x"]) == 2
