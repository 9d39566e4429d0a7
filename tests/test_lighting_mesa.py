"""Lit vertex colours against Mesa's, number for number.

tests/lighting_cases.py holds 170-odd lighting set-ups (random combinations of every
light kind, light-model switch, colour material, normal handling, modelview and w, plus
hand-picked boundary cases); tools/mesa_lighting_feedback.py ran them on Mesa's
llvmpipe in feedback mode and stored the lit colours in
tests/references/lighting_feedback.json.  Here softgl runs the same calls in feedback
mode and must give the same colours to float32 rounding.
"""
import json
from pathlib import Path

import numpy as np
import pytest

import lighting_cases
import softgl
import softgl.GL as GL

REFERENCE = Path(__file__).resolve().parent / "references" / "lighting_feedback.json"
DATA = json.loads(REFERENCE.read_text(encoding="utf-8"))
CASES = lighting_cases.make_cases()
TOLERANCE = 2e-5            # float32 arithmetic in a different order (Mesa fuses mul-adds)


def test_reference_matches_the_cases():
    """The stored colours were made from exactly these cases (else rerun the tool)."""
    import hashlib
    digest = hashlib.sha256(json.dumps(CASES, sort_keys=True).encode()).hexdigest()
    assert digest == DATA["cases_sha256"]
    assert sorted(DATA["colors"]) == sorted(c["name"] for c in CASES)


def test_all_cases_agree_with_mesa():
    worst = {}
    for case in CASES:
        softgl.offscreen(64, 64)
        got = lighting_cases.run_case(GL, case)
        want = np.array(DATA["colors"][case["name"]])
        assert got.shape == want.shape, case["name"]
        worst[case["name"]] = float(np.abs(got - want).max())
    bad = {k: v for k, v in worst.items() if v > TOLERANCE}
    assert not bad, "colours differ from Mesa's: %s" % bad


@pytest.mark.parametrize("name", ["spot_cone_edge", "spot_cutoff_0", "spot_cutoff_90",
                                  "specular_shininess_0", "specular_front_0_back_5",
                                  "local_viewer_at_eye", "homogeneous_w",
                                  "scaled_normals_none", "scaled_normals_rescale"])
def test_edge_case_values(name):
    """The boundary cases, one by one (a failure names the boundary)."""
    case = next(c for c in CASES if c["name"] == name)
    softgl.offscreen(64, 64)
    got = lighting_cases.run_case(GL, case)
    np.testing.assert_allclose(got, DATA["colors"][name], atol=TOLERANCE, rtol=0)
