"""The record's own noise floor (harness.diagnose.noise.record_noise) and what remains after the causes
(harness.diagnose.lack_of_fit), against closed forms on synthetic records of known noise."""

import numpy as np
import pandas as pd
import pytest
from scipy.signal import butter, sosfilt, sosfreqz

from harness.diagnose.lack_of_fit import explained_share, remaining_block
from harness.diagnose.noise import NOISE_CUTOFF_HZ, NOISE_ORDER, channel_noise, record_noise
from harness.diagnose.signals import noise_std
from harness.diagnose.significance import TestLevel

N = 20_000
# asymptotic standard deviation of the median-absolute-deviation scale estimate of n Gaussian samples,
# relative to sigma: sqrt(1 / (2 n 0.3675)), 0.3675 its efficiency (Huber and Ronchetti 2009, Robust
# Statistics, 2nd ed., Wiley, sec. 5.5)
MAD_REL_STD = 1.166 / np.sqrt(N)


def _smooth_signal(t):
    """A flight-like response: content in the 0.2-2 Hz excitation band only."""
    return 0.1 * np.sin(2 * np.pi * 0.3 * t) + 0.05 * np.sin(2 * np.pi * 1.1 * t + 0.4) + 0.02 * np.sin(2 * np.pi * 1.9 * t)


@pytest.mark.parametrize("rate_hz", [20.0, 50.0, 100.0])
def test_record_noise_of_white_noise_is_its_level(rate_hz):
    rng = np.random.default_rng(int(rate_hz))
    t = np.arange(N) / rate_hz
    sigma = 1e-3
    estimate = record_noise(_smooth_signal(t) + rng.normal(0.0, sigma, N), rate_hz)
    assert abs(estimate / sigma - 1.0) < 4 * MAD_REL_STD, estimate


def _response(sos, rate_hz):
    f, h = sosfreqz(sos, worN=1 << 15, fs=rate_hz)
    return f, np.abs(h) ** 2


def test_record_noise_sees_noise_low_passed_before_sampling():
    """Noise that an anti-alias filter shaped (8th-order Butterworth at 10 Hz, 100 Hz samples, as a data system
    might): third differences see almost none of it; the smoothing residual sees the 6-10 Hz band, its expected
    value in closed form from the filters' responses (a linear filter of Gaussian noise is Gaussian)."""
    rate_hz, sigma = 100.0, 1e-3
    rng = np.random.default_rng(7)
    pre = butter(8, 10.0, fs=rate_hz, output="sos")
    noise = sosfilt(pre, rng.normal(0.0, sigma, N + 2000))[2000:]
    t = np.arange(N) / rate_hz
    x = _smooth_signal(t) + noise
    f, g2 = _response(pre, rate_hz)
    _, h2 = _response(butter(NOISE_ORDER, NOISE_CUTOFF_HZ, fs=rate_hz, output="sos"), rate_hz)
    keep = (1.0 - h2) ** 2
    expected = sigma * np.sqrt(np.mean(keep * g2) / np.mean(keep))
    d3 = (2 * np.sin(np.pi * f / rate_hz)) ** 6  # power response of the third difference
    expected_d3 = sigma * np.sqrt(np.mean(d3 * g2) / 20.0)
    assert abs(record_noise(x, rate_hz) / expected - 1.0) < 6 * MAD_REL_STD
    # the point: the record's floor is several times what third differences see (in closed form, and measured;
    # the measured third differences also hold some of the signal's own at 1.1-1.9 Hz)
    assert expected > 3 * expected_d3 and record_noise(x, rate_hz) > 3 * noise_std(x)


def test_channel_noise_keeps_documented_levels():
    """A documented channel keeps max(third differences, documented), a replay input its third differences: the
    record noise enters neither."""
    rate_hz, sigma = 50.0, 1e-3
    rng = np.random.default_rng(3)
    t = np.arange(4000) / rate_hz
    pre = butter(8, 8.0, fs=rate_hz, output="sos")
    coloured = sosfilt(pre, rng.normal(0.0, sigma, len(t)))
    data = pd.DataFrame({"time_s": t, "alpha_rad": _smooth_signal(t) + coloured,
                         "beta_rad": _smooth_signal(t) + coloured, "elevator_rad": _smooth_signal(t) + coloured})
    level = channel_noise(data, {"alpha_rad": (2e-5, 0.0)}, inputs=["elevator_rad"])
    assert level["alpha_rad"] == max(noise_std(data["alpha_rad"]), 2e-5)
    assert level["elevator_rad"] == noise_std(data["elevator_rad"])
    assert level["beta_rad"] == pytest.approx(record_noise(data["beta_rad"], rate_hz), rel=1e-9)  # rate from time_s
    assert level["beta_rad"] > 3 * noise_std(data["beta_rad"])


def test_explained_share_closed_form():
    assert explained_share(5.0, 1.0, 1.0) == 1.0
    assert explained_share(5.0, 3.0, 1.0) == pytest.approx(1 - (9 - 1) / (25 - 1))
    assert explained_share(2.0, 3.0, 1.0) == pytest.approx(1 - 8 / 3)  # worse: negative
    assert explained_share(1.0, 0.5, 1.0) is None  # at the floor: nothing to explain


def test_remaining_names_the_modelled_effect_and_reports_the_other_channel():
    """Two effects, one modelled: channel a's effect is in the extended replay, channel b's (another form) is in
    neither. The block keeps the causes, calls a explained and b remaining, with b's ratio and share in closed form."""
    rate_hz, sigma, amp_a, amp_b = 50.0, 1e-3, 0.02, 0.01
    rng = np.random.default_rng(11)
    t = np.arange(N) / rate_hz
    effect_a = amp_a * np.sin(2 * np.pi * 0.7 * t)
    effect_b = amp_b * np.sign(np.sin(2 * np.pi * 0.2 * t))  # a square wave, RMS amp_b
    data = pd.DataFrame({"time_s": t, "a": effect_a + rng.normal(0, sigma, N), "b": effect_b + rng.normal(0, sigma, N)})
    nominal = np.zeros((N, 2))
    extended = np.column_stack([effect_a, np.zeros(N)])
    cause = {"kind": "aero", "summary": "the modelled effect"}
    block = remaining_block(data, nominal, extended, ["a", "b"], np.array([sigma, sigma]), TestLevel(0.01),
                            acted=["a"], causes=[cause], named=True)
    assert block["lack_of_fit"] and block["remaining"] == ["b"] and block["explained_by"] == [cause]
    a, b = block["channels"]["a"], block["channels"]["b"]
    assert not a["significant"] and a["acted"] and not b["acted"]
    # a: the residual is the noise alone; its mean square sigma^2 (1 +- sqrt(2/N)) against amp_a^2 / 2 of error
    assert a["explained_share"] == pytest.approx(1.0, abs=4 * np.sqrt(2 / N) * sigma**2 / (amp_a**2 / 2))
    assert a["ratio_extended"] == pytest.approx(1.0, abs=4 / np.sqrt(2 * N))
    # b: untouched, its ratio sqrt(amp_b^2 + sigma^2) / sigma, nothing explained
    assert b["ratio_extended"] == pytest.approx(np.hypot(amp_b, sigma) / sigma, rel=4 / np.sqrt(2 * N))
    assert b["explained_share"] == 0.0 and b["ratio_nominal"] == b["ratio_extended"]
    assert "b " in block["sentence"] and "not acted on" in block["sentence"]


def test_nothing_remains_when_the_causes_explain_every_channel():
    rate_hz, sigma = 50.0, 1e-3
    rng = np.random.default_rng(5)
    t = np.arange(N) / rate_hz
    effect = 0.01 * np.sin(2 * np.pi * 0.5 * t)
    data = pd.DataFrame({"time_s": t, "a": effect + rng.normal(0, sigma, N)})
    block = remaining_block(data, np.zeros((N, 1)), effect[:, None], ["a"], np.array([sigma]), TestLevel(0.01),
                            acted=["a"])
    assert not block["lack_of_fit"] and block["remaining"] == []


def test_report_keeps_causes_that_explain_in_part_with_their_gain():
    """report.py's block: causes that leave lack of fit where they act (not named) are shown under remaining, with
    their estimates, bounds, equation-error estimates and validation gain; named causes get no second gain."""
    from types import SimpleNamespace

    from harness.diagnose.cause import Cause
    from harness.diagnose.report import _remaining

    rate_hz, sigma = 50.0, 1e-3
    rng = np.random.default_rng(2)
    t = np.arange(4000) / rate_hz
    effect = 0.01 * np.sin(2 * np.pi * 0.5 * t)
    data = pd.DataFrame({"time_s": t, "alpha_rad": effect + 0.005 * np.sin(2 * np.pi * 0.1 * t) + rng.normal(0, sigma, len(t))})
    start = Cause("sensor_bias", {"alpha_rad_bias": 0.0}, channel="alpha_rad")
    ee = start.with_estimates({"alpha_rad_bias": 0.011}, {"alpha_rad_bias": 0.001})
    oe = start.with_estimates({"alpha_rad_bias": 0.010}, {"alpha_rad_bias": 0.0002})
    records = SimpleNamespace(estimation=data, channels=["alpha_rad"])
    mismatch = SimpleNamespace(replayed=np.zeros((len(t), 1)), floor=np.array([sigma]))
    refinement = SimpleNamespace(causes=[oe], replayed=effect[:, None], after={"alpha_rad": {}}, acted=["alpha_rad"],
                                 method="output error")
    selection = SimpleNamespace(causes=[ee])
    gain = SimpleNamespace(block={"channels": {}, "excited_channels": ["alpha_rad"]})
    for named in (False, True):
        report = {}
        _remaining(report, records, mismatch, selection, refinement, TestLevel(0.01), gain if not named else None, named)
        block = report["remaining"]
        assert block["named"] is named and block["remaining"] == ["alpha_rad"]  # the 0.1 Hz part is not modelled
        cause = block["explained_by"][0]
        assert cause["parameters"]["alpha_rad_bias"] == [0.010, 0.0002]
        assert cause["equation_error_estimate"]["alpha_rad_bias"] == [0.011, 0.001]
        assert ("gain" in block) is (not named)
