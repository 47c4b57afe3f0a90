"""Evaluate a model at a fixed state, by JSBSim, with integration suspended.

This is how the harness asks the XML model for its coefficients and state
derivatives (evaluate, trim, linearise, equation error): set the initial
conditions, run ``run_ic`` (which computes every model once without
integrating) and read the properties. Nothing of the model is re-implemented in
Python; only the rigid-body kinematics that relate (u, v, w) to (V, alpha, beta)
appear here.

The manifest's ``[static] properties`` are applied first: for the EFTV they put
the actuators in bypass (positions equal the clipped commands at once) and keep
the control law and the excitation off.
"""

import math

import numpy as np

from harness import units
from harness.errors import InputError, SimulationError
from harness.fdm import load_aircraft, new_fdm, run_ic
from harness.paths import resolve_root
from harness.run import set_properties
from harness.vehicle import load_vehicle

G0_FPS2 = units.STANDARD_GRAVITY_MPS2 * units.M_TO_FT


class StaticModel:
    """A loaded aircraft that can be put in any state and read.

    Parameters
    ----------
    aircraft : str
        Aircraft name (``aircraft/NAME/NAME.xml`` under the root).
    root : str or pathlib.Path, optional
        JSBSim root.
    properties : dict, optional
        More ``{property: value}`` to hold (after the manifest's ``[static]`` ones).
    """

    IC_PROPERTIES = ("lat-geod-deg", "long-gc-deg", "h-sl-ft", "phi-rad", "theta-rad", "psi-true-rad", "u-fps",
                     "v-fps", "w-fps", "p-rad_sec", "q-rad_sec", "r-rad_sec")
    _ic = None

    def __init__(self, aircraft, root=None, properties=None):
        self._nodes = {}  # property name -> its node's reader (see read)
        self.vehicle = load_vehicle(resolve_root(root), aircraft)
        self.root = self.vehicle.root  # where the model lives (a stock model without manifest: its driven copy)
        self.fdm = new_fdm(self.root)
        load_aircraft(self.fdm, self.root, aircraft)
        self.fixed = dict(self.vehicle.settings.get("static", {}).get("properties", {}))
        self.fixed.update(properties or {})
        set_properties(self.fdm, self.fixed, self.vehicle.manifest_path)
        self.where = f"{self.vehicle.xml_path}"

    # ------------------------------------------------------------ state
    def speed_for_mach(self, mach, altitude_m):
        """True airspeed [m/s] for a gas-correct Mach number at an altitude."""
        prop = self.vehicle.settings.get("mach", {}).get("sound_speed_property")
        fdm = self.fdm
        fdm["ic/h-sl-ft"] = altitude_m * units.M_TO_FT
        if prop is None:
            fdm["ic/vt-fps"] = 100.0
            run_ic(fdm, self.where)
            return mach * fdm["atmosphere/a-fps"] * units.FT_TO_M
        fdm["ic/vt-fps"] = 100.0
        run_ic(fdm, self.where)
        return mach * fdm[prop] * (1.0 if prop.endswith("-mps") else units.FT_TO_M)   # a property in m/s or ft/s

    def set_state(self, altitude_m, speed_mps, alpha_rad=0.0, beta_rad=0.0, theta_rad=None, gamma_rad=None,
                  phi_rad=0.0, psi_rad=0.0, p_radps=0.0, q_radps=0.0, r_radps=0.0, controls=None,
                  properties=None, latitude_deg=0.0, longitude_deg=0.0, fresh=False):
        """Put the model in a state and compute every model once.

        Parameters
        ----------
        altitude_m : float
            Altitude above sea level [m].
        speed_mps : float
            True airspeed [m/s].
        alpha_rad, beta_rad : float
            Aerodynamic angles [rad].
        theta_rad, gamma_rad : float, optional
            Pitch angle, or flight-path angle [rad] (theta wins when both given;
            default level flight path).
        phi_rad, psi_rad : float
            Bank and heading [rad].
        p_radps, q_radps, r_radps : float
            Body rates [rad/s].
        controls : dict, optional
            ``{control name: deflection}`` in rad (``-norm`` commands in their own unit,
            e.g. throttle).
        properties : dict, optional
            ``{property: value}`` set for this evaluation only.
        fresh : bool
            Run the initial conditions twice: a second ``run_ic`` on the same executive keeps the
            integrators' history of the previous flight (found with the MSL range fits), which matters
            when the model is flown from here, not when it is only read.
        """
        fdm = self.fdm
        vt = speed_mps * units.M_TO_FT
        cos_b = math.cos(beta_rad)
        u = vt * math.cos(alpha_rad) * cos_b
        v = vt * math.sin(beta_rad)
        w = vt * math.sin(alpha_rad) * cos_b
        if theta_rad is None:
            theta_rad = alpha_rad + (gamma_rad or 0.0)  # exact for wings level, beta = 0
        if self._ic is None:  # the property nodes set_state writes, looked up once (the same writes, faster)
            manager = fdm.get_property_manager()
            self._ic = [manager.get_node(f"ic/{n}", False).set_double_value for n in self.IC_PROPERTIES]
            self._command_specs = {n: (manager.get_node(self.vehicle.control(n).command, False).set_double_value,
                                       self.vehicle.control(n)) for n in self.vehicle.controls}
            self._qbar = manager.get_node("aero/qbar-psf", False).get_double_value
        values = (latitude_deg, longitude_deg, altitude_m * units.M_TO_FT, phi_rad, theta_rad, psi_rad, u, v, w,
                  p_radps, q_radps, r_radps)  # in the order of IC_PROPERTIES
        for set_value, value in zip(self._ic, values):
            set_value(value)
        controls = controls or {}
        for name, (command, spec) in self._command_specs.items():  # unnamed controls are centred
            command(spec.command_value(controls.get(name, 0.0)))
        for name in controls.keys() - self._command_specs.keys():
            control = self.vehicle.control(name)
            fdm[control.command] = control.command_value(controls[name])
        set_properties(fdm, properties, self.where)
        run_ic(fdm, self.where)
        if fresh:
            run_ic(fdm, self.where)
        if not math.isfinite(self._qbar()):
            raise SimulationError(f"{self.where}: non-finite dynamic pressure at h = {altitude_m} m, V = {speed_mps} m/s")

    # ------------------------------------------------------------ reads
    def coefficients(self):
        """Aerodynamic coefficients of the current state.

        Returns
        -------
        dict
            CL, CD, CY (wind axes), Cl, Cm, Cn (body axes, about the CG, on the
            model's span and chord), L_over_D; plus mach, qbar_pa.
        """
        fdm = self.fdm
        qs = fdm["aero/qbar-psf"] * fdm["metrics/Sw-sqft"]
        if qs <= 0:
            raise SimulationError(f"{self.where}: zero dynamic pressure, coefficients undefined")
        span, chord = fdm["metrics/bw-ft"], fdm["metrics/cbarw-ft"]
        # JSBSim's wind-axis aero forces hold drag, side force and lift with positive drag and lift.
        cl = fdm["forces/fwz-aero-lbs"] / qs
        cd = fdm["forces/fwx-aero-lbs"] / qs
        return {
            "CL": cl,
            "CD": cd,
            "CY": fdm["forces/fwy-aero-lbs"] / qs,
            "Cl": fdm["moments/l-aero-lbsft"] / (qs * span),
            "Cm": fdm["moments/m-aero-lbsft"] / (qs * chord),
            "Cn": fdm["moments/n-aero-lbsft"] / (qs * span),
            "L_over_D": cl / cd if cd != 0 else float("nan"),
            "mach": fdm[self.vehicle.mach_property],
            "qbar_pa": fdm["aero/qbar-psf"] * units.PSF_TO_PA,
        }

    def body_accelerations(self):
        """(udot, vdot, wdot) [m/s^2] and (pdot, qdot, rdot) [rad/s^2] of the current state."""
        fdm = self.fdm
        lin = np.array([fdm["accelerations/udot-ft_sec2"], fdm["accelerations/vdot-ft_sec2"],
                        fdm["accelerations/wdot-ft_sec2"]]) * units.FT_TO_M
        ang = np.array([fdm["accelerations/pdot-rad_sec2"], fdm["accelerations/qdot-rad_sec2"],
                        fdm["accelerations/rdot-rad_sec2"]])
        return lin, ang

    def read(self, prop):
        """Value of any property of the current state."""
        return self.reader(prop)()

    def reader(self, prop):
        """A function of no argument returning the property's value in the current state (its node looked
        up once: equation error reads a dozen per sample, 500 000 per record)."""
        try:
            return self._nodes[prop]
        except KeyError:
            node = self.fdm.get_property_manager().get_node(prop, False)
            if node is None:
                raise InputError(f"{self.where}: unknown property '{prop}'") from None
            self._nodes[prop] = node.get_double_value
            return node.get_double_value
