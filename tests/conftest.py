"""Shared fixtures: a fresh offscreen GL context per test, with GL errors recorded
(softgl.ERROR_CHECKING off) or raised, as the test asks."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import softgl

collect_ignore_glob = ["programs/*", "_*.py"]   # GLUT programs and helper scripts, not tests
_warmers = []


def pytest_collection_finish(session):
    """Numba compiles on one core.  The ray tracer's kernels are the longest to compile
    (minutes on a fresh checkout), so when ray tracer tests are selected a second process
    compiles them into the kernel cache while the GL tests run on the first core; by the
    time the ray tracer tests come, they load the cached code (or, if they come first,
    compile it themselves as usual).  With a warm cache the warm-up takes a second."""
    if any(Path(str(item.fspath)).name.startswith("test_raytrace") for item in session.items):
        script = Path(__file__).with_name("_warm_raytrace.py")
        _warmers.append(subprocess.Popen([sys.executable, str(script)],
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))


def pytest_sessionfinish(session, exitstatus):
    for proc in _warmers:
        if proc.poll() is None:
            proc.kill()
        proc.wait()


@pytest.fixture
def gl():
    """softgl.GL with a current 64x64 single-buffered RGBA context, errors recorded."""
    from softgl import GL
    from softgl.engine import display_list, immediate
    immediate.reset()
    immediate.in_begin = False
    immediate.compiling = None
    display_list.replaying = 0
    saved = softgl.ERROR_CHECKING
    softgl.ERROR_CHECKING = False
    softgl.offscreen(64, 64, double=False)
    yield GL
    softgl.ERROR_CHECKING = saved


def read_rgb(gl, width=64, height=64):
    """The framebuffer as (height, width, 3) uint8, row 0 at the bottom (GL order)."""
    data = gl.glReadPixels(0, 0, width, height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(height, width, 3)


def pixel_ortho(gl, width=64, height=64):
    """Projection so that object coordinates are window coordinates."""
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
