"""The diagnosis finds an effect hidden in EFTV truth data, drawn at random from a family.

Each case draws (seeded) an effect's size over the range the record resolves
(harness.testing.truth.FAMILY: lower bounds from the Cramer-Rao bounds of a nominal record);
makes truth data with `harness fly --root <copy>`, the copy's XML edited as an engineer would
(harness.testing.truth.make_truth_root); runs `harness diagnose` on the nominal model without
telling it anything; and checks the answer against what was drawn. One draw per kind,
longitudinal and lateral; one two-at-once case; one effect outside the library (the right
answer: no cause); one nominal record. The seed is printed (pytest -s) and can be changed with
HARNESS_FAMILY_SEED to draw a new family; benchmarks/diagnose_family.py runs the wide version.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from harness.fly import fly_to_file
from harness.testing.grade import find, named_text
from harness.testing.truth import FAMILY, FOREIGN, draw, make_truth_root

SEED = int(os.environ.get("HARNESS_FAMILY_SEED", "20261213"))
# every kind of the family, and one two-at-once case (an aero term and a sensor bias; the ARES test has
# Clbeta with Cnr): the family tests must stay a few minutes of `make test`
KINDS = sorted(FAMILY) + ["pitch_damping+alpha_sensor_bias"]
WITHIN_STD = 3.0  # estimate within 3 reported standard errors of the injected value
# validation cut of the model error (the floor taken out, harness.diagnose.gain) on every excited channel
GAIN_MIN_PCT = 70.0
# Kinds the pipeline misses today at the default seed, measured on the merged code (issue 11 stays open on
# them). They are not run in `make test` (each costs a diagnosis); benchmarks/diagnose_family.py draws them all.
KNOWN_MISSES = {
    # none at the default seed since output error fits every segment's initial state and takes out the
    # surfaces' noise bias (the aileron effectiveness was named 0.876 +- 0.008 for 0.908 drawn before them)
}


def assert_found(report, effect):
    """The report names every injected cause: its kind, control or channel, the estimate within
    3 standard errors of the truth, and at least a 70 % validation cut of the model error (the floor taken
    out) on every excited channel."""
    assert report["mismatch"]["significant"], report["mismatch"]
    assert report["cause"] is not None, report.get("best_candidate")
    for expected in effect.expected():
        got = find(report, expected)
        assert got is not None, f"{expected} not named; the report names: {named_text(report)}"
        value, std = got
        assert abs(value - expected.value) <= WITHIN_STD * std, (expected, value, std)
    gain = report["gain"]
    for channel in gain["excited_channels"]:
        assert gain["channels"][channel]["error_reduction_pct"] >= GAIN_MIN_PCT, (channel, gain["channels"][channel])


def assert_no_confident_wrong_cause(report):
    """An effect outside the library: "unexplained" or no cause, never a named cause."""
    assert report["cause"] is None and not report.get("causes"), named_text(report)


def diagnose_truth(repo_root, tmp_path, effect, seed):
    """Fly the truth (estimation at Mach 1.35, validation at Mach 2) and run the command on it."""
    root = repo_root
    if effect is not None:
        root = make_truth_root(repo_root, tmp_path / "truth", "eftv", effect)
    est, val = tmp_path / "estimation.csv", tmp_path / "validation.csv"
    fly_to_file(repo_root / "scripts/eftv_pid_mach135.xml", est, root=root, seed=seed)
    fly_to_file(repo_root / "scripts/eftv_pid_mach2.xml", val, root=root, seed=seed + 1)
    out = tmp_path / "diagnosis"
    done = subprocess.run([sys.executable, "-m", "harness", "diagnose", "--aircraft", "eftv", "--measured", str(est),
                           "--validation", str(val), "--root", str(repo_root), "--out", str(out)],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads((out / "report.json").read_text()), out, done.stdout


def family_params(kinds, misses):
    """Each kind a test; a known miss marked expected-to-fail with its measured reason, and not run."""
    return [pytest.param(k, marks=pytest.mark.xfail(run=False, reason=misses[k])) if k in misses else k for k in kinds]


@pytest.mark.parametrize("kind", family_params(KINDS, KNOWN_MISSES))
def test_hidden_effect_is_found(repo_root, tmp_path, kind):
    rng = np.random.default_rng([SEED, KINDS.index(kind)])
    effect = draw(rng, kinds=[kind], aircraft="eftv")
    print(f"HARNESS_FAMILY_SEED={SEED}: drew {effect.to_dict()}")
    report, out, stdout = diagnose_truth(repo_root, tmp_path, effect, seed=int(rng.integers(1, 10_000)))
    assert_found(report, effect)
    assert (out / "report.html").is_file() and report["extension"]["functions"]
    assert stdout.count("\n") >= 3  # the printed summary: mismatch, cause, gain, files


def test_no_effect_no_cause(repo_root, tmp_path):
    report, _, _ = diagnose_truth(repo_root, tmp_path, None, seed=int(SEED % 9973))
    assert not report["mismatch"]["significant"], report["mismatch"]
    assert report["cause"] is None and report["extension"] is None and report["gain"] is None


def test_foreign_effect_gets_no_confident_wrong_cause(repo_root, tmp_path):
    """One of the foreign effects (hysteresis, |beta| alpha, a moment varying in time), by the seed."""
    rng = np.random.default_rng([SEED, 99])
    effect = draw(rng, kinds=sorted(FOREIGN), aircraft="eftv")
    print(f"HARNESS_FAMILY_SEED={SEED}: drew foreign {effect.to_dict()}")
    report, _, _ = diagnose_truth(repo_root, tmp_path, effect, seed=int(rng.integers(1, 10_000)))
    assert_no_confident_wrong_cause(report)
