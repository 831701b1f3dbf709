"""Random designs over the documented parameter space build a sound worm or are refused.

Property (issue 6): for ``a`` 40..200 mm, ``Z1`` 1..3, ``Z2`` 15..60, ``R`` 0.3..1.1 times the
largest radius the wheel holds (``2 a sin(pi/Z2) / 2.2``), ``k1`` 0.1..0.5, either hand and
either layout, a design either

* resolves and builds a worm that is one valid solid, keeps its volume through STEP (within
  1e-4 mm x area), matches a watertight STL's volume within deflection x area, lies within
  1 um of random analytic flank points of eq. (22) (the worm audit
  :func:`rollerworm.cad.audit.audit_worm`) and passes ``check`` over a mesh cycle, or
* is refused with a :class:`~rollerworm.geometry.errors.DesignError` that gives a reason.

Each design runs in its own process with a timeout, so a hang fails the test instead of
stalling it. ``pytest -m fuzz`` draws ``ROLLERWORM_FUZZ_EXAMPLES`` (10) designs with a fixed
seed (``derandomize``) plus two explicit ones; ``pytest -m proof`` runs the first 20 designs
of ``scripts/fuzz_designs.py`` (seed 2026), the long run with a summary; the script's own
behaviour (deterministic cases, the resumable journal, the tally) is ``test_fuzz_script.py``.
"""

from __future__ import annotations

import json
import math
import os

import pytest
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st
from run_cases import fuzz

EXAMPLES = int(os.environ.get("ROLLERWORM_FUZZ_EXAMPLES", "10"))

# A random design takes from seconds (refused) to a few minutes (a 250 mm worm meshed at
# 0.01 mm): the property test is the opt-in set ``pytest -m fuzz``; the first 20 designs of
# the long run are in the ``proof`` set that CI runs (``pytest -m proof``).
TIMEOUT_S = float(os.environ.get("ROLLERWORM_FUZZ_TIMEOUT", "150"))
FLANK_POINTS = 150  # per flank; the long run uses fuzz.FLANK_POINTS

S = fuzz.SPACE
designs = st.builds(
    fuzz.design_values,
    a=st.floats(*S["centre_distance"]),
    z1=st.integers(*S["worm_starts"]),
    z2=st.integers(*S["roller_count"]),
    r_fraction=st.floats(*S["roller_radius_fraction"]),
    k1=st.floats(*S["throat_coefficient"]),
    hand=st.sampled_from(S["hand"]),
    layout=st.sampled_from(S["layout"]),
)

PAPER = dict(
    centre_distance=75.0,
    worm_starts=1,
    roller_count=20,
    roller_radius=7.0,
    throat_coefficient=0.16,
    hand="right",
    layout="single",
)
CROWDED = {**PAPER, "roller_count": 60, "roller_radius": 11.25}


@pytest.mark.fuzz
@settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=True,
    database=None,
    phases=[Phase.explicit, Phase.generate],  # no shrinking: each case is a process
    suppress_health_check=list(HealthCheck),
)
@example(values=PAPER)
@example(values=CROWDED)
@given(values=designs)
def test_random_design_builds_a_sound_worm_or_is_refused_with_a_reason(values):
    r = fuzz.run_in_subprocess(
        values, seed=1, timeout=TIMEOUT_S, flank_points=FLANK_POINTS, self_intersection=False
    )
    assert r["status"] != "hung", f"no answer within {TIMEOUT_S:g} s: {values}"
    assert r["status"] in ("built", "refused"), json.dumps(r)
    # the wheel rule, derived here: neighbours need 2R + 0.2R <= chord pitch 2 a sin(pi/Z2)
    a, z2, radius = values["centre_distance"], values["roller_count"], values["roller_radius"]
    crowding = 2.2 * radius / (2 * a * math.sin(math.pi / z2))
    if abs(crowding - 1) > 1e-3:
        assert ("collide" in r.get("reason", "")) == (crowding > 1), r
    if r["status"] == "refused":
        assert r["stage"] in ("design", "cad")
        assert r["reason"].strip()
        if r["parameter"]:
            assert r["parameter"] in r["reason"]
        return
    assert r["solids"] == 1 and r["valid"]
    assert abs(r["step_volume_mm3"] - r["volume_mm3"]) <= r["step_volume_bound_mm3"]
    assert r["stl_open_edges"] == 0
    assert abs(r["stl_volume_mm3"] - r["volume_mm3"]) <= r["stl_volume_bound_mm3"]
    assert r["max_flank_deviation_mm"] <= 1e-3
    assert r["failed"] == [], r["failed"]  # incl. the mesh-cycle check


def test_crowded_wheel_is_refused_for_colliding_rollers():
    # chord pitch 2 * 75 sin(3 deg) = 7.85 mm cannot hold rollers of diameter 22.5 mm
    r = fuzz.run_case(CROWDED)
    assert r["status"] == "refused" and r["stage"] == "design"
    assert r["parameter"] == "roller_radius" and "collide" in r["reason"]


def test_a_case_over_its_time_limit_counts_as_hung():
    # a fresh interpreter cannot even import the package in 0.2 s
    r = fuzz.run_in_subprocess(PAPER, timeout=0.2)
    assert r["status"] == "hung" and r["values"] == PAPER


@pytest.mark.proof
def test_first_twenty_designs_of_the_long_run_build_sound_worms_or_are_refused(tmp_path):
    summary_file = tmp_path / "fuzz-summary.json"
    code = fuzz.main(
        [
            "--count",
            "20",
            "--jobs",
            "2",
            "--no-self-intersection",
            "--timeout",
            "900",
            "--json",
            str(summary_file),
        ]
    )
    summary = json.loads(summary_file.read_text())
    assert summary["count"] == 20 and summary["seed"] == fuzz.DEFAULT_SEED
    assert summary["failed"] == summary["hung"] == 0, json.dumps(summary["failures"])[:2000]
    assert code == 0 and summary["built"] + summary["refused"] == 20
    for case in summary["cases"]:
        if case["status"] == "built":  # the audit's own figures, against its bounds
            assert case["solids"] == 1 and case["valid"] and case["stl_open_edges"] == 0
            assert case["max_flank_deviation_mm"] <= 1e-3
            assert case["check_volume_mm3"] == 0.0
