"""A small flight recorder for stock JSBSim aircraft: truth plus seeded white noise, as a flight record.

It stands for the user's own recorder: it knows nothing of the project's vehicles, sensor
systems or manifests. It flies any model of a JSBSim root (a copy of a jsbsim-wheel aircraft
with its engine/ and systems/, edited or not), trimmed by JSBSim in level flight with the
engine running, under a simple pilot loop in Python (pitch attitude held by the elevator,
wings levelled by the ailerons, a yaw damper on the rudder) while an excitation programme
plays on all three axes (doublets and 3-2-1-1 inputs on elevator, aileron and rudder, every axis
excited again in the last 30 % of the record), each added to the pilot's command. Every pulse
edge ramps over :data:`RAMP_S`, as a servo or a pilot moves a surface: the stock c172x's rudder has
no actuator, so a commanded step would move it within one frame, between two samples of the record,
and a replay (which interpolates the measured positions between samples) would see it as a ramp over
a whole sample interval. Measured on a noise-free nominal c172x record (seed 1): with steps, the
nominal replay's residual RMS was 4.7e-4 rad in beta, 1.1e-3 rad/s in p and in r, 4.1e-3 m/s2 in ay,
almost all of it in the segments with rudder inputs (three to six times a tenth of :data:`NOISE`);
with 0.1 s ramps 2.2e-5 rad, 2.6e-4 and 6.0e-5 rad/s, 1.7e-4 m/s2.

Each sample is the model's state read after the frame (when state, air data and forces agree),
in the flight-record schema of :mod:`harness.record`: surfaces by the flight-test convention
(``aileron_rad`` = (left - right) / 2, positive rolling the right wing down), specific forces
from the total forces over the mass, plus independent white noise of :data:`NOISE` from a seeded
generator, and optional constant sensor biases.
"""

import math
from pathlib import Path

import jsbsim
import numpy as np
import pandas as pd

from harness import units
from harness.diagnose.replay import INTEGRATOR, INTEGRATORS
from harness.record import write_record

__all__ = ["NOISE", "PROGRAMME", "record"]

# white-noise level [SI] of each recorded channel (typical light-aircraft instrumentation)
NOISE = {"alpha_rad": math.radians(0.1), "beta_rad": math.radians(0.1), "p_radps": math.radians(0.2),
         "q_radps": math.radians(0.2), "r_radps": math.radians(0.2), "phi_rad": math.radians(0.1),
         "theta_rad": math.radians(0.1), "psi_rad": math.radians(0.1), "vt_mps": 0.1, "alt_m": 0.5,
         "ax_mps2": 0.02, "ay_mps2": 0.02, "az_mps2": 0.02, "elevator_rad": math.radians(0.05),
         "aileron_rad": math.radians(0.05), "rudder_rad": math.radians(0.05), "throttle_norm": 0.002,
         "v_north_mps": 0.05, "v_east_mps": 0.05, "v_down_mps": 0.05, "mach": 0.0003, "qbar_pa": 2.0}
# (axis, start [s], pulse [s], amplitude [command, -norm], shape): shapes 'doublet' (1, -1) and '3211'
PROGRAMME = (("elevator", 2.0, 0.5, 0.12, "3211"), ("aileron", 6.0, 1.0, 0.25, "doublet"),
             ("rudder", 10.0, 1.0, 0.35, "doublet"), ("elevator", 14.0, 1.0, 0.10, "doublet"),
             ("rudder", 18.0, 0.6, 0.30, "3211"), ("aileron", 22.0, 0.6, 0.25, "3211"),
             # the last 30 % (a held-out validation part) excites every axis again
             ("aileron", 29.0, 1.0, 0.25, "doublet"), ("elevator", 32.5, 0.5, 0.12, "3211"),
             ("rudder", 36.0, 0.6, 0.30, "3211"))
SHAPES = {"doublet": (1, 1, -1, -1), "3211": (1, 1, 1, -1, -1, 1, -1)}  # unit pulses of the pulse length / 2
RAMP_S = 0.1  # every pulse edge ramps over this time (four samples at 40 Hz; below the 0.25 s half-pulse)
COMMAND = {"elevator": "fcs/elevator-cmd-norm", "aileron": "fcs/aileron-cmd-norm", "rudder": "fcs/rudder-cmd-norm"}


def excitation(t_s, programme=PROGRAMME, ramp_s=RAMP_S):
    """The programme's commands at time ``t_s`` [s]: ``{axis: value}`` (-norm units).

    The square pulses averaged over the last ``ramp_s`` (each edge a linear ramp of that length,
    ending ``ramp_s`` after the square edge; 0: steps).
    """
    out = {axis: 0.0 for axis in COMMAND}
    for axis, start, pulse, amplitude, shape in programme:
        half = 0.5 * pulse
        for k, sign in enumerate(SHAPES[shape]):
            t0, t1 = start + k * half, start + (k + 1) * half
            if ramp_s > 0:
                share = max(0.0, min(t_s, t1) - max(t_s - ramp_s, t0)) / ramp_s
            else:
                share = 1.0 if t0 <= t_s < t1 else 0.0
            out[axis] += amplitude * sign * share
    return out


def _truth(fdm):
    mass = fdm["inertia/mass-slugs"]
    return {
        "alt_m": fdm["position/h-sl-ft"] * units.FT_TO_M,
        "lat_deg": fdm["position/lat-geod-deg"], "lon_deg": fdm["position/long-gc-deg"],
        "vt_mps": fdm["velocities/vt-fps"] * units.FT_TO_M, "mach": fdm["velocities/mach"],
        "qbar_pa": fdm["aero/qbar-psf"] * units.PSF_TO_PA,
        "alpha_rad": fdm["aero/alpha-rad"], "beta_rad": fdm["aero/beta-rad"],
        "p_radps": fdm["velocities/p-rad_sec"], "q_radps": fdm["velocities/q-rad_sec"],
        "r_radps": fdm["velocities/r-rad_sec"],
        "phi_rad": fdm["attitude/phi-rad"], "theta_rad": fdm["attitude/theta-rad"],
        "psi_rad": fdm["attitude/psi-rad"],
        "ax_mps2": fdm["forces/fbx-total-lbs"] / mass * units.FT_TO_M,
        "ay_mps2": fdm["forces/fby-total-lbs"] / mass * units.FT_TO_M,
        "az_mps2": fdm["forces/fbz-total-lbs"] / mass * units.FT_TO_M,
        "v_north_mps": fdm["velocities/v-north-fps"] * units.FT_TO_M,
        "v_east_mps": fdm["velocities/v-east-fps"] * units.FT_TO_M,
        "v_down_mps": fdm["velocities/v-down-fps"] * units.FT_TO_M,
        "elevator_rad": fdm["fcs/elevator-pos-rad"],
        "aileron_rad": 0.5 * (fdm["fcs/left-aileron-pos-rad"] - fdm["fcs/right-aileron-pos-rad"]),
        "rudder_rad": fdm["fcs/rudder-pos-rad"],
        "throttle_norm": fdm["fcs/throttle-pos-norm"],
    }


def record(root, aircraft, out, seed, duration_s=40.0, rate_hz=40.0, altitude_m=1500.0, speed_kts=100.0,
           biases=None, programme=PROGRAMME, noise=None):
    """Fly ``aircraft`` of ``root`` under the pilot loop and the programme; write a flight record.

    Parameters
    ----------
    root : str or pathlib.Path
        JSBSim root (aircraft/NAME/NAME.xml, engine/, systems/).
    aircraft : str
    out : str or pathlib.Path
        Record CSV to write (sidecar beside it).
    seed : int
        Seed of the noise generator.
    duration_s : float
        Length [s].
    rate_hz : float
        Sample rate [Hz]; a whole number of the model's frames per sample (40 Hz: 3 frames at 120 Hz).
    altitude_m : float
        Trim altitude [m].
    speed_kts : float
        Trim calibrated airspeed [kt] (JSBSim's ``ic/vc-kts``).
    biases : dict, optional
        ``{column: bias}`` constant sensor biases [SI] added to the recorded channel.
    programme : tuple
        Excitation (see :data:`PROGRAMME`).
    noise : dict, optional
        White-noise levels (default :data:`NOISE`).

    Returns
    -------
    pathlib.Path
        The record written.
    """
    fdm = jsbsim.FGFDMExec(str(root), None)
    fdm.set_debug_level(0)
    if not fdm.load_model(aircraft):
        raise RuntimeError(f"{root}: JSBSim could not load {aircraft}")
    for prop in INTEGRATORS:  # as the replay: no half-frame lag of the rates or the attitude
        fdm[prop] = INTEGRATOR
    fdm["ic/h-sl-ft"] = altitude_m * units.M_TO_FT
    fdm["ic/vc-kts"] = speed_kts
    fdm["ic/gamma-deg"] = 0.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["fcs/throttle-cmd-norm"] = 0.7
    fdm.do_trim(1)
    trim = {axis: fdm[prop] for axis, prop in COMMAND.items()}
    theta_ref = fdm["attitude/theta-rad"]
    dt = fdm.get_delta_t()
    per_sample = int(round(1.0 / (rate_hz * dt)))
    if abs(per_sample * dt * rate_hz - 1.0) > 1e-9:
        raise ValueError(f"rate_hz {rate_hz}: not a whole number of the model's frames ({1.0 / dt:g} Hz)")
    rows = []
    n_frames = int(round(duration_s / dt))
    for frame in range(n_frames + 1):
        if frame % per_sample == 0:
            rows.append({"time_s": frame * dt, **_truth(fdm)})
        t = frame * dt
        extra = excitation(t, programme)
        theta, phi = fdm["attitude/theta-rad"], fdm["attitude/phi-rad"]
        p, q, r = fdm["velocities/p-rad_sec"], fdm["velocities/q-rad_sec"], fdm["velocities/r-rad_sec"]
        # the pilot: elevator (positive nose down) holds the trim pitch attitude, ailerons (positive right wing
        # down) level the wings, the rudder (positive nose left) damps the yaw rate
        fdm[COMMAND["elevator"]] = trim["elevator"] - 2.0 * (theta_ref - theta) + 0.5 * q + extra["elevator"]
        fdm[COMMAND["aileron"]] = trim["aileron"] - 1.5 * phi - 0.3 * p + extra["aileron"]
        fdm[COMMAND["rudder"]] = trim["rudder"] + 0.8 * r + extra["rudder"]
        if frame < n_frames and not fdm.run():
            break
    data = pd.DataFrame(rows)
    rng = np.random.default_rng(seed)
    levels = dict(NOISE if noise is None else noise)
    for column, sigma in levels.items():
        if column in data.columns and sigma > 0:
            data[column] = data[column] + rng.normal(0.0, sigma, len(data))
    for column, bias in (biases or {}).items():
        data[column] = data[column] + bias
    data["psi_rad"] = np.angle(np.exp(1j * data["psi_rad"]))  # heading in (-pi, pi]: no jump near north
    source = {"recorder": "harness.testing.recorder", "root": str(Path(root).resolve()), "aircraft": aircraft,
              "trim": {"altitude_m": altitude_m, "speed_kts": speed_kts}, "programme": [list(p) for p in programme]}
    return write_record(data, out, aircraft, rate_hz, seed=seed, source=source,
                        extra={"noise": levels, "biases": dict(biases or {}),
                               "cg_frame": "none recorded"})
