"""Candidate causes of a model mismatch, each a parameterised extension fitted to the
equation-error residuals of the six coefficients, and their comparison.

Every hypothesis predicts the coefficient residual ``r(t) = C_measured - C_model``
of all six coefficients as ``S(t) theta`` with a few physical parameters:

=====================  ======  ================================================================
hypothesis             kind    predicted residual
=====================  ======  ================================================================
aero increments        aero    sum of library terms (stepwise per coefficient, PSE)
control effectiveness  control (k - 1) * [C(x, delta) - C(x, 0)] (the control's own tables)
control time delay     control -tau * dC/ddelta * d(delta)/dt (first order in tau)
CG shift               mass    dCm = dx CN / c, dCn = dx CY / b (moments taken about the new CG)
sensor bias            sensor  -dC/ds * b (the model was evaluated at the biased reading)
sensor scale factor    sensor  -dC/ds * s (k - 1) / k, written (k - 1) to first order
=====================  ======  ================================================================

Each is fitted by weighted least squares over the stacked coefficients, with
standard errors corrected for coloured residuals (Morelli and Klein 1997): first
weighted by each coefficient's white-noise level, then (:func:`reweight`) refitted
with the effective noise level that the best first-pass candidate leaves. They are
compared by the Bayesian information criterion, summed over the coefficients on
each one's effective sample size; among hypotheses
whose BIC is within :data:`PARSIMONY_BIC` of the best, the one with fewer
parameters, then a single physical mechanism over aero increments, is preferred.
"""

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy import stats

from harness.diagnose.coefficients import COEFFICIENTS
from harness.ident.covariance import coloured_covariance
from harness.ident.stepwise import StepwiseRegression

PARSIMONY_BIC = 6.0  # "strong" evidence threshold of Kass and Raftery (1995)
MAX_LAG = 200  # residual autocorrelation kept to 200 samples (5 s at 40 Hz) in the coloured bounds


@dataclass
class Evidence:
    """What equation error measured, at every sample (rows are time).

    Attributes
    ----------
    residual : ndarray (N, 6)
        C_measured - C_model for CL, CD, CY, Cl, Cm, Cn.
    scale : ndarray (6,)
        Noise level of each residual (its weight is 1/scale^2).
    terms : pandas.DataFrame
        Library regressors (bias, alpha, ..., mach_alpha).
    d_alpha, d_beta : ndarray (N, 6)
        Model derivatives dC/dalpha, dC/dbeta [1/rad].
    d_control, contribution : dict of ndarray (N, 6)
        dC/ddelta [1/rad] and C(delta) - C(0) per control.
    control_rate : dict of ndarray (N,)
        d(delta)/dt [rad/s] per control.
    cn, cy : ndarray (N,)
        Measured normal- and side-force coefficients (body axes).
    span_m, chord_m : float
    sensors : dict of ndarray (N,)
        Measured alpha_rad and beta_rad.
    weight_scale : ndarray (6,), optional
        Noise level each coefficient is weighted with in the fits (default ``scale``);
        :func:`compare` sets it from the residual the best first-pass hypothesis leaves.
    """

    residual: np.ndarray
    scale: np.ndarray
    terms: pd.DataFrame
    d_alpha: np.ndarray
    d_beta: np.ndarray
    d_control: dict
    contribution: dict
    control_rate: dict
    cn: np.ndarray
    cy: np.ndarray
    span_m: float
    chord_m: float
    sensors: dict
    weight_scale: np.ndarray = None

    @property
    def n(self):
        return self.residual.shape[0]

    @property
    def weights(self):
        """Per-coefficient weights of the fits (1 / noise level)."""
        return 1.0 / (self.scale if self.weight_scale is None else self.weight_scale)


@dataclass
class Hypothesis:
    """One fitted candidate cause.

    Attributes
    ----------
    key : str
        Identifier, e.g. ``control_effectiveness:elevator``.
    kind : str
        aero, control, mass or sensor.
    params : list of str
    sensitivities : ndarray (N, 6, k)
    theta, std, std_white : ndarray (k,)
    rss, bic : float
    rss_each : ndarray (6,)
        Weighted residual sum of squares of each coefficient.
    explained : float
        Fraction of the weighted residual sum of squares it removes.
    detail : dict
        Kind-specific information (terms, control name, sensor channel).
    """

    key: str
    kind: str
    params: list
    sensitivities: np.ndarray
    detail: dict = field(default_factory=dict)
    theta: np.ndarray = None
    std: np.ndarray = None
    std_white: np.ndarray = None
    rss: float = np.nan
    rss_each: np.ndarray = None
    bic: float = np.nan
    explained: float = 0.0
    residual_after: np.ndarray = None

    @property
    def k(self):
        return len(self.params)


def effective_samples(residual):
    """Effective number of independent samples of a coloured series (Bartley's formula).

    ``N_eff = N / (1 + 2 sum_k rho_k)``, summed up to the first non-positive autocorrelation.
    """
    v = np.asarray(residual, dtype=float)
    v = v - v.mean()
    n = len(v)
    var = float(v @ v) / n
    if n < 4 or var == 0:
        return float(n)
    spectrum = np.fft.rfft(v, 2 * n)
    acf = np.fft.irfft(spectrum * np.conj(spectrum))[:n] / (n * var)
    total = 0.0
    for rho in acf[1:]:
        if rho <= 0:
            break
        total += rho
    return float(max(1.0, n / (1.0 + 2.0 * total)))


def fit(hypothesis, evidence, n_eff, coloured=True):
    """Weighted least squares of one hypothesis; fills theta, std, rss, bic, explained.

    ``coloured=False`` leaves ``std`` at the white-residual value (cheap: the ranking needs only the RSS);
    :func:`coloured_std` completes it for the hypotheses that are kept.
    """
    w = evidence.weights
    s = hypothesis.sensitivities * w[None, :, None]
    r = evidence.residual * w[None, :]
    a = s.reshape(-1, hypothesis.k)
    z = r.reshape(-1)
    rss0 = float(z @ z)
    theta, *_ = np.linalg.lstsq(a, z, rcond=None)
    after = r - s @ theta
    rss = float(np.sum(after**2))
    n_total = z.size
    sigma2 = rss / max(1, n_total - hypothesis.k)
    info = a.T @ a
    cov_white = sigma2 * np.linalg.pinv(info)
    hypothesis.theta = theta
    hypothesis.std_white = np.sqrt(np.diag(cov_white))
    hypothesis.std = hypothesis.std_white
    hypothesis._weighted = (s, after)
    if coloured:
        coloured_std(hypothesis)
    hypothesis.rss = rss
    hypothesis.explained = 1.0 - rss / rss0 if rss0 > 0 else 0.0
    hypothesis.rss_each = np.maximum(np.sum(after**2, axis=0), 1e-300)
    hypothesis.bic = n_eff * np.log(rss / n_total) + hypothesis.k * np.log(n_eff)
    hypothesis.residual_after = after / w[None, :]
    return hypothesis


def coloured_std(hypothesis):
    """Standard errors corrected for coloured residuals (Morelli and Klein 1997), never below the white ones."""
    s, after = hypothesis._weighted
    cov = coloured_covariance(s, after, max_lag=MAX_LAG)
    hypothesis.std = np.sqrt(np.maximum(np.diag(cov), hypothesis.std_white**2))
    return hypothesis


COLOURED_TOP = 8  # hypotheses (best BIC first) that get coloured-residual bounds


def _single(evidence, columns):
    """(N, 6, 1) sensitivities from a dict {coefficient: regressor}."""
    s = np.zeros((evidence.n, len(COEFFICIENTS), 1))
    for name, values in columns.items():
        s[:, COEFFICIENTS.index(name), 0] = values
    return s


def physical_hypotheses(evidence, controls):
    """The one-parameter physical candidates (control, mass, sensor)."""
    out = []
    for name in controls:
        out.append(Hypothesis(f"control_effectiveness:{name}", "control", [f"{name}_effectiveness_minus_1"],
                              evidence.contribution[name][:, :, None], {"control": name, "what": "effectiveness"}))
        out.append(Hypothesis(f"control_delay:{name}", "control", [f"{name}_delay_s"],
                              (-evidence.d_control[name] * evidence.control_rate[name][:, None])[:, :, None],
                              {"control": name, "what": "delay"}))
    out.append(Hypothesis("cg_shift", "mass", ["cg_shift_x_m"],
                          _single(evidence, {"Cm": evidence.cn / evidence.chord_m, "Cn": evidence.cy / evidence.span_m}),
                          {}))
    for sensor, deriv in (("alpha_rad", evidence.d_alpha), ("beta_rad", evidence.d_beta)):
        out.append(Hypothesis(f"sensor_bias:{sensor}", "sensor", [f"{sensor}_bias"], (-deriv)[:, :, None],
                              {"channel": sensor, "what": "bias"}))
        reading = evidence.sensors[sensor]
        out.append(Hypothesis(f"sensor_scale:{sensor}", "sensor", [f"{sensor}_scale_minus_1"],
                              (-deriv * reading[:, None])[:, :, None], {"channel": sensor, "what": "scale"}))
    return out


def aero_hypothesis(evidence, inflation, skip=()):
    """Stepwise regression (PSE, F to enter and exit scaled by the residual colour) per coefficient.

    Parameters
    ----------
    inflation : ndarray (6,)
        N / N_eff of each coefficient's residual: the F thresholds of 4 are multiplied by it,
        since a coloured residual overstates the information in the samples.
    """
    selected = []
    for j, name in enumerate(COEFFICIENTS):
        if name in skip:
            continue
        z = evidence.residual[:, j] / evidence.scale[j]
        f_crit = 4.0 * inflation[j]
        # PSE with the noise bound inflated the same way (Klein & Morelli 2006, eq. 5.94 with N_eff)
        sigma2 = float(np.var(z)) * inflation[j]
        model = StepwiseRegression(f_enter=f_crit, f_exit=f_crit, forced=(), criterion="pse", sigma2_max=sigma2)
        model.fit(evidence.terms, z)
        selected += [(name, term) for term in model.selected_]
    s = np.zeros((evidence.n, len(COEFFICIENTS), len(selected)))
    for k, (name, term) in enumerate(selected):
        s[:, COEFFICIENTS.index(name), k] = evidence.terms[term].to_numpy()
    params = [f"{name}:{term}" for name, term in selected]
    return Hypothesis("aero", "aero", params, s, {"terms": selected})


@dataclass
class Comparison:
    """Outcome of :func:`compare`: the ranked hypotheses and the significance of the best."""

    ranked: list
    winner: Hypothesis
    p_value: float
    n_eff: float
    n_eff_coefficients: np.ndarray


def with_background(mechanism, evidence, inflation, n_eff):
    """A physical mechanism plus the aero terms that the stepwise regression still finds after it.

    Equation error carries small systematic residuals of its own (reconstruction and filtering);
    every candidate gets the same freedom to absorb them, so that the comparison rests on what the
    mechanism explains.
    """
    # The background lives in the force coefficients only: equation error's own artefacts are there (errors
    # of the reconstructed alpha reach CL through the lift-curve slope), in every record, whatever the
    # cause. The moments must be explained by the mechanism (or left to the comparison with aero terms).
    moments = [COEFFICIENTS.index(c) for c in ("Cl", "Cm", "Cn")]
    acts = np.zeros(len(COEFFICIENTS), dtype=bool)
    acts[moments] = True
    rest = Evidence(**{**evidence.__dict__, "residual": mechanism.residual_after})
    background = aero_hypothesis(rest, inflation, skip=[COEFFICIENTS[j] for j in np.flatnonzero(acts)])
    combined = Hypothesis(mechanism.key, mechanism.kind, list(mechanism.params) + list(background.params),
                          np.concatenate([mechanism.sensitivities, background.sensitivities], axis=2),
                          {**mechanism.detail, "mechanism_params": list(mechanism.params),
                           "background": list(background.params)})
    return fit(combined, evidence, n_eff, coloured=False)


def reweight(candidates, reference, evidence, n_eff):
    """Second pass: weight and score every candidate by the noise that ``reference`` leaves.

    The first pass weights each coefficient by its white-noise level. Where a residual is coloured
    (equation error's CL artefact, differentiated coloured gyro noise: ten and three white-noise levels
    on ARES), that over-weights it: a mechanism acting on several coefficients is pulled by the worst
    of them, and one pooled RSS lets the largest unexplained residual drown a moment term. The residual
    of the best first-pass candidate gives each coefficient its effective noise level (RMS times the
    square root of N / N_eff) and its effective sample size; every candidate is refitted with those
    weights and scored by the sum of the coefficients' log-likelihoods, each on its own effective
    sample size (an unknown variance per coefficient, as in output error). The sample sizes come from
    the residual after the fit, not from the nominal one: the effect itself is a slow signal and would
    make the coefficient carrying it look like a handful of samples.

    Returns
    -------
    ndarray (6,)
        Effective sample size of each coefficient.
    """
    after = reference.residual_after
    n_each = np.array([effective_samples(after[:, j]) for j in range(len(COEFFICIENTS))])
    level = np.sqrt(np.mean(after**2, axis=0) * evidence.n / n_each)
    evidence.weight_scale = np.maximum(level, evidence.scale)
    for h in candidates:
        fit(h, evidence, n_eff, coloured=False)
        per_coefficient_bic(h, n_each, evidence.n)
    return n_each


def per_coefficient_bic(hypothesis, n_each, n):
    """BIC from the coefficients' own RSS and effective sample sizes ``n_each`` (6,), ``n`` samples each."""
    hypothesis.bic = float(np.sum(n_each * np.log(hypothesis.rss_each / n)) + hypothesis.k * np.log(np.sum(n_each)))
    return hypothesis


def compare(evidence, controls):
    """Fit every hypothesis and rank them by BIC (best first).

    Returns
    -------
    Comparison
        ``ranked`` best first by BIC (the caller applies the parsimony rule after its own
        pruning); ``p_value`` of the best one's F test against no change, on the effective sample size.
    """
    inflation = np.array([evidence.n / effective_samples(evidence.residual[:, j]) for j in range(len(COEFFICIENTS))])
    n_eff = float(evidence.residual.size / np.mean(inflation))
    candidates = []
    for mechanism in physical_hypotheses(evidence, controls):
        fit(mechanism, evidence, n_eff, coloured=False)
        candidates.append(with_background(mechanism, evidence, inflation, n_eff))
    aero = aero_hypothesis(evidence, inflation)
    if aero.k:
        aero.detail["mechanism_params"] = list(aero.params)
        candidates.append(fit(aero, evidence, n_eff, coloured=False))
    n_each = reweight(candidates, min(candidates, key=lambda h: h.bic), evidence, n_eff)
    ranked = sorted(candidates, key=lambda h: h.bic)
    for h in ranked[:COLOURED_TOP]:
        coloured_std(h)
    ranked = ranked[:COLOURED_TOP]
    best = ranked[0]
    total = float(np.sum((evidence.residual * evidence.weights) ** 2))
    gain = total - best.rss
    dof2 = max(1.0, n_eff - best.k)
    f_value = (gain / best.k) / (best.rss / evidence.residual.size) / (evidence.residual.size / n_eff)
    p_value = float(stats.f.sf(f_value, best.k, dof2))
    return Comparison(ranked, best, p_value, n_eff, n_each)
