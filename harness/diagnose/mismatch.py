"""Stage 3 of the diagnosis: replay the nominal model and test its mismatch (optionally with equation error too).

The floor of a channel is what its residual would be if the model were right: the sensor noise
(measured, or the sensor model's documented level, the larger) and the replay's own spread when the
measured inputs and initial states get fresh noise of the measured kind (a second replay,
:func:`harness.diagnose.simulate.replay_floor`). The mismatch of a channel is significant when its
residual RMS is too large for noise at the floor's level (:func:`harness.diagnose.significance.floor_test`
on the residual's effective sample size); the channels share the test level by Holm's procedure.

The replay test alone is weak for effects that change how the vehicle damps or answers a control:
the replay restarts from the measured states every few seconds, so their residual stays small against
an uncertain floor. Equation error measures the same effects directly in the moment coefficients.
With ``mismatch_test="union"`` (:func:`harness.diagnose.pipeline.diagnose`) the mismatch of the record
is decided by two tests, each at half the stated level (Bonferroni,
:meth:`harness.diagnose.significance.TestLevel.split`), and is significant when either rejects: the
replay floor test above (Holm over the channels), or the equation-error screen of the candidate causes
(:func:`harness.diagnose.hypotheses.propose`, each candidate's parameter against zero on
coloured-residual bounds, Holm over the candidates) *confirmed by the replay*: some screened candidate's
likelihood ratio on the replayed outputs (every segment's initial state fitted) passes at the level in the
first selection step
(:func:`combine`, then :func:`confirm`). The second path needs both tests to reject, so its
false-alarm rate is at most the screen's (half the level) even where equation error is biased on
records of the nominal model: a bias of the coefficients alone is not called a mismatch.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from harness.diagnose.noise import channel_noise
from harness.diagnose.significance import effective_samples, floor_test, holm
from harness.diagnose.simulate import replay_floor
from harness.diagnose.variant import CausesReplay
from harness.ident.metrics import theil_u

__all__ = ["Mismatch", "replay_nominal", "combine", "confirm", "floor_of", "channel_table"]


@dataclass
class Mismatch:
    """The nominal model's replay of the estimation record and its test.

    Attributes
    ----------
    replayed : ndarray (N, ny)
        The nominal model's outputs, columns ``channels``.
    floor : ndarray (ny,)
        Floor of each channel (SI).
    channels : dict
        Per channel: ``rms``, ``theil_u``, ``floor``, ``ratio_to_floor``, ``n_effective``, ``p_value``,
        ``significant``.
    significant : bool
        The mismatch of the record: the replay test or (after :func:`combine`) the equation-error test
        rejects.
    level : harness.diagnose.significance.TestLevel
        The level of the replay test (half the stated level once combined).
    replay_significant : bool
        Some channel's replay residual is above its floor at ``level`` (Holm over the channels).
    equation_error : dict, optional
        The equation-error test (:func:`combine`): ``significant``, ``level``, ``candidates`` (how many
        passed the screen), ``best`` (key, z, p_value of the strongest), and after :func:`confirm`
        ``confirmed`` (some screened candidate's replay likelihood ratio passed).
    stated : harness.diagnose.significance.TestLevel, optional
        The stated level the two tests share.
    """

    replayed: np.ndarray
    floor: np.ndarray
    channels: dict
    significant: bool
    level: object
    replay_significant: bool = None
    equation_error: dict = None
    stated: object = None

    def test_text(self):
        replay = (f"a channel's replay residual is significant when its RMS is too large for noise at its floor "
                  f"(chi-squared on the residual's effective sample size) at {self.level.text()} over all "
                  f"channels (Holm)")
        if self.equation_error is None:
            return replay + f"; false-alarm rate {self.level.text()}"
        return (f"the mismatch is significant when either of two tests rejects, each at half the stated level "
                f"(Bonferroni, false-alarm rate {self.stated.text()} in all): {replay}; or the equation-error "
                f"screen, some candidate cause's parameter differing from zero on coloured-residual bounds at "
                f"{self.equation_error['level']:.3g} (two-sided, Holm over the candidates) that the replayed "
                f"outputs confirm (some screened candidate's likelihood ratio significant in the first selection "
                f"step)")


def floor_of(simulator, data, channels, documented, seed, base=None):
    """Floor per channel: the sensor noise and the replay's spread under fresh noise, combined (RMS).

    The sensor noise of a channel is the documented level where the sensor model gives one, else the
    record's own (:func:`harness.diagnose.noise.channel_noise`: third differences, or the residual of a
    smoothing fit, the larger; the replay's input columns by third differences). ``base``: the
    simulator's replay at theta = 0 when it is already at hand (the replay is deterministic, so it is
    not flown again).
    """
    inputs = [c for c in data.columns if c.endswith(("_rad", "_norm")) and c.split("_")[0] in simulator.controls]
    level = channel_noise(data, documented, inputs)
    noise = {c: (level[c], documented.get(c, (0.0, 0.0))[1]) for c in level}
    spread = replay_floor(simulator, np.zeros(len(simulator.names)), np.random.default_rng(seed), noise, base)
    sensor = np.array([level[c] for c in channels])
    return np.sqrt(sensor**2 + spread**2)


def channel_table(measured, replayed, channels, floor, level):
    """Per-channel RMS, Theil's U, ratio to the floor and its test (Holm over the channels)."""
    out = {}
    for j, c in enumerate(channels):
        m = measured[c].to_numpy(float)
        residual = m - replayed[:, j]
        rms = float(np.sqrt(np.mean(residual**2)))
        n_eff = effective_samples(residual)
        out[c] = {"rms": rms, "theil_u": float(theil_u(m, replayed[:, j])), "floor": float(floor[j]),
                  "ratio_to_floor": rms / float(floor[j]) if floor[j] > 0 else float("inf"),
                  "n_effective": float(n_eff), "p_value": floor_test(rms, float(floor[j]), n_eff)}
    for c, flag in zip(out, holm([s["p_value"] for s in out.values()], level)):
        out[c]["significant"] = flag
    return out


def replay_nominal(records, checks, level, seed=0):
    """Replay the nominal model against the estimation record and test the mismatch at ``level``."""
    simulator = CausesReplay(records, [], records.estimation, checks.states_estimation)
    replayed = simulator.nominal()
    floor = floor_of(simulator, records.estimation, records.channels, records.documented, seed, base=replayed)
    table = channel_table(records.estimation, replayed, records.channels, floor, level)
    significant = any(s["significant"] for s in table.values())
    return Mismatch(replayed, floor, table, significant, level, replay_significant=significant)


def combine(mismatch, candidates, stated):
    """The record's mismatch from both tests: the replay's (``mismatch``, at half of ``stated``) or the
    equation-error screen's (``candidates``, at the other half) rejecting.

    Returns
    -------
    Mismatch
        A copy with ``significant`` the union and ``equation_error`` the screen's decision.
    """
    best = candidates.screened[0] if candidates.screened else None
    equation_error = {"significant": bool(candidates.screened), "level": candidates.level.alpha,
                      "candidates": len(candidates.screened),
                      "best": None if best is None else {"key": best.key, "z": float(best.z),
                                                         "p_value": float(best.p_value)}}
    return dataclasses.replace(mismatch, significant=bool(mismatch.replay_significant or candidates.screened),
                               equation_error=equation_error, stated=stated)


def confirm(mismatch, selection):
    """The union's decision once the selection has flown the screened candidates.

    The equation-error screen makes the record mismatched only when the replayed outputs confirm one of
    its candidates (a likelihood ratio that passed in the first selection step,
    :func:`harness.diagnose.selection.select`); a replay test that rejected stands alone.

    Returns
    -------
    Mismatch
        ``mismatch`` itself for the replay test alone, else a copy with ``significant`` decided and
        ``equation_error["confirmed"]`` set.
    """
    if mismatch.equation_error is None:
        return mismatch
    confirmed = bool(selection.steps) and any(t["passed"] for t in selection.steps[0])
    equation_error = dict(mismatch.equation_error, confirmed=confirmed)
    significant = bool(mismatch.replay_significant or (equation_error["significant"] and confirmed))
    return dataclasses.replace(mismatch, significant=significant, equation_error=equation_error)
