"""Term library, stepwise regression, least squares and the coloured-residual correction.

True coefficients are drawn at random (seeded, printed on failure) so that no
test hard-codes the answer; every tolerance states its reason.
"""

import numpy as np
import pandas as pd
import pytest

from harness.errors import InputError
from harness.ident import EquationError, StepwiseRegression, TermLibrary, ordinary_least_squares


def _flight_like(rng, n=1200, dt=0.02):
    """Explanatory variables of a manoeuvre: smooth, partly correlated signals."""
    t = np.arange(n) * dt

    def smooth(scale):
        w = rng.normal(size=n + 50)
        k = np.exp(-0.5 * (np.arange(-25, 26) / 8.0) ** 2)
        return scale * np.convolve(w, k / k.sum(), mode="same")[25:-25] * 5

    alpha = 0.05 + smooth(0.04)
    elevator = smooth(0.03) - 0.3 * (alpha - 0.05)
    return pd.DataFrame({
        "time_s": t,
        "alpha_rad": alpha,
        "beta_rad": smooth(0.03),
        "mach": 0.6 + smooth(0.02),
        "phat": smooth(0.01),
        "qhat": smooth(0.01),
        "rhat": smooth(0.01),
        "elevator_rad": elevator,
        "aileron_rad": smooth(0.04),
        "rudder_rad": smooth(0.04),
    })


def test_term_library_columns_match_hand_computation():
    df = pd.DataFrame({"alpha_rad": [0.1, -0.2], "beta_rad": [-0.05, 0.02], "mach": [0.5, 0.8],
                       "phat": [0.01, 0.0], "qhat": [0.0, 0.02], "rhat": [0.03, 0.0],
                       "elevator_rad": [0.01, 0.02], "aileron_rad": [0.0, 0.1], "rudder_rad": [0.2, 0.0]})
    lib = TermLibrary(products=[("alpha", "elevator")])
    out = lib.transform(df)
    assert list(out.columns) == lib.names
    assert lib.names[:10] == ["bias", "alpha", "alpha2", "beta", "abs_beta", "phat", "qhat", "rhat",
                              "mach", "mach_alpha"]
    np.testing.assert_allclose(out["alpha2"], [0.01, 0.04])
    np.testing.assert_allclose(out["abs_beta"], [0.05, 0.02])
    np.testing.assert_allclose(out["mach_alpha"], [0.05, -0.16])
    np.testing.assert_allclose(out["alpha*elevator"], [0.001, -0.004])
    np.testing.assert_allclose(out["rudder"], [0.2, 0.0])
    np.testing.assert_allclose(out["bias"], [1.0, 1.0])


def test_term_library_missing_column_is_one_line_error():
    with pytest.raises(InputError, match="missing column.*elevator_rad") as err:
        TermLibrary(terms=["bias", "alpha"], controls=["elevator"]).transform(pd.DataFrame({"alpha_rad": [0.1]}))
    assert "\n" not in str(err.value)
    with pytest.raises(InputError):
        TermLibrary(terms=["gamma"])


@pytest.mark.parametrize("seed", [11, 12, 13])
def test_stepwise_selects_true_terms_and_rejects_spurious(seed):
    rng = np.random.default_rng(seed)
    df = _flight_like(rng)
    lib = TermLibrary()
    phi = lib.transform(df)
    candidates = [n for n in lib.names if n != "bias"]
    true_terms = list(rng.choice(candidates, size=3, replace=False))
    coef = {t: rng.choice([-1, 1]) * rng.uniform(0.5, 2.0) / phi[t].std() * 0.01 for t in true_terms}
    coef["bias"] = rng.uniform(-0.02, 0.02)
    signal = sum(c * phi[t] for t, c in coef.items())
    noise_std = 0.1 * np.std(signal - coef["bias"])
    z = signal + rng.normal(0.0, noise_std, len(df))
    sw = StepwiseRegression().fit(phi, z)
    info = f"seed {seed}: true {coef}, selected {sw.selected_}, history {sw.history_}"
    assert sorted(sw.selected_) == sorted(true_terms + ["bias"]), info
    for t, c in coef.items():
        # the estimate is unbiased with the reported standard error (white noise): 3 sigma
        assert abs(sw.coef_[t] - c) < 3 * sw.std_[t], info
    # PSE decreases along the accepted entries, ends at its minimum
    assert sw.pse_ == pytest.approx(min(sw.pse_history_))
    assert 0.95 < sw.r2_ <= 1.0  # noise is 10 % of the signal: R^2 ~ 0.99
    for t in sw.selected_:
        if t != "bias":
            assert sw.f_values_[t] > 4.0


def test_stepwise_null_selects_only_forced_bias():
    rng = np.random.default_rng(5)
    phi = TermLibrary().transform(_flight_like(rng))
    z = 0.01 + rng.normal(0.0, 1e-3, len(phi))
    sw = StepwiseRegression().fit(phi, z)
    assert sw.selected_ == ["bias"], sw.history_
    assert abs(sw.coef_["bias"] - 0.01) < 3 * sw.std_["bias"]


def test_forced_term_must_exist():
    with pytest.raises(InputError, match="forced"):
        StepwiseRegression(forced=["bias"]).fit(pd.DataFrame({"alpha": [1.0, 2.0, 3.0]}), [1.0, 2.0, 3.0])


def test_ordinary_least_squares_against_closed_form():
    rng = np.random.default_rng(21)
    x = np.column_stack([np.ones(200), rng.normal(size=200), rng.normal(size=200)])
    theta = rng.normal(size=3)
    z = x @ theta + rng.normal(0, 0.1, 200)
    res = ordinary_least_squares(x, z, names=["bias", "a", "b"])
    # closed form (X'X)^-1 X'z and s^2 (X'X)^-1 computed here independently
    xtx = x.T @ x
    est = np.linalg.solve(xtx, x.T @ z)
    s2 = np.sum((z - x @ est) ** 2) / (200 - 3)
    np.testing.assert_allclose(res.coef, est, rtol=1e-10)
    np.testing.assert_allclose(res.std, np.sqrt(np.diag(s2 * np.linalg.inv(xtx))), rtol=1e-10)
    assert np.all(np.abs(res.coef - theta) < 3 * res.std)


def test_equation_error_estimator_pattern():
    rng = np.random.default_rng(3)
    df = _flight_like(rng)
    lib = TermLibrary(terms=["bias", "alpha", "alpha2", "qhat"], controls=["elevator"])
    truth = {"bias": rng.uniform(-0.05, 0.05), "alpha": -rng.uniform(0.3, 1.5), "elevator": -rng.uniform(0.5, 2)}
    z = truth["bias"] + truth["alpha"] * df.alpha_rad + truth["elevator"] * df.elevator_rad
    z = z + rng.normal(0, 2e-3, len(df))
    ee = EquationError(lib)
    assert ee.fit(df, z) is ee
    assert sorted(ee.selected_) == sorted(truth)
    for t, c in truth.items():
        assert abs(ee.coef_[t] - c) < 3 * ee.std_[t]
    ols = EquationError(lib, selector="all").fit(df, z)
    assert ols.selected_ == lib.names
    np.testing.assert_allclose(ee.predict(df), z, atol=5 * 2e-3)


def test_coloured_residual_correction_matches_true_noise_covariance():
    """With AR(1) residuals, the corrected standard error tracks the exact
    covariance (X'X)^-1 X' Sigma X (X'X)^-1 built from the known noise
    correlation; the white-noise formula underestimates it."""
    rng = np.random.default_rng(8)
    n, rho, sigma = 1500, 0.95, 1e-3
    df = _flight_like(rng, n=n)
    x = np.column_stack([np.ones(n), df.alpha_rad, df.elevator_rad])
    e = rng.normal(0, sigma, n)
    v = np.empty(n)
    v[0] = e[0] / np.sqrt(1 - rho**2)
    for i in range(1, n):
        v[i] = rho * v[i - 1] + e[i]
    theta = np.array([0.01, -0.8, -1.2])
    z = x @ theta + v
    res = ordinary_least_squares(x, z, coloured=True)
    lags = np.abs(np.subtract.outer(np.arange(n), np.arange(n)))
    big_sigma = sigma**2 / (1 - rho**2) * rho**lags
    xtx_inv = np.linalg.inv(x.T @ x)
    exact = np.sqrt(np.diag(xtx_inv @ x.T @ big_sigma @ x @ xtx_inv))
    assert np.all(res.std_coloured > 2.0 * res.std)  # rho = 0.95: white formula far too small
    # one noise record estimates the autocorrelation: agreement within a factor 1.6
    ratio = res.std_coloured / exact
    assert np.all((ratio > 1 / 1.6) & (ratio < 1.6)), ratio
    # with white residuals the correction changes little
    res_w = ordinary_least_squares(x, x @ theta + e, coloured=True)
    assert np.all(np.abs(res_w.std_coloured / res_w.std - 1) < 0.5)


def test_coloured_covariance_against_double_sum_with_segments():
    """The FFT evaluation equals the literal double sum of Morelli & Klein's
    formula, with the autocorrelation pooled within two separate segments."""
    from harness.ident.covariance import coloured_covariance

    rng = np.random.default_rng(4)
    n, ny, npar = 50, 2, 3
    s = rng.normal(size=(n, ny, npar))
    v = rng.normal(size=(n, ny))
    w = np.diag(rng.uniform(0.5, 2.0, ny))
    segs = [(0, 20), (20, 50)]
    r = {}
    for a0, a1 in segs:
        for i in range(a0, a1):
            for j in range(a0, a1):
                r[i - j] = r.get(i - j, 0.0) + np.outer(v[i], v[j]) / n
    middle = sum(s[i].T @ w @ r[i - j] @ w @ s[j] for a0, a1 in segs for i in range(a0, a1) for j in range(a0, a1))
    m_inv = np.linalg.inv(sum(s[i].T @ w @ s[i] for i in range(n)))
    np.testing.assert_allclose(coloured_covariance(s, v, w, segments=[20, 30]), m_inv @ middle @ m_inv,
                               rtol=1e-9, atol=1e-14)


@pytest.mark.parametrize("max_lag", [0, 3, 25])
def test_coloured_covariance_against_double_sum_with_a_lag_limit(max_lag):
    """With a lag limit, the double sum keeps |i - j| <= max_lag (one segment longer than the limit,
    one shorter); the autocorrelation is pooled within the segments over the same lags."""
    from harness.ident.covariance import coloured_covariance

    rng = np.random.default_rng(5)
    n, ny, npar = 61, 3, 2
    s = rng.normal(size=(n, ny, npar))
    v = rng.normal(size=(n, ny))
    segs = [(0, 8), (8, 61)]
    r = {}
    for a0, a1 in segs:
        for i in range(a0, a1):
            for j in range(a0, a1):
                if abs(i - j) <= max_lag:
                    r[i - j] = r.get(i - j, 0.0) + np.outer(v[i], v[j]) / n
    middle = sum(s[i].T @ r[i - j] @ s[j] for a0, a1 in segs for i in range(a0, a1) for j in range(a0, a1)
                 if abs(i - j) <= max_lag)
    m_inv = np.linalg.inv(sum(s[i].T @ s[i] for i in range(n)))
    np.testing.assert_allclose(coloured_covariance(s, v, max_lag=max_lag, segments=[8, 53]), m_inv @ middle @ m_inv,
                               rtol=1e-9, atol=1e-14)
