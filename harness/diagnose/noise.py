"""Sensor noise of a flight record: what the data show, and what the vehicle's sensor model documents.

Third differences (:func:`harness.diagnose.signals.noise_std`) measure the white part of a
channel's noise only. Coloured noise (a Gauss-Markov process with a correlation time of many
samples, as on the ARES) is nearly invisible to them, yet it reaches the replay's residual in full
and, through the segments' initial states, the replay itself. Where the vehicle's sensor system
documents a channel's level and correlation time (properties ``systems/sensors/sigma/<column>``
and ``systems/sensors/tau-s/<column>``, as the data sheet of a real instrument would), the
diagnosis uses them; the larger of the two levels counts.

A channel without a documented level (a record of a model without sensor system, real flight data)
that is not a replay input gets the larger of the third-difference level and the record's own noise in the band just above the
rigid-body response (:func:`record_noise`): the residual of a smoothing fit of the channel, as SIDPAC
estimates measurement noise from the residual of its optimal Fourier smoothing (smoo; Klein and
Morelli 2006, Aircraft System Identification, AIAA, ch. 11, and Morelli's SIDPAC). Third
differences weigh the top of the spectrum, near the Nyquist frequency, and see nothing of noise
that the data system low-passed before sampling (the SIDPAC Twin Otter records, filtered near
8-15 Hz: third differences give 6e-6 rad on alpha where the spectrum's flat floor from 2 to 15 Hz
is several times that); nor of a quantised channel, whose third differences are mostly zero. For
white noise both estimate the same level.
"""

import numpy as np
from scipy.signal import butter, lfilter, sosfiltfilt, sosfreqz
from scipy.stats import median_abs_deviation

from harness.diagnose.signals import noise_std

__all__ = ["documented_noise", "channel_noise", "record_noise", "fresh_noise", "NOISE_CUTOFF_HZ"]

# the smoothing fit of record_noise: zero-phase Butterworth (run forward and backward), its cut-off twice
# signals.CUTOFF_HZ, so that the 0.2-2 Hz excitation band leaks less than 1e-4 of its amplitude into
# the residual ((2/6)^8, the 8th-order edge of the forward-backward 4th-order filter), while the band
# above it, where a data system's anti-alias filter still passes noise, is in the residual
NOISE_CUTOFF_HZ = 6.0
NOISE_ORDER = 4
MIN_SAMPLES = 64


def documented_noise(model, columns):
    """``{column: (sigma, tau_s)}`` of the model's sensor system (tau 0: white).

    Parameters
    ----------
    model : harness.static.StaticModel
    columns : iterable of str
        Record columns; those without a ``systems/sensors/sigma/<column>`` property are left out.
    """
    manager = model.fdm.get_property_manager()
    out = {}
    for column in columns:
        sigma = manager.get_node(f"systems/sensors/sigma/{column}", False)
        if sigma is None:
            continue
        tau = manager.get_node(f"systems/sensors/tau-s/{column}", False)
        out[column] = (float(sigma.get_double_value()), float(tau.get_double_value()) if tau is not None else 0.0)
    return out


def record_noise(values, rate_hz, cutoff_hz=NOISE_CUTOFF_HZ):
    """Noise level [unit of ``values``] of a channel from its own record: the residual of a smoothing fit.

    The channel is smoothed by a zero-phase low-pass filter (Butterworth of order :data:`NOISE_ORDER`
    run forward and backward, cut-off ``cutoff_hz``); the residual, measured minus smoothed, holds the
    noise above the cut-off and (below 1e-4 of its amplitude) the response. Its robust standard
    deviation (median absolute deviation times 1.4826, so that manoeuvre edges do not count) is
    divided by the square root of the share of white-noise power the residual keeps,
    ``mean over 0..f_Nyquist of (1 - |H(f)|^2)^2`` (``|H|^2`` the forward-backward filter's response),
    so that for white noise of level ``s`` the result estimates ``s``. For noise the data system
    low-passed before sampling it gives the flat level of the band between the cut-off and the
    anti-alias filter, averaged over the residual's band (a lower bound of the in-band level).

    Parameters
    ----------
    values : array_like
        Uniformly sampled channel [SI].
    rate_hz : float
        Sample rate [Hz].
    cutoff_hz : float
        Cut-off of the smoothing fit [Hz].

    Returns
    -------
    float
        The level [SI]; 0 when the record is too short (under :data:`MIN_SAMPLES`) or its Nyquist
        frequency not above ``1.25 cutoff_hz`` (no band above the smoothing to measure in).
    """
    v = np.asarray(values, dtype=float)
    if len(v) < MIN_SAMPLES or not np.isfinite(rate_hz) or rate_hz <= 2.5 * cutoff_hz:
        return 0.0
    sos = butter(NOISE_ORDER, cutoff_hz, fs=rate_hz, output="sos")
    residual = v - sosfiltfilt(sos, v)
    _, h = sosfreqz(sos, worN=4096, fs=rate_hz)
    kept = float(np.mean((1.0 - np.abs(h) ** 2) ** 2))
    return float(median_abs_deviation(residual, scale="normal") / np.sqrt(kept))


def channel_noise(data, documented=None, inputs=()):
    """Noise level [SI] of every record column.

    A documented column: the measured white level (third differences) or the documented one, the
    larger. A column without a documented level: the third-difference level or the record's own
    (:func:`record_noise`, the residual of a smoothing fit), the larger; except the replay's
    ``inputs`` (surface and throttle columns), which keep the third-difference level: they move in
    steps (doublets, 3-2-1-1) whose edges leak into a smoothing residual, and a replay takes them as
    given (their noise enters the floor only through the replay's spread). ``data`` needs ``time_s``
    for the sample rate (without it, the third-difference level alone).
    """
    documented = documented or {}
    inputs = set(inputs)
    rate_hz = np.nan
    if "time_s" in data.columns and len(data) > 1:
        rate_hz = 1.0 / float(np.median(np.diff(data["time_s"].to_numpy(float))))
    out = {}
    for c in data.columns:
        if c == "time_s":
            continue
        if c in documented:
            out[c] = max(noise_std(data[c]), documented[c][0])
        elif c in inputs:
            out[c] = noise_std(data[c])
        else:
            out[c] = max(noise_std(data[c]), record_noise(data[c], rate_hz))
    return out


def fresh_noise(n, sigma, tau_s, rate_hz, rng):
    """``n`` samples of noise of level ``sigma``: white, or first-order Gauss-Markov with correlation time ``tau_s``.

    The Gauss-Markov process starts in its stationary distribution.
    """
    white = rng.normal(0.0, 1.0, n)
    if tau_s <= 0:
        return sigma * white
    a = np.exp(-1.0 / (rate_hz * tau_s))
    coloured, _ = lfilter([np.sqrt(1 - a * a)], [1.0, -a], white[1:], zi=[a * white[0]])
    return sigma * np.concatenate([[white[0]], coloured])
