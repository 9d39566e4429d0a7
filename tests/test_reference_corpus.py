"""The Mesa reference data is complete and current for the programs it was made from.

Regenerate after changing or adding a program (maintainers only, needs the Mesa venv):
    .mesa-venv/bin/python tools/mesa_reference.py NAME...
"""
import hashlib
import json
import re
from pathlib import Path

import pytest

from imagecompare import load_png

TESTS_DIR = Path(__file__).resolve().parent
PROJECT_ROOT = TESTS_DIR.parent
REFERENCE_DIR = TESTS_DIR / "references"
CASES = json.loads((REFERENCE_DIR / "calibration.json").read_text(encoding="utf-8"))
REGENERATE = ".mesa-venv/bin/python tools/mesa_reference.py"


def expected_case_names():
    """Case names the tool derives from the program files (see tools/mesa_reference.py)."""
    names = {p.stem for p in (TESTS_DIR / "programs").glob("*.py") if not p.name.startswith("_")}
    for example in (PROJECT_ROOT / "examples").glob("*.py"):
        head = example.read_text(encoding="utf-8", errors="replace").splitlines()[:30]
        if any(re.match(r"\s*#\s*reference:", line) for line in head):
            names.add("example_" + example.stem)
    return names


def test_every_program_has_a_reference_and_no_reference_is_orphaned():
    expected = expected_case_names()
    missing = sorted(expected - set(CASES))
    orphaned = sorted(set(CASES) - expected)
    assert not missing, "no reference for %s: run %s %s" % (missing, REGENERATE, " ".join(missing))
    assert not orphaned, "references without a program: %s (%s --prune)" % (orphaned, REGENERATE)


@pytest.mark.parametrize("name", sorted(CASES))
def test_reference_is_current(name):
    case = CASES[name]
    program = PROJECT_ROOT / case["program"]
    digest = hashlib.sha256(program.read_bytes()).hexdigest()
    assert digest == case["sha256"], "%s changed since its reference was made: run %s %s" % (
        case["program"], REGENERATE, name)
    assert case["kind"] in ("image", "text") and case["frames"] >= 1
    if case["kind"] == "text":
        assert (REFERENCE_DIR / ("%s.txt" % name)).read_text(encoding="utf-8").strip()
        return
    image = load_png(REFERENCE_DIR / ("%s.png" % name))
    assert image.shape == (case["height"], case["width"], 3)
    if case["size"]:
        assert [case["width"], case["height"]] == case["size"]
    assert case["width"] <= 256 and case["height"] <= 256, "keep test programs small"
    calibration = case["calibration"]        # None: "calibrate=no", the floors apply
    if calibration is not None:
        assert 0.0 <= calibration["frac_diff"] <= 1.0
        assert 0.0 <= calibration["frac_unmatched"] <= 1.0
    assert image.std() > 0, "a blank reference tests nothing"


GL_ERROR_NAMES = {"GL_INVALID_ENUM", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
                  "GL_STACK_OVERFLOW", "GL_STACK_UNDERFLOW", "GL_OUT_OF_MEMORY"}


def _plain_argument(value):
    """Arguments in gl_errors.json are data only: numbers, null, enum names, lists of these,
    and typed arrays."""
    if value is None or isinstance(value, (bool, int, float)):
        return True
    if isinstance(value, str):
        return re.fullmatch(r"GL_[A-Z0-9_]+", value) is not None
    if isinstance(value, list):
        return all(_plain_argument(v) for v in value)
    if isinstance(value, dict):
        return (set(value) == {"array", "values"}
                and value["array"] in ("uint8", "uint16", "uint32", "int32", "float32")
                and all(isinstance(v, (int, float)) for v in value["values"]))
    return False


def test_gl_error_reference_is_plain_data_and_exercises_faults():
    data = json.loads((REFERENCE_DIR / "gl_errors.json").read_text(encoding="utf-8"))
    sequences = data["sequences"]
    assert len(sequences) >= 20
    seen_errors = set()
    for sequence in sequences:
        assert sequence["calls"], sequence["id"]
        for entry in sequence["calls"]:
            assert re.fullmatch(r"gl[A-Z][A-Za-z0-9]*", entry["call"]), entry
            assert _plain_argument(entry["args"]), entry
            assert set(entry) <= {"call", "args", "errors", "count", "result"}, entry
            for name in entry.get("errors", []):
                assert name in GL_ERROR_NAMES, entry
                seen_errors.add(name)
            if "count" in entry:
                assert len(entry["result"]) == entry["count"], entry
    assert seen_errors == GL_ERROR_NAMES - {"GL_OUT_OF_MEMORY"}
