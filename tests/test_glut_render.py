"""GLUT shapes and fonts drawn by softgl, against freeglut's drawn by Mesa.

Pending: pytest does not collect this file (its name does not start with test_) until
softgl.GL's rendering is settled; run it with
    python -m pytest tests/pending_test_glut_render.py
The scenes are tests/glut_render_scenes.py; the references (llvmpipe frames plus the
llvmpipe-vs-softpipe calibration) are tests/data/glut_render_mesa.npz, written by
tools/check_glut_shapes.py --write-images.  The pass rule is tests/imagecompare.py's.
Since softgl.GLUT's geometry and glyphs equal freeglut's (tests/test_glut_shapes.py,
tests/test_glut_fonts.py), what this checks is softgl.GL's drawing of them: client vertex
arrays with GL_UNSIGNED_SHORT indices, lighting, glBitmap with the unpack state, and
line strips under the modelview matrix.
"""
import json
from pathlib import Path

import numpy as np
import pytest

from glut_render_scenes import HEIGHT, SCENES, WIDTH
from imagecompare import assert_frame_matches

TESTS_DIR = Path(__file__).resolve().parent
IMAGES = TESTS_DIR / "data" / "glut_render_mesa.npz"
FAILURE_DIR = TESTS_DIR.parent / ".cache" / "render-failures"


@pytest.fixture(scope="module")
def references():
    with np.load(IMAGES) as data:
        frames = {k.split(":", 1)[1]: data[k] for k in data.files if k.startswith("frame:")}
        calibration = json.loads(str(data["calibration"]))
    return frames, calibration


def render(scene):
    import softgl
    import softgl.GL as GL
    import softgl.GLUT as GLUT
    softgl.offscreen(WIDTH, HEIGHT)
    scene(GL, GLUT)
    GL.glFinish()
    data = GL.glReadPixels(0, 0, WIDTH, HEIGHT, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    rgba = np.frombuffer(bytes(data) if not isinstance(data, np.ndarray) else data.tobytes(),
                         np.uint8).reshape(HEIGHT, WIDTH, 4)
    return rgba[::-1, :, :3].copy()


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene_matches_mesa(references, name):
    frames, calibration = references
    actual = render(SCENES[name])
    assert_frame_matches("glut_" + name, actual, frames[name], calibration[name], FAILURE_DIR)


def test_references_cover_every_scene(references):
    frames, calibration = references
    assert set(frames) == set(SCENES) == set(calibration)
    for frame in frames.values():
        assert frame.shape == (HEIGHT, WIDTH, 3) and frame.std() > 5     # not blank
