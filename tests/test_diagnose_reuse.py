"""A replay already flown is reused, not flown again (benchmarks/diagnose_cost.py): the floor takes the
nominal replay it is given, and output error's own replay at its estimate is the refined causes' replay.
That is only right because a replay is deterministic (a fresh model per call): checked here against
replays flown again independently, bit for bit."""

import numpy as np
import pytest

from harness.diagnose.cause import Cause
from harness.diagnose.checks import run_checks
from harness.diagnose.mismatch import floor_of
from harness.diagnose.records import read_records
from harness.diagnose.refine import OE_SEGMENT_S, _output_error
from harness.diagnose.variant import CausesReplay

DATA = ("data", "eftv_hidden_effect")
SECONDS = 30.0  # the first 30 s of the shipped record: enough segments, a few seconds of CPU


@pytest.fixture(scope="module")
def short(repo_root):
    data = repo_root.joinpath(*DATA)
    records = read_records("eftv", data / "eftv_pid_mach135.csv", data / "eftv_pid_mach2.csv", repo_root)
    checks = run_checks(records)
    n = int(SECONDS * records.rate_hz)
    return records, checks, records.estimation.iloc[:n].reset_index(drop=True), checks.states_estimation.iloc[:n]


def test_the_floor_from_a_given_nominal_replay_is_the_floor_flown_anew(short):
    records, checks, data, states = short
    sim = CausesReplay(records, [], data, states)
    first, second = sim.nominal(), sim.nominal()
    assert np.array_equal(first, second)  # the premise: the same replay twice, bit for bit
    anew = floor_of(sim, data, records.channels, records.documented, 0)
    given = floor_of(sim, data, records.channels, records.documented, 0, base=first)
    assert np.all(anew > 0)
    assert np.array_equal(anew, given)


def test_output_errors_replay_at_its_estimate_is_the_refined_causes_replay(short):
    records, checks, data, states = short
    short_records = type(records)(**{**records.__dict__, "estimation": data})
    short_checks = type(checks)(**{**checks.__dict__, "states_estimation": states})
    start = [Cause("sensor_bias", {"alpha_rad_bias": 0.01}, channel="alpha_rad"),
             Cause("control_effectiveness", {"elevator_effectiveness_minus_1": 0.0}, control="elevator")]
    refined, oe = _output_error(short_records, short_checks, start, workers=1)
    theta = oe.theta_
    # the refined values: output error's optimum with the input-noise bias taken out (harness.diagnose.input_noise)
    assert np.array_equal([v for c in refined for v in c.values.values()], theta + oe.input_noise_.delta)
    # an independent replay, variant written anew, in the fit's segments, is the fit's own replay at its
    # optimum; its outputs are that replay with the fitted initial states (harness.diagnose.segment_states)
    flown = CausesReplay(short_records, refined, data, states, segment_s=OE_SEGMENT_S)(theta)
    assert np.array_equal(flown, oe.simulate.simulate(theta))
    assert np.array_equal(oe.simulate(theta), oe.y_)


def _written_with_constants(records, causes, data, states, folder):
    """The replay of a variant written the plain way: the causes' numbers as constants in its XML."""
    from harness.diagnose.extend import write_variant
    from harness.diagnose.replay import replay
    from harness.static import StaticModel

    info = write_variant(str(records.root), folder, records.aircraft, causes, records.vehicle.mach_property,
                         records.control_properties, dt_s=records.dt_s, sensor_properties=records.sensor_properties)
    model = StaticModel(info["variant"], folder)
    return replay(model, data, records.rate_hz, list(records.vehicle.controls), channels=records.channels,
                  states=states).outputs[records.channels].to_numpy(float)


def test_one_variant_per_process_flies_every_cause_set_as_its_own_variant_would(short, tmp_path):
    """The variant a process writes holds every aero term and effectiveness factor asked of it, as properties;
    a cause set flown on it is, bit for bit, the variant written for that set alone with constants."""
    from harness.diagnose.variant import replay_many, variants_written

    records, checks, data, states = short
    sets = [[Cause("aero", {"Cm:qhat": -1.0912345678912})],
            [Cause("control_effectiveness", {"elevator_effectiveness_minus_1": -0.123456789123}, control="elevator"),
             Cause("aero", {"Cl:beta": 0.0123456789})],
            [Cause("aero", {"Cm:qhat": -0.5, "Cn:beta": 0.01})]]
    before = variants_written()
    flown = replay_many(records, sets, data, states)
    assert variants_written() - before <= 1  # one variant for all three sets (none if one already holds them)
    for k, (causes, y) in enumerate(zip(sets, flown)):
        assert np.array_equal(y, _written_with_constants(records, causes, data, states, tmp_path / f"v{k}"))
    # the nominal model is the variant at zero increments and unit factors
    zero = CausesReplay(records, sets[1], data, states)([0.0, 0.0])
    assert np.array_equal(zero, CausesReplay(records, [], data, states).nominal())
