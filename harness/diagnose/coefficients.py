"""Force and moment coefficients: measured from the record, and the model's by JSBSim.

Measured (equation-error "output"), after Klein & Morelli (2006) ch. 11:
body force coefficients from the specific forces, ``CX = m ax / (qbar S)`` (an
unpowered vehicle: the accelerometers see the aerodynamic force only), rotated
to wind axes with the measured alpha and beta; moment coefficients from the
rigid-body moment equations with angular accelerations differentiated from the
measured rates.

Model: every sample's measured state (smoothed) and measured surface positions
are set in JSBSim (:class:`harness.static.StaticModel`) and the coefficients
read back (the moment coefficients with the propulsion and external moments
added, since the rate gyros see them as the accelerometers see the thrust); the same evaluation with alpha, beta or one control perturbed gives
the local derivatives the hypotheses need.
"""

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from harness import units
from harness.diagnose.signals import derivative, smooth
from harness.measured import THRUST_PROPERTY

COEFFICIENTS = ("CL", "CD", "CY", "Cl", "Cm", "Cn")
STATE_COLUMNS = ("alt_m", "vt_mps", "alpha_rad", "beta_rad", "theta_rad", "phi_rad", "psi_rad", "p_radps", "q_radps",
                 "r_radps")
DALPHA_RAD = math.radians(0.2)  # central-difference steps: inside the tables' 1-deg cells, far above round-off
DCONTROL_RAD = math.radians(0.2)


@dataclass(frozen=True)
class MassProperties:
    """Mass [kg] and inertia [kg m^2] of the model, read from JSBSim."""

    mass_kg: float
    ixx: float
    iyy: float
    izz: float
    ixz: float

    @classmethod
    def of(cls, model):
        model.set_state(altitude_m=1000.0, speed_mps=100.0)  # JSBSim fills the mass properties in run_ic
        read = model.read
        return cls(
            mass_kg=read("inertia/mass-slugs") * units.SLUG_TO_KG,
            ixx=read("inertia/ixx-slugs_ft2") * units.SLUGFT2_TO_KGM2,
            iyy=read("inertia/iyy-slugs_ft2") * units.SLUGFT2_TO_KGM2,
            izz=read("inertia/izz-slugs_ft2") * units.SLUGFT2_TO_KGM2,
            # JSBSim's property is minus the product of inertia of L = Ixx pdot - Ixz (rdot + p q) (checked on the
            # wheel's DHC6: the accelerations it computes from its moments give +981 slug ft2 where it reads -981)
            ixz=-read("inertia/ixz-slugs_ft2") * units.SLUGFT2_TO_KGM2,
        )


def reference_geometry(model):
    """(S [m^2], b [m], c [m]) of the model's metrics."""
    return (model.read("metrics/Sw-sqft") * units.FT2_TO_M2, model.read("metrics/bw-ft") * units.FT_TO_M,
            model.read("metrics/cbarw-ft") * units.FT_TO_M)


def measured_coefficients(data, rate_hz, mass, geometry, qbar_pa, filter_inputs=True, other=None):
    """Coefficients of the record.

    Parameters
    ----------
    data : pandas.DataFrame
        Flight record (ax/ay/az_mps2, p/q/r_radps, alpha_rad, beta_rad).
    rate_hz : float
    mass : MassProperties
    geometry : tuple
        (S, b, c) [m^2, m, m].
    qbar_pa : ndarray
        Dynamic pressure [Pa] per sample.
    filter_inputs : bool
        Low-pass the inputs (False: raw, for noise estimates).
    other : ndarray (N, 3), optional
        Non-aerodynamic body-force coefficients (thrust) of the model at the measured states, removed
        from what the accelerometers measure.

    Returns
    -------
    pandas.DataFrame
        CL, CD, CY (wind), Cl, Cm, Cn (body), and the body-axis CX, CYb, CZ, CN (= -CZ).
    """
    area, span, chord = geometry
    qs = qbar_pa * area
    f = (lambda v: smooth(v, rate_hz)) if filter_inputs else (lambda v: np.asarray(v, dtype=float))
    cx = mass.mass_kg * f(data["ax_mps2"]) / qs
    cyb = mass.mass_kg * f(data["ay_mps2"]) / qs
    cz = mass.mass_kg * f(data["az_mps2"]) / qs
    if other is not None:
        cx, cyb, cz = cx - other[:, 0], cyb - other[:, 1], cz - other[:, 2]
    alpha, beta = f(data["alpha_rad"]), f(data["beta_rad"])
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    p, q, r = (f(data[c]) for c in ("p_radps", "q_radps", "r_radps"))
    if filter_inputs:
        pdot, qdot, rdot = (derivative(data[c], rate_hz) for c in ("p_radps", "q_radps", "r_radps"))
    else:  # central differences: the white part of the noise is what counts here
        pdot, qdot, rdot = (np.gradient(data[c].to_numpy(dtype=float), 1.0 / rate_hz) for c in ("p_radps", "q_radps", "r_radps"))
    m = mass
    roll = m.ixx * pdot - m.ixz * (rdot + p * q) + (m.izz - m.iyy) * q * r
    pitch = m.iyy * qdot + (m.ixx - m.izz) * p * r + m.ixz * (p * p - r * r)
    yaw = m.izz * rdot - m.ixz * (pdot - q * r) + (m.iyy - m.ixx) * p * q
    return pd.DataFrame({
        "CL": cx * sa - cz * ca,
        "CD": -(cx * ca * cb + cyb * sb + cz * sa * cb),
        "CY": -cx * ca * sb + cyb * cb - cz * sa * sb,
        "Cl": roll / (qs * span),
        "Cm": pitch / (qs * chord),
        "Cn": yaw / (qs * span),
        "CX": cx, "CYb": cyb, "CZ": cz, "CN": -cz,
    })


class ModelEvaluator:
    """The model's coefficients at the measured states, and their local derivatives.

    Parameters
    ----------
    model : harness.static.StaticModel
    states : pandas.DataFrame
        Smoothed measured states (see :data:`STATE_COLUMNS`).
    controls : pandas.DataFrame
        Measured surface positions, one column ``<name>_rad`` per manifest control; a ``thrust_n``
        column (measured thrust [N]) is set as the model's measured-thrust drive
        (:data:`harness.measured.THRUST_PROPERTY`) when the model has one.
    """

    def __init__(self, model, states, controls, rate_hz=None):
        self.model = model
        self.states = states
        self.controls = controls
        self.rate_hz = rate_hz
        self._settled = False

    def _engine_frames(self):
        """Frames to run after each sample so that engines follow the record in time (0 without engines).

        An engine's torque and thrust depend on its own states (spool, propeller speed, manifold), which the
        initial conditions neither set nor advance: evaluated at a state alone, a running c172x engine gives
        twice its flight torque. With engines, the samples are evaluated in time order and the model runs one
        sample interval (the record's, or 3 frames: 40 Hz at 120 Hz) after each, the rigid body being set
        again at the next sample.
        """
        fdm = self.model.fdm
        if fdm.get_propulsion().get_num_engines() == 0:
            return 0
        if self.rate_hz:
            return max(1, int(round(1.0 / (self.rate_hz * fdm.get_delta_t()))))
        return 3

    def _pass(self, alpha_shift=0.0, beta_shift=0.0, control_override=None):
        # plain floats for the per-sample loop (numpy scalars index and enter math slower; the same values)
        s = {c: self.states[c].to_numpy(dtype=float).tolist() for c in STATE_COLUMNS}
        surfaces = [c for c in self.controls.columns if c != "thrust_n"]
        names = [n.rsplit("_", 1)[0] for n in surfaces]
        positions = self.controls[surfaces].to_numpy(dtype=float).tolist()
        thrust = None
        if "thrust_n" in self.controls.columns and self.model.fdm.get_property_manager().hasNode(THRUST_PROPERTY):
            thrust = (self.controls["thrust_n"].to_numpy(dtype=float) / units.LBF_TO_N).tolist()
        rows = np.empty((len(self.states), len(COEFFICIENTS) + 4))
        read_node = self.model.reader
        set_state, coefficients = self.model.set_state, self.model.coefficients
        engine_frames = self._engine_frames()
        if engine_frames and not self._settled:
            self._settle(names, positions, thrust)
        run = self.model.fdm.run
        # the readers of the non-aerodynamic moments and forces, looked up once (not per sample)
        moments = [(read_node(f"moments/{axis}-total-lbsft"), read_node(f"moments/{axis}-aero-lbsft"), read_node(length))
                   for axis, length in (("l", "metrics/bw-ft"), ("m", "metrics/cbarw-ft"), ("n", "metrics/bw-ft"))]
        forces = [(read_node(f"forces/fb{a}-total-lbs"), read_node(f"forces/fb{a}-aero-lbs")) for a in "xyz"]
        qbar_psf, area_sqft = read_node("aero/qbar-psf"), read_node("metrics/Sw-sqft")
        for i in range(len(rows)):
            controls = dict(zip(names, positions[i]))
            if control_override:
                name, value = control_override
                controls[name] = value(controls[name])
            set_state(altitude_m=s["alt_m"][i], speed_mps=s["vt_mps"][i], alpha_rad=s["alpha_rad"][i] + alpha_shift,
                      beta_rad=s["beta_rad"][i] + beta_shift, theta_rad=s["theta_rad"][i], phi_rad=s["phi_rad"][i],
                      psi_rad=s["psi_rad"][i], p_radps=s["p_radps"][i], q_radps=s["q_radps"][i],
                      r_radps=s["r_radps"][i], controls=controls,
                      properties=None if thrust is None else {THRUST_PROPERTY: thrust[i]})
            c = coefficients()
            rows[i, : len(COEFFICIENTS)] = [c[k] for k in COEFFICIENTS]
            # the gyros see every moment: the propulsion and external ones (engine torque, thrust line) join the
            # model's moment coefficients (zero for a model without them)
            for k, (total, aero, length) in enumerate(moments):
                extra = total() - aero()
                if extra:
                    rows[i, 3 + k] += extra / (qbar_psf() * area_sqft() * length())
            for _ in range(engine_frames):  # the engines advance one sample interval (the rigid body is set again)
                run()
            rows[i, len(COEFFICIENTS)] = c["qbar_pa"]
            # non-aerodynamic body forces (thrust, external reactions) over qbar S: the accelerometers see them
            qs = qbar_psf() * area_sqft()
            rows[i, len(COEFFICIENTS) + 1:] = [(total() - aero()) / qs for total, aero in forces]
        return pd.DataFrame(rows, columns=list(COEFFICIENTS) + ["qbar_pa", "CX_other", "CY_other", "CZ_other"])

    def _settle(self, names, positions, thrust):
        """Run the engines at the first sample's state and controls for ENGINE_SETTLE_S (see replay)."""
        from harness.diagnose.replay import ENGINE_SETTLE_S

        s = {c: float(self.states[c].iloc[0]) for c in STATE_COLUMNS}
        controls = dict(zip(names, positions[0]))
        properties = None if thrust is None else {THRUST_PROPERTY: thrust[0]}
        fdm = self.model.fdm
        for _ in range(int(round(ENGINE_SETTLE_S / fdm.get_delta_t()))):
            self.model.set_state(altitude_m=s["alt_m"], speed_mps=s["vt_mps"], alpha_rad=s["alpha_rad"],
                                 beta_rad=s["beta_rad"], theta_rad=s["theta_rad"], phi_rad=s["phi_rad"],
                                 psi_rad=s["psi_rad"], p_radps=s["p_radps"], q_radps=s["q_radps"],
                                 r_radps=s["r_radps"], controls=controls, properties=properties)
            fdm.run()
        self._settled = True

    def nominal(self):
        """Coefficients at the measured states (and the model's qbar [Pa])."""
        return self._pass()

    def d_alpha(self):
        """dC/dalpha [1/rad] at the measured states."""
        return (self._pass(alpha_shift=DALPHA_RAD)[list(COEFFICIENTS)]
                - self._pass(alpha_shift=-DALPHA_RAD)[list(COEFFICIENTS)]) / (2 * DALPHA_RAD)

    def d_beta(self):
        """dC/dbeta [1/rad] at the measured states."""
        return (self._pass(beta_shift=DALPHA_RAD)[list(COEFFICIENTS)]
                - self._pass(beta_shift=-DALPHA_RAD)[list(COEFFICIENTS)]) / (2 * DALPHA_RAD)

    def d_control(self, name):
        """dC/d(control) [1/rad] at the measured states."""
        plus = self._pass(control_override=(name, lambda v: v + DCONTROL_RAD))[list(COEFFICIENTS)]
        minus = self._pass(control_override=(name, lambda v: v - DCONTROL_RAD))[list(COEFFICIENTS)]
        return (plus - minus) / (2 * DCONTROL_RAD)

    def contribution(self, name, nominal):
        """C(measured deflection) - C(deflection 0): what the control's tables add."""
        zero = self._pass(control_override=(name, lambda v: 0.0))[list(COEFFICIENTS)]
        return nominal[list(COEFFICIENTS)] - zero
