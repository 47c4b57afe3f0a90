"""Stage 6 of the diagnosis: which causes the record shows, by forward selection.

The one place that selects. It runs only when the nominal model's mismatch is significant
(:mod:`harness.diagnose.mismatch`: the replay test, or with ``mismatch_test="union"`` the replay test or
the equation-error screen, each at half the stated level), so that a record of the nominal model gets a
cause at most at the stated rate.

*Discovery* is the equation-error screen (:mod:`harness.diagnose.hypotheses`): a candidate's
parameter differs from zero on coloured-residual bounds, Holm over the candidates. After each step
the candidates are proposed and screened again, at the same level, on the equation-error residual
the causes already chosen leave (a weaker cause hides behind a stronger one).

*Confirmation* is the replay: every screened candidate is added to the causes already chosen, all
their parameters are fitted together to the equation-error residual, and the extended model is
replayed against the estimation record. Every segment of a replay starts from the measured states,
whose noise the surfaces answered in closed loop, so the transient that noise starts in each segment
is in the replay's residual, and a candidate that changes how the segments start or answer can fit
part of it. Both replays are therefore compared with every segment's initial state fitted
(:class:`harness.diagnose.segment_states.SegmentStates`, linearised at the nominal model: one replay
per freed state component, flown once per selection; the components of the axes the candidate acts
on, :func:`harness.diagnose.segment_states.freed_for`), as output error does; a candidate that the
replay as flown shows at the level and the fitted one does not is tested again with its own state
sensitivities (those of the model extended by it, one more replay per state component: a damping
candidate's transients decay faster than the nominal model's, and with the nominal's sensitivities
the fitted initial states mimic part of a damping change; measured: an EFTV yaw damping of -4.30
drawn, Cn:rhat at its equation-error value -2.41, likelihood ratio 609 as flown, 4.5 with the
nominal's sensitivities and 273 with its own). The likelihood-ratio
statistic of the candidate against the current model on the fitted outputs (per channel an unknown
noise variance on the effective sample size of the current residual; a channel the candidate does not
change adds nothing) must pass chi-squared at the test level, Holm over the step's candidates. A cause
is thus named only when both the coefficients (equation error) and the responses (the replay) show
it, each at the level: a bias of one evidence path alone does not name a cause. (Measured: with the
replay only required to be no worse, the lateral equation-error bias of the EFTV named a cause on 3
of 6 null records. Without the initial states fitted, the replay confirmed a Cn-alpha and a 0.7 ms
elevator delay, both equation-error biases of the ARES closed loop, on 2 of 50 ARES null records at
seeds 90000-90099, and let 4 of 50 through as mismatched; with them, 0 and 1 of the same 50; over
every candidate of the first 20 of those records at its equation-error value, 880 trials, the
statistic passed the 1 % point of chi-squared(1) on 0.8 % of them, against 3.7 % without.) Sensor
causes are also checked against the flight-path reconstruction (below). Among the candidates
confirmed, the lowest BIC enters, on the replay as flown (initial states as measured: the fitted
statistics of the candidates that were not tested again carry the nominal model's state sensitivities,
which err on the side of naming nothing, and the ranking should not); within
2 BIC units, which the record cannot tell apart, a mechanism before a library term
(``BIC_EQUIVALENT``). The likelihood ratio is evaluated at the equation-error estimate, not at the
output-error optimum: it is smaller than the optimum's, so the test errs on the side of naming
nothing. (At the best point of the line from the current model to that estimate it is not a test at
the level: over every candidate of 20 EFTV null records, seeds 90000-90039, it passed the 1 % point of
chi-squared(1) on 12 % of the 900 trials, 6.6 % at the estimate, so that even there the EFTV's
replay test is not at its level. The cause is the surfaces' pick-off noise, which drives the replay:
a Wald test at the linearised output-error optimum on coloured-residual bounds passes its 1 % point
on 3.7 % of the ARES trials, whose surfaces are measured exactly, and on 27 % of the EFTV's,
systematically (Cl:phat at median z +7.6 on all 20 records); with the pick-offs' noise off, one
record's longitudinal candidates fell from z of about 4 to below 1; the first-order input-noise
correction of output error takes out only part of it on these 5 s segments, 24 %;
``benchmarks/replay_test_null.py``. Since the flight-path reconstruction's record ends were mended the
likelihood ratio at the estimate passes on 7.8 % of the EFTV's trials, 0.7 % of the ARES's.) A
candidate whose replay diverges is dropped with its reason.

*Form* (lack of fit), a condition of entry, tested twice: in equation error (:func:`split_consistency`),
the causes with the candidate are fitted apart where each sensitivity is small and where it is large;
in the replayed outputs (:func:`output_split`), the fraction of the candidate's change of the outputs
that the record shows is fitted apart where that change is small and where it is large. Causes of the
right form have one value in both parts (up to their coloured-residual bounds), while a cause that
only approximates an effect outside the library takes values that depend on the amplitude. Wald
tests at the level; the candidate is refused when both reject (an intersection-union test: its level
is at most the level of the cleaner of the two). Each domain has a bias of its own where the
excitation is small: equation error's control regressors are the measured positions, which in closed
loop carry the law's answer to the sensors' noise (measured: five true ARES aileron and rudder
effectiveness changes in 24 draws refused at p = 1e-5 to 0.0025, the small-sensitivity half near no
change; the outputs pass them, p = 0.05 to 0.3, the ARES surfaces being measured exactly), and the
replay is driven by measured positions whose noise it carries (an EFTV aileron effectiveness, whose
pick-offs are noisy, at p = 0.0026 in the outputs, 0.22 in equation error). A sensor cause of an
air-data angle must also agree with the flight-path reconstruction, which is independent of the
aerodynamic model (:func:`kinematic_agreement`). A candidate failing either is refused (and listed),
and the next confirmed candidate is tried. A mismatch whose candidates are all refused is
"unexplained".
"""

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from harness.diagnose.check import kinematic_flow
from harness.diagnose.hypotheses import MAX_LAG_S, NOISE_SHARE_MAX, dense, joint_fit, noise_correction, rescreen
from harness.diagnose.significance import bic, effective_samples, holm, likelihood_ratio, wald_test
from harness.diagnose.replay import SEGMENT_S, segment_samples
from harness.diagnose.segment_states import SegmentStates, freed_for
from harness.diagnose.variant import CausesReplay, replay_many
from harness.ident.covariance import coloured_covariance
from harness.ident.least_squares import ordinary_least_squares

__all__ = ["Selection", "select", "split_consistency", "FittedCurrent", "fitted_rss", "segment_states", "MAX_CAUSES"]

MAX_CAUSES = 4  # forward selection stops after this many causes (each step costs one replay per candidate)
# BIC differences below 2 are "not worth more than a bare mention" (Kass and Raftery 1995, J. Am. Stat.
# Assoc. 90, 773-795): between candidates the record cannot tell apart, the mechanism is named (a control's
# effectiveness acts through all of its own tables; a library term in one coefficient is its approximation)
BIC_EQUIVALENT = 2.0


@dataclass
class Selection:
    """The causes the outputs show, in the order they entered.

    Attributes
    ----------
    chosen : list of Hypothesis
        The candidates that entered.
    causes : list of Cause
        Their causes with the joint equation-error estimates.
    replayed : ndarray (N, ny)
        The replay of the nominal model extended by ``causes``.
    steps : list of dict
        Per step and candidate: ``label``, ``lr`` and ``p_value`` (initial states fitted), ``bic`` (the
        replay as flown), ``passed``, ``entered``, ``split_p_value`` (the split-record test of the causes
        with it, when it passed).
    split : dict
        The split-record consistency test of the chosen causes (:func:`split_consistency`).
    refused : list of dict
        Candidates that passed the likelihood-ratio test but whose values differ between small and large excitation:
        ``label``, ``summary``, ``step``, ``split_consistency``.
    dropped : list of dict
        Candidates whose replay failed: ``label``, ``reason``.
    """

    chosen: list
    causes: list
    replayed: np.ndarray
    steps: list = field(default_factory=list)
    dropped: list = field(default_factory=list)
    level: object = None
    split: dict = None
    refused: list = field(default_factory=list)

    @property
    def inconsistent(self):
        """A candidate the outputs confirm was refused because its values differ between parts of the record
        (lack of fit: it approximates an effect of another form), and either no cause was named, or the
        refused one was confirmed with the named causes already in the model and by a larger likelihood
        ratio than any of them entered with: the record's largest mismatch is one the library does not
        express, and the causes named beside it do not explain the record. (Measured: a backlash on the
        EFTV's alpha, its Cm:qhat refused, LR 376 with the aileron's effectiveness in the model, while
        that entered at LR 13 on the aileron's known equation-error bias.)"""
        if not self.refused:
            return False
        if not self.chosen:
            return True
        entered = [(i, t) for i, step in enumerate(self.steps, start=1) for t in step if t["entered"]]
        last = max(i for i, _ in entered)
        strongest = max(t["lr"] for _, t in entered)
        return any(r["step"] > last and r.get("lr", -np.inf) > strongest for r in self.refused)


def _conflicts(candidate, chosen):
    """A candidate the chosen ones already hold (the same parameter)."""
    return any(set(candidate.params) & set(h.params) for h in chosen)


def _next_pool(candidates, chosen, values):
    """The candidates of the next step: fitted and screened anew on the equation-error residual that
    the causes already chosen leave (a weaker cause hides behind a stronger one in the nominal residual)."""
    evidence = candidates.evidence
    explained = sum(h.sensitivities @ np.array([v[p] for p in h.params]) for h, v in zip(chosen, values))
    rest = dataclasses.replace(evidence, residual=evidence.residual - explained, weight_scale=None)
    taken = {p for h in chosen for p in h.params}
    return [h for h in rescreen(candidates, rest).screened if not set(h.params) & taken]


def _causes(chosen, values):
    return [h.cause.with_estimates(v, {k: float(s) for k, s in zip(h.params, h.std)}) for h, v in zip(chosen, values)]


def select(candidates, mismatch, records, checks, level, log=lambda line: None):
    """Forward selection of causes at ``level``.

    Parameters
    ----------
    candidates : harness.diagnose.hypotheses.Candidates
    mismatch : harness.diagnose.mismatch.Mismatch
        The nominal replay (the selection's starting point).
    records, checks : stages 1 and 2
    level : harness.diagnose.significance.TestLevel

    Returns
    -------
    Selection
    """
    data = records.estimation
    z = data[records.channels].to_numpy(float)
    n = len(z)
    chosen, replayed, split = [], mismatch.replayed, None
    steps, dropped, refused = [], [], []
    pool = list(candidates.screened) if mismatch.significant else []
    # every replay compared with each segment's initial state fitted: the components of the axes the
    # candidate acts on (segment_states.freed_for), the nominal model's state sensitivities, each flown once
    states = None
    while pool and len(chosen) < MAX_CAUSES:
        current = z - replayed
        rss0_flown = np.sum(current**2, axis=0)
        n_flown = np.array([effective_samples(current[:, j]) for j in range(current.shape[1])])
        k0 = sum(h.k for h in chosen)
        pool = [h for h in pool if not _conflicts(h, chosen)]
        fits = []
        for h in pool:
            values = joint_fit(chosen + [h], candidates.evidence)
            fits.append((h, values, _causes(chosen + [h], values)))
        flown = replay_many(records, [causes for _, _, causes in fits], data, checks.states_estimation)
        needed = {s for h in pool for s in freed_for(h.coefficients)}
        states = (segment_states(records, checks, z, mismatch.replayed, freed=needed) if states is None
                  else states.with_freed(set(states.freed) | needed))
        current_fit = FittedCurrent(states, z, replayed)
        trials = []
        for (h, values, causes), y in zip(fits, flown):
            if isinstance(y, Exception):  # a replay diverged, a variant not writable
                dropped.append({"label": h.key, "reason": f"its replay failed: {y}"})
                pool.remove(h)
                continue
            if not np.all(np.isfinite(y)):
                dropped.append({"label": h.key, "reason": "its replay gave non-finite outputs"})
                pool.remove(h)
                continue
            freed = freed_for(h.coefficients)
            view, _, rss0, n_each = current_fit(freed)
            lr, p = likelihood_ratio(rss0, fitted_rss(view, z, replayed, y, rss0), n_each, h.k)
            rss_flown = np.sum((z - y) ** 2, axis=0)
            if p >= level.alpha and likelihood_ratio(rss0_flown, rss_flown, n_flown, h.k)[1] < level.alpha:
                # shown as flown, not with the nominal model's state sensitivities: its own (a damping
                # candidate's decay faster; see the module docstring)
                own = segment_states(records, checks, z, y, causes, freed=freed)
                lr, p = likelihood_ratio(rss0, fitted_rss(own, z, replayed, y, rss0), n_each, h.k)
            # the ranking of those that pass: the replay as flown (see the module docstring)
            trials.append({"hypothesis": h, "values": values, "causes": causes, "replayed": y, "lr": lr,
                           "p_value": p, "bic": bic(rss_flown, n_flown, n, k0 + h.k)})
        if not trials:
            break
        # equation error discovered the candidates (the screen); the replayed outputs must show each too: its
        # likelihood ratio significant at the level, Holm over the step's candidates (a cause is named only
        # when both the coefficients and the responses show it)
        passed = holm([t["p_value"] for t in trials], level)
        best = None
        for t in _entry_order([t for t, ok in zip(trials, passed) if ok]):
            t["split"] = split_consistency(chosen + [t["hypothesis"]], candidates.evidence, level)
            # refused for its form only when both domains show it (an intersection-union test, level alpha):
            # each has a bias of its own, and on a record one of them is clean (see the module docstring);
            # the outputs are asked only when equation error rejects
            t["output_split"] = (output_split(current, t["replayed"] - replayed, records.rate_hz, level)
                                 if t["split"]["significant"] else None)
            wrong_form = t["output_split"] is not None and t["output_split"]["significant"]
            if t["output_split"] is not None:
                log(f"  form of {t['hypothesis'].key}: equation error p = {t['split']['p_value']:.2g}, "
                    f"outputs p = {t['output_split']['p_value']:.2g}")
            kinematic = kinematic_agreement(t["causes"][-1], data, records.rate_hz, level)
            if not wrong_form and not (kinematic and kinematic["significant"]):
                best = t
                break
            why = (f"its values differ between parts of the record, in equation error (split by the size of the "
                   f"sensitivity, p = {t['split']['p_value']:.2g}) and in the replayed outputs (split by the size "
                   f"of its change, p = {t['output_split']['p_value']:.2g})"
                   if wrong_form else
                   f"the flight-path reconstruction does not confirm it (sensor error {kinematic['kinematic'][0]:.3g} "
                   f"+- {kinematic['kinematic'][1]:.2g}, p = {kinematic['p_value']:.2g})")
            refused.append({"label": t["hypothesis"].key, "summary": t["causes"][-1].sentence(), "step": len(steps) + 1,
                            "lr": t["lr"],
                            "split_consistency": t["split"], "output_split": t["output_split"],
                            "kinematic_agreement": kinematic, "why": why})
        steps.append([{"label": t["hypothesis"].key, "summary": t["causes"][-1].sentence(), "lr": t["lr"],
                       "p_value": t["p_value"], "bic": t["bic"], "passed": ok, "entered": t is best,
                       "split_p_value": t["split"]["p_value"] if "split" in t else None,
                       "output_split_p_value": t["output_split"]["p_value"] if t.get("output_split") else None}
                      for t, ok in zip(trials, passed)])
        log(f"selection step {len(steps)}: " + ", ".join(f"{t['hypothesis'].key} LR {t['lr']:.1f}" for t in
                                                         sorted(trials, key=lambda t: -t["lr"])[:4]))
        if best is None:
            break
        log(f"  entered {best['hypothesis'].key} (form test: p = {best['split']['p_value']:.2g})")
        chosen = chosen + [best["hypothesis"]]
        replayed = best["replayed"]
        split = best["split"]
        pool = _next_pool(candidates, chosen, best["values"])
    for r in refused:
        log(f"  refused {r['label']} at step {r['step']}: {r['why']}")
    values = joint_fit(chosen, candidates.evidence) if chosen else []
    return Selection(chosen, _causes(chosen, values), replayed, steps, dropped, level, split, refused)


class FittedCurrent:
    """The current model's replay ``current`` with each segment's initial state fitted, per set of freed
    state components (``states``: :func:`segment_states`), each formed once: ``self(freed)`` is (the fit of
    those components, the fitted outputs, their residual sum of squares and effective sample size per
    channel)."""

    def __init__(self, states, measured, current):
        self.states, self.measured, self.current = states, measured, current
        self._of = {}

    def __call__(self, freed):
        if freed not in self._of:
            view = self.states.with_freed(freed)
            outputs = view.fitted(self.current)
            residual = self.measured - outputs
            self._of[freed] = (view, outputs, np.sum(residual**2, axis=0),
                               np.array([effective_samples(c) for c in residual.T]))
        return self._of[freed]


def fitted_rss(states, measured, current, candidate, rss_current):
    """Residual sums of squares per channel of a candidate's replay with each segment's initial state fitted
    (``states``: :func:`segment_states`); a channel the candidate does not change keeps ``rss_current``, the
    current model's (its fitted initial states move with the joint fit only)."""
    changed = np.any(candidate != current, axis=0)
    return np.where(changed, np.sum((measured - states.fitted(candidate)) ** 2, axis=0), rss_current)


def segment_states(records, checks, measured, flown, causes=(), freed=None, segment_s=SEGMENT_S):
    """The initial-state fit of every selection replay segment (``segment_s`` long), linearised at the
    nominal model extended by ``causes`` (:class:`harness.diagnose.segment_states.SegmentStates`; its first
    replay is ``flown``, not flown again), of the state components ``freed`` (default all)."""
    simulate = CausesReplay(records, list(causes), records.estimation, checks.states_estimation, segment_s)
    theta = np.array([v for c in causes for v in c.values.values()], dtype=float)
    return SegmentStates(simulate, measured, theta, segment_samples(simulate.segment_s, records.rate_hz),
                         start=flown, freed=freed)


def _entry_order(trials):
    """The passing trials in the order they are tried: lowest BIC first, except that among those within
    ``BIC_EQUIVALENT`` of the lowest left a mechanism (control, mass, sensor) goes before a library term."""
    left = sorted(trials, key=lambda t: t["bic"])
    while left:
        near = [t for t in left if t["bic"] - left[0]["bic"] < BIC_EQUIVALENT]
        t = min(near, key=lambda t: (t["hypothesis"].cause.kind == "aero", t["bic"]))
        left.remove(t)
        yield t


def kinematic_agreement(cause, data, rate_hz, level):
    """Whether the flight-path reconstruction agrees with a sensor cause of an air-data angle.

    The reconstruction (:mod:`harness.diagnose.check`) gives the flow angle from the GPS velocity and the
    attitude, independent of any aerodynamic model, so ``d = reading - reconstructed`` is the sensor's
    error plus noise: its mean estimates a bias; its slope on the reconstructed angle (with a constant:
    a wind, an alignment) estimates a scale error ``k - 1``. Least squares with coloured-residual
    bounds. The cause is confirmed when the reconstruction finds an error of the same kind and sign
    that differs from zero at ``level`` (two-sided): a second, independent test that the sensor is
    wrong, so that a sensor cause which equation error or the replay suggest for another reason (an
    air-data scale fitting the replay's initial-state spread) is refused. The values are not required
    to agree: the equation-error bound of a sensor bias is optimistic (its estimate is shown beside
    the reconstruction's in the report).

    Returns
    -------
    dict or None
        ``kinematic`` ([value, std]), ``cause`` ([value, std]), ``p_value`` (of the reconstruction's
        estimate against zero), ``significant`` (the reconstruction does not confirm the cause: no error
        at ``level``, or one of the other sign), ``test``; None when the cause is not of an air-data
        angle or the record has no GPS velocity.
    """
    channel = getattr(cause, "channel", None)
    if cause.kind not in ("sensor_bias", "sensor_scale") or channel not in ("alpha_rad", "beta_rad") or \
            not {"v_north_mps", "v_east_mps", "v_down_mps"} <= set(data.columns):
        return None
    alpha, beta, _ = kinematic_flow(data)
    reference = alpha if channel == "alpha_rad" else beta
    d = data[channel].to_numpy(float) - reference
    if cause.kind == "sensor_bias":
        x, names = np.ones((len(d), 1)), ["bias"]
    else:
        x, names = np.column_stack([reference, np.ones_like(reference)]), ["scale_minus_1", "constant"]
    fit = ordinary_least_squares(x, d, names=names, coloured=True, max_lag=max(1, int(round(MAX_LAG_S * rate_hz))))
    std = fit.std_coloured if fit.std_coloured is not None else fit.std
    name = next(iter(cause.values))
    mine, mine_std = float(cause.values[name]), float(cause.stds.get(name, 0.0))
    theirs, theirs_std = float(fit.coef[0]), float(std[0])
    p = float(2.0 * stats.norm.sf(abs(theirs) / max(theirs_std, 1e-300)))
    confirmed = p < level.alpha and np.sign(theirs) == np.sign(mine)
    return {"kinematic": [theirs, theirs_std], "cause": [mine, mine_std], "p_value": p,
            "significant": bool(not confirmed),
            "test": f"the sensor error estimated from the reading minus the flight-path reconstruction (mean for a "
                    f"bias, slope on the reconstructed angle for a scale) must differ from zero at {level.text()} "
                    f"(two-sided, coloured-residual bound) with the cause's sign"}


def _grouped_noise(chosen, group):
    """The chosen causes' noise designs (:attr:`Hypothesis.noise_design`) with their columns split like the
    sensitivities by ``group``; designs of one noise source summed (one realisation acts on all)."""
    widths = [len(h.params) for h in chosen]
    merged, offset = {}, 0
    for h, width in zip(chosen, widths):
        for source, d, regressor in h.noise_design:
            d = dense(d)
            full = merged.setdefault((source, regressor), np.zeros((d.shape[0], d.shape[1], sum(widths))))
            full[:, :, offset:offset + width] += d
        offset += width
    return [(source, np.concatenate([d * (group == g)[:, None, :] for g in (0, 1)], axis=2), regressor)
            for (source, regressor), d in merged.items()]


def _two_group_test(s, r, group, max_lag, correction=None):
    """Each parameter's sensitivity split in two columns by ``group`` (n, k) of 0/1, fitted together by
    weighted least squares with their coloured-residual covariance; Wald test that the two values of
    every parameter agree. ``correction``: ``(C2, C1)`` of the errors in the regressors
    (:func:`harness.diagnose.hypotheses.noise_correction`), removed as in the candidate fits. Returns
    (values (2, k), stds (2, k), statistic, p-value)."""
    n, _, k = s.shape
    columns = np.concatenate([s * (group == g)[:, None, :] for g in (0, 1)], axis=2)  # (n, 6, 2k)
    a = columns.reshape(-1, 2 * k)
    m = a.T @ a
    c2, c1 = correction if correction is not None else (np.zeros((2 * k, 2 * k)), np.zeros(2 * k))
    if np.any(c2) or np.any(c1):
        share = float(np.max(np.real(np.linalg.eigvals(np.linalg.pinv(m) @ c2))))
        if share > NOISE_SHARE_MAX:  # as the candidate fits: the noise never claims a regressor whole
            c2, c1 = c2 * NOISE_SHARE_MAX / share, c1 * NOISE_SHARE_MAX / share
        inverse = np.linalg.pinv(m - c2)
        theta = inverse @ (a.T @ r.reshape(-1) + c1)
    else:
        inverse = np.linalg.pinv(m)
        theta, *_ = np.linalg.lstsq(a, r.reshape(-1), rcond=None)
    after = r - columns @ theta
    white = float(np.sum(after**2)) / max(1, after.size - 2 * k) * inverse
    cov = coloured_covariance(columns, after, max_lag=max_lag)
    if np.any(c2):  # the compensated information matrix outside, as the candidate fits' bounds
        cov = inverse @ (m @ cov @ m) @ inverse
    # never tighter than the white-noise bound (as the candidate screen's standard errors)
    grow = np.sqrt(np.maximum(np.diag(cov), np.diag(white)) / np.maximum(np.diag(cov), 1e-300))
    cov = cov * np.outer(grow, grow)
    contrast = np.hstack([-np.eye(k), np.eye(k)])
    statistic, p = wald_test(contrast @ theta, contrast @ cov @ contrast.T)
    return theta.reshape(2, k), np.sqrt(np.maximum(np.diag(cov), 0.0)).reshape(2, k), statistic, p


# The split groups samples by the sensitivity's running RMS over this span, not by its value: grouped by
# the measured value itself, the groups are chosen by the measurement noise, which biases both (EFTV
# aileron pick-off noise: a true effectiveness refused). Short against the manoeuvres' pulses (1-2 s), so
# that the split stays one of amplitude: over 1 s, the quiet spells between the ARES multistep's pulses
# fell into the small group and true ARES aileron and rudder effectiveness were refused (p 5e-6, 0.0023);
# over 0.25 s (10 samples at 40 Hz, 25 at 100 Hz) both pass (0.646 +- 0.0054 against 0.6465, 0.679 +-
# 0.0093 against 0.658), and the EFTV aileron case too (p = 0.44).
SPLIT_WINDOW_S = 0.25


def _local_rms(values, window):
    """Centred running RMS of each column of ``values`` (n, k) over ``window`` samples."""
    from scipy.ndimage import uniform_filter1d

    return np.sqrt(uniform_filter1d(values**2, size=window, axis=0, mode="nearest"))


def output_split(residual, change, rate_hz, level):
    """Whether a candidate's change of the replayed outputs has one size over the whole record (its form,
    tested on the outputs).

    The candidate's replay changes the outputs by ``change`` against the current model; where that change
    is small and where it is large (by its running RMS over :data:`SPLIT_WINDOW_S`, every channel in
    units of its current residual's RMS, split at the median), the fraction of it the measurements show is
    fitted apart, and the two fractions are compared by a Wald test on their coloured-residual covariance
    at ``level``. A cause of the right form moves the outputs in proportion to its size everywhere; one
    that approximates an effect of another form (a threshold, a hysteresis) does not. The replay is
    driven by the measured surface positions, so, unlike the equation-error split, a control's
    regressors carry no feedback of the sensors' noise.

    Returns
    -------
    dict
        ``values`` ``[[value, std], [value, std]]`` (small, large), ``statistic``, ``p_value``,
        ``significant``, ``test``.
    """
    rms = np.sqrt(np.maximum(np.mean(residual**2, axis=0), 1e-300))
    r, d = residual / rms, change / rms
    magnitude = _local_rms(np.sqrt(np.sum(d**2, axis=1))[:, None], max(1, int(round(SPLIT_WINDOW_S * rate_hz))))
    large = (magnitude > np.median(magnitude)).astype(int)
    values, stds, statistic, p = _two_group_test(d[:, :, None], r, large, max(1, int(round(MAX_LAG_S * rate_hz))))
    return {"values": [[float(values[g, 0]), float(stds[g, 0])] for g in (0, 1)], "statistic": statistic,
            "p_value": p, "significant": bool(p < level.alpha),
            "test": f"the fraction of the candidate's change of the replayed outputs that the record shows, fitted "
                    f"apart where that change is below and above its median; the two against their "
                    f"coloured-residual covariance (Wald, chi-squared with 1 dof) at {level.text()}"}


def split_consistency(chosen, evidence, level):
    """Whether the chosen causes take one value over the whole record (a test of their form).

    Each parameter's sensitivity is split into two columns by its magnitude (below, above that
    parameter's median), and the two values of every parameter are fitted together by weighted least
    squares with their coloured-residual covariance (Morelli and Klein 1997); Wald test that they agree,
    chi-squared with k degrees of freedom (k parameters), at ``level``: a functional-form test in the
    manner of Ramsey's. A cause of the right form has one value in both; a cause that only approximates
    an effect of another form (a relay taken for a proportional term) has different ones.

    (A split by the halves of the record was tried and dropped: on a record whose manoeuvres are
    sequential, one half hardly excites a parameter, its estimate there is ruled by the equation
    error's small biases, and a true cause was refused: ARES Cn_beta, -0.040 +- 0.0016 in one half
    against +0.025 +- 0.015 in the other, p = 2e-5.)

    (A second form test, each library term split also by whether its regressor's motion in the candidate's
    replay grows or shrinks, fitted by instrumental variables, was built and dropped (commit b6ca23e): it
    refused the ARES backlash that this test passes (p = 4e-5 to 1.5e-3 over three draws), but also true
    EFTV pitch-damping changes of -1.746 and +0.045 per q-hat (p = 2e-4 and 0.004): the EFTV's Cm
    equation-error residual carries a direction-dependent misfit of its own.)

    Parameters
    ----------
    chosen : list of Hypothesis
    evidence : harness.diagnose.evidence.Evidence
        The weighted evidence of the candidate screen.
    level : harness.diagnose.significance.TestLevel

    Returns
    -------
    dict
        ``magnitude`` (``values`` ``{parameter: [[value, std], [value, std]]}`` for the small- and
        the large-sensitivity half, ``statistic``, ``p_value``), ``dof``, ``p_value``, ``significant``
        (the values differ at ``level``), ``test`` (its sentence).
    """
    w = evidence.weights
    s = np.concatenate([h.sensitivities for h in chosen], axis=2) * w[None, :, None]
    r = evidence.residual * w[None, :]
    n, _, k = s.shape
    max_lag = max(1, int(round(MAX_LAG_S * evidence.rate_hz)))
    magnitude = _local_rms(np.sqrt(np.sum(s**2, axis=1)), max(1, int(round(SPLIT_WINDOW_S * evidence.rate_hz))))
    large = (magnitude > np.median(magnitude, axis=0)[None, :]).astype(int)
    names = [p for h in chosen for p in h.params]
    correction = noise_correction(_grouped_noise(chosen, large), 2 * k, evidence)
    values, stds, statistic, p = _two_group_test(s, r, large, max_lag, correction)
    out = {"magnitude": {"values": {name: [[float(values[g, j]), float(stds[g, j])] for g in (0, 1)]
                                    for j, name in enumerate(names)}, "statistic": statistic, "p_value": p}}
    out.update(dof=k, p_value=p, significant=bool(p < level.alpha),
               test=f"each chosen parameter fitted by equation error apart where its sensitivity is below and "
                    f"above its median; the two values against their coloured-residual covariance (Wald, "
                    f"chi-squared with {k} dof) at {level.text()}: a cause of the right form takes one value in both")
    return out
