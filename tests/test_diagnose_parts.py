"""Parts of the diagnosis against independent numbers: reconstruction, consistency checks, replay."""

import json

import numpy as np
import pytest

from harness.diagnose.check import kinematic_consistency
from harness.diagnose.reconstruct import model_gravity_mps2, reconstruct_angles
from harness.diagnose.replay import replay
from harness.fly import fly
from harness.record import read_record
from harness.run import run_script
from harness.static import StaticModel

SCRIPT = "scripts/eftv_pid_mach135.xml"


@pytest.fixture(scope="module")
def nominal_record(repo_root):
    return fly(repo_root / SCRIPT, repo_root, seed=21, end_time_s=30.0)[0]


@pytest.fixture(scope="module")
def truth(repo_root):
    return run_script(repo_root / SCRIPT, repo_root, seed=21, end_time_s=30.0, rate_hz=120.0).data


def test_reconstruction_cuts_the_air_data_noise(repo_root, nominal_record, truth):
    gravity = model_gravity_mps2(StaticModel("eftv", repo_root), nominal_record["alt_m"])
    alpha, beta = reconstruct_angles(nominal_record, 40.0, gravity)
    t = nominal_record["time_s"] - 1.0 / 120.0  # samples describe the state one frame before their stamp
    true_alpha = np.interp(t, truth["time_s"], truth["alpha_rad"])
    inner = slice(80, -80)  # 2 s from each end: the forward-backward filters' edge transients
    raw_error = np.std((nominal_record["alpha_rad"] - true_alpha)[inner])
    assert raw_error == pytest.approx(0.002, rel=0.15)  # the sensor's sigma (systems/eftv_sensors.xml)
    assert np.std((alpha - true_alpha)[inner]) < raw_error / 4
    assert abs(np.mean((alpha - true_alpha)[inner])) < 1e-4


def test_reconstruction_holds_at_the_record_ends(repo_root, nominal_record, truth):
    """The first and last 2 s (where the segments of a replay start first and last) are reconstructed as
    well as the interior, a quarter of the sensor's noise: with a few samples of odd extension the
    zero-phase filter pinned the angle at the first sample to that sample's reading (measured on this
    record: alpha 0.00147 rad RMS over the first 2 s)."""
    gravity = model_gravity_mps2(StaticModel("eftv", repo_root), nominal_record["alt_m"])
    alpha, beta = reconstruct_angles(nominal_record, 40.0, gravity)
    t = nominal_record["time_s"] - 1.0 / 120.0
    for name, reconstructed in (("alpha_rad", alpha), ("beta_rad", beta)):
        error = reconstructed - np.interp(t, truth["time_s"], truth[name])
        for end in (slice(0, 80), slice(-80, None)):
            assert np.sqrt(np.mean(error[end] ** 2)) < 0.002 / 4, (name, end)  # sigma: systems/eftv_sensors.xml


def test_consistency_finds_the_shipped_alpha_bias_and_nothing_on_a_nominal_record(repo_root, nominal_record):
    data, meta = read_record(repo_root / "data" / "eftv_hidden_effect" / "eftv_pid_mach135.csv")
    truth = json.loads((repo_root / "data" / "eftv_hidden_effect" / "TRUTH.json").read_text())["hidden_effect"]
    checks = {c["channel"]: c for c in kinematic_consistency(data, meta["rate_hz"])}
    if truth["kind"] == "alpha_sensor_bias":
        assert not checks["alpha_rad"]["consistent"]
        assert abs(checks["alpha_rad"]["bias"] - truth["size"]) < 3 * checks["alpha_rad"]["bias_std"] + 2e-4
    nominal = kinematic_consistency(nominal_record, 40.0)
    assert all(c["consistent"] for c in nominal), nominal


def test_replay_of_a_noise_free_nominal_record(repo_root):
    """The nominal model against its own noise-free record: residuals below the sensor noise.

    Not zero: the 8 Hz low-pass on the measured surface positions rounds the corners of the rate-limited
    steps, and the local cubic fit of the initial states smooths them; together about half a noise level.
    """
    data, _ = fly(repo_root / SCRIPT, repo_root, seed=3, end_time_s=20.0,
                  properties={"systems/sensors/noise-gain": 0.0})
    model = StaticModel("eftv", repo_root)
    result = replay(model, data, 40.0, ["elevator", "aileron"])
    # the roll rate gets 3 noise levels: the near-neutral roll mode (roll damping -0.14 1/s) integrates
    # the small input-filter error over each 5 s segment
    for column, bound in (("alpha_rad", 0.002), ("q_radps", 0.001), ("az_mps2", 0.02), ("p_radps", 0.003)):
        rms = np.sqrt(np.mean((data[column] - result.outputs[column]) ** 2))
        assert rms < bound, (column, rms)
