"""Bad input never crashes, hangs or allocates without bound: NaN, infinite and huge
coordinates, degenerate primitives, absurd sizes — a GL error or a clear exception."""
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import softgl
from conftest import pixel_ortho, read_rgb

BAD = [float("nan"), float("inf"), -float("inf"), 1e30, -1e30, 1e300]


@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_TRIANGLES",
                                  "GL_QUADS", "GL_POLYGON"])
def test_non_finite_and_huge_coordinates(gl, mode):
    pixel_ortho(gl)
    rng = np.random.default_rng(0)
    gl.glPointSize(3)
    gl.glLineWidth(2)
    for bad in BAD:
        gl.glBegin(getattr(gl, mode))
        for k in range(12):
            v = rng.uniform(0, 64, 3)
            if k % 3 == 1:
                v[k % 2] = bad
            gl.glVertex3f(*v)
        gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex4f(1, 1, 0, 0)          # a point at infinity
    gl.glVertex4f(0, 1, 0, -1e-30)
    gl.glVertex4f(40, 30, 0, 1)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_NO_ERROR
    read_rgb(gl)


def test_huge_triangles_are_clipped_exactly(gl):
    pixel_ortho(gl)
    gl.glColor3f(1, 0, 0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-1e9, -1e9)
    gl.glVertex2f(1e9, -1e9)
    gl.glVertex2f(0, 1e9)
    gl.glEnd()
    img = read_rgb(gl)
    assert (img[..., 0] == 255).all()   # covers the whole window


def test_degenerate_primitives_draw_nothing(gl):
    pixel_ortho(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(10, 10); gl.glVertex2f(20, 20); gl.glVertex2f(30, 30)       # collinear
    gl.glVertex2f(5, 5); gl.glVertex2f(5, 5); gl.glVertex2f(5, 5)             # one point
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(40, 40); gl.glVertex2f(40, 40)                              # zero length
    gl.glEnd()
    assert not read_rgb(gl).any()


def test_non_numeric_vertex_is_a_clear_error(gl):
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f("a", 1, 2)
    with pytest.raises(TypeError, match="glVertex"):
        gl.glEnd()
    gl.glBegin(gl.GL_POINTS)            # and the state is usable again
    gl.glVertex2f(1, 1)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_absurd_sizes(gl):
    with pytest.raises(ValueError, match="framebuffer size"):
        softgl.offscreen(10 ** 6, 10 ** 6)
    softgl.offscreen(1, 1)
    gl.glViewport(0, 0, 2 ** 30, 2 ** 30)      # clamped to GL_MAX_VIEWPORT_DIMS
    gl.glScissor(-10 ** 9, -10 ** 9, 2 ** 31 - 1, 2 ** 31 - 1)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-1, -1); gl.glVertex2f(3, -1); gl.glVertex2f(-1, 3)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_NO_ERROR
    with pytest.raises(ValueError, match="too short"):       # never read past client memory
        gl.glDrawPixels(10 ** 4, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"")


def test_short_arrays_are_a_clear_error(gl):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros(6, np.float32))
    with pytest.raises(ValueError, match="too short"):
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 30)
    with pytest.raises(ValueError):
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.array([0, 1, 99], np.uint32))


def test_images_do_not_depend_on_the_number_of_threads(tmp_path):
    """The same scene rendered with 1 and 2 Numba threads gives identical pixels."""
    script = textwrap.dedent("""
        import sys, numpy as np, softgl
        from softgl.GL import *
        softgl.offscreen(160, 120)
        glMatrixMode(GL_PROJECTION); glFrustum(-1, 1, -0.75, 0.75, 1, 20)
        glMatrixMode(GL_MODELVIEW); glTranslatef(0, 0, -4)
        glEnable(GL_DEPTH_TEST); glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        rng = np.random.default_rng(1)
        glBegin(GL_TRIANGLES)
        for k in range(600):
            glColor4f(*rng.uniform(0, 1, 4)); glVertex3f(*rng.uniform(-2, 2, 3))
        glEnd()
        glBegin(GL_LINES)
        for k in range(200):
            glColor3f(*rng.uniform(0, 1, 3)); glVertex3f(*rng.uniform(-2, 2, 3))
        glEnd()
        sys.stdout.buffer.write(glReadPixels(0, 0, 160, 120, GL_RGBA, GL_UNSIGNED_BYTE))
    """)
    images = []
    for threads in ("1", "2"):
        env = dict(__import__("os").environ, NUMBA_NUM_THREADS=threads)
        out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                             timeout=900, check=True)
        images.append(out.stdout)
    assert len(images[0]) == 160 * 120 * 4
    assert images[0] == images[1]
