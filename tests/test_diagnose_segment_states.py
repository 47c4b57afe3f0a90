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


def test_fitted_takes_out_the_initial_state_errors_of_any_replay_given():
    """``fitted(outputs)`` of a replay from the wrong states is the record itself (a linear plant: the
    corrections are the state errors exactly), and a start replay given in is not flown again."""
    theta = np.array([1.5, 0.8])
    u, z, wrong, _ = record(theta)
    flights = []

    class Counted(Plant):
        def __call__(self, t):
            flights.append(self.states is wrong.states)
            return super().__call__(t)

        def with_states(self, states):
            return Counted(self.u, states)

    start = wrong(theta)
    fitted = SegmentStates(Counted(u, wrong.states), z, theta, PER_SEGMENT, start=start)
    assert flights == [False] * len(fitted.freed)  # the perturbed replays only
    np.testing.assert_allclose(fitted.fitted(start), z, atol=1e-6)
    np.testing.assert_allclose(fitted(theta), z, atol=1e-6)


class Gain:
    """A static gain ``y = b u`` driven by a record's measured ``aileron_rad``."""

    names = ["b"]

    def __init__(self, data):
        self.data = data

    def with_data(self, data):
        return Gain(data)

    def __call__(self, theta):
        return theta[0] * self.data[["aileron_rad"]].to_numpy(float)


class Unprojected:
    """The wrapper interface of SegmentStates with nothing projected."""

    def __init__(self, simulate):
        self.simulate = simulate

    def reused_for(self, simulate):
        return Unprojected(simulate)

    def __call__(self, theta):
        return self.simulate(theta)


def test_input_noise_correction_takes_out_the_attenuation_of_a_noisy_input():
    """Output error on a static gain driven by a measured input with noise of variance s_n^2 (s_u^2 the
    input's own): the estimate is attenuated to b s_u^2 / (s_u^2 + s_n^2) (least squares in closed form);
    the correction takes out the first-order part, leaving b (1 - (s_n^2 / (s_u^2 + s_n^2))^2)."""
    from types import SimpleNamespace

    from harness.diagnose.input_noise import input_noise_correction

    rng = np.random.default_rng(11)
    n, b, s_u, s_n, s_e = 200_000, 2.0, 1.0, 0.3, 0.05
    u = s_u * rng.normal(size=n)
    measured = pd.DataFrame({"aileron_rad": u + s_n * rng.normal(size=n)})
    z = (b * u + s_e * rng.normal(size=n))[:, None]
    sim = Unprojected(Gain(measured))
    fit = OutputError(sim, [1.0], names=["b"], max_iter=20).fit(z)
    shrink = s_n**2 / (s_u**2 + s_n**2)
    assert abs(fit.theta_[0] - b * (1 - shrink)) < 0.01  # the attenuated estimate, as least squares gives it
    records = SimpleNamespace(vehicle=SimpleNamespace(controls=["aileron"], control=lambda name: SimpleNamespace(
        name=name, command="fcs/aileron-cmd-norm")), documented={"aileron_rad": (s_n, 0.0)}, estimation=measured)
    correction = input_noise_correction(sim, fit.theta_, fit.std_, fit.fisher_, np.linalg.inv(fit.R_), records)
    assert correction.levels == {"aileron_rad": s_n}
    assert abs(fit.theta_[0] + correction.delta[0] - b * (1 - shrink**2)) < 0.02


class TwoPlants:
    """Two uncoupled first-order plants, state 1 from ``alpha_rad`` and state 2 from ``beta_rad``, outputs
    (x1, x2); each flight counted in ``flights`` by the components its initial states were stepped in."""

    names = ["a", "b"]

    def __init__(self, u, states, flights, reference=None):
        self.u, self.states, self.flights = u, states, flights
        self.reference = states if reference is None else reference

    def with_states(self, states):
        return TwoPlants(self.u, states, self.flights, self.reference)

    def __call__(self, theta):
        moved = [c for c in self.states.columns if not self.states[c].equals(self.reference[c])]
        self.flights.append(tuple(moved))
        one = Plant(self.u, self.states[["alpha_rad"]])(theta)[:, 0]
        two = Plant(-self.u, self.states[["beta_rad"]].rename(columns={"beta_rad": "alpha_rad"}))(theta)[:, 0]
        return np.column_stack([one, two])


def test_freeing_one_axis_corrects_its_states_only_and_flies_only_what_is_missing():
    """Uncoupled plants: freeing ``alpha_rad`` alone makes output 1 the record (the corrections are its
    state errors exactly) and leaves output 2 as flown from its wrong states; the same fit reached from
    the full one or by adding ``beta_rad`` later equals one built so, and only the missing component is
    flown."""
    theta = np.array([1.5, 0.8])
    n, rng = 400, np.random.default_rng(5)
    u = np.sign(np.sin(np.arange(n) * DT_S * 2.1))
    t = np.arange(n) * DT_S
    truth = pd.DataFrame({"alpha_rad": 0.2 * np.sin(0.7 * t), "beta_rad": 0.1 * np.cos(0.4 * t)})
    z = TwoPlants(u, truth, [])(theta)  # the record: each segment flown from the true initial states
    wrong = truth + 0.05 * rng.normal(size=truth.shape)
    flights = []
    plant = TwoPlants(u, wrong, flights)
    one = SegmentStates(plant, z, theta, PER_SEGMENT, freed=["alpha_rad"])
    assert one.freed == ["alpha_rad"] and flights == [(), ("alpha_rad",)]
    y = plant(theta)
    np.testing.assert_allclose(one.fitted(y)[:, 0], z[:, 0], atol=1e-6)
    np.testing.assert_array_equal(one.fitted(y)[:, 1], y[:, 1])
    flights.clear()
    both = one.with_freed(["alpha_rad", "beta_rad"])
    assert flights == [("beta_rad",)]  # the missing component only
    np.testing.assert_allclose(both.fitted(y), z, atol=1e-6)
    full = SegmentStates(plant, z, theta, PER_SEGMENT)
    np.testing.assert_allclose(full.with_freed(["alpha_rad"]).fitted(y), one.fitted(y), atol=1e-12)
    np.testing.assert_allclose(full.fitted(y), both.fitted(y), atol=1e-12)
