"""Bias-compensated least squares of the candidate fits (errors in the reconstructed angles)."""

import numpy as np
import pandas as pd
import pytest

from harness.diagnose.coefficients import COEFFICIENTS
from harness.diagnose.evidence import Evidence
from harness.diagnose.hypotheses import aero_term, fit

CL = COEFFICIENTS.index("Cl")


def _null_evidence(rng, n=4000, beta_std=2e-4, noise_std=2e-4, cl_beta=-0.03, delta=0.0):
    """A null record in closed form: the true sideslip b, the reconstructed one b + e; the measured Cl is
    (cl_beta + delta) b, the model's cl_beta (b + e), so the residual is delta b - cl_beta e."""
    b = beta_std * rng.standard_normal(n)
    e = noise_std * rng.standard_normal(n)
    residual = np.zeros((n, len(COEFFICIENTS)))
    residual[:, CL] = delta * b - cl_beta * e
    d_beta = np.zeros((n, len(COEFFICIENTS)))
    d_beta[:, CL] = cl_beta
    zeros = np.zeros((n, len(COEFFICIENTS)))
    noise = {"beta_rad": {"filtered": noise_std**2, "raw": noise_std**2, "cross": noise_std**2},
             "alpha_rad": {"filtered": 0.0, "raw": 0.0, "cross": 0.0}}
    return Evidence(residual=residual, scale=np.ones(len(COEFFICIENTS)), terms=pd.DataFrame({"beta": b + e}),
                    d_alpha=zeros, d_beta=d_beta, d_control={}, contribution={}, control_rate={}, cn=np.zeros(n),
                    cy=np.zeros(n), span_m=1.0, chord_m=1.0, sensors={"beta_rad": b + e}, rate_hz=40.0,
                    angle_noise=noise)


@pytest.mark.parametrize("delta", [0.0, 0.01])
def test_compensated_fit_is_unbiased_where_least_squares_is_not(delta):
    rng = np.random.default_rng(3)
    cl_beta, beta_std, noise_std = -0.03, 2e-4, 2e-4
    plain, compensated = [], []
    for _ in range(40):
        evidence = _null_evidence(rng, beta_std=beta_std, noise_std=noise_std, cl_beta=cl_beta, delta=delta)
        h = fit(aero_term(evidence, "Cl", "beta"), evidence, coloured=False)
        compensated.append(h.theta[0])
        x, y = evidence.terms["beta"].to_numpy(), evidence.residual[:, CL]
        plain.append(float(x @ y / (x @ x)))
    share = noise_std**2 / (beta_std**2 + noise_std**2)
    # closed form of plain least squares: delta attenuated, plus -cl_beta times the noise share
    assert np.mean(plain) == pytest.approx(delta * (1 - share) - cl_beta * share, abs=1e-3)
    assert np.mean(compensated) == pytest.approx(delta, abs=1.5e-3)
    assert abs(np.mean(compensated) - delta) < 0.1 * abs(np.mean(plain) - delta)


def test_without_angle_noise_the_fit_is_plain_least_squares():
    rng = np.random.default_rng(4)
    evidence = _null_evidence(rng)
    evidence.angle_noise = None
    h = fit(aero_term(evidence, "Cl", "beta"), evidence, coloured=False)
    x, y = evidence.terms["beta"].to_numpy(), evidence.residual[:, CL]
    assert h.theta[0] == pytest.approx(x @ y / (x @ x), rel=1e-9)


def _aileron_evidence(rng, n=4000, delta_std=4e-4, noise_std=2e-4, cl_da=0.06, loss=-0.1):
    """A record in closed form with a noisy aileron pick-off: the true position d, the measured d + n; the
    measured Cl is (1 + loss) cl_da d, the model's cl_da (d + n), so the residual is loss cl_da d - cl_da n."""
    d = delta_std * rng.standard_normal(n)
    e = noise_std * rng.standard_normal(n)
    residual = np.zeros((n, len(COEFFICIENTS)))
    residual[:, CL] = loss * cl_da * d - cl_da * e
    slope = np.zeros((n, len(COEFFICIENTS)))
    slope[:, CL] = cl_da
    zeros = np.zeros((n, len(COEFFICIENTS)))
    noise = {"aileron_rad": {"filtered": noise_std**2, "raw": noise_std**2, "cross": noise_std**2}}
    return Evidence(residual=residual, scale=np.ones(len(COEFFICIENTS)), terms=pd.DataFrame({"aileron": d + e}),
                    d_alpha=zeros, d_beta=zeros, d_control={"aileron": slope},
                    contribution={"aileron": slope * (d + e)[:, None]}, control_rate={"aileron": np.zeros(n)},
                    cn=np.zeros(n), cy=np.zeros(n), span_m=1.0, chord_m=1.0,
                    sensors={"alpha_rad": np.zeros(n), "beta_rad": np.zeros(n)}, rate_hz=40.0, angle_noise=noise)


def test_a_noisy_surface_pick_off_is_compensated_in_effectiveness_and_its_library_term():
    from harness.diagnose.hypotheses import physical_candidates

    rng = np.random.default_rng(5)
    loss, delta_std, noise_std, cl_da = -0.1, 4e-4, 2e-4, 0.06
    share = noise_std**2 / (delta_std**2 + noise_std**2)
    plain, effectiveness, term = [], [], []
    for _ in range(40):
        evidence = _aileron_evidence(rng, delta_std=delta_std, noise_std=noise_std, cl_da=cl_da, loss=loss)
        mechanism = [h for h in physical_candidates(evidence, ["aileron"]) if h.cause.kind == "control_effectiveness"][0]
        effectiveness.append(fit(mechanism, evidence, coloured=False).theta[0])
        term.append(fit(aero_term(evidence, "Cl", "aileron"), evidence, coloured=False).theta[0])
        x, y = evidence.contribution["aileron"][:, CL], evidence.residual[:, CL]
        plain.append(float(x @ y / (x @ x)))
    # plain least squares: the loss attenuated, and minus the whole noise share (closed form)
    assert np.mean(plain) == pytest.approx(loss * (1 - share) - share, abs=5e-3)
    assert np.mean(effectiveness) == pytest.approx(loss, abs=5e-3)
    assert np.mean(term) == pytest.approx(loss * cl_da, abs=5e-3 * cl_da)


def test_surface_noise_is_the_filtered_mean_square_of_white_pick_off_noise():
    from harness.diagnose.evidence import surface_noise
    from harness.diagnose.signals import smooth

    rng = np.random.default_rng(6)
    n, sigma, rate_hz = 40_000, 2e-4, 40.0
    noise = sigma * rng.standard_normal(n)
    data = pd.DataFrame({"aileron_rad": noise})
    got = surface_noise(data, rate_hz, ["aileron"])["aileron_rad"]
    filtered = smooth(noise, rate_hz)
    inner = slice(200, n - 200)  # the filter's ends left out, as the evidence does
    # 40 000 samples: the sample mean squares are within a few per cent of their expectations
    assert got["raw"] == pytest.approx(np.mean(noise[inner] ** 2), rel=0.05)
    assert got["filtered"] == pytest.approx(np.mean(filtered[inner] ** 2), rel=0.08)
    assert got["cross"] == pytest.approx(np.mean((noise * filtered)[inner]), rel=0.08)
