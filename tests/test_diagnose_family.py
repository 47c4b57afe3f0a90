"""The diagnosis finds an effect hidden in truth data, drawn at random from a family.

Each case draws (seeded) an effect kind's size and, where it applies, the control; makes truth data
with `harness fly --root <modified copy>` (the copy edited in code by harness.hidden_effects); runs
`harness diagnose` on the nominal model without telling it anything; and checks the answer against
what was drawn. The seed is printed (pytest -s) and can be changed with HARNESS_FAMILY_SEED to draw a
new family; benchmarks/diagnose_family.py runs the wide version.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from harness.fly import fly_to_file
from harness.hidden_effects import FAMILY, draw, make_truth_root

SEED = int(os.environ.get("HARNESS_FAMILY_SEED", "20261213"))
KINDS = sorted(FAMILY)


def expected(effect):
    """(kind, check) for a drawn effect: check(report) returns (estimate, std) of the injected quantity."""
    if effect.kind == "pitch_damping":
        return "aero", lambda r: _term(r, "Cm", "qhat")
    if effect.kind == "cm_alpha":
        return "aero", lambda r: _term(r, "Cm", "alpha")
    if effect.kind == "control_effectiveness":
        return "control", lambda r: (r["cause"]["control"]["effectiveness"], r["cause"]["control"]["effectiveness_std"])
    if effect.kind == "control_delay":
        return "control", lambda r: (r["cause"]["control"]["delay_s"], r["cause"]["control"]["delay_std_s"])
    if effect.kind == "cg_shift":
        return "mass", lambda r: (r["cause"]["mass"]["cg_shift_x_m"], r["cause"]["mass"]["std_m"])
    if effect.kind == "alpha_sensor_bias":
        return "sensor", lambda r: (r["cause"]["sensor"]["bias"], r["cause"]["sensor"]["bias_std"])
    raise AssertionError(effect.kind)


def _term(report, coefficient, regressor):
    terms = [t for t in report["cause"]["terms"] if t["coefficient"] == coefficient and t["regressor"] == regressor]
    assert terms, f"no {coefficient}/{regressor} term in {report['cause']['terms']}"
    return terms[0]["value"], terms[0]["std"]


def assert_found(report, effect):
    """The report names the drawn effect: kind, control or channel, estimate within 3 standard errors,
    and at least a 70 % validation RMS cut on every excited channel."""
    assert report["mismatch"]["significant"], report["mismatch"]
    assert report["cause"] is not None, report.get("best_candidate")
    kind_expected, estimate_of = expected(effect)
    assert report["cause"]["kind"] == kind_expected, report["cause"]["summary"]
    if effect.control:
        assert report["cause"]["control"]["name"] == effect.control
    if effect.kind == "alpha_sensor_bias":
        assert report["cause"]["sensor"]["channel"] == "alpha_rad"
    value, std = estimate_of(report)
    assert abs(value - truth_value(effect)) <= 3 * std, (value, std, truth_value(effect))
    gain = report["gain"]
    for channel in gain["excited_channels"]:
        assert gain["channels"][channel]["reduction_pct"] >= 70.0, (channel, gain["channels"][channel])


def truth_value(effect):
    if effect.kind == "control_delay":
        return effect.extra["delay_s"]
    return effect.size


def diagnose_truth(repo_root, tmp_path, effect, seed):
    """Fly the truth (estimation at Mach 1.35, validation at Mach 2) and run the command on it."""
    root = tmp_path / "truth"
    if effect is not None:
        make_truth_root(repo_root, root, "eftv", effect)
    else:
        root = repo_root
    est, val = tmp_path / "estimation.csv", tmp_path / "validation.csv"
    fly_to_file(repo_root / "scripts/eftv_pid_mach135.xml", est, root=root, seed=seed)
    fly_to_file(repo_root / "scripts/eftv_pid_mach2.xml", val, root=root, seed=seed + 1)
    out = tmp_path / "diagnosis"
    done = subprocess.run([sys.executable, "-m", "harness", "diagnose", "--aircraft", "eftv", "--measured", str(est),
                           "--validation", str(val), "--root", str(repo_root), "--out", str(out)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads((out / "report.json").read_text()), out, done.stdout


@pytest.mark.parametrize("kind", KINDS)
def test_hidden_effect_is_found(repo_root, tmp_path, kind):
    rng = np.random.default_rng([SEED, KINDS.index(kind)])
    effect = draw(rng, kinds=[kind])
    print(f"HARNESS_FAMILY_SEED={SEED}: drew {effect.to_dict()}")
    report, out, stdout = diagnose_truth(repo_root, tmp_path, effect, seed=int(rng.integers(1, 10_000)))
    assert_found(report, effect)
    assert (out / "report.html").is_file() and report["extension"]["functions"]
    assert stdout.count("\n") >= 3  # the printed summary: mismatch, cause, gain, files


def test_no_effect_no_cause(repo_root, tmp_path):
    report, _, _ = diagnose_truth(repo_root, tmp_path, None, seed=int(SEED % 9973))
    assert report["cause"] is None and report["extension"] is None and report["gain"] is None
    assert not report["mismatch"]["significant"]


def test_foreign_effect_gets_no_confident_wrong_cause(repo_root, tmp_path):
    rng = np.random.default_rng([SEED, 99])
    effect = draw(rng, kinds=["periodic_moment"])
    print(f"HARNESS_FAMILY_SEED={SEED}: drew foreign {effect.to_dict()}")
    report, _, _ = diagnose_truth(repo_root, tmp_path, effect, seed=int(rng.integers(1, 10_000)))
    assert report["mismatch"]["significant"]
    assert report["cause"] is None
    assert report["unexplained"] is True
    assert "residual_location" in report
