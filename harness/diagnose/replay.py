"""Replay: fly a model against the measured inputs of a flight record.

The model is flown open loop with its surfaces following the measured positions
(actuators bypassed, control law and excitation off, sensor noise off: the
manifest's ``[settings.static]`` properties), in segments of
:data:`SEGMENT_S` seconds, each started from the measured state (angles from the
flight-path reconstruction). Short segments keep the comparison local: a
neutral spiral or a slow phugoid does not accumulate into a mismatch that no
aerodynamic change could explain. The model's own sensor outputs are compared
with the record, so that a sensor bias or scale factor of a model variant is
seen as it would be measured.

Any JSBSim model is driven by what was measured: a model without manifest is flown from its
driven copy (:mod:`harness.inferred`), whose surface positions are set directly whatever its
FCS, actuators or hysteresis; a record's measured thrust (``thrust_n``) is written every frame to
the thrust drive of the record's model (:mod:`harness.measured`, mass properties included). A
model with engines first runs them at the first segment's state for :data:`ENGINE_SETTLE_S`:
their spool and propeller speed are states that the initial conditions do not set.
"""

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.signal import butter, savgol_filter, sosfiltfilt

from harness import units
from harness.diagnose.reconstruct import model_gravity_mps2, reconstruct_angles
from harness.errors import SimulationError
from harness.measured import THRUST_PROPERTY

SEGMENT_S = 5.0
# Rates, attitude and body velocities integrated by fourth-order Adams-Bashforth (JSBSim's value 5), as
# the experiment scripts: the default rectangular Euler puts the rates half a frame behind the moments
# that drive them and the attitude (hence alpha) half a frame behind the rates, and second order still
# leaves (5/12) (omega dt)^2 between rates and moments: errors of the replay that equation error and
# output error would read as damping and control effectiveness.
INTEGRATOR = 5
INTEGRATORS = ("simulation/integrator/rate/rotational", "simulation/integrator/position/rotational",
               "simulation/integrator/rate/translational")
# What each record column measures, as JSBSim properties and the factor to SI. They are read at the
# end of a frame, when the state, the auxiliary values and the forces all describe the same instant.
TRUTH = {
    "alpha_rad": (("aero/alpha-rad",), 1.0),
    "beta_rad": (("aero/beta-rad",), 1.0),
    "p_radps": (("velocities/p-rad_sec",), 1.0),
    "q_radps": (("velocities/q-rad_sec",), 1.0),
    "r_radps": (("velocities/r-rad_sec",), 1.0),
    "phi_rad": (("attitude/phi-rad",), 1.0),
    "theta_rad": (("attitude/theta-rad",), 1.0),
    "vt_mps": (("velocities/vt-fps",), units.FT_TO_M),
    "ax_mps2": (("forces/fbx-total-lbs", "inertia/mass-slugs"), units.FT_TO_M),
    "ay_mps2": (("forces/fby-total-lbs", "inertia/mass-slugs"), units.FT_TO_M),
    "az_mps2": (("forces/fbz-total-lbs", "inertia/mass-slugs"), units.FT_TO_M),
}
CHANNELS = tuple(TRUTH)


@dataclass
class Replay:
    """A replayed model: its outputs at the record's samples, and where segments start."""

    outputs: pd.DataFrame
    segment_starts: list


INITIAL_WINDOW_S = 0.275  # span of the local cubic fit giving a segment's initial state (11 samples at 40 Hz)


POSITION_CUTOFF_HZ = 8.0


def column_of(control):
    """The record column of a control: ``<name>_rad`` for a surface, ``<name>_norm`` for a throttle."""
    from harness.linearize import input_name

    return input_name(control)


def frame_time_s(rate_hz, model_dt_s):
    """Frame time [s] a replay flies at: a whole number of frames per record sample, nearest the model's own.

    40 Hz records on a 1/120 s model keep 1/120 s (3 frames per sample); 50 Hz records give 0.01 s.
    """
    per_sample = max(1, int(round(1.0 / (rate_hz * model_dt_s))))
    if abs(per_sample * model_dt_s * rate_hz - 1.0) <= 1e-6:
        return model_dt_s
    return 1.0 / (rate_hz * per_sample)


def position_cutoff_hz(vehicle):
    """Cut-off [Hz] of the low-pass on the measured surface positions, or None for none.

    :data:`POSITION_CUTOFF_HZ` for a model with a manifest: its surfaces move through the model's
    actuators, whose bandwidth lies below it, so the filter takes out sensor noise and nothing the
    model could follow. None for a driven copy of a model without manifest (:mod:`harness.inferred`):
    there the measured position is written to the surface directly, with no actuator, and the true
    surface may move faster than the cut-off (a stock c172x's surfaces step within one frame). On a
    noise-free c172x record the 8 Hz filter alone left a side-acceleration residual of 0.0126 m/s^2
    RMS (0.0041 without it), an error the replay floor does not contain.
    """
    if (getattr(vehicle, "inferred", None) or {}).get("controls"):
        return None
    return POSITION_CUTOFF_HZ


def _position_filter(values, rate_hz, cutoff_hz=POSITION_CUTOFF_HZ):
    if cutoff_hz is None or len(values) < 30 or cutoff_hz >= 0.5 * rate_hz:
        return values
    sos = butter(2, cutoff_hz, fs=rate_hz, output="sos")
    return sosfiltfilt(sos, values)


def initial_states(data, rate_hz, g_mps2):
    """The measured state at every sample, for segment starts.

    ``g_mps2`` is the gravitational acceleration [m/s^2] (scalar or per sample) of the
    flight-path reconstruction.

    Angles come from the flight-path reconstruction; the other states from a local cubic fit
    (Savitzky-Golay) over :data:`INITIAL_WINDOW_S` seconds, which removes most of the noise without the
    lag or the edge effects of a whole-record filter.
    """
    alpha, beta = reconstruct_angles(data, rate_hz, g_mps2)
    samples = max(5, 2 * int(round((INITIAL_WINDOW_S * rate_hz - 1) / 2)) + 1)  # nearest odd, enough for a cubic
    window = min(samples, len(data) - (1 - len(data) % 2))
    frame = pd.DataFrame({c: savgol_filter(data[c].to_numpy(float), window, 3) for c in
                          ("alt_m", "vt_mps", "theta_rad", "phi_rad", "psi_rad", "p_radps", "q_radps", "r_radps")})
    frame["alpha_rad"], frame["beta_rad"] = alpha, beta
    for c in ("lat_deg", "lon_deg"):
        frame[c] = data[c].to_numpy() if c in data.columns else 0.0
    return frame


def segment_samples(segment_s, rate_hz):
    """Samples per replay segment of ``segment_s`` seconds at ``rate_hz`` (at least 2)."""
    return max(2, int(round(segment_s * rate_hz)))


def segment_bounds(n_samples, per_segment):
    """``[(first, end), ...]`` of the replay's segments: a new one every ``per_segment`` samples, the last one
    running to the end of the record."""
    starts = list(range(0, n_samples - 1, per_segment))
    return [(a, n_samples if a == starts[-1] else a + per_segment) for a in starts]


ENGINE_SETTLE_S = 3.0  # engines (spool, propeller speed) run at least this long at the first initial state
ENGINE_SETTLE_MAX_S = 30.0  # ... and at most this long, until their thrust has settled
ENGINE_SETTLE_TOL = 1e-4  # settled: the engines' total thrust changed by less than this fraction over a check span
ENGINE_SETTLE_CHECK_S = 0.5


def _settle_engines(model, init, controls, properties, sensors, thrust_lbs):
    """Bring the engines' own states (spool, propeller speed: not reset by the initial conditions) to the first
    segment's condition: hold its state and controls, re-setting the rigid-body state every frame, for at least
    :data:`ENGINE_SETTLE_S` and until the engines' total thrust changes by less than :data:`ENGINE_SETTLE_TOL`
    (relative) over :data:`ENGINE_SETTLE_CHECK_S` (at most :data:`ENGINE_SETTLE_MAX_S`), so that the first segment
    does not start with an engine still spooling up. (A fixed 3 s left the stock c172x's propeller short of its
    speed: a noise-free record then replayed with ax 0.0107 m/s^2 RMS instead of 0.0017.)"""
    init = {k: float(v) for k, v in init.items()}
    for column, (bias, scale) in (sensors or {}).items():
        if column in init:
            init[column] = (init[column] - bias) / scale
    props = dict(properties or {}, **({} if thrust_lbs is None else {THRUST_PROPERTY: thrust_lbs}))
    fdm = model.fdm
    propulsion = fdm.get_propulsion()
    engines = [f"propulsion/engine[{k}]/thrust-lbs" for k in range(propulsion.get_num_engines())]

    def thrust():
        return sum(fdm[p] for p in engines)

    dt = fdm.get_delta_t()
    check = max(1, int(round(ENGINE_SETTLE_CHECK_S / dt)))
    minimum, maximum = int(round(ENGINE_SETTLE_S / dt)), int(round(ENGINE_SETTLE_MAX_S / dt))
    previous = None
    for frame in range(maximum):
        model.set_state(altitude_m=init["alt_m"], speed_mps=init["vt_mps"], alpha_rad=init["alpha_rad"],
                        beta_rad=init["beta_rad"], theta_rad=init["theta_rad"], phi_rad=init["phi_rad"],
                        psi_rad=init["psi_rad"], p_radps=init["p_radps"], q_radps=init["q_radps"],
                        r_radps=init["r_radps"], controls=controls, properties=props)
        fdm.run()
        if (frame + 1) % check == 0:
            now = thrust()
            if (previous is not None and frame + 1 >= minimum
                    and abs(now - previous) <= ENGINE_SETTLE_TOL * max(abs(now), 1.0)):
                return
            previous = now


def replay(model, data, rate_hz, controls, properties=None, channels=CHANNELS, sensors=None,
           segment_s=SEGMENT_S, states=None):
    """Replay ``model`` against a record.

    Parameters
    ----------
    model : harness.static.StaticModel
    data : pandas.DataFrame
        The record (its ``<control>_rad`` and ``<control>_norm`` columns drive the controls).
    rate_hz : float
    controls : list of str
    properties : dict, optional
        Model properties to hold (extension parameters).
    channels : sequence of str
        Record columns to produce (see :data:`TRUTH`).
    sensors : dict, optional
        ``{column: (bias, scale)}``: a sensor model, ``reading = scale * truth + bias``; the
        segment's initial state is then ``(measured - bias) / scale``.
    segment_s : float
    states : pandas.DataFrame, optional
        Precomputed :func:`initial_states` (default: computed with the model's gravity).

    Returns
    -------
    Replay
    """
    fdm = model.fdm
    dt = frame_time_s(rate_hz, fdm.get_delta_t())
    fdm.set_dt(dt)
    for prop in INTEGRATORS:
        fdm[prop] = INTEGRATOR
    per_sample = int(round(1.0 / (rate_hz * dt)))
    manager = fdm.get_property_manager()
    columns = [c for c in channels if c in data.columns and c in TRUTH]
    # every frame's reads are raw property values, one row per record sample; the units and the
    # force-over-mass quotients are applied to whole columns afterwards (the same operations, in bulk)
    nodes = [manager.get_node(p, False) for c in columns for p in TRUTH[c][0]]
    getters = [node.get_double_value for node in nodes]
    if states is None:
        states = initial_states(data, rate_hz, model_gravity_mps2(model, data["alt_m"]))
    time = data["time_s"].to_numpy(float)
    # the measured positions pass a zero-phase low-pass above the actuators' bandwidth: their noise would
    # otherwise drive the model (a near-neutral roll mode integrates it) and raise the replay's floor
    # (a driven copy's surfaces take the measured positions unfiltered: see position_cutoff_hz)
    cutoff_hz = position_cutoff_hz(model.vehicle)
    positions = {name: _position_filter(data[column_of(model.vehicle.control(name))].to_numpy(float), rate_hz,
                                        cutoff_hz)
                 for name in controls}
    command = {name: model.vehicle.control(name) for name in controls}
    command_nodes = {name: manager.get_node(command[name].command, False) for name in controls}
    # measured thrust stands in for the engines when the model is the record's (harness.measured)
    thrust_node = manager.get_node(THRUST_PROPERTY, False) if "thrust_n" in data.columns else None
    thrust_lbs = data["thrust_n"].to_numpy(float) / units.LBF_TO_N if thrust_node is not None else None
    raw = np.full((len(data), len(getters)), np.nan)
    per_segment = segment_samples(segment_s, rate_hz)
    bounds = segment_bounds(len(data), per_segment)
    starts = [a for a, _ in bounds]
    sensors = sensors or {}

    if fdm.get_propulsion().get_num_engines() > 0:
        _settle_engines(model, states.iloc[0], {n: positions[n][0] for n in controls}, properties, sensors,
                        None if thrust_lbs is None else float(thrust_lbs[0]))
    for start, end in bounds:  # the last segment runs to the end
        init = {k: float(v) for k, v in states.iloc[start].items()}
        for column, (bias, scale) in sensors.items():
            if column in init:
                init[column] = (init[column] - bias) / scale
        model.set_state(altitude_m=init["alt_m"], speed_mps=init["vt_mps"], alpha_rad=init["alpha_rad"],
                        beta_rad=init["beta_rad"], theta_rad=init["theta_rad"], phi_rad=init["phi_rad"],
                        psi_rad=init["psi_rad"], p_radps=init["p_radps"], q_radps=init["q_radps"],
                        r_radps=init["r_radps"], controls={n: positions[n][start] for n in controls},
                        properties=dict(properties or {}, **({} if thrust_lbs is None else
                                                             {THRUST_PROPERTY: float(thrust_lbs[start])})), latitude_deg=init["lat_deg"], longitude_deg=init["lon_deg"],
                        fresh=True)
        raw[start] = [get() for get in getters]
        # Record sample start+m describes the state 3m frames after the segment's initial state (both
        # one frame before their stamps); frame j's surfaces are the measured ones of that instant.
        frames = (end - start - 1) * per_sample
        frame_times = time[start] + np.arange(1, frames + 1) * dt
        # every frame's commands at once (vectorised, the same values), as plain floats for the frame loop
        setters = [(command_nodes[n].set_double_value,
                    command[n].command_value(np.interp(frame_times, time[start:end], positions[n][start:end])).tolist())
                   for n in controls]
        if thrust_lbs is not None:
            setters.append((thrust_node.set_double_value,
                            np.interp(frame_times, time[start:end], thrust_lbs[start:end]).tolist()))
        run = fdm.run
        j = 0
        for row in range(start + 1, end):
            for _ in range(per_sample):
                for set_value, values in setters:
                    set_value(values[j])
                j += 1
                if not run():
                    break
            else:
                raw[row] = [get() for get in getters]
                continue
            break
        if not np.all(np.isfinite(raw[start:end])):
            raise SimulationError(f"{model.vehicle.xml_path}: replay diverged in the segment starting at "
                                  f"t = {time[start]:.2f} s")
    out, k = {}, 0
    for c in columns:
        if len(TRUTH[c][0]) == 2:
            out[c] = raw[:, k] / raw[:, k + 1] * TRUTH[c][1]
        else:
            out[c] = raw[:, k] * TRUTH[c][1]
        k += len(TRUTH[c][0])
    frame = pd.DataFrame(out, columns=columns)
    for column, (bias, scale) in sensors.items():
        if column in frame.columns:
            frame[column] = scale * frame[column] + bias
    return Replay(frame, starts)
