"""`harness diagnose --aircraft ares` finds an effect hidden in ARES truth data, drawn at random.

As tests/test_diagnose_family.py, on the Mars airplane: coloured sensor noise, an open-loop spiral
(+0.016 1/s) and a slow height mode, a powered vehicle (thrust replayed from the throttle record).
Each case draws (seeded, HARNESS_FAMILY_SEED to redraw) an effect from
harness.testing.truth.ARES_FAMILY (longitudinal and lateral kinds, a two-at-once case, one effect
outside the library), builds it into a copy of the repository, flies the multistep identification
script for estimation and the multisine script for validation, and checks the diagnosis against
what was drawn.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from harness.fly import fly_to_file
from harness.testing.truth import ARES_FAMILY, ARES_FOREIGN, draw, make_truth_root
from test_diagnose_family import assert_found, assert_no_confident_wrong_cause, family_params

SEED = int(os.environ.get("HARNESS_FAMILY_SEED", "20261213"))
KINDS = sorted(ARES_FAMILY) + ["cl_beta+yaw_damping"]  # every kind, and one two-at-once case (the EFTV test has the other)
FRAME_S = 0.01  # the ARES scripts fly at 100 Hz
# Known misses at the default seed, measured on the merged code (see test_diagnose_family.KNOWN_MISSES)
KNOWN_MISSES = {
    # none at the default seed since the selection's replay test fits every segment's initial state (before,
    # the Cl:beta of cl_beta+yaw_damping, +0.0084 drawn, was not confirmed beside Cn:rhat: LR 4.4, p = 0.036)
}


def diagnose_truth(repo_root, tmp_path, effect, seed):
    root = repo_root
    if effect is not None:
        root = make_truth_root(repo_root, tmp_path / "truth", "ares", effect, dt_s=FRAME_S)
    est, val = tmp_path / "estimation.csv", tmp_path / "validation.csv"
    fly_to_file(repo_root / "scripts/ares_pid_multistep.xml", est, root=root, seed=seed)
    fly_to_file(repo_root / "scripts/ares_pid_multisine.xml", val, root=root, seed=seed + 1)
    out = tmp_path / "diagnosis"
    done = subprocess.run([sys.executable, "-m", "harness", "diagnose", "--aircraft", "ares", "--measured", str(est),
                           "--validation", str(val), "--root", str(repo_root), "--out", str(out)],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads((out / "report.json").read_text()), out


@pytest.mark.parametrize("kind", family_params(KINDS, KNOWN_MISSES))
def test_hidden_effect_is_found_on_ares(repo_root, tmp_path, kind):
    rng = np.random.default_rng([SEED, 7, KINDS.index(kind)])
    effect = draw(rng, kinds=[kind], aircraft="ares")
    print(f"HARNESS_FAMILY_SEED={SEED}: drew {effect.to_dict()}")
    report, out = diagnose_truth(repo_root, tmp_path, effect, seed=int(rng.integers(1, 10_000)))
    assert_found(report, effect)
    # the extended model is a stock-runnable root with the nominal aircraft's scripts switched to it
    assert (out / "model" / "scripts" / "ares_pid_multistep.xml").is_file()


def test_nominal_ares_record_has_no_cause(repo_root, tmp_path):
    report, _ = diagnose_truth(repo_root, tmp_path, None, seed=int(SEED % 9967))
    assert not report["mismatch"]["significant"], report["mismatch"]
    assert report["cause"] is None and report["extension"] is None


# |beta| alpha is left out here: on the multistep it is alpha_trim |beta|, a library term (harness.testing.truth)
FOREIGN_KINDS = sorted(set(ARES_FOREIGN) - {"abs_beta_alpha"})


@pytest.mark.xfail(run=False, reason="a confident wrong cause: the drawn backlash is named Cm:qhat -5.43 +- 0.24 with an "
                                     "elevator delay of 1.0 ms; neither form test tells it from damping (Cm:qhat split p = 0.021 "
                                     "in equation error, 0.045 in the replayed outputs; a motion test refused it, but also "
                                     "true EFTV pitch-damping changes: see selection.split_consistency; issue 11 stays "
                                     "open on it)")
def test_foreign_effect_on_ares_gets_no_confident_wrong_cause(repo_root, tmp_path):
    """One of the foreign effects (hysteresis, a moment varying in time), by the seed."""
    rng = np.random.default_rng([SEED, 7, 99])
    effect = draw(rng, kinds=FOREIGN_KINDS, aircraft="ares")
    print(f"HARNESS_FAMILY_SEED={SEED}: drew foreign {effect.to_dict()}")
    report, _ = diagnose_truth(repo_root, tmp_path, effect, seed=int(rng.integers(1, 10_000)))
    assert_no_confident_wrong_cause(report)
