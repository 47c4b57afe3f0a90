"""Sensor noise of a flight record: what the data show, and what the vehicle's sensor model documents.

Third differences (:func:`harness.diagnose.signals.noise_std`) measure the white part of a
channel's noise only. Coloured noise (a Gauss-Markov process with a correlation time of many
samples, as on the ARES) is nearly invisible to them, yet it reaches the replay's residual in full
and, through the segments' initial states, the replay itself. Where the vehicle's sensor system
documents a channel's level and correlation time (properties ``systems/sensors/sigma/<column>``
and ``systems/sensors/tau-s/<column>``, as the data sheet of a real instrument would), the
diagnosis uses them; the larger of the two levels counts.
"""

import numpy as np
from scipy.signal import lfilter

from harness.diagnose.signals import noise_std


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


def channel_noise(data, documented=None):
    """Noise level [SI] of every record column: the measured white level or the documented one, the larger."""
    documented = documented or {}
    return {c: max(noise_std(data[c]), documented.get(c, (0.0, 0.0))[0]) for c in data.columns if c != "time_s"}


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
