"""Statistical efficiency of the diagnosis: do the reported bounds hold? One effect per kind, many noise replicas.

Measures, never passes or fails. For each kind of ``--kinds`` (default: every single kind of
the vehicle's family, sensor biases included), one effect of a fixed size (``--size-fraction``
of the way from the lower to the upper bound of the family's first range on the side drawn,
default the middle) is built into a scratch copy of the repository; for each of ``--replicas``
noise replicas an estimation and a validation record are flown with their own sensor-noise
seeds from the same truth, and the diagnosis runs on the nominal model. From the estimates of
the replicas whose report names the injected parameter, and their reported standard errors:

- scatter: the sample standard deviation of the estimates;
- mean reported std, and the ratio scatter / mean reported std (1 when the reported bounds are
  right; the issue's target is at most 1.5);
- the bias of the mean, in units of its standard error (scatter / sqrt(N));
- RMS of z = (estimate - truth) / reported std, and the fraction within 3 reported std.

Each replica is kept in its own file (``--out``/<aircraft>/<kind>_<i>.json): a rerun resumes,
and a larger ``--replicas`` extends an earlier run. Cases run in ``--jobs`` processes, each
diagnosis with one worker.

Usage::

    python benchmarks/diagnose_efficiency.py [--aircraft eftv] [--kinds pitch_damping alpha_sensor_bias ...]
                                             [--replicas 30] [--jobs 2] [--size-fraction 0.5]
                                             [--out out/benchmarks/diagnose_efficiency]
"""

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _truth import EXPERIMENTS, REPO, code_version, grade, run_case, run_resumable  # noqa: E402

from harness.testing.truth import HiddenEffect, family_of  # noqa: E402

FIRST_SEED = 1000
TARGET_RATIO = 1.5


def effect_of(aircraft, kind, fraction):
    """The fixed effect of a kind: ``fraction`` of the way through the family's last range (the one
    of the increasing side); of a two-at-once kind, each part so in its own range."""
    family, _, combined = family_of(aircraft)
    if kind in combined:
        parts = [effect_of(aircraft, part, fraction).to_dict() for part in combined[kind]]
        return HiddenEffect(kind, math.nan, None, {"parts": parts})
    lo, hi = family[kind][0][-1]
    if lo < 0 and hi <= 0:  # a range of negative sizes: from the small end
        lo, hi = hi, lo
    size = lo + fraction * (hi - lo)
    control = kind.rsplit("_", 1)[0] if kind.endswith(("_effectiveness", "_delay")) else None
    return HiddenEffect(kind, float(size), control)


def _one(args):
    aircraft, effect_dict, i = args
    effect = HiddenEffect.from_dict(effect_dict)
    result = run_case(effect, FIRST_SEED + 2 * i, FIRST_SEED + 2 * i + 1, workers=1, aircraft=aircraft)
    if result["report"] is not None:
        result["grade"] = grade(HiddenEffect.from_dict(result["effect"]), result["report"])
        result["report"] = {k: result["report"].get(k) for k in ("mismatch", "cause", "causes", "unexplained", "gain")}
    return result


def summarise(results, index=0):
    """Figures over the replicas whose report named every injected parameter, for the ``index``-th of them
    (a two-at-once kind has two)."""
    good = [r for r in results if r.get("grade") and r["grade"]["term_ok"]]
    est = np.array([r["grade"]["parameters"][index]["estimate"] for r in good])
    std = np.array([r["grade"]["parameters"][index]["std"] for r in good])
    graded = [r for r in results if r.get("grade") and r["grade"].get("parameters")]
    truth = graded[0]["grade"]["parameters"][index]["truth"] if graded else math.nan
    n = len(est)
    out = {"truth": truth, "n": len(results), "n_right_term": n, "n_crashed": sum(1 for r in results if r.get("error")),
           "n_hit": sum(1 for r in results if r.get("grade") and r["grade"]["hit"])}
    if n >= 2:
        scatter = float(np.std(est, ddof=1))
        out.update(mean=float(est.mean()), scatter=scatter, mean_reported_std=float(std.mean()),
                   ratio=scatter / float(std.mean()), bias_over_sem=float((est.mean() - truth) / (scatter / math.sqrt(n))),
                   within_3std=float(np.mean(np.abs(est - truth) <= 3.0 * std)),
                   rms_z=float(np.sqrt(np.mean(((est - truth) / std) ** 2))))
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--aircraft", default="eftv", choices=sorted(EXPERIMENTS))
    parser.add_argument("--kinds", nargs="+", help="kinds of the family (default: all)")
    parser.add_argument("--replicas", type=int, default=30, help="noise replicas per kind")
    parser.add_argument("--size-fraction", type=float, default=0.5, help="where in the kind's range the size sits")
    parser.add_argument("--jobs", type=int, default=2, help="replicas run in parallel")
    parser.add_argument("--out", default=str(REPO / "out" / "benchmarks" / "diagnose_efficiency"),
                        help="folder of the case files (resumable)")
    args = parser.parse_args(argv)
    family, _, combined = family_of(args.aircraft)
    kinds = args.kinds or list(family)
    unknown = [k for k in kinds if k not in family and k not in combined]
    if unknown:
        parser.error(f"--kinds: {unknown} not in the {args.aircraft} family ({', '.join(list(family) + list(combined))})")
    print(f"code: {code_version()}")
    cases = []
    for kind in kinds:
        effect = effect_of(args.aircraft, kind, args.size_fraction)
        cases += [(f"{kind}_{i:03d}", (args.aircraft, effect.to_dict(), i)) for i in range(args.replicas)]
    start = time.perf_counter()
    results = run_resumable(cases, Path(args.out) / args.aircraft, args.jobs, _one)
    wall = time.perf_counter() - start
    print(f"\n{args.aircraft}: {args.replicas} noise replicas per kind, size at {args.size_fraction:g} of the range")
    print(f"{'kind':<24} {'truth':>11} {'named':>6} {'mean':>11} {'scatter':>10} {'mean std':>10} {'ratio':>6} "
          f"{'bias/sem':>8} {'rms z':>6} {'in 3 std':>8} {'<= 1.5':>6}")
    rows = [(kind, i, f"{kind}[{part}]" if kind in combined else kind)
            for kind in kinds for i, part in enumerate(combined.get(kind, [kind]))]
    for kind, index, label in rows:
        f = summarise([r for (key, _), r in zip(cases, results) if key.rsplit("_", 1)[0] == kind], index)
        if "mean" not in f:
            print(f"{label:<24} {f['truth']:>11.4g} {f['n_right_term']:>3}/{f['n']:<2} (too few named to measure a scatter;"
                  f" {f['n_crashed']} crashed)")
            continue
        print(f"{label:<24} {f['truth']:>11.4g} {f['n_right_term']:>3}/{f['n']:<2} {f['mean']:>11.4g} {f['scatter']:>10.3g} "
              f"{f['mean_reported_std']:>10.3g} {f['ratio']:>6.2f} {f['bias_over_sem']:>+8.1f} {f['rms_z']:>6.2f} "
              f"{100 * f['within_3std']:>7.0f}% {'yes' if f['ratio'] <= TARGET_RATIO else 'NO':>6}")
    times = [r["diagnose_s"] for r in results if "diagnose_s" in r]
    if times:
        print(f"diagnose {np.median(times):.1f} s median per replica (one worker); wall {wall:.0f} s for the cases run now")
    return 0


if __name__ == "__main__":
    sys.exit(main())
