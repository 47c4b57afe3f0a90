"""Stage 7 of the diagnosis: output error with JSBSim in the loop on the selected causes' parameters.

The variant (the nominal model extended by the causes, :class:`harness.diagnose.variant.CausesReplay`)
is replayed against the estimation record; the parameters start at the selection's joint
equation-error estimate; the initial state of every segment is fitted with them
(:mod:`harness.diagnose.segment_states`: the measured states carry the sensors' noise, which in closed
loop the surfaces answered, and output error biased the causes' parameters to explain the transients it
starts; the components of the axes the causes act on); the standard errors are the Cramer-Rao bounds
corrected for coloured residuals. The sensitivities are forward differences, corrected between evaluations by Broyden
updates (one replay per iteration), and the fit stops when the cost changes by less than
:data:`TOL_COST` (relative), the FVSysID criterion, and both the last step and the Gauss-Newton step
on sensitivities computed afresh at the end are below :data:`TOL_STD` of every parameter's bound (on
a 30-minute record the cost criterion alone, on updated sensitivities, stopped at Cm:qhat -1.1120
where the optimum is -1.1149 +- 0.0010). Each parameter is then tested (its estimate over
its bound, two-sided, Holm over all parameters at the test level); those the outputs cannot tell
from zero are dropped and the rest refitted once, from the first fit's optimum and sensitivities. Lack of fit: a channel the causes act on (its fit changes significantly with them) that
is still above its floor means the causes do not explain the record; a channel above its floor that
they do not act on is reported, not held against them (it cannot speak for them). When output error fails (a replay diverges on the way), the equation-error estimates
stand and the report says why.
"""

from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from harness.diagnose.mismatch import channel_table
from harness.diagnose.significance import effective_samples, holm, likelihood_ratio
from harness.diagnose.input_noise import input_noise_correction
from harness.diagnose.replay import segment_samples
from harness.diagnose.segment_states import SegmentStates, freed_for
from harness.diagnose.variant import CausesReplay
from harness.errors import HarnessError
from harness.ident.output_error import OutputError

__all__ = ["Refinement", "refine", "MAX_LAG_S"]

MAX_LAG_S = 5.0  # residual autocorrelation kept to 5 s in the coloured bounds
# Output error flies segments of 2 s, not the replay's 5 s. Each segment is driven by measured surface
# positions and starts from measured states, both noisy; a lightly damped mode integrates that noise, and
# more damping shrinks the response to it, so over long segments output error buys a smaller residual with
# a larger damping (errors in variables). Measured on an EFTV roll-damping record (Cl:phat -0.0316 drawn,
# equation error -0.0307 +- 0.0031): the det R minimum lay near -0.11 with 5 s segments, between -0.03 and
# -0.06 with 2 s. For t short against the mode's time constant the noise response grows with t whatever
# the damping, while the damping's own effect on the response stays. (Measured before output error fitted
# every segment's initial state and took out the input-noise bias; whether longer segments serve now is
# not measured.)
OE_SEGMENT_S = 2.0
MAX_ITER = 8
TOL_COST = 1e-4  # FVSysID's stop: relative change of the cost (det R) between iterations ...
TOL_STD = 0.1  # ... with a last step below a tenth of every bound (a long record's optimum is sharper)


@dataclass
class Refinement:
    """The causes with their output-error estimates.

    Attributes
    ----------
    causes : list of Cause
    method : str
        How the estimates were obtained (iterations, convergence, or why equation error stands).
    dropped_terms : list of dict
        ``{"name", "value", "std", "p_value"}`` of parameters the outputs could not tell from zero.
    failures : list of str
    """

    causes: list
    method: str
    dropped_terms: list = field(default_factory=list)
    failures: list = field(default_factory=list)
    after: dict = None
    replayed: np.ndarray = None

    acted: list = field(default_factory=list)

    @property
    def lack_of_fit(self):
        """Channels the causes act on whose residual is still above the floor at the test level."""
        return [c for c, s in (self.after or {}).items() if s["significant"] and c in self.acted]

    @property
    def untouched(self):
        """Channels above their floor that the causes do not act on (a mismatch they cannot speak for)."""
        return [c for c, s in (self.after or {}).items() if s["significant"] and c not in self.acted]


def _output_error(records, checks, causes, workers, executor=None, sensitivities=None, states=None, freed=None):
    """Output error on ``causes`` from their values; returns (refined causes, the fit).

    Forward-difference sensitivities, corrected by Broyden updates between evaluations, and the
    FVSysID stop (relative cost change below 1e-4 once); every segment's initial state fitted with
    the parameters (:class:`harness.diagnose.segment_states.SegmentStates`). ``executor``: a pool already
    running (else one of ``workers`` processes is started and shut down here); ``sensitivities``: those
    at the start values when already at hand, and ``states`` the initial-state fit of a previous fit (a
    refit from its optimum); ``freed``: the state components fitted (default all;
    :func:`harness.diagnose.segment_states.freed_for`).
    """
    replayed = CausesReplay(records, causes, records.estimation, checks.states_estimation, segment_s=OE_SEGMENT_S)
    theta0 = np.array([v for c in causes for v in c.values.values()], dtype=float)
    own = executor is None and workers and workers > 1 and len(theta0) > 1
    if own:
        executor = ProcessPoolExecutor(workers)
    try:
        # every segment's initial state fitted with the causes (harness.diagnose.segment_states)
        if states is None:
            sim = SegmentStates(replayed, records.estimation[records.channels].to_numpy(dtype=float), theta0,
                                segment_samples(OE_SEGMENT_S, records.rate_hz), executor, freed=freed)
        else:
            sim = states.reused_for(replayed)
        oe = OutputError(sim, theta0, names=list(sim.names), executor=executor, max_iter=MAX_ITER, tol_cost=TOL_COST,
                         tol_theta=np.inf, tol_std=TOL_STD, difference="forward", jacobian="broyden",
                         initial_sensitivities=sensitivities, max_lag=records.samples(MAX_LAG_S))
        oe.fit(records.estimation[records.channels].to_numpy(dtype=float))
        std = np.maximum(oe.std_coloured_, oe.std_)
        # the bias from the surfaces' measurement noise (harness.diagnose.input_noise), taken out
        correction = input_noise_correction(sim, oe.theta_, std, oe.fisher_, np.linalg.inv(oe.R_), records,
                                            executor=executor, at_theta=oe.y_)
    finally:
        if own:
            executor.shutdown()
    theta = oe.theta_ + (correction.delta if correction is not None else 0.0)
    oe.input_noise_ = correction
    refined = []
    k = 0
    for c in causes:
        names = list(c.values)
        refined.append(c.with_estimates(dict(zip(names, map(float, theta[k:k + len(names)]))),
                                        dict(zip(names, map(float, std[k:k + len(names)])))))
        k += len(names)
    return refined, oe


def _tests(causes, level):
    rows = [(i, name, c.values[name], c.stds[name]) for i, c in enumerate(causes) for name in c.values]
    p = [float(2 * stats.norm.sf(abs(v) / max(s, 1e-300))) for _, _, v, s in rows]
    return rows, p, holm(p, level)


def refine(selection, mismatch, records, checks, level, workers=2, log=lambda line: None):
    """Output error on the selected causes; parameters not significant at ``level`` are dropped.

    The result's ``after`` is the estimation record's channel table with the refined causes, replayed
    in the nominal replay's segments and tested against the same floors as the nominal model
    (:func:`harness.diagnose.mismatch.channel_table`); the fit itself flies :data:`OE_SEGMENT_S`.
    """
    result = _refine(selection, records, checks, level, workers, log)
    if result.causes:
        try:
            if result.replayed is None:  # the replay of the floor's segments at the estimate
                result.replayed = CausesReplay(records, result.causes, records.estimation,
                                               checks.states_estimation)([v for c in result.causes
                                                                          for v in c.values.values()])
            result.after = channel_table(records.estimation, result.replayed, records.channels, mismatch.floor, level)
            result.acted = acted_on(records, mismatch, result.replayed, level)
        except (HarnessError, ValueError) as error:  # a replay diverged, a variant not writable
            result.failures.append(f"the replay with the refined causes failed: {error}")
            result.causes = []
    return result


def acted_on(records, mismatch, replayed, level):
    """The channels whose fit the causes change significantly (better or worse): per channel the
    likelihood-ratio statistic of the residual with and without them against chi-squared(1) at ``level``."""
    z = records.estimation[records.channels].to_numpy(float)
    out = []
    for j, c in enumerate(records.channels):
        before, after = z[:, j] - mismatch.replayed[:, j], z[:, j] - replayed[:, j]
        lr, _ = likelihood_ratio([before @ before], [after @ after], [effective_samples(before)], 1)
        if abs(lr) > stats.chi2.isf(level.alpha, 1):
            out.append(c)
    return out


def _refine(selection, records, checks, level, workers, log):
    causes = list(selection.causes)
    n_parameters = sum(len(c.values) for c in causes)
    # the initial states of the axes the causes act on (harness.diagnose.segment_states)
    freed = freed_for({c for h in selection.chosen for c in h.coefficients})
    executor = ProcessPoolExecutor(workers) if workers and workers > 1 and n_parameters > 1 else None
    try:
        return _refine_on(causes, records, checks, level, workers, log, executor, freed)
    finally:
        if executor is not None:
            executor.shutdown()


def _refine_on(causes, records, checks, level, workers, log, executor, freed=None):
    failures, dropped = [], []
    sensitivities = states = None
    for attempt in range(2):
        try:
            refined, oe = _output_error(records, checks, causes, workers, executor, sensitivities, states, freed)
        except (HarnessError, ValueError) as error:  # a replay diverged, a variant not writable
            failures.append(f"output error failed ({error}); the equation-error estimates stand")
            log(failures[-1])
            return Refinement(causes, "equation error (output error failed)", dropped, failures)
        method = (f"output error ({oe.n_iter_} iterations, converged {bool(oe.converged_)}; each segment's "
                  f"initial state fitted)")
        rows, p, significant = _tests(refined, level)
        if all(significant) or attempt == 1:  # the floor's segments differ from the fit's: replayed anew in refine
            return Refinement(refined, method, dropped, failures)
        keep = {}
        for (i, name, value, std), pv, ok in zip(rows, p, significant):
            if ok:
                keep.setdefault(i, []).append(name)
            else:
                dropped.append({"name": name, "value": float(value), "std": float(std), "p_value": pv})
        causes = [refined[i].restricted(names) for i, names in sorted(keep.items())]
        log(f"output error: {len(dropped)} parameter(s) not significant, dropped: "
            + ", ".join(d["name"] for d in dropped))
        if not causes:
            return Refinement([], method, dropped, failures)
        # the refit starts from the first optimum with the kept parameters' sensitivities there (Broyden
        # updates correct them for the dropped ones' absence)
        sensitivities = oe.sensitivities_[:, :, [j for j, ok in enumerate(significant) if ok]]
        states = oe.simulate
    return Refinement(causes, method, dropped, failures)
