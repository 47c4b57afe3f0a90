"""Calibration of the selection's replay test on records of the nominal model (no hidden effect).

Measures, never passes or fails. For each vehicle, ``--records`` null records (the experiment of
:data:`_truth.EXPERIMENTS`, the nominal model, fresh sensor-noise seeds and excitation amplitudes as
in ``diagnose_null.py``) are read as the diagnosis reads them, and *every* candidate cause of
:func:`harness.diagnose.hypotheses.propose`, screened or not, is replayed at its equation-error value.
Its statistic against the nominal model is taken five ways:

* **likelihood ratio as flown** (:func:`harness.diagnose.significance.likelihood_ratio`, per channel an
  unknown variance on the effective sample size): the replays as they come, every segment starting
  from the measured state;
* **likelihood ratio, initial states fitted**: both replays with every segment's initial state fitted,
  the components of the axes the candidate acts on (:func:`harness.diagnose.selection.segment_states`,
  :func:`harness.diagnose.segment_states.freed_for`): the statistic the selection tests;
* **likelihood ratio fitted, input noise taken out**: the same, each channel's residual sum of squares
  of the candidate less the change of the power of its response to one draw of the surfaces'
  documented noise (the replay is driven by the measured positions; :mod:`harness.diagnose.input_noise`);
* **change test**: the fraction of the candidate's change of the (fitted) outputs that the residual
  holds, against its coloured-residual bound (:func:`change_test`, a Wald test at the linearised
  output-error optimum: for one parameter the line through both models is its whole space);
* **change test, input noise taken out**: the same with the first-order bias of the input noise removed.

At the output-error optimum a likelihood-ratio statistic of a one-parameter candidate is
chi-squared(1) under the null, and at any other value it is smaller, so the share of trials above the
1 % point of chi-squared(1) is at most 1 % when the test holds its level; the change test's |z| is
compared with the two-sided 1 % point of the normal. Printed: the shares and means over all trials and
over the screened candidates (those the selection would test), and the candidates most often above.
``--segment-s`` replays segments of another length (output error flies 2 s), ``--noise-gain 0`` flies
noise-free records and ``--property`` sets any property in the flights (a sensor's sigma: its noise
off); the documented levels stay, so the input-noise statistics are then meaningless.

Usage::

    python benchmarks/replay_test_null.py [--aircraft eftv ares] [--records 20] [--first-seed 90000]
        [--segment-s 5] [--noise-gain 1] [--property NAME=VALUE ...] [--show 10]
"""

import argparse
import shutil
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _truth import EXPERIMENTS, REPO, code_version  # noqa: E402

LEVEL = 0.01


def change_test(residual, change, max_lag, noise_response=None):
    """Whether the record shows a proposed change of the outputs: the fraction of it the residual holds.

    ``residual = z - y0`` (N, ny), the current model's; ``change = y1 - y0``, what a candidate would
    change. Weighted least squares of the residual on the change, each channel weighted by the inverse
    variance of its residual, gives the fraction ``beta`` (1: the record shows the change whole, 0:
    none of it); its standard error is the coloured-residual bound (Morelli and Klein 1997: the
    autocorrelation of the residual and of the change both enter, to ``max_lag`` samples; never below
    the white-noise bound), the one the Cramer-Rao bounds of output error get. Two-sided Wald test of
    ``beta = 0``: for a candidate of one parameter, the line through the two models is its whole
    parameter space, so this is the test of that parameter at the (linearised) output-error optimum.

    ``noise_response``: ``(n0, n1)``, the response of the current model and of the candidate to one draw
    of the measured inputs' noise (the replay with the draw added, less the replay without it). The
    replay is driven by measured inputs, and the fraction is then biased towards a smaller response
    to their noise (errors in the variables, :mod:`harness.diagnose.input_noise`); the first-order bias
    at ``beta`` is taken out, ``beta + P'(beta) / (2 m)`` with ``P(beta)`` the weighted power of the noise
    response along the line (quadratic: ``n0 + beta (n1 - n0)``) and ``m`` the weighted power of the change.

    Returns
    -------
    (float, float, float, float)
        ``beta``, its standard error, ``z = beta / std`` and the two-sided p-value.
    """
    from scipy import stats

    from harness.ident.covariance import coloured_covariance

    r, d = np.asarray(residual, dtype=float), np.asarray(change, dtype=float)
    w = 1.0 / np.maximum(np.var(r, axis=0), 1e-300)
    m = float(np.sum(d * d * w))
    if m <= 0:
        return 0.0, float("inf"), 0.0, 1.0
    beta = float(np.sum(d * r * w)) / m
    if noise_response is not None:
        n0, n1 = (np.asarray(a, dtype=float) for a in noise_response)
        moved = n1 - n0
        slope = 2.0 * float(np.sum(moved * n0 * w)) + 2.0 * beta * float(np.sum(moved * moved * w))
        beta += slope / (2.0 * m)
    after = r - beta * d
    white = float(np.sum(after * after * w)) / max(1, after.size - 1) / m
    coloured = float(coloured_covariance(d[:, :, None], after, np.diag(w), max_lag=max_lag)[0, 0])
    std = float(np.sqrt(max(coloured, white)))
    z = beta / std
    return beta, std, z, float(2.0 * stats.norm.sf(abs(z)))


def trials_of_record(args):
    """Per candidate of one null record: its key, whether screened, and its statistics (dict)."""
    aircraft, i, first, flight_properties, segment_s = args
    from harness.diagnose.checks import run_checks
    from harness.diagnose.evidence import gather_evidence
    from harness.diagnose.hypotheses import MAX_LAG_S, joint_fit, propose
    from harness.diagnose.input_noise import input_noise_levels, noisy_inputs
    from harness.diagnose.mismatch import replay_nominal
    from harness.diagnose.records import read_records
    from harness.diagnose.replay import SEGMENT_S
    from harness.diagnose.segment_states import freed_for
    from harness.diagnose.selection import FittedCurrent, _causes, fitted_rss, segment_states
    from harness.diagnose.significance import TestLevel, effective_samples, likelihood_ratio
    from harness.diagnose.variant import CausesReplay, replay_many
    from harness.fly import fly_to_file
    from harness.testing.truth import scale_excitation

    estimation_script, validation_script, _ = EXPERIMENTS[aircraft]
    scale = float(np.random.default_rng([first, i]).uniform(0.8, 1.2))  # as diagnose_null.py draws it
    with tempfile.TemporaryDirectory(prefix="bench-replay-null-") as scratch:
        root = Path(scratch) / "truth"
        for folder in ("aircraft", "systems", "scripts", "engine"):
            if (REPO / folder).is_dir():
                shutil.copytree(REPO / folder, root / folder, dirs_exist_ok=True)
        scale_excitation(root, aircraft, scale)
        est, val = Path(scratch) / "est.csv", Path(scratch) / "val.csv"
        properties = flight_properties or None
        fly_to_file(root / estimation_script, est, root=root, seed=first + 2 * i, properties=properties)
        fly_to_file(root / validation_script, val, root=root, seed=first + 2 * i + 1, properties=properties)
        level = TestLevel(LEVEL).split(2)
        records = read_records(aircraft, est, val, REPO)
        checks = run_checks(records)
        mismatch = replay_nominal(records, checks, level, 0)
        candidates = propose(gather_evidence(records, checks), records.surfaces, level)
        z = records.estimation[records.channels].to_numpy(float)
        nominal = (mismatch.replayed if segment_s == SEGMENT_S else
                   CausesReplay(records, [], records.estimation, checks.states_estimation, segment_s).nominal())
        states = segment_states(records, checks, z, nominal, segment_s=segment_s)
        flown_now = z - nominal
        n_flown = [effective_samples(flown_now[:, j]) for j in range(z.shape[1])]
        current_fit = FittedCurrent(states, z, nominal)  # as the selection: the states of each candidate's axes
        pool = list(candidates.pool)
        cause_sets = [_causes([h], joint_fit([h], candidates.evidence)) for h in pool]
        replays = replay_many(records, cause_sets, records.estimation, checks.states_estimation, segment_s=segment_s)
        max_lag = records.samples(MAX_LAG_S)
        levels = input_noise_levels(records)
        noisy = None
        if levels:  # the replays again with one draw of the surfaces' documented noise added
            noisy = replay_many(records, cause_sets + [[]], noisy_inputs(records, levels, 0),
                                checks.states_estimation, segment_s=segment_s)
        out = []
        for k, (h, y) in enumerate(zip(pool, replays)):
            if isinstance(y, Exception) or not np.all(np.isfinite(y)):
                continue
            lr_flown, _ = likelihood_ratio(np.sum(flown_now**2, axis=0), np.sum((z - y) ** 2, axis=0), n_flown, 1)
            view, now, rss_now, n_fitted = current_fit(freed_for(h.coefficients))
            rss_candidate = fitted_rss(view, z, nominal, y, rss_now)
            lr_fitted, _ = likelihood_ratio(rss_now, rss_candidate, n_fitted, 1)
            change = view.fitted(y) - now
            beta, std, z_change, _ = change_test(z - now, change, max_lag)
            trial = {"key": h.key, "screened": h in candidates.screened, "lr_flown": lr_flown,
                     "lr_fitted": lr_fitted, "z": z_change, "beta": beta, "std": std,
                     "theta": float(h.theta[0]) if h.theta is not None else float("nan")}
            if noisy is not None and not isinstance(noisy[k], Exception) and not isinstance(noisy[-1], Exception):
                n0 = view.fitted(noisy[-1]) - now
                n1 = view.fitted(noisy[k]) - view.fitted(y)
                trial["z_corrected"] = change_test(z - now, change, max_lag, (n0, n1))[2]
                changed = np.any(y != nominal, axis=0)
                power = np.sum(n1**2, axis=0) - np.sum(n0**2, axis=0)
                trial["lr_corrected"] = likelihood_ratio(rss_now, rss_candidate - np.where(changed, power, 0.0),
                                                         n_fitted, 1)[0]
            out.append(trial)
        return out


def main(argv=None):
    from scipy import stats

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--aircraft", nargs="+", default=sorted(EXPERIMENTS), choices=sorted(EXPERIMENTS))
    parser.add_argument("--records", type=int, default=20, help="null records per vehicle")
    parser.add_argument("--first-seed", type=int, default=90_000,
                        help="noise seeds of record i are first + 2 i and first + 2 i + 1")
    parser.add_argument("--jobs", type=int, default=2, help="records run in parallel")
    parser.add_argument("--noise-gain", type=float, default=1.0,
                        help="systems/sensors/noise-gain of the flights (0: noise-free; the documented levels stay)")
    parser.add_argument("--property", action="append", default=[], metavar="NAME=VALUE",
                        help="a property set in the flights, e.g. systems/sensors/sigma/aileron_rad=0 (repeatable)")
    parser.add_argument("--segment-s", type=float, default=5.0,
                        help="replay segments [s] (the selection's: 5, those of the floor; output error's: 2)")
    parser.add_argument("--show", type=int, default=10, help="candidates listed by how often they pass the point")
    args = parser.parse_args(argv)
    if args.records < 1:
        parser.error(f"--records: expected a positive count, got {args.records}")
    properties = {"systems/sensors/noise-gain": args.noise_gain} if args.noise_gain != 1.0 else {}
    for item in args.property:
        name, _, value = item.partition("=")
        try:
            properties[name] = float(value)
        except ValueError:
            parser.error(f"--property: expected NAME=VALUE with a number, got {item!r}")
    critical = float(stats.chi2.isf(LEVEL, 1))
    two_sided = float(stats.norm.isf(LEVEL / 2))  # the change test's point
    print(f"code: {code_version()}")
    for aircraft in args.aircraft:
        jobs = [(aircraft, i, args.first_seed, properties, args.segment_s) for i in range(args.records)]
        with ProcessPoolExecutor(args.jobs) as executor:
            trials = [t for record in executor.map(trials_of_record, jobs) for t in record]
        print(f"\n{aircraft}: {args.records} null records, seeds {args.first_seed}-"
              f"{args.first_seed + 2 * args.records - 1}; share of trials above chi-squared(1)'s "
              f"{LEVEL:g} point ({critical:.2f}), at most {LEVEL:g} when the test holds its level")
        statistics = (("lr_flown", "likelihood ratio as flown", critical),
                      ("lr_fitted", "likelihood ratio, initial states fitted", critical),
                      ("lr_corrected", "likelihood ratio fitted, input noise taken out", critical),
                      ("z", "change test |z|", two_sided),
                      ("z_corrected", "change test |z|, input noise taken out", two_sided))
        for name, chosen in (("every candidate", trials), ("screened", [t for t in trials if t["screened"]])):
            print(f"  {name}: {len(chosen)} trials")
            for column, label, point in statistics:
                v = np.array([t[column] for t in chosen if column in t])
                if v.size:
                    above = np.abs(v) > point if column.startswith("z") else v > point
                    print(f"    {label:48s} share above {np.mean(above):.3f} "
                          f"(mean {np.mean(v):+.2f}, sd {np.std(v):.2f})")
        # where the excess lies: the candidates most often above the point
        for column, label, point in statistics[1:]:
            by_key = {}
            for t in trials:
                if column in t:
                    by_key.setdefault(t["key"], []).append(t[column])
            share = {k: np.mean((np.abs(v) if column.startswith("z") else np.array(v)) > point)
                     for k, v in by_key.items()}
            worst = sorted(by_key, key=lambda k: -share[k])[:args.show]
            print(f"  most often above, {label}: " + ", ".join(
                f"{k} {share[k]:.2f} (median {np.median(by_key[k]):+.1f})" for k in worst if share[k] > 0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
