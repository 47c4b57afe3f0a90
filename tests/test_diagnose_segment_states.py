"""Output error with every segment's initial state fitted (harness.diagnose.segment_states).

A first-order plant flown in segments, ``x' = -a x + b u``, output ``x`` and ``2 x``, each segment from
a given initial state, in closed form (exact discretisation written here, not the code under test). The
record's outputs are flown from the true initial states; the simulation starts from states off by a
known error in every segment. For a linear plant the fitted corrections are those errors exactly, and
output error on the fitted simulation finds the true parameters, where output error from the wrong
states does not.
"""

import numpy as np
import pandas as pd

from harness.diagnose.segment_states import SegmentStates
from harness.ident import OutputError

DT_S = 0.05
PER_SEGMENT = 40


class Plant:
    """Segments of ``x' = -a x + b u`` (theta = a, b) from ``states['alpha_rad']`` at each segment start."""

    names = ["a", "b"]

    def __init__(self, u, states):
        self.u, self.states = u, states

    def with_states(self, states):
        return Plant(self.u, states)

    def __call__(self, theta):
        a, b = theta
        decay = np.exp(-a * DT_S)
        gain = b * (1.0 - decay) / a  # zero-order hold
        x = np.empty(len(self.u))
        for first in range(0, len(self.u) - 1, PER_SEGMENT):
            end = len(self.u) if first + PER_SEGMENT >= len(self.u) - 1 else first + PER_SEGMENT
            x[first] = self.states["alpha_rad"].iloc[first]
            for k in range(first + 1, end):
                x[k] = decay * x[k - 1] + gain * self.u[k - 1]
        return np.column_stack([x, 2.0 * x])


def record(theta, n=400, seed=3):
    rng = np.random.default_rng(seed)
    u = np.sign(np.sin(np.arange(n) * DT_S * 2.1)) + 0.3 * rng.normal(size=n)
    truth = pd.DataFrame({"alpha_rad": np.zeros(n)})
    measured = Plant(u, truth)  # the true initial states: those of a continuous flight
    a, b = theta
    x = np.empty(n)
    x[0] = 0.2
    for k in range(1, n):
        x[k] = np.exp(-a * DT_S) * x[k - 1] + b * (1 - np.exp(-a * DT_S)) / a * u[k - 1]
    truth["alpha_rad"] = x
    errors = pd.DataFrame({"alpha_rad": x + 0.05 * rng.normal(size=n)})
    return u, measured.with_states(truth)(theta), Plant(u, errors), x


def test_corrections_are_the_initial_state_errors():
    theta = np.array([1.5, 0.8])
    u, z, wrong, x = record(theta)
    fitted = SegmentStates(wrong, z, theta, PER_SEGMENT)
    starts = [a for a, _ in fitted.blocks]
    corrections = fitted.initial_state_corrections(wrong(theta))[:, fitted.freed.index("alpha_rad")]
    np.testing.assert_allclose(corrections, x[starts] - wrong.states["alpha_rad"].to_numpy()[starts], atol=1e-6)
    np.testing.assert_allclose(fitted(theta), z, atol=1e-6)


def test_output_error_finds_the_parameters_from_wrong_initial_states():
    """The state sensitivities are those at the start values (as the diagnosis's, from equation error):
    started 3 % off, the fit lands within 0.05 %; from the wrong states alone it is off by more than 1 %."""
    theta = np.array([1.5, 0.8])
    u, z, wrong, _ = record(theta)
    start = theta * 1.03
    fitted = OutputError(SegmentStates(wrong, z, start, PER_SEGMENT), start, names=["a", "b"], max_iter=30).fit(z)
    np.testing.assert_allclose(fitted.theta_, theta, rtol=5e-4)
    plain = OutputError(wrong, start, names=["a", "b"], max_iter=30).fit(z)
    assert np.max(np.abs(plain.theta_ / theta - 1)) > 0.01  # the wrong states bias the plain fit
