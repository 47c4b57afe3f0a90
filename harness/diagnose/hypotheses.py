"""Stage 5 of the diagnosis: the candidate causes, each fitted to the equation-error residual.

Every candidate is one :class:`harness.diagnose.cause.Cause` with one parameter; it predicts the
coefficient residual ``r(t) = C_measured - C_model`` of all six coefficients as ``S(t) theta``:

=====================  ================================================================
cause kind             predicted residual
=====================  ================================================================
aero                   a library term of one coefficient (those a stepwise regression picks)
control_effectiveness  (k - 1) * [C(x, delta) - C(x, 0)] (the control's own tables)
control_delay          -tau * dC/ddelta * d(delta)/dt (first order in tau)
cg_shift               dCm = dx CN / c, dCn = dx CY / b (moments taken about the new CG)
sensor_bias            -dC/ds * b (the model was evaluated at the biased reading)
sensor_scale           -dC/ds * s (k - 1) / k, written (k - 1) to first order
=====================  ================================================================

Each is fitted by weighted least squares over the stacked coefficients, each coefficient weighted
by its effective noise level (the residual the best first-pass candidate leaves, times the square
root of N / N_eff), with standard errors corrected for coloured residuals (Morelli and Klein 1997).

Errors in the variables. The model is evaluated at the reconstructed angles, whose error ``e``
(the sensor noise through the reconstruction) enters the residual as ``-dC/ds e`` and, for a
candidate built from the angle itself (the library's alpha and beta terms, a sensor scale), the
regressor as ``D e``. Plain least squares is then biased: on the EFTV, whose sideslip excursions
(0.0002 rad) are as small as the reconstruction's error, Cl:beta and Cn:beta came out at half
their modelled values with the opposite sign on every null record. The fits are bias-compensated
least squares (Klein and Morelli 2006, sec. 5.6; Söderström, "Errors-in-variables methods in
system identification", Automatica 43, 2007): with ``m2`` the mean square of ``e`` from
:func:`harness.diagnose.evidence.angle_noise`,

    theta = (A'A - m2 sum D'D)^-1 (A'z + m2 sum D' dC/ds),

which is unbiased to first order in ``m2``; its covariance is the coloured one with the same
compensated information matrix, plus the scatter of the compensation over the noise replicas (the
record's own error realises ``m2`` only approximately: a slow error has few effective samples).
A candidate goes on to the selection when its parameter differs from zero at the test level
(two-sided, coloured bounds; Holm over all candidates). Equation error carries small systematic
residuals of its own (reconstruction, filtering), so this is a screen, not the decision: the
selection (:mod:`harness.diagnose.selection`) tests each candidate on the replayed outputs.
"""

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from harness.diagnose.cause import Cause, outside_physical_range, parameter_name
from harness.diagnose.coefficients import COEFFICIENTS
from harness.diagnose.significance import detectable, effective_samples, holm
from harness.ident.covariance import coloured_covariance

__all__ = ["Hypothesis", "Candidates", "propose", "rescreen", "fit", "joint_fit", "detectability",
           "noise_correction", "MAX_LAG_S"]

MAX_LAG_S = 5.0  # residual autocorrelation kept to 5 s in the coloured bounds
MOMENTS = [COEFFICIENTS.index(c) for c in ("Cl", "Cm", "Cn")]


@dataclass(frozen=True)
class OneCoefficient:
    """A design (N, 6, 1) that is zero but in one coefficient, held as that column only: a library term's
    sensitivity and noise design (34 of the 45 candidates; held dense, they took 160 MB on a 30-minute
    record).

    Attributes
    ----------
    column : int
        The coefficient's index in :data:`harness.diagnose.coefficients.COEFFICIENTS`.
    values : ndarray (N,)
    """

    column: int
    values: np.ndarray

    def dense(self):
        """The (N, 6, 1) array."""
        out = np.zeros((len(self.values), len(COEFFICIENTS), 1))
        out[:, self.column, 0] = self.values
        return out


def dense(design):
    """A design as its (N, 6, k) array (:class:`OneCoefficient` expanded)."""
    return design.dense() if isinstance(design, OneCoefficient) else design


@dataclass
class Hypothesis:
    """One candidate cause and its equation-error fit.

    Attributes
    ----------
    cause : Cause
        The cause, with its equation-error estimate and standard error.
    design : ndarray (N, 6, k) or OneCoefficient
        Predicted coefficient residual per unit of each parameter, as held (:attr:`sensitivities` gives
        the array).
    theta, std, std_white : ndarray (k,)
    rss_each : ndarray (6,)
        Weighted residual sum of squares of each coefficient after the fit.
    explained : float
        Fraction of the weighted residual sum of squares it removes.
    z, p_value : float
        Its parameter's estimate over its coloured standard error, and the two-sided p-value.
    """

    cause: Cause
    design: object
    theta: np.ndarray = None
    std: np.ndarray = None
    std_white: np.ndarray = None
    rss_each: np.ndarray = None
    explained: float = 0.0
    z: float = 0.0
    p_value: float = 1.0
    noise_design: list = field(default_factory=list)
    """``[(angle, D, regressor)]``: how the regressors move with the error of a reconstructed angle
    (``D`` (N, 6, k) per unit error, or a :class:`OneCoefficient`; ``regressor`` "filtered" or "raw", whether
    they pass the filter)."""

    @property
    def sensitivities(self):
        """ndarray (N, 6, k): the design as an array."""
        return dense(self.design)

    @property
    def coefficients(self):
        """Names of the coefficients the cause acts on: those whose sensitivity is not zero throughout."""
        if isinstance(self.design, OneCoefficient):
            return (COEFFICIENTS[self.design.column],)
        acted = np.any(self.design != 0, axis=(0, 2))
        return tuple(c for c, a in zip(COEFFICIENTS, acted) if a)

    @property
    def params(self):
        return list(self.cause.values)

    @property
    def k(self):
        return len(self.params)

    @property
    def key(self):
        return self.cause.label if self.cause.kind != "aero" else f"aero:{self.params[0]}"

    def residual_left(self, evidence):
        """The coefficient residual (N, 6) of ``evidence`` that the fitted parameters leave (computed when
        asked: a copy per candidate holds 3.5 MB on a 30-minute record, and only the best's is used)."""
        return evidence.residual - self.sensitivities @ self.theta


@dataclass
class Candidates:
    """What the candidate stage hands to the selection.

    Attributes
    ----------
    screened : list of Hypothesis
        Candidates whose parameter differs from zero at the test level, best (largest |z|) first.
    rejected : list of Hypothesis
        The others.
    pool : list of Hypothesis
        Every candidate in the order they were built (the selection screens them again on the residual its
        causes leave, :func:`rescreen`).
    evidence : harness.diagnose.evidence.Evidence
        The evidence with the weights the fits used.
    n_each : ndarray (6,)
        Effective sample size of each coefficient's residual.
    """

    screened: list
    rejected: list
    evidence: object
    n_each: np.ndarray
    level: object = None
    pool: list = field(default_factory=list)
    notes: list = field(default_factory=list)  # screened candidates outside their physical range: label, summary, reason


def _max_lag(evidence):
    return max(1, int(round(MAX_LAG_S * evidence.rate_hz)))


NOISE_SHARE_MAX = 0.9  # the compensation removes at most this share of a regressor's power


def _noise_jacobian(evidence, source):
    """dC/d(source) [1/rad] (N, 6) of the model evaluation: a reconstructed angle's, or a surface's
    (``"<control>_rad"``) whose measured position the model was evaluated at."""
    if source == "alpha_rad":
        return evidence.d_alpha
    if source == "beta_rad":
        return evidence.d_beta
    return evidence.d_control[source[:-len("_rad")]]


def noise_correction(noise_design, k, evidence):
    """``(C2, C1)``: what the errors of the reconstructed angles and the surface readings add, in
    expectation, to ``A'A`` and take from ``A'z`` of a weighted fit of ``k`` parameters whose regressors
    move with them as ``noise_design`` says (:attr:`Hypothesis.noise_design`); zero without a design or
    without :attr:`Evidence.angle_noise`."""
    c2, c1 = np.zeros((k, k)), np.zeros(k)
    noise = evidence.angle_noise or {}
    w2 = evidence.weights**2
    for angle, d, regressor in noise_design:
        if angle not in noise:
            continue
        m2 = noise[angle]["filtered" if regressor == "filtered" else "raw"]
        m1 = noise[angle]["filtered" if regressor == "filtered" else "cross"]
        jac = _noise_jacobian(evidence, angle)
        d = dense(d)
        c2 += m2 * np.einsum("tjk,tjl,j->kl", d, d, w2)
        c1 += m1 * np.einsum("tjk,tj,j->k", d, jac, w2)
    return c2, c1


def compensation_scatter(hypothesis, evidence, theta):
    """Covariance (k, k) of ``C1 - C2 theta`` about its expectation over the noise replicas of
    :func:`harness.diagnose.evidence.angle_noise`: the compensation removes the angle error's mean square,
    the record's own realisation differs from it (a few effective samples of a slow error), and the
    coloured bound, which holds the regressors fixed, does not see that (zero without replicas)."""
    k = hypothesis.k
    noise = evidence.angle_noise or {}
    w2 = evidence.weights**2
    terms = []
    for angle, d, regressor in hypothesis.noise_design:
        replicas = (noise.get(angle) or {}).get("replicas")
        if replicas is None or len(replicas["filtered"]) < 2 or replicas["filtered"].shape[1] != evidence.n:
            continue
        jac = _noise_jacobian(evidence, angle)
        d = dense(d)
        he, e = replicas["filtered"], replicas["raw"]
        second = he**2 if regressor == "filtered" else e**2
        first = he**2 if regressor == "filtered" else e * he
        c2 = np.einsum("tjk,tjl,j,rt->rkl", d, d, w2, second)
        c1 = np.einsum("tjk,tj,j,rt->rk", d, jac, w2, first)
        terms.append(c1 - c2 @ theta)
    if not terms:
        return np.zeros((k, k))
    total = np.sum(terms, axis=0)  # (replicas, k)
    return np.atleast_2d(np.cov(total, rowvar=False))


def fit(hypothesis, evidence, coloured=True):
    """Weighted, bias-compensated least squares of one hypothesis (see the module's note on errors in the
    variables); fills theta, std, rss_each, explained, z, p_value."""
    w = evidence.weights
    s = hypothesis.sensitivities * w[None, :, None]
    r = evidence.residual * w[None, :]
    a = s.reshape(-1, hypothesis.k)
    z = r.reshape(-1)
    rss0 = float(z @ z)
    m = a.T @ a
    c2, c1 = noise_correction(hypothesis.noise_design, hypothesis.k, evidence)
    if np.any(c2) or np.any(c1):
        # a regressor whose power the noise would claim almost whole carries no information: keep a share
        share = float(np.max(np.real(np.linalg.eigvals(np.linalg.pinv(m) @ c2)))) if np.any(m) else 0.0
        if share > NOISE_SHARE_MAX:
            c2, c1 = c2 * NOISE_SHARE_MAX / share, c1 * NOISE_SHARE_MAX / share
        compensated = m - c2
        theta = np.linalg.pinv(compensated) @ (a.T @ z + c1)
    else:
        compensated = m
        theta, *_ = np.linalg.lstsq(a, z, rcond=None)
    after = r - s @ theta
    rss = float(np.sum(after**2))
    sigma2 = rss / max(1, z.size - hypothesis.k)
    inverse = np.linalg.pinv(compensated)
    std_white = np.sqrt(np.diag(sigma2 * inverse))
    std = std_white
    if coloured:
        cov = coloured_covariance(s, after, max_lag=_max_lag(evidence))
        if compensated is not m:  # the same middle term, the compensated information matrix outside, and
            # the scatter of the compensation itself
            cov = inverse @ (m @ cov @ m + compensation_scatter(hypothesis, evidence, theta)) @ inverse
        std = np.sqrt(np.maximum(np.diag(cov), std_white**2))
    hypothesis.theta, hypothesis.std, hypothesis.std_white = theta, std, std_white
    hypothesis.rss_each = np.maximum(np.sum(after**2, axis=0), 1e-300)
    hypothesis.explained = 1.0 - rss / rss0 if rss0 > 0 else 0.0
    hypothesis.cause = hypothesis.cause.with_estimates(dict(zip(hypothesis.params, theta)),
                                                       dict(zip(hypothesis.params, std)), "equation error")
    hypothesis.z = float(np.max(np.abs(theta) / np.maximum(std, 1e-300)))
    hypothesis.p_value = float(min(1.0, 2.0 * stats.norm.sf(hypothesis.z) * hypothesis.k))
    return hypothesis


def joint_fit(hypotheses, evidence):
    """Least-squares estimates of several candidates together (their sensitivities side by side).

    Returns
    -------
    list of dict
        Per hypothesis, ``{parameter: value}``.
    """
    s = np.concatenate([h.sensitivities for h in hypotheses], axis=2)
    w = evidence.weights
    a = (s * w[None, :, None]).reshape(-1, s.shape[2])
    theta, *_ = np.linalg.lstsq(a, (evidence.residual * w[None, :]).reshape(-1), rcond=None)
    out, k = [], 0
    for h in hypotheses:
        out.append(dict(zip(h.params, map(float, theta[k:k + h.k]))))
        k += h.k
    return out


def _single(evidence, columns):
    """(N, 6, 1) sensitivities from a dict {coefficient: regressor}."""
    s = np.zeros((evidence.n, len(COEFFICIENTS), 1))
    for name, values in columns.items():
        s[:, COEFFICIENTS.index(name), 0] = values
    return s


def physical_candidates(evidence, controls):
    """The one-parameter physical candidates (control, mass, sensor)."""
    out = []
    for name in controls:
        out.append(Hypothesis(Cause("control_effectiveness", {parameter_name("control_effectiveness", name): 0.0},
                                    control=name), evidence.contribution[name][:, :, None],
                              noise_design=[(f"{name}_rad", evidence.d_control[name][:, :, None], "filtered")]))
        out.append(Hypothesis(Cause("control_delay", {parameter_name("control_delay", name): 0.0}, control=name),
                              (-evidence.d_control[name] * evidence.control_rate[name][:, None])[:, :, None]))
    out.append(Hypothesis(Cause("cg_shift", {"cg_shift_x_m": 0.0}),
                          _single(evidence, {"Cm": evidence.cn / evidence.chord_m, "Cn": evidence.cy / evidence.span_m})))
    for sensor, deriv in (("alpha_rad", evidence.d_alpha), ("beta_rad", evidence.d_beta)):
        out.append(Hypothesis(Cause("sensor_bias", {f"{sensor}_bias": 0.0}, channel=sensor), (-deriv)[:, :, None]))
        reading = evidence.sensors[sensor]
        out.append(Hypothesis(Cause("sensor_scale", {f"{sensor}_scale_minus_1": 0.0}, channel=sensor),
                              (-deriv * reading[:, None])[:, :, None],
                              noise_design=[(sensor, (-deriv)[:, :, None], "raw")]))
    return out


def _term_noise(evidence, coefficient, term):
    """Noise design of a library term: its derivative with respect to a reconstructed angle's error or a
    surface's measurement noise."""
    j = COEFFICIENTS.index(coefficient)
    terms = evidence.terms
    slope = {"alpha": ("alpha_rad", lambda: np.ones(evidence.n)), "beta": ("beta_rad", lambda: np.ones(evidence.n)),
             "alpha2": ("alpha_rad", lambda: 2.0 * terms["alpha"].to_numpy()),
             "mach_alpha": ("alpha_rad", lambda: terms["mach"].to_numpy())}
    for control in evidence.d_control:  # a control's own term: its filtered measured position
        slope[control] = (f"{control}_rad", lambda: np.ones(evidence.n))
    if term not in slope or (term in ("alpha2",) and "alpha" not in terms) or (term == "mach_alpha" and "mach" not in terms):
        return []
    angle, values = slope[term]
    return [(angle, OneCoefficient(j, values()), "filtered")]


def aero_term(evidence, coefficient, term):
    """The candidate ``coefficient:term`` (one library term)."""
    s = OneCoefficient(COEFFICIENTS.index(coefficient), evidence.terms[term].to_numpy(dtype=float))
    return Hypothesis(Cause("aero", {f"{coefficient}:{term}": 0.0}), s,
                      noise_design=_term_noise(evidence, coefficient, term))


def aero_candidates(evidence):
    """Every library term of the moment coefficients, each a one-parameter candidate tested like the others
    (its coloured-residual bound, Holm over all candidates). A stepwise F test with one inflation factor
    per coefficient (N / N_eff of its residual) missed strong effects: their residual is as coloured as
    the motion, so the factor grew with the effect (Cl:phat at z = 7.7 on coloured bounds was not picked)."""
    return [aero_term(evidence, COEFFICIENTS[j], term) for j in MOMENTS for term in evidence.terms.columns]


def _effective_weights(evidence, reference):
    """A copy of the evidence weighted by the effective noise level the ``reference`` fit leaves."""
    after = reference.residual_left(evidence)
    n_each = np.array([effective_samples(after[:, j]) for j in range(len(COEFFICIENTS))])
    level = np.sqrt(np.mean(after**2, axis=0) * evidence.n / n_each)
    return dataclasses.replace(evidence, weight_scale=np.maximum(level, evidence.scale)), n_each


def propose(evidence, surfaces, level):
    """Fit every candidate and screen them at ``level`` (Holm over the candidates).

    Returns
    -------
    Candidates
    """
    return _screen(physical_candidates(evidence, surfaces) + aero_candidates(evidence), evidence, level)


def rescreen(candidates, evidence):
    """The candidates of :func:`propose` fitted and screened again on another ``evidence`` of the same record
    (its residual less what causes already chosen explain), at the same level. The candidates' sensitivities
    and noise designs depend on the record and the model only, so they are shared, not built again (built
    anew, the 45 added 230 MB at every step on a 30-minute record)."""
    return _screen([dataclasses.replace(h) for h in candidates.pool], evidence, candidates.level)


def _screen(candidates, evidence, level):
    for h in candidates:
        fit(h, evidence, coloured=False)
    weighted, n_each = _effective_weights(evidence, max(candidates, key=lambda h: h.explained))
    for h in candidates:
        fit(h, weighted)
    passed = holm([h.p_value for h in candidates], level)
    screened = sorted([h for h, ok in zip(candidates, passed) if ok], key=lambda h: -h.z)
    rejected = [h for h, ok in zip(candidates, passed) if not ok]
    # a cause must be one the aircraft can have (harness.diagnose.cause.PHYSICAL_RANGES): the others are not named
    outside = [(h, outside_physical_range(h.cause, evidence.chord_m)) for h in screened]
    screened = [h for h, why in outside if why is None]
    dropped = [{"label": h.key, "summary": h.cause.sentence(), "reason": why} for h, why in outside if why]
    return Candidates(screened, rejected + [h for h, why in outside if why], weighted, n_each, level,
                      pool=candidates, notes=dropped)


# the main parameter of each kind, as a flight-test engineer names it, for "what the record could not see"
MAIN_TERMS = {"Clp": ("Cl", "phat"), "Cnr": ("Cn", "rhat"), "Clbeta": ("Cl", "beta"), "Cnbeta": ("Cn", "beta"),
              "Cmq": ("Cm", "qhat"), "Cmalpha": ("Cm", "alpha")}


def detectability(evidence, surfaces, level, m):
    """Smallest effect each main parameter would show at the screen's level (``level / m``, the first
    step of Holm over ``m`` candidates), from its coloured-residual standard error on this record.

    Returns
    -------
    dict
        ``{name: {"cause_kind", "parameter", "std", "smallest_detectable", "unit"}}``.
    """
    screen = level.split(max(1, m))
    out = {}
    items = [(label, aero_term(evidence, c, t), "per rad" if t in ("alpha", "beta") else f"per {t[0]}-hat")
             for label, (c, t) in MAIN_TERMS.items() if t in evidence.terms.columns]
    for h in physical_candidates(evidence, surfaces):
        unit = {"control_effectiveness": "-", "control_delay": "s", "cg_shift": "m", "sensor_bias": "rad",
                "sensor_scale": "-"}[h.cause.kind]
        items.append((h.cause.label, h, unit))
    for label, h, unit in items:
        fit(h, evidence)
        out[label] = {"cause_kind": h.cause.kind, "parameter": h.params[0], "std": float(h.std[0]),
                      "smallest_detectable": detectable(float(h.std[0]), screen), "unit": unit}
    return out
