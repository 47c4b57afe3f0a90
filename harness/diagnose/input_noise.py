"""Output error's bias from the noise of the measured surface positions, estimated and taken out.

The replay is driven by the measured positions, pick-off noise ``n`` included: its outputs hold the
model's response ``G(theta) n`` to that noise, which the measured outputs do not, and output error
lowers that response's power ``P(theta) = E sum_i (G n)^T R^-1 (G n)`` by choosing a smaller gain (more
damping, less effectiveness). Measured on the EFTV roll-damping draw at the default seed (Cl:phat
-0.0316): with every segment's initial state fitted, -0.0485 +- 0.0047 with the pick-offs' 0.0002 rad
noise, -0.0324 +- 0.0027 on the same flight recorded without it.

The unbiased estimating equation minimises the cost less the expected noise power, ``J(theta) -
P(theta) / 2``; one Newton step from the output-error optimum gives the correction

    delta theta = M^-1 grad P(theta_hat) / 2,    M = sum_i S^T R^-1 S (output error's information),

the first-order bias of errors in the input variables (Soderstrom, "Errors-in-variables methods in
system identification", Automatica 43(6), 2007).
``P`` is evaluated by simulation: the replay flown with a fresh draw of white noise of the documented
level added to each measured position (the replay filters it as it filters the record), less the replay
without it, with the same draw at ``theta_hat`` and at ``theta_hat + h_k`` (common random numbers: the
difference is smooth). Only documented levels are used (the sensor file, ``records.documented``): a
level measured from the record itself (third differences) also holds the surfaces' own fast motion
(EFTV aileron 0.00037 rad against 0.0002 documented) and would over-correct.
"""

from dataclasses import dataclass

import numpy as np

from harness.diagnose.replay import column_of

__all__ = ["InputNoiseCorrection", "input_noise_levels", "noisy_inputs", "input_noise_correction"]

STEP_OF_BOUND = 0.5  # the difference step of grad P, in parameter bounds (P is smooth on that scale)


@dataclass
class InputNoiseCorrection:
    """What :func:`input_noise_correction` found.

    Attributes
    ----------
    delta : ndarray
        The correction added to each parameter [parameter units].
    levels : dict
        ``{record column: sigma}`` of the noise added [rad].
    replays : int
        Replays flown for it.
    """

    delta: np.ndarray
    levels: dict
    replays: int


def input_noise_levels(records):
    """``{record column: documented sigma}`` of the surfaces the replay is driven by (none undocumented)."""
    out = {}
    for name in records.vehicle.controls:
        column = column_of(records.vehicle.control(name))
        if column.endswith("_rad") and column in (records.documented or {}) and column in records.estimation.columns:
            sigma = float(records.documented[column][0])
            if sigma > 0:
                out[column] = sigma
    return out


def noisy_inputs(records, levels, seed=0):
    """The estimation record with a fresh draw of white noise of ``levels`` (``{column: sigma}``) added to
    those columns (the surfaces' measured positions)."""
    rng = np.random.default_rng(seed)
    noisy = records.estimation.copy()
    for column, sigma in levels.items():
        noisy[column] = noisy[column] + sigma * rng.normal(size=len(noisy))
    return noisy


def input_noise_correction(simulate, theta, std, fisher, weight, records, seed=0, executor=None, at_theta=None):
    """The first-order output-error bias from the surfaces' measurement noise (module docstring).

    Parameters
    ----------
    simulate : harness.diagnose.segment_states.SegmentStates
        Output error's simulation (its ``simulate`` a :class:`harness.diagnose.variant.CausesReplay`).
    theta, std : ndarray
        Output error's estimate and bounds.
    fisher : ndarray (np, np)
        Its information matrix ``M``.
    weight : ndarray (ny, ny)
        ``R^-1`` at the estimate.
    records : harness.diagnose.records.Records
    seed : int
        Seed of the noise draw.
    executor : concurrent.futures.Executor, optional
    at_theta : ndarray (N, ny), optional
        ``simulate(theta)`` when already flown (output error's outputs at its optimum).

    Returns
    -------
    InputNoiseCorrection or None
        None when no surface has a documented noise level.
    """
    levels = input_noise_levels(records)
    if not levels:
        return None
    theta = np.asarray(theta, dtype=float)
    noisy = noisy_inputs(records, levels, seed)
    clean_sim, noisy_sim = simulate, simulate.reused_for(simulate.simulate.with_data(noisy))
    steps = STEP_OF_BOUND * np.maximum(np.asarray(std, dtype=float), 1e-12)
    points = [theta] + [theta + h * np.eye(len(theta))[k] for k, h in enumerate(steps)]
    jobs = [(sim, p) for p in points for sim in (clean_sim, noisy_sim)]
    known = {0: at_theta} if at_theta is not None else {}  # the clean replay at theta, when given
    todo = [k for k in range(len(jobs)) if k not in known]
    if executor is not None:
        done = [f.result() for f in [executor.submit(*jobs[k]) for k in todo]]
    else:
        done = [jobs[k][0](jobs[k][1]) for k in todo]
    flown = {**known, **dict(zip(todo, done))}

    def power(k):
        d = np.asarray(flown[2 * k + 1], dtype=float) - np.asarray(flown[2 * k], dtype=float)
        return float(np.einsum("ia,ab,ib->", d, weight, d))

    p0 = power(0)
    gradient = np.array([(power(k + 1) - p0) / h for k, h in enumerate(steps)])
    delta = np.linalg.pinv(fisher) @ gradient / 2.0
    return InputNoiseCorrection(delta, levels, len(todo))
