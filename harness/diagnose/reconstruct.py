"""Flight-path reconstruction: low-noise angle of attack and sideslip from the kinematics.

The air-data angles are noisy; evaluating the model at noisy angles biases
equation error (errors in the regressors). The rigid-body kinematics give their
rates from the rate gyros and accelerometers (Klein & Morelli 2006, ch. 10):

    alpha_dot = q - tan(beta) (p cos(alpha) + r sin(alpha))
                + (az cos(alpha) - ax sin(alpha) + g (cos(alpha) cos(phi) cos(theta) + sin(alpha) sin(theta)))
                  / (V cos(beta))
    beta_dot  = p sin(alpha) - r cos(alpha)
                + (ay cos(beta) - sin(beta) (ax cos(alpha) + az sin(alpha)) + g cos(beta) sin(phi) cos(theta)
                   - g sin(beta) (cos(alpha) ... )) / V   (first-order form used below)

with ax, ay, az the specific forces (body axes). Their integral is exact at high
frequency but drifts; the air data are unbiased by the integration but noisy. A
zero-phase complementary combination keeps the integral above, and the air data
below, a crossover of :data:`CROSSOVER_HZ` (where the integrated gyro noise
equals the air-data noise for typical sensors). A sensor bias of the air data is
kept (it lives in the low frequencies), so that it can still be diagnosed.
"""

import numpy as np
from scipy.integrate import cumulative_trapezoid
from scipy.signal import butter, sosfiltfilt

from harness import units

CROSSOVER_HZ = 0.1
GRAVITY_POINTS = 5  # altitudes at which the model's gravity is read over a record's altitude span


def model_gravity_mps2(model, altitude_m):
    """The model's gravitational acceleration [m/s^2] at each altitude of a record.

    The planet is the model's (inverse-square on Mars, WGS84 with J2 on Earth): JSBSim is asked at
    :data:`GRAVITY_POINTS` altitudes across the span and the result interpolated.

    Parameters
    ----------
    model : harness.static.StaticModel
    altitude_m : array_like
        Altitudes [m] above the planet's reference radius.
    """
    altitude_m = np.asarray(altitude_m, dtype=float)
    points = np.linspace(np.min(altitude_m), np.max(altitude_m), GRAVITY_POINTS)
    gravity = []
    for h in points:
        model.set_state(altitude_m=float(h), speed_mps=100.0)
        gravity.append(model.read("accelerations/gravity-ft_sec2") * units.FT_TO_M)
    return np.interp(altitude_m, points, gravity) if np.ptp(points) > 0 else np.full(altitude_m.shape, gravity[0])


def _low_pass(values, rate_hz, cutoff_hz, edge="odd"):
    """Zero-phase second-order Butterworth low-pass. ``edge="even"``: the record mirrored at its ends over
    one period of the cut-off (the default odd extension of a few samples pins the output at each end to
    the end sample itself, noise included)."""
    sos = butter(2, cutoff_hz, fs=rate_hz, output="sos")
    if edge == "odd":
        return sosfiltfilt(sos, values)
    return sosfiltfilt(sos, values, padtype="even", padlen=min(len(values) - 1, int(round(rate_hz / cutoff_hz))))


def _complementary(measured, rate, rate_hz):
    integral = cumulative_trapezoid(rate, dx=1.0 / rate_hz, initial=0.0)
    # the air data's share, mirrored at the record's ends: with the default padding the reconstructed angle
    # at the first sample was the first reading, its noise whole (measured: an EFTV null record's beta
    # 0.0075 rad at t = 0 against 0.0043 a second later and 0 flown, beta noise 0.002 rad), and the replay's
    # first segment started from it
    return integral + _low_pass(measured - integral, rate_hz, CROSSOVER_HZ, edge="even")


def reconstruct_angles(data, rate_hz, g_mps2):
    """Reconstructed alpha and beta [rad] of a flight record.

    Parameters
    ----------
    data : pandas.DataFrame
        Record with alpha_rad, beta_rad, vt_mps, p/q/r_radps, phi/theta_rad, ax/ay/az_mps2.
    rate_hz : float
    g_mps2 : float or ndarray
        Gravitational acceleration [m/s^2] (per sample; :func:`model_gravity_mps2` gives the model's).

    Returns
    -------
    alpha_rad, beta_rad : ndarray
    """
    a, b = data["alpha_rad"].to_numpy(float), data["beta_rad"].to_numpy(float)
    v = np.maximum(data["vt_mps"].to_numpy(float), 1.0)
    p, q, r = (data[c].to_numpy(float) for c in ("p_radps", "q_radps", "r_radps"))
    phi, theta = data["phi_rad"].to_numpy(float), data["theta_rad"].to_numpy(float)
    ax, ay, az = (data[c].to_numpy(float) for c in ("ax_mps2", "ay_mps2", "az_mps2"))
    # the kinematic rates are evaluated along the smoothed air-data angles (their noise is then second order)
    a_s, b_s = _low_pass(a, rate_hz, 2.0), _low_pass(b, rate_hz, 2.0)
    ca, sa, cb, sb = np.cos(a_s), np.sin(a_s), np.cos(b_s), np.sin(b_s)
    g_z = g_mps2 * np.cos(phi) * np.cos(theta)
    g_x = -g_mps2 * np.sin(theta)
    g_y = g_mps2 * np.sin(phi) * np.cos(theta)
    # body accelerations of the velocity vector: specific force plus gravity
    fx, fy, fz = ax + g_x, ay + g_y, az + g_z
    alpha_dot = q - np.tan(b_s) * (p * ca + r * sa) + (fz * ca - fx * sa) / (v * cb)
    beta_dot = p * sa - r * ca + (fy * cb - sb * (fx * ca + fz * sa)) / v
    return _complementary(a, alpha_dot, rate_hz), _complementary(b, beta_dot, rate_hz)
