"""Calibration of the selection's replay test on records of the nominal model (no hidden effect).

Measures, never passes or fails. For each vehicle, ``--records`` null records (the experiment of
:data:`_truth.EXPERIMENTS`, the nominal model, fresh sensor-noise seeds and excitation amplitudes as
in ``diagnose_null.py``) are read as the diagnosis reads them, and *every* candidate cause of
:func:`harness.diagnose.hypotheses.propose`, screened or not, is replayed at its equation-error value.
Its likelihood-ratio statistic against the nominal model (:func:`harness.diagnose.significance.likelihood_ratio`,
per channel an unknown variance on the effective sample size) is taken two ways:

* **as flown**: the replays as they come, every segment starting from the measured state;
* **fitted**: both replays with every segment's initial state fitted, the components of the axes the
  candidate acts on (:func:`harness.diagnose.selection.segment_states`,
  :func:`harness.diagnose.segment_states.freed_for`), the statistic the selection tests.

At the output-error optimum the statistic of a one-parameter candidate is chi-squared(1) under the
null, and at any other value it is smaller, so the fraction of trials above the 1 % point of
chi-squared(1) is at most 1 % when the test holds its level. Printed: that fraction for both, over
all trials and over the screened candidates (those the selection would test), with the mean.

Usage::

    python benchmarks/replay_test_null.py [--aircraft eftv ares] [--records 20] [--first-seed 90000]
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


def trials_of_record(args):
    """[(key, screened, lr as flown, lr fitted)] of every candidate of one null record."""
    aircraft, i, first = args
    from harness.diagnose.checks import run_checks
    from harness.diagnose.evidence import gather_evidence
    from harness.diagnose.hypotheses import joint_fit, propose
    from harness.diagnose.mismatch import replay_nominal
    from harness.diagnose.records import read_records
    from harness.diagnose.segment_states import freed_for
    from harness.diagnose.selection import _causes, fitted_rss, segment_states
    from harness.diagnose.significance import TestLevel, effective_samples, likelihood_ratio
    from harness.diagnose.variant import replay_many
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
        fly_to_file(root / estimation_script, est, root=root, seed=first + 2 * i)
        fly_to_file(root / validation_script, val, root=root, seed=first + 2 * i + 1)
        level = TestLevel(LEVEL).split(2)
        records = read_records(aircraft, est, val, REPO)
        checks = run_checks(records)
        mismatch = replay_nominal(records, checks, level, 0)
        candidates = propose(gather_evidence(records, checks), records.surfaces, level)
        z = records.estimation[records.channels].to_numpy(float)
        states = segment_states(records, checks, z, mismatch.replayed)
        flown_now = z - mismatch.replayed
        n_flown = [effective_samples(flown_now[:, j]) for j in range(z.shape[1])]
        current_of = {}  # as the selection: the states of the axes each candidate acts on
        pool = list(candidates.pool)
        values = [joint_fit([h], candidates.evidence) for h in pool]
        replays = replay_many(records, [_causes([h], v) for h, v in zip(pool, values)], records.estimation,
                              checks.states_estimation)
        out = []
        for h, y in zip(pool, replays):
            if isinstance(y, Exception) or not np.all(np.isfinite(y)):
                continue
            lr_flown, _ = likelihood_ratio(np.sum(flown_now**2, axis=0), np.sum((z - y) ** 2, axis=0), n_flown, 1)
            freed = freed_for(h.coefficients)
            if freed not in current_of:
                view = states.with_freed(freed)
                fitted_now = z - view.fitted(mismatch.replayed)
                current_of[freed] = (view, np.sum(fitted_now**2, axis=0),
                                     [effective_samples(c) for c in fitted_now.T])
            view, rss_now, n_fitted = current_of[freed]
            lr_fitted, _ = likelihood_ratio(rss_now, fitted_rss(view, z, mismatch.replayed, y, rss_now), n_fitted, 1)
            out.append((h.key, h in candidates.screened, lr_flown, lr_fitted))
        return out


def main(argv=None):
    from scipy import stats

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--aircraft", nargs="+", default=sorted(EXPERIMENTS), choices=sorted(EXPERIMENTS))
    parser.add_argument("--records", type=int, default=20, help="null records per vehicle")
    parser.add_argument("--first-seed", type=int, default=90_000,
                        help="noise seeds of record i are first + 2 i and first + 2 i + 1")
    parser.add_argument("--jobs", type=int, default=2, help="records run in parallel")
    args = parser.parse_args(argv)
    if args.records < 1:
        parser.error(f"--records: expected a positive count, got {args.records}")
    critical = float(stats.chi2.isf(LEVEL, 1))
    print(f"code: {code_version()}")
    for aircraft in args.aircraft:
        jobs = [(aircraft, i, args.first_seed) for i in range(args.records)]
        with ProcessPoolExecutor(args.jobs) as executor:
            trials = [t for record in executor.map(trials_of_record, jobs) for t in record]
        print(f"\n{aircraft}: {args.records} null records, seeds {args.first_seed}-"
              f"{args.first_seed + 2 * args.records - 1}; share of trials above chi-squared(1)'s "
              f"{LEVEL:g} point ({critical:.2f}), at most {LEVEL:g} when the test holds its level")
        for name, chosen in (("every candidate", trials), ("screened", [t for t in trials if t[1]])):
            if not chosen:
                print(f"  {name:16s}: none")
                continue
            flown = np.array([t[2] for t in chosen])
            fitted = np.array([t[3] for t in chosen])
            print(f"  {name:16s}: {len(chosen):4d} trials; as flown {np.mean(flown > critical):.3f} "
                  f"(mean LR {np.mean(flown):+.1f}), initial states fitted {np.mean(fitted > critical):.3f} "
                  f"(mean LR {np.mean(fitted):+.1f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
