"""The decisions of the diagnosis: the union of the two mismatch tests and the split-record test.

Checked against closed forms (chi-squared rejection rates of a Wald test with a known covariance)
and synthetic equation-error residuals whose truth is known: a cause of the right form passes the
split-record test at about its level; a linear cause fitted to a relay, or to an effect that changes
half-way through the record, fails it.
"""

from types import SimpleNamespace

import numpy as np
from scipy import stats

from harness.diagnose.mismatch import Mismatch, combine, confirm
from harness.diagnose.selection import split_consistency
from harness.diagnose.significance import TestLevel, wald_test


def test_wald_test_rejects_at_its_level_under_the_null():
    rng = np.random.default_rng(3)
    cov = np.array([[2.0, 0.6], [0.6, 0.5]])
    draws = rng.multivariate_normal([0.0, 0.0], cov, size=20_000)
    p = np.array([wald_test(d, cov)[1] for d in draws])
    # chi-squared(2): P(p < 0.05) = 0.05; 20 000 draws give a binomial standard error of 0.0015
    assert abs(np.mean(p < 0.05) - 0.05) < 0.006
    # the statistic itself: d^T C^-1 d for one vector by hand
    d = np.array([1.0, -2.0])
    assert np.isclose(wald_test(d, cov)[0], d @ np.linalg.solve(cov, d))
    assert np.isclose(wald_test(d, cov)[1], stats.chi2.sf(d @ np.linalg.solve(cov, d), 2))


def _evidence(residual, rate_hz=40.0):
    """The parts of Evidence the split-record test reads (weights 1: residuals already in noise units)."""
    return SimpleNamespace(residual=residual, weights=np.ones(residual.shape[1]), rate_hz=rate_hz, angle_noise=None)


def _cause(regressor, j=4):
    """One parameter acting on coefficient j (Cm) through ``regressor``."""
    s = np.zeros((len(regressor), 6, 1))
    s[:, j, 0] = regressor
    return SimpleNamespace(sensitivities=s, params=["theta"], noise_design=[])


def _regressor(rng, n):
    """A manoeuvre-like regressor: a smoothed random signal with a variable amplitude."""
    x = np.convolve(rng.standard_normal(n + 40), np.ones(40) / 40, mode="valid")[:n]
    return x / np.std(x)


def test_right_cause_passes_the_split_test_at_about_its_level():
    rng = np.random.default_rng(11)
    level = TestLevel(0.05)
    n, rejected = 2000, 0
    for _ in range(100):
        x = _regressor(rng, n)
        residual = 0.01 * rng.standard_normal((n, 6))
        residual[:, 4] += 0.3 * x
        rejected += split_consistency([_cause(x)], _evidence(residual), level)["significant"]
    # at 5 %, 100 records: P(more than 12 rejections) < 0.005 (binomial)
    assert rejected <= 12, rejected


def test_a_linear_cause_fitted_to_a_relay_fails_the_split_test():
    rng = np.random.default_rng(5)
    n = 4000
    x = _regressor(rng, n)
    residual = 0.05 * rng.standard_normal((n, 6))
    residual[:, 4] += 0.2 * np.sign(x)  # a relay in x: not proportional to it
    result = split_consistency([_cause(x)], _evidence(residual), TestLevel(0.01))
    assert result["significant"], result
    small, large = result["magnitude"]["values"]["theta"]
    assert small[0] > large[0]  # the relay's apparent slope is steeper where x is small


def test_mismatch_is_the_union_of_the_two_tests_at_half_the_level_each():
    stated = TestLevel(0.01)
    replay = Mismatch(np.zeros((3, 1)), np.ones(1), {}, False, stated.split(2), replay_significant=False)
    screen = SimpleNamespace(level=stated.split(2), screened=[])
    quiet = combine(replay, screen, stated)
    assert not quiet.significant and quiet.equation_error == {"significant": False, "level": 0.005,
                                                              "candidates": 0, "best": None}
    best = SimpleNamespace(key="aero:Cm:qhat", z=7.0, p_value=2e-12)
    loud = combine(replay, SimpleNamespace(level=stated.split(2), screened=[best]), stated)
    assert loud.significant and not loud.replay_significant
    assert loud.equation_error["best"]["key"] == "aero:Cm:qhat"
    assert "0.5 %" in loud.test_text() and "1 %" in loud.test_text()


def test_a_screen_the_replay_does_not_confirm_is_no_mismatch():
    """The screen's path needs the replay's likelihood ratio too: a record is mismatched on it only when
    some screened candidate passed in the first selection step; a replay floor test that rejected stands."""
    stated = TestLevel(0.01)
    best = SimpleNamespace(key="control_effectiveness:aileron", z=8.0, p_value=1e-15)
    screen = SimpleNamespace(level=stated.split(2), screened=[best])
    replay = Mismatch(np.zeros((3, 1)), np.ones(1), {}, False, stated.split(2), replay_significant=False)
    loud = combine(replay, screen, stated)
    refused_by_replay = SimpleNamespace(steps=[[{"passed": False}, {"passed": False}]])
    confirmed = SimpleNamespace(steps=[[{"passed": False}, {"passed": True}], [{"passed": False}]])
    assert not confirm(loud, refused_by_replay).significant
    assert confirm(loud, refused_by_replay).equation_error["confirmed"] is False
    assert confirm(loud, confirmed).significant
    assert not confirm(loud, SimpleNamespace(steps=[])).significant  # nothing flown: nothing confirmed
    replay_rejects = Mismatch(np.zeros((3, 1)), np.ones(1), {}, True, stated.split(2), replay_significant=True)
    assert confirm(combine(replay_rejects, screen, stated), refused_by_replay).significant
    alone = Mismatch(np.zeros((3, 1)), np.ones(1), {}, True, stated, replay_significant=True)
    assert confirm(alone, refused_by_replay) is alone  # the replay test alone: nothing to confirm


def _air_data(rng, n=4000, bias=0.0, scale=1.0):
    """A record at zero attitude: body velocity = GPS velocity, alpha = atan2(w, u); the vane reads
    ``scale * alpha + bias`` plus noise."""
    import pandas as pd

    t = np.arange(n) / 40.0
    alpha = 0.05 + 0.03 * np.sin(0.7 * t) + 0.01 * np.sin(2.3 * t)
    speed = 200.0
    u, w = speed * np.cos(alpha), speed * np.sin(alpha)
    return pd.DataFrame({"v_north_mps": u + 0.05 * rng.standard_normal(n), "v_east_mps": np.zeros(n),
                         "v_down_mps": w + 0.05 * rng.standard_normal(n), "phi_rad": np.zeros(n),
                         "theta_rad": np.zeros(n), "psi_rad": np.zeros(n),
                         "alpha_rad": scale * alpha + bias + 0.001 * rng.standard_normal(n)})


def test_flight_path_reconstruction_confirms_a_real_sensor_error_and_refuses_an_invented_one():
    from harness.diagnose.cause import Cause
    from harness.diagnose.selection import kinematic_agreement

    rng = np.random.default_rng(2)
    level = TestLevel(0.01)
    bias = Cause("sensor_bias", {"alpha_rad_bias": 0.004}, {"alpha_rad_bias": 1e-4}, channel="alpha_rad")
    real = kinematic_agreement(bias, _air_data(rng, bias=0.004), 40.0, level)
    assert not real["significant"] and abs(real["kinematic"][0] - 0.004) < 4 * real["kinematic"][1]
    assert kinematic_agreement(bias, _air_data(rng), 40.0, level)["significant"]  # the vane is right
    scale = Cause("sensor_scale", {"alpha_rad_scale_minus_1": 0.5}, {"alpha_rad_scale_minus_1": 0.02},
                  channel="alpha_rad")
    invented = kinematic_agreement(scale, _air_data(rng, bias=0.002), 40.0, level)
    assert invented["significant"] and abs(invented["kinematic"][0]) < 4 * invented["kinematic"][1]
    found = kinematic_agreement(scale, _air_data(rng, scale=1.05), 40.0, level)
    assert not found["significant"] and abs(found["kinematic"][0] - 0.05) < 4 * found["kinematic"][1]
