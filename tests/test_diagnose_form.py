"""The motion form test of the selection: a library term must take one value however its regressor moves.

Synthetic equation-error residuals whose truth is known: a damping term of the right form passes
at about the test's level; a damping term fitted to a backlash on alpha (an effect with memory,
outside the library: its moment depends on alpha's direction of travel, see
harness.testing.truth's hysteresis kind) fails it, while the split by the size of the sensitivity
alone does not see it. The parts are read from the regressor as the replay flies it (no noise):
read from the measured regressor, whose noise is the measured coefficient's, the test would
reject a right cause far above its level.
"""

from types import SimpleNamespace

import numpy as np
import pandas as pd

from harness.diagnose.selection import form_consistency, motion_consistency, split_consistency
from harness.diagnose.significance import TestLevel

RATE_HZ = 50.0


def _evidence(residual):
    """The parts of Evidence the form tests read (weights 1: residuals already in noise units)."""
    return SimpleNamespace(residual=residual, weights=np.ones(residual.shape[1]), rate_hz=RATE_HZ, angle_noise=None)


def _term(regressor, name="Cm:qhat", j=4):
    """A one-term library cause acting on coefficient j through ``regressor``."""
    s = np.zeros((len(regressor), 6, 1))
    s[:, j, 0] = regressor
    return SimpleNamespace(sensitivities=s, params=[name], k=1, cause=SimpleNamespace(kind="aero"), noise_design=[])


def _angle(rng, n, width=60):
    """A manoeuvre-like angle history [rad]: smoothed random steps, a few times the backlash wide."""
    steps = np.repeat(rng.standard_normal(n // width + 2), width)[:n]
    kernel = np.hanning(width) / np.hanning(width).sum()
    return 0.02 * np.convolve(steps, kernel, mode="same")


def _backlash(x, width):
    """Output of a backlash of total ``width`` driven by ``x`` (closed form of the play: the output
    moves only when the input pushes it at either edge)."""
    out, o = np.empty_like(x), x[0]
    for i, v in enumerate(x):
        o = min(max(o, v - width / 2), v + width / 2)
        out[i] = o
    return out


def test_right_term_passes_the_motion_test_at_about_its_level():
    rng = np.random.default_rng(21)
    level = TestLevel(0.05)
    n, rejected = 3000, 0
    for _ in range(60):
        q = np.gradient(_angle(rng, n)) * RATE_HZ
        residual = 0.01 * rng.standard_normal((n, 6))
        residual[:, 4] += 0.5 * q / np.std(q) * 0.01
        motion = pd.DataFrame({"qhat": q})
        rejected += motion_consistency([_term(q)], _evidence(residual), motion, level)["significant"]
    # at 5 %, 60 records: P(more than 8 rejections) < 0.01 (binomial)
    assert rejected <= 8, rejected


def test_a_damping_term_fitted_to_a_backlash_fails_the_motion_test():
    rng = np.random.default_rng(4)
    n, width = 6000, np.radians(0.5)
    alpha = _angle(rng, n)
    q = np.gradient(alpha) * RATE_HZ
    effect = 0.18 * (_backlash(alpha, width) - alpha)  # the truth model's dCm of the hysteresis kind
    residual = 0.5 * np.std(effect) * rng.standard_normal((n, 6))
    residual[:, 4] += effect
    level = TestLevel(0.01)
    cause = _term(q)
    moving = motion_consistency([cause], _evidence(residual), pd.DataFrame({"qhat": q}), level)
    assert moving["significant"], moving
    # where the motion is small and dies away (alpha turning back through the play) the apparent damping
    # is the steepest: the backlash holds its full moment there while q is near zero
    small_shrinking, small_growing, large_shrinking, large_growing = (v for v, _ in moving["values"]["Cm:qhat"])
    assert abs(small_shrinking) > abs(large_growing)
    # the whole test (Holm over the two form tests) refuses it too
    assert form_consistency([cause], _evidence(residual), level, pd.DataFrame({"qhat": q}))["significant"]


def test_parts_from_the_measured_rate_would_select_its_noise():
    """The measured moment holds the derivative of the rate's noise: parts read from the measured rate's
    direction of travel bias a right term's values apart; parts read from the noise-free motion do not."""
    rng = np.random.default_rng(8)
    n, level = 4000, TestLevel(0.01)
    bad = good = 0
    for _ in range(10):
        q = np.gradient(_angle(rng, n)) * RATE_HZ
        noise = np.convolve(rng.standard_normal(n), np.ones(5) / 5, mode="same") * 0.3 * np.std(q)
        measured = q + noise
        residual = 0.002 * rng.standard_normal((n, 6))
        residual[:, 4] += 0.02 * measured / np.std(q) + 0.05 * np.gradient(noise) * RATE_HZ / np.std(q)
        cause = _term(measured)
        bad += motion_consistency([cause], _evidence(residual), pd.DataFrame({"qhat": measured}), level)["significant"]
        good += motion_consistency([cause], _evidence(residual), pd.DataFrame({"qhat": q}), level)["significant"]
    assert bad >= 8, bad  # the noise-selected parts differ on (nearly) every record
    assert good <= 2, good  # the motion's parts at about the level (P(> 2 of 10 at 1 %) < 2e-4)


def test_form_consistency_is_holm_over_the_two_tests():
    rng = np.random.default_rng(2)
    n = 3000
    q = np.gradient(_angle(rng, n)) * RATE_HZ
    residual = 0.01 * rng.standard_normal((n, 6))
    residual[:, 4] += 0.003 * q / np.std(q)
    level, cause, ev = TestLevel(0.01), _term(q), _evidence(residual)
    motion = pd.DataFrame({"qhat": q})
    split = split_consistency([cause], ev, level)
    moving = motion_consistency([cause], ev, motion, level)
    both = form_consistency([cause], ev, level, motion)
    assert np.isclose(both["p_value"], min(1.0, 2 * min(split["p_value"], moving["p_value"])))
    assert both["significant"] == (min(split["p_value"], moving["p_value"]) < level.alpha / 2)
    # without a replay (or without a library term) the split test alone decides, at the whole level
    alone = form_consistency([cause], ev, level, None)
    assert alone["motion"] is None and np.isclose(alone["p_value"], split["p_value"])
    mechanism = SimpleNamespace(sensitivities=cause.sensitivities, params=["elevator_effectiveness_minus_1"], k=1,
                                cause=SimpleNamespace(kind="control_effectiveness"), noise_design=[])
    assert motion_consistency([mechanism], ev, motion, level) is None
