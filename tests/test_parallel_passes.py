"""Large draws take the per-vertex and per-primitive passes (arrays.homogeneous,
vertex.transform, clip's triangle classification, window coordinates, the triangles to
fill) in their parallel versions (engine/parallel.py); small ones the one-thread
versions of the same loop bodies.  One large draw must give the image of the same
triangles drawn in small pieces, bit for bit."""
import numpy as np

from softgl.engine.parallel import PARALLEL_ITEMS


def _image(gl, pos, col, pieces):
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, col)
    n = len(pos)
    step = -(-n // pieces) // 3 * 3
    for first in range(0, n, step):
        gl.glDrawArrays(gl.GL_TRIANGLES, first, min(step, n - first))
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()


def test_large_draw_gives_the_image_of_small_ones(gl):
    rng = np.random.default_rng(3)
    T = PARALLEL_ITEMS + 1000
    centre = rng.uniform(-5, 5, (T, 1, 3))
    centre[:, :, 2] = rng.uniform(-7, 2.5, (T, 1))    # some behind the near plane / eye
    pos = (centre + rng.uniform(-0.3, 0.3, (T, 3, 3))).reshape(-1, 3).astype(np.float32)
    pos[7::501] = np.nan
    col = rng.uniform(0, 1, (3 * T, 4)).astype(np.float32)
    whole = _image(gl, pos, col, 1)
    pieces = _image(gl, pos, col, 64)           # ~530 triangles per draw: one thread
    assert len(np.unique(whole.reshape(-1, 4), axis=0)) > 1000
    assert np.array_equal(whole, pieces)
