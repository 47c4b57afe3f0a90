"""Stage 9 of the diagnosis: stability and control derivatives, the engineer's cross-check.

Real records have no ground truth. What an engineer compares instead are the stability and control
derivatives at the record's mean condition: the nominal model's, the extended model's, and those of an
independent identification of the same record by the textbook linear equation error (Klein & Morelli
2006, ch. 5): each coefficient, computed from the record alone (accelerometers, angular accelerations,
mass and inertia), regressed by least squares on a bias and its linear terms (alpha, beta, p-hat, q-hat,
r-hat, surfaces), with standard errors corrected for coloured residuals (:mod:`harness.ident`); and by
output error on a linear model of each axis (ch. 6, :mod:`harness.diagnose.linear_oe`: short period;
SIDPAC's lateral structure), started from the equation-error estimates. The identifications use none of
the diagnosis's fitted causes, nor the model's coefficients.

The model's derivatives are central differences of its JSBSim coefficients (:class:`harness.static.StaticModel`)
about the mean condition: a few dozen static evaluations.

Units: derivatives with respect to an angle or a surface deflection are per radian; rate derivatives are
with respect to the non-dimensional rates ``phat = p b / (2 V)``, ``qhat = q cbar / (2 V)``,
``rhat = r b / (2 V)`` (dimensionless). Aileron sign: the flight-record convention (positive rolls the
right wing down).
"""

import math
import tempfile
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from harness.diagnose.coefficients import MassProperties, measured_coefficients, reference_geometry
from harness.diagnose.extend import write_variant
from harness.diagnose.linear_oe import output_error_derivatives
from harness.diagnose.reconstruct import model_gravity_mps2, reconstruct_angles
from harness.diagnose.signals import smooth
from harness.measured import THRUST_PROPERTY
from harness.ident import EquationError, TermLibrary
from harness.static import StaticModel
from harness import units

__all__ = ["Derivatives", "LATERAL", "LONGITUDINAL", "compare_derivatives", "condition_of", "model_derivatives",
           "identify_derivatives"]

# (coefficient, term): the derivatives listed, as SIDPAC lists them for the Twin Otter
LATERAL = [("CY", "beta"), ("CY", "rhat"), ("CY", "rudder"),
           ("Cl", "beta"), ("Cl", "phat"), ("Cl", "rhat"), ("Cl", "aileron"), ("Cl", "rudder"),
           ("Cn", "beta"), ("Cn", "phat"), ("Cn", "rhat"), ("Cn", "aileron"), ("Cn", "rudder")]
LONGITUDINAL = [("CL", "alpha"), ("CL", "elevator"), ("Cm", "alpha"), ("Cm", "qhat"), ("Cm", "elevator")]
PAIRS = LONGITUDINAL + LATERAL
RATES = ("phat", "qhat", "rhat")
ANGLES = ("alpha", "beta")
# central-difference steps: 0.2 deg for angles and surfaces (inside the tables' 1-deg cells, far above
# round-off), 1e-3 for the non-dimensional rates (about 0.1 deg/s on the EFTV at Mach 1.35)
STEP = {"alpha": math.radians(0.2), "beta": math.radians(0.2), "phat": 1e-3, "qhat": 1e-3, "rhat": 1e-3}
STEP_SURFACE_RAD = math.radians(0.2)


@dataclass
class Derivatives:
    """Derivatives at the record's mean condition: nominal model, extended model, identified.

    Attributes
    ----------
    condition : dict
        Mean of the estimation record: ``alt_m`` [m], ``vt_mps`` [m/s], ``alpha_rad``, ``beta_rad``,
        ``theta_rad`` [rad], and ``controls`` ``{name: mean position}`` (surfaces in rad).
    nominal : dict
        ``{"CL_alpha": value, ...}`` of the nominal model (per rad; rate derivatives per non-dimensional rate).
    extended : dict or None
        The same of the extended model (None when the diagnosis extends nothing).
    identified : dict
        ``{name: (value, std)}`` of the independent equation-error identification (std: coloured-residual
        standard error, same units).
    output_error : dict
        ``{name: (value, std)}`` of the independent output-error identification on a linear model per axis
        (std: the larger of the Cramer-Rao bound and its coloured-residual correction).
    omitted : list of str
        Derivatives left out, and why (a regressor the record lacks).
    method : str
        How each column was obtained (for the report).
    """

    condition: dict
    nominal: dict
    extended: dict = None
    identified: dict = field(default_factory=dict)
    output_error: dict = field(default_factory=dict)
    omitted: list = field(default_factory=list)
    method: str = ""

    def block(self):
        """The report.json ``derivatives`` block (docs/report.md)."""
        c = self.condition
        return {
            "condition": {"alt_m": c["alt_m"], "vt_mps": c["vt_mps"], "alpha_rad": c["alpha_rad"],
                          "beta_rad": c["beta_rad"], "theta_rad": c["theta_rad"], "controls": dict(c["controls"])},
            "units": "per rad for angles and surfaces; per non-dimensional rate (p b/2V, q c/2V, r b/2V) for rates",
            "method": self.method,
            "omitted": list(self.omitted),
            "values": {k: {"nominal": float(v),
                           "extended": None if self.extended is None else float(self.extended[k]),
                           "identified": [float(x) for x in self.identified[k]] if k in self.identified else None,
                           "output_error": ([float(x) for x in self.output_error[k]] if k in self.output_error
                                            else None)}
                       for k, v in self.nominal.items()},
        }


def condition_of(data, controls):
    """Mean condition of a record.

    Parameters
    ----------
    data : pandas.DataFrame
        Flight record (``alt_m``, ``vt_mps``, ``alpha_rad``, ``beta_rad``, ``theta_rad``).
    controls : dict
        ``{control name: record column}`` whose mean positions are held.

    Returns
    -------
    dict
        See :attr:`Derivatives.condition`.
    """
    out = {k: float(data[k].mean()) for k in ("alt_m", "vt_mps", "alpha_rad", "beta_rad", "theta_rad")}
    out["controls"] = {name: float(data[column].mean()) for name, column in controls.items() if column in data.columns}
    return out


def model_derivatives(model, condition, pairs):
    """Central differences of a model's coefficients about ``condition``.

    Parameters
    ----------
    model : harness.static.StaticModel
    condition : dict
        See :func:`condition_of`.
    pairs : list of (str, str)
        ``(coefficient, term)``; a term is ``alpha``, ``beta``, ``phat``, ``qhat``, ``rhat`` or a control name
        of ``condition["controls"]``.

    Returns
    -------
    dict
        ``{"<coefficient>_<term>": derivative}`` (per rad; per non-dimensional rate).
    """
    span, chord = model.vehicle.span_m, model.vehicle.chord_m
    v = condition["vt_mps"]
    cache = {}

    def coefficients(term, h):
        if (term, h) in cache:
            return cache[term, h]
        shift = {term: h}
        rates = {"p_radps": shift.get("phat", 0.0) * 2 * v / span, "q_radps": shift.get("qhat", 0.0) * 2 * v / chord,
                 "r_radps": shift.get("rhat", 0.0) * 2 * v / span}
        controls = {c: x + shift.get(c, 0.0) for c, x in condition["controls"].items()}
        model.set_state(altitude_m=condition["alt_m"], speed_mps=v,
                        alpha_rad=condition["alpha_rad"] + shift.get("alpha", 0.0),
                        beta_rad=condition["beta_rad"] + shift.get("beta", 0.0), theta_rad=condition["theta_rad"],
                        controls=controls, properties=condition.get("properties"), **rates)
        cache[term, h] = model.coefficients()
        return cache[term, h]

    out = {}
    for coef, term in pairs:
        h = STEP.get(term, STEP_SURFACE_RAD)
        out[f"{coef}_{term}"] = (coefficients(term, h)[coef] - coefficients(term, -h)[coef]) / (2 * h)
    return out


def _qbar_pa(model, data):
    """Dynamic pressure [Pa] per sample: the record's ``qbar_pa``, else the standard atmosphere of the model
    (its density at three altitudes spanning the record, log-interpolated) with the measured airspeed."""
    if "qbar_pa" in data.columns:
        return data["qbar_pa"].to_numpy(float)
    alt = data["alt_m"].to_numpy(float)
    grid = np.unique([alt.min(), alt.mean(), alt.max()])
    rho = []
    for h in grid:
        model.set_state(altitude_m=float(h), speed_mps=100.0)
        rho.append(model.read("atmosphere/rho-slugs_ft3") * units.SLUG_TO_KG / units.FT_TO_M ** 3)
    rho_kgm3 = np.exp(np.interp(alt, grid, np.log(rho)))
    return 0.5 * rho_kgm3 * data["vt_mps"].to_numpy(float) ** 2


def identify_derivatives(data, rate_hz, model, pairs, surfaces):
    """Independent linear equation-error identification of a record (harness.ident).

    Each coefficient of :func:`harness.diagnose.coefficients.measured_coefficients` (the record alone, with the
    model's mass, inertia and reference geometry; record ``thrust_n`` removed from the axial force when
    present) is regressed on a bias and its terms of ``pairs``: the record's angles (give reconstructed ones,
    see :func:`compare_derivatives`), rates and surfaces, low-passed like the coefficients. Standard errors corrected for coloured residuals (Morelli & Klein 1997).

    Parameters
    ----------
    data : pandas.DataFrame
        Flight record.
    rate_hz : float
        Sample rate [Hz].
    model : harness.static.StaticModel
        Source of the mass properties and reference geometry only.
    pairs : list of (str, str)
    surfaces : dict
        ``{surface name: record column}`` (rad).

    Returns
    -------
    dict
        ``{"<coefficient>_<term>": (value, std)}``.
    """
    mass = MassProperties.of(model)
    area, span, chord = reference_geometry(model)
    qbar = smooth(_qbar_pa(model, data), rate_hz)
    other = None
    if "thrust_n" in data.columns:
        other = np.zeros((len(data), 3))
        other[:, 0] = smooth(data["thrust_n"].to_numpy(float), rate_hz) / (qbar * area)
    coefs = measured_coefficients(data, rate_hz, mass, (area, span, chord), qbar, other=other)
    v = smooth(data["vt_mps"], rate_hz)
    frame = pd.DataFrame({"alpha_rad": smooth(data["alpha_rad"], rate_hz), "beta_rad": smooth(data["beta_rad"], rate_hz),
                          "phat": smooth(data["p_radps"], rate_hz) * span / (2 * v),
                          "qhat": smooth(data["q_radps"], rate_hz) * chord / (2 * v),
                          "rhat": smooth(data["r_radps"], rate_hz) * span / (2 * v)})
    for name, column in surfaces.items():
        frame[f"{name}_rad"] = smooth(data[column], rate_hz)
    out = {}
    for coef in dict.fromkeys(c for c, _ in pairs):
        terms = [t for c, t in pairs if c == coef]
        library = TermLibrary(terms=["bias"] + [t for t in terms if t in ANGLES + RATES],
                              controls=[t for t in terms if t not in ANGLES + RATES])
        ee = EquationError(library, selector="all", coloured=True).fit(frame, coefs[coef].to_numpy())
        for t in terms:
            std = ee.std_coloured_[t] if ee.std_coloured_ else ee.std_[t]
            out[f"{coef}_{t}"] = (float(ee.coef_[t]), float(std))
    return out


def available_pairs(surfaces, pairs=PAIRS):
    """The pairs whose term the record has (a surface without a record column is left out).

    Returns
    -------
    kept : list of (str, str)
    omitted : list of str
    """
    kept, omitted = [], []
    for coef, term in pairs:
        if term in ANGLES + RATES or term in surfaces:
            kept.append((coef, term))
        else:
            omitted.append(f"{coef}_{term}: the record has no {term} column")
    return kept, omitted


def compare_derivatives(records, refinement=None, checks=None, pairs=PAIRS):
    """The nominal, extended and identified derivatives at the estimation record's mean condition.

    Parameters
    ----------
    records : harness.diagnose.records.Records
        Estimation record, nominal model (with the record's mass properties), surfaces.
    refinement : harness.diagnose.refine.Refinement, optional
        The diagnosis's causes; with causes, named or (lack of fit where they act) explaining the record in
        part (report ``remaining``), the extended model is written to a temporary folder and differentiated too.
    pairs : list of (str, str)
        Derivatives to list (default: :data:`LONGITUDINAL` and :data:`LATERAL`).
    checks : harness.diagnose.checks.Checks, optional
        Its gravity along the record (default: the model's at the record's altitudes), for the flight-path
        reconstruction of alpha and beta that the identification regresses on (errors in the regressors
        bias least squares towards zero; the reconstruction is kinematic, independent of any aerodynamic
        model, and keeps the measured mean).

    Returns
    -------
    Derivatives
    """
    data = records.estimation
    surfaces = {s: records.inputs.get(s, f"{s}_rad") for s in records.surfaces
                if records.inputs.get(s, f"{s}_rad") in data.columns}
    pairs, omitted = available_pairs(surfaces, pairs)
    held = {c: col for c, col in records.inputs.items() if c in records.vehicle.controls and col in data.columns}
    condition = condition_of(data, held)
    if "thrust_n" in data.columns and records.model.fdm.get_property_manager().hasNode(THRUST_PROPERTY):
        # the record's mean thrust in place of the engines' (harness.measured), as the evidence evaluates it
        condition["properties"] = {THRUST_PROPERTY: float(data["thrust_n"].mean()) / units.LBF_TO_N}
    nominal = model_derivatives(records.model, condition, pairs)
    extended = None
    if refinement is not None and refinement.causes:
        with tempfile.TemporaryDirectory(prefix="harness-derivatives-") as scratch:
            info = write_variant(records.root, scratch, records.aircraft, refinement.causes,
                                 records.vehicle.mach_property, records.control_properties, dt_s=records.dt_s,
                                 sensor_properties=records.sensor_properties)
            extended = model_derivatives(StaticModel(info["variant"], scratch), condition, pairs)
    regressed = data.copy()
    gravity = checks.gravity_estimation_mps2 if checks is not None else model_gravity_mps2(records.model, data["alt_m"])
    regressed["alpha_rad"], regressed["beta_rad"] = reconstruct_angles(data, records.rate_hz, gravity)
    identified = identify_derivatives(regressed, records.rate_hz, records.model, pairs, surfaces)
    # output error on the measured outputs (noise in the angles is output noise there), from the EE estimates
    output_error, notes = output_error_derivatives(
        data, records.rate_hz, MassProperties.of(records.model), reference_geometry(records.model),
        _qbar_pa(records.model, data), surfaces, start=identified)
    wanted = {f"{c}_{t}" for c, t in pairs}
    output_error = {k: v for k, v in output_error.items() if k in wanted}
    omitted += notes
    method = ("nominal and extended: central differences of the JSBSim coefficients about the estimation record's "
              "mean condition (0.2 deg in angles and surfaces, 1e-3 in the non-dimensional rates); identified: "
              "linear equation error on the coefficients computed from the record alone, each on a bias and its "
              "terms (alpha and beta from the kinematic flight-path reconstruction), least squares with coloured-residual "
              "standard errors (harness.ident); output_error: output error (harness.ident.OutputError) on a linear "
              "model of each axis about the mean condition (short period: alpha, q, az on elevator; lateral: beta, "
              "p, r, phi, ay on aileron and rudder, SIDPAC's structure), a bias on every state equation and output, "
              "started from the equation-error estimates, bounds the larger of Cramer-Rao and its coloured-residual "
              "correction; both independent of the diagnosis's causes")
    return Derivatives(condition=condition, nominal=nominal, extended=extended, identified=identified,
                       output_error=output_error, omitted=omitted, method=method)
