"""Differential rendering tests: every reference program, run on softgl, against Mesa.

The cases are the entries of tests/references/calibration.json, written by
tools/mesa_reference.py from tests/programs/*.py (and examples/*.py that ask for it).  Each
program is an unchanged PyOpenGL + GLUT program; softgl.launcher.run_program runs it
in-process with the same capture protocol as the Mesa tool (reshape, N frames on a fake
clock, the frame read inside glutSwapBuffers or after display()).  Image cases compare the
last frame with llvmpipe's by the calibrated rule in tests/imagecompare.py; text cases
compare stdout after whitespace normalisation.  On a failure softgl's output and a
difference picture land in .cache/render-failures/.
"""
import contextlib
import difflib
import io
import json
from pathlib import Path

import numpy as np
import pytest

from imagecompare import assert_frame_matches, load_png, normalize_text
from softgl.launcher import run_program

TESTS_DIR = Path(__file__).resolve().parent
PROJECT_ROOT = TESTS_DIR.parent
REFERENCE_DIR = TESTS_DIR / "references"
FAILURE_DIR = PROJECT_ROOT / ".cache" / "render-failures"
CASES = json.loads((REFERENCE_DIR / "calibration.json").read_text(encoding="utf-8"))


def _forget_old_failure(name):
    for stale in FAILURE_DIR.glob("%s.*" % name):
        stale.unlink()


def _run(case):
    size = tuple(case["size"]) if case["size"] else None
    return run_program(str(PROJECT_ROOT / case["program"]), frames=case["frames"], size=size)


def _check_text(name, case):
    captured = io.StringIO()
    with contextlib.redirect_stdout(captured):
        _run(case)
    actual = normalize_text(captured.getvalue())
    expected = normalize_text((REFERENCE_DIR / ("%s.txt" % name)).read_text(encoding="utf-8"))
    if actual == expected:
        return
    FAILURE_DIR.mkdir(parents=True, exist_ok=True)
    saved = FAILURE_DIR / ("%s.softgl.txt" % name)
    saved.write_text(captured.getvalue(), encoding="utf-8")
    diff = "\n".join(difflib.unified_diff(expected.splitlines(), actual.splitlines(),
                                          "mesa", "softgl", lineterm="", n=1))
    pytest.fail("%s prints something else than on Mesa (softgl's output: %s):\n%s"
                % (name, saved, diff[:4000]), pytrace=False)


def _check_image(name, case):
    frames = _run(case)
    assert frames, "%s: run_program returned no frame" % name
    frame = np.asarray(frames[-1])
    expected = load_png(REFERENCE_DIR / ("%s.png" % name))
    assert_frame_matches(name, frame, expected, case.get("calibration"), FAILURE_DIR)


@pytest.mark.parametrize("name", sorted(CASES))
def test_program_matches_mesa(name):
    case = CASES[name]
    _forget_old_failure(name)
    if case["kind"] == "text":
        _check_text(name, case)
    else:
        _check_image(name, case)
