"""Differential GL-error test: softgl reports the same glGetError as Mesa after every call.

tests/references/gl_errors.json (written by tools/mesa_errors.py on Mesa's llvmpipe, checked
against softpipe) holds seeded sequences of GL 1.x calls, valid and faulty, each call with
the errors glGetError drained after it and, for state queries, the values returned.  Each
sequence is replayed here in a fresh softgl GLUT window with softgl.ERROR_CHECKING off,
so that faulty calls record their error instead of raising.

Arguments in the file are plain data: numbers, lists, null, GL enum names (resolved with
getattr on softgl.GL) and typed arrays {"array": dtype, "values": [...]}; nothing is
evaluated.
"""
import json
from pathlib import Path

import numpy as np
import pytest

import softgl
from softgl import GL, GLUT

REFERENCE = Path(__file__).resolve().parent / "references" / "gl_errors.json"
DATA = json.loads(REFERENCE.read_text(encoding="utf-8"))
SEQUENCES = {sequence["id"]: sequence for sequence in DATA["sequences"]}
ERROR_CODES = {int(getattr(GL, name)): name for name in (
    "GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
    "GL_STACK_OVERFLOW", "GL_STACK_UNDERFLOW", "GL_OUT_OF_MEMORY")}
MAX_REPORTED = 12


def resolve(value):
    """A JSON argument as a call argument: enum names through getattr, typed arrays."""
    if isinstance(value, str):
        if not value.startswith("GL_"):
            raise ValueError("not a GL enum name: %r" % value)
        return getattr(GL, value)
    if isinstance(value, list):
        return [resolve(item) for item in value]
    if isinstance(value, dict):
        return np.array(value["values"], dtype=value["array"])
    return value


def drain_errors():
    errors = []
    for _ in range(8):
        code = int(GL.glGetError())
        if code == int(GL.GL_NO_ERROR):
            break
        errors.append(ERROR_CODES.get(code, "0x%x" % code))
    return errors


def first_values(result, count):
    if isinstance(result, (bytes, bytearray)):
        values = np.frombuffer(bytes(result), np.uint8)
    else:
        values = np.asarray(result, dtype=np.float64).ravel()
    return values[:count]


@pytest.fixture(scope="module")
def glut_ready():
    GLUT.glutInit(["gl_errors"])
    mode = 0
    for name in DATA["display_mode"]:
        mode |= int(getattr(GLUT, name))
    GLUT.glutInitDisplayMode(mode)
    GLUT.glutInitWindowSize(*DATA["window_size"])
    return True


@pytest.fixture
def fresh_window(glut_ready):
    saved = softgl.ERROR_CHECKING
    softgl.ERROR_CHECKING = False
    window = GLUT.glutCreateWindow(b"gl_errors")
    drain_errors()
    try:
        yield window
    finally:
        GLUT.glutDestroyWindow(window)
        softgl.ERROR_CHECKING = saved


def describe(index, entry):
    return "#%d %s(%s)" % (index, entry["call"], ", ".join(json.dumps(a) for a in entry["args"]))


@pytest.mark.parametrize("sequence_id", sorted(SEQUENCES))
def test_errors_match_mesa(sequence_id, fresh_window):
    mismatches = []
    for index, entry in enumerate(SEQUENCES[sequence_id]["calls"]):
        function = getattr(GL, entry["call"])
        try:
            result = function(*[resolve(argument) for argument in entry["args"]])
        except Exception as problem:        # softgl must record, not raise, with checking off
            mismatches.append("%s raised %s: %s" % (describe(index, entry),
                                                    type(problem).__name__, problem))
            drain_errors()
            continue
        if "errors" in entry:
            errors = drain_errors()
            if errors != entry["errors"]:
                mismatches.append("%s: glGetError gives %s, Mesa %s" % (
                    describe(index, entry), errors or ["GL_NO_ERROR"],
                    entry["errors"] or ["GL_NO_ERROR"]))
        if "result" in entry:
            if result is None:
                mismatches.append("%s returns None" % describe(index, entry))
                continue
            values = first_values(result, entry["count"])
            expected = np.array(entry["result"], dtype=np.float64)
            if values.shape != expected.shape or not np.allclose(values, expected,
                                                                 rtol=1e-4, atol=1e-5):
                mismatches.append("%s returns %s, Mesa %s" % (
                    describe(index, entry), values.tolist(), expected.tolist()))
    assert not mismatches, "%d of %d calls differ from Mesa:\n  %s" % (
        len(mismatches), len(SEQUENCES[sequence_id]["calls"]),
        "\n  ".join(mismatches[:MAX_REPORTED]))
