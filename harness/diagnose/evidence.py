"""Stage 4 of the diagnosis: the equation-error evidence of a record against the nominal model."""

import dataclasses
from dataclasses import dataclass

import numpy as np
import pandas as pd

from harness.diagnose.coefficients import (COEFFICIENTS, STATE_COLUMNS, MassProperties, ModelEvaluator,
                                           measured_coefficients, reference_geometry)
from harness.diagnose.reconstruct import model_gravity_mps2, reconstruct_angles
from harness.diagnose.signals import CUTOFF_HZ, derivative, noise_std, smooth
from harness.ident.terms import BASE_TERMS, TermLibrary

__all__ = ["Evidence", "build_evidence", "gather_evidence", "interior", "angle_noise", "surface_noise"]

MACH_SPAN_MIN = 0.05  # Mach range of a record below which the library has no Mach terms
# Samples this close to either end of the record are left out of the evidence: there the zero-phase
# filter runs on its padding, and filtering then differentiating the rates (measured side) no longer
# equals filtering the sampled coefficients (model side). Measured on a noise-free EFTV record against
# JSBSim's own qdot: the error of the filtered derivative is 80 % of the signal in the first 0.25 s,
# 20 % at 0.5 s, below 0.1 % after 1 s (3 periods of the 3 Hz cut-off); kept, these 1 % of the samples
# made the elevator and bias terms of Cm look significant on null records.
EDGE_PERIODS = 3.0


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
    rate_hz : float
        Sample rate of the record.
    table : pandas.DataFrame, optional
        Measured and model coefficients per sample (for the report).
    weight_scale : ndarray (6,), optional
        Noise level each coefficient is weighted with in the fits (default ``scale``);
        :func:`harness.diagnose.hypotheses.propose` returns a copy with it set from the residual the
        best first-pass candidate leaves.
    angle_noise : dict, optional
        ``{"alpha_rad" | "beta_rad": {"filtered", "raw", "cross"}}``: mean squares [rad^2] of the error
        ``e`` of the reconstructed angle the model was evaluated at, filtered like the regressors
        (``E[(He)^2]``), unfiltered (``E[e^2]``) and their product (``E[e He]``), from
        :func:`angle_noise`; the fits remove the bias this error puts into them (errors in the
        variables, see :func:`harness.diagnose.hypotheses.fit`). It also holds, under each surface's record
        column (``"aileron_rad"`` ...), the same mean squares of the surface's measurement noise
        (:func:`surface_noise`), which enters the model evaluation and the control regressors alike.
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
    rate_hz: float = 1.0
    table: pd.DataFrame = None
    weight_scale: np.ndarray = None
    angle_noise: dict = None

    @property
    def n(self):
        return self.residual.shape[0]

    @property
    def weights(self):
        """Per-coefficient weights of the fits (1 / noise level)."""
        return 1.0 / (self.scale if self.weight_scale is None else self.weight_scale)


def _filter_weights(rate_hz, n):
    """Impulse response of the smoothing filter (for its white-noise gain)."""
    impulse = np.zeros(min(n, 201))
    impulse[len(impulse) // 2] = 1.0
    return smooth(impulse, rate_hz)


def surface_noise(data, rate_hz, controls, documented=None):
    """Mean squares [rad^2] of each surface position's measurement noise, as :func:`angle_noise` gives them.

    The model is evaluated at the measured positions and the control regressors are the measured
    positions, both filtered: a pick-off's noise ``n`` puts ``-dC/ddelta H n`` into the residual and
    ``dC/ddelta H n`` into the regressor, and least squares reads that as lost effectiveness, the more so
    where the surface moves little (measured on the EFTV: an aileron effectiveness of -0.158 +- 0.021 where
    its sensitivity is below its median, -0.096 +- 0.0018 above, truth -0.092; noise-free one value). The
    level is the documented one (``documented``) or the measured white level (third differences,
    :func:`harness.diagnose.signals.noise_std`); white noise through the filter ``H`` of impulse response
    ``h``: ``E[(Hn)^2] = sigma^2 sum h^2`` and ``E[n Hn] = sigma^2 h_0``.

    Returns
    -------
    dict
        ``{column: {"filtered", "raw", "cross"}}`` for each surface column in ``data``.
    """
    documented = documented or {}
    weights = _filter_weights(rate_hz, len(data))
    out = {}
    for name in controls:
        column = f"{name}_rad"
        if column not in data.columns:
            continue
        sigma = documented[column][0] if column in documented else noise_std(data[column])
        out[column] = {"filtered": float(sigma**2 * np.sum(weights**2)), "raw": float(sigma**2),
                       "cross": float(sigma**2 * weights[len(weights) // 2])}
    return out


def library_inputs(data, states, controls, rate_hz, span_m, chord_m):
    """Explanatory variables of the term library: alpha, beta, Mach, p-hat, q-hat, r-hat, controls."""
    speed = states["vt_mps"].to_numpy()
    frame = pd.DataFrame({
        "alpha_rad": states["alpha_rad"].to_numpy(),
        "beta_rad": states["beta_rad"].to_numpy(),
        "mach": data["mach"].to_numpy(),
        "phat": states["p_radps"].to_numpy() * span_m / (2 * speed),
        "qhat": states["q_radps"].to_numpy() * chord_m / (2 * speed),
        "rhat": states["r_radps"].to_numpy() * span_m / (2 * speed),
    })
    for name in controls:
        frame[f"{name}_rad"] = data[f"{name}_rad"].to_numpy()
    return frame


ANGLE_NOISE_REPLICAS = 8  # noise replicas of the reconstruction error's mean square (scatter about 1/sqrt(8 N_eff))
RECONSTRUCTION_INPUTS = ("alpha_rad", "beta_rad", "vt_mps", "p_radps", "q_radps", "r_radps", "phi_rad", "theta_rad",
                         "ax_mps2", "ay_mps2", "az_mps2")


def angle_noise(data, rate_hz, g_mps2, documented=None, keep=None, replicas=ANGLE_NOISE_REPLICAS, seed=0):
    """Mean squares [rad^2] of the reconstructed angles' error that the record's sensor noise makes.

    The reconstruction (:func:`harness.diagnose.reconstruct.reconstruct_angles`) is linear in the noise of
    its inputs to first order: fresh noise at each input channel's level is added to the record ``replicas``
    times, and the change of the reconstructed angles is the error the record's own noise puts into them,
    in distribution. The level is the measured white level (third differences,
    :func:`harness.diagnose.signals.noise_std`), or for a channel the sensor system documents as coloured
    (a correlation time), which third differences do not see, the documented level and correlation time.

    Parameters
    ----------
    data : pandas.DataFrame
        The record (measured angles, rates, attitudes, specific forces, speed).
    rate_hz : float
    g_mps2 : float or ndarray
    documented : dict, optional
        ``{column: (sigma, tau_s)}`` of the sensor system.
    keep : slice, optional
        Samples the mean squares are taken over (default all).
    replicas : int
    seed : int

    Returns
    -------
    dict
        ``{"alpha_rad" | "beta_rad": {"filtered": E[(He)^2], "raw": E[e^2], "cross": E[e He], "replicas":
        {"filtered": He, "raw": e}}}``, ``H`` the regressors' filter (:func:`harness.diagnose.signals.smooth`),
        the replicas (replicas, samples of ``keep``) for the scatter the compensation leaves.
    """
    from harness.diagnose.noise import fresh_noise

    documented = documented or {}
    columns = [c for c in RECONSTRUCTION_INPUTS if c in data.columns]
    coloured = {c: documented[c] for c in columns if c in documented and documented[c][1] > 0}
    level = {c: coloured[c][0] if c in coloured else noise_std(data[c]) for c in columns}
    base = reconstruct_angles(data, rate_hz, g_mps2)
    rng = np.random.default_rng(seed)
    keep = keep if keep is not None else slice(0, len(data))
    sums = {c: np.zeros(3) for c in ("alpha_rad", "beta_rad")}
    kept = {c: {"filtered": [], "raw": []} for c in ("alpha_rad", "beta_rad")}
    for _ in range(replicas):
        noisy = data[columns].copy()  # the reconstruction reads these columns only
        for c in columns:
            noisy[c] = data[c].to_numpy(float) + fresh_noise(len(data), level[c], coloured.get(c, (0.0, 0.0))[1],
                                                             rate_hz, rng)
        for name, angle, angle0 in zip(("alpha_rad", "beta_rad"), reconstruct_angles(noisy, rate_hz, g_mps2), base):
            e = angle - angle0
            he = smooth(e, rate_hz)
            sums[name] += [np.mean(he[keep] ** 2), np.mean(e[keep] ** 2), np.mean((e * he)[keep])]
            kept[name]["filtered"].append(he[keep])
            kept[name]["raw"].append(e[keep])
    out = {}
    for name, v in sums.items():
        out[name] = dict(zip(("filtered", "raw", "cross"), (v / replicas).tolist()))
        out[name]["replicas"] = {k: np.array(r) for k, r in kept[name].items()}
    return out


def build_evidence(data, rate_hz, model, controls, inputs=None, g_mps2=None, documented=None):
    """Equation-error evidence of a record.

    Parameters
    ----------
    data : pandas.DataFrame
        Checked flight record.
    rate_hz : float
    model : harness.static.StaticModel
        The nominal model.
    controls : list of str
        Surfaces (manifest control names with a ``<name>_rad`` column): the hypotheses' controls.
    inputs : dict, optional
        Every control the model is evaluated with, ``{name: record column}`` (surfaces and throttles).
    g_mps2 : float or ndarray, optional
        Gravitational acceleration [m/s^2] per sample (default: the model's, at the record's altitudes).
    documented : dict, optional
        ``{column: (sigma, tau_s)}`` of the sensor system (:func:`harness.diagnose.noise.documented_noise`),
        for the reconstructed angles' error (:func:`angle_noise`).

    Returns
    -------
    evidence : Evidence
        On the record's :func:`interior` samples (the filter's end transients left out).
    table : pandas.DataFrame
        Measured and model coefficients per sample of the same rows (for the report).
    """
    mass = MassProperties.of(model)
    area, span, chord = reference_geometry(model)
    # errors in the regressors bias least squares: the angles come from the flight-path reconstruction
    data = data.copy()
    if g_mps2 is None:
        g_mps2 = model_gravity_mps2(model, data["alt_m"])
    keep = interior(len(data), rate_hz)
    noise_of_angles = angle_noise(data, rate_hz, g_mps2, documented, keep)
    data["alpha_rad"], data["beta_rad"] = reconstruct_angles(data, rate_hz, g_mps2)
    # The model is evaluated at the raw measured states; everything that enters the regression, on
    # both sides, then passes the same Savitzky-Golay filter, so that filtering cannot masquerade as
    # a model error (consistent filtering of output and regressors).
    states = data[[c for c in STATE_COLUMNS]]
    inputs = inputs or {c: f"{c}_rad" for c in controls}
    positions = data[list(inputs.values())]
    evaluator = ModelEvaluator(model, states, positions)

    def filtered(frame):
        return pd.DataFrame({c: smooth(frame[c], rate_hz) for c in frame.columns})

    raw_nominal = evaluator.nominal()
    nominal = filtered(raw_nominal)
    qbar = data["qbar_pa"].to_numpy() if "qbar_pa" in data.columns else nominal["qbar_pa"].to_numpy()
    other = nominal[["CX_other", "CY_other", "CZ_other"]].to_numpy()
    measured = measured_coefficients(data, rate_hz, mass, (area, span, chord), smooth(qbar, rate_hz), other=other)
    residual = (measured[list(COEFFICIENTS)] - nominal[list(COEFFICIENTS)]).to_numpy()
    # noise level of each residual: the white part (third differences) of the unfiltered residual,
    # carried through the filter's noise gain
    raw = measured_coefficients(data, rate_hz, mass, (area, span, chord), qbar, filter_inputs=False,
                                other=raw_nominal[["CX_other", "CY_other", "CZ_other"]].to_numpy())
    gain = np.sqrt(np.sum(_filter_weights(rate_hz, len(data)) ** 2))
    scale = np.array([max(noise_std(raw[c] - raw_nominal[c]) * gain, 1e-12) for c in COEFFICIENTS])
    # Mach terms only where the record's Mach number varies: at a near-constant Mach (ARES: 0.707-0.710)
    # "mach" is the bias and "mach_alpha" is alpha times a constant, and the stepwise regression would
    # name a Cm_alpha change a Mach-alpha one
    mach_span = float(np.ptp(data["mach"].to_numpy(float)))
    library = TermLibrary(terms=[t for t in BASE_TERMS if mach_span >= MACH_SPAN_MIN or t not in ("mach", "mach_alpha")],
                          controls=tuple(controls))
    terms = filtered(library.fit_transform(library_inputs(data, states, controls, rate_hz, span, chord)))
    evidence = Evidence(
        residual=residual,
        scale=scale,
        terms=terms,
        d_alpha=filtered(evaluator.d_alpha()).to_numpy(),
        d_beta=filtered(evaluator.d_beta()).to_numpy(),
        d_control={c: filtered(evaluator.d_control(c)).to_numpy() for c in controls},
        contribution={c: filtered(evaluator.contribution(c, raw_nominal)).to_numpy() for c in controls},
        control_rate={c: derivative(data[f"{c}_rad"], rate_hz) for c in controls},
        cn=measured["CN"].to_numpy(),
        cy=measured["CYb"].to_numpy(),
        span_m=span,
        chord_m=chord,
        sensors={"alpha_rad": data["alpha_rad"].to_numpy(), "beta_rad": data["beta_rad"].to_numpy()},
        rate_hz=float(rate_hz),
        angle_noise={**noise_of_angles, **surface_noise(data, rate_hz, controls, documented)},
    )
    table = pd.concat([measured[list(COEFFICIENTS)].add_suffix("_measured"),
                       nominal[list(COEFFICIENTS)].add_suffix("_model")], axis=1)
    table.insert(0, "time_s", data["time_s"].to_numpy())
    return trimmed(evidence, keep), table.iloc[keep].reset_index(drop=True)


def interior(n, rate_hz):
    """The samples of an ``n``-sample record far enough from its ends for the filter (a slice).

    :data:`EDGE_PERIODS` periods of the filter's cut-off are dropped at each end; a record too short
    to spare them (fewer than 10 times as many samples left) is kept whole.
    """
    edge = int(round(EDGE_PERIODS / CUTOFF_HZ * rate_hz))
    if n < 10 * 2 * edge:
        return slice(0, n)
    return slice(edge, n - edge)


def trimmed(evidence, keep):
    """A copy of the evidence restricted to the samples ``keep`` (a slice)."""
    return dataclasses.replace(
        evidence,
        residual=evidence.residual[keep],
        terms=evidence.terms.iloc[keep].reset_index(drop=True),
        d_alpha=evidence.d_alpha[keep],
        d_beta=evidence.d_beta[keep],
        d_control={c: v[keep] for c, v in evidence.d_control.items()},
        contribution={c: v[keep] for c, v in evidence.contribution.items()},
        control_rate={c: v[keep] for c, v in evidence.control_rate.items()},
        cn=evidence.cn[keep],
        cy=evidence.cy[keep],
        sensors={c: v[keep] for c, v in evidence.sensors.items()},
    )


def gather_evidence(records, checks):
    """Equation-error evidence of the estimation record (the angles from the flight-path reconstruction)."""
    evidence, table = build_evidence(records.estimation, records.rate_hz, records.model, records.surfaces,
                                     records.inputs, checks.gravity_estimation_mps2, records.documented)
    evidence.table = table
    return evidence
