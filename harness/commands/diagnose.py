"""``harness diagnose --aircraft NAME --measured RECORD.csv [--validation R2.csv] [--root DIR] [--out DIR]``."""

import sys


def _alpha(text):
    import argparse

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a probability such as 0.01, got '{text}'") from None
    if not 0.0 < value < 0.5:
        raise argparse.ArgumentTypeError(f"expected a false-alarm rate between 0 and 0.5, got {value}")
    return value


def register(subparsers):
    from harness.validate import MAX_SAMPLES

    parser = subparsers.add_parser("diagnose", help="what the model gets wrong against a flight record, why, and the fix")
    parser.add_argument("--aircraft", required=True)
    parser.add_argument("--measured", required=True, help="flight record CSV (harness schema)")
    parser.add_argument("--validation", help="a second record for the gain (default: hold out the last 30 %%)")
    parser.add_argument("--root", help="JSBSim root of the nominal model (default: this repository)")
    parser.add_argument("--out", default="out/diagnose", help="folder for report.json, report.html and the model")
    parser.add_argument("--max-samples", type=int, default=MAX_SAMPLES,
                        help=f"refuse records of more rows than this (default {MAX_SAMPLES:g}; the work grows with them)")
    parser.add_argument("--workers", type=int, default=2, help="processes for the output-error sensitivities")
    parser.add_argument("--alpha", type=_alpha, default=0.01,
                        help="false-alarm rate of the tests (default 0.01: a nominal record gets a cause at most 1 %% "
                             "of the time)")
    parser.add_argument("--mismatch-test", choices=("replay", "union"), default="union",
                        help="union (default): the replay floor test, or the equation-error screen confirmed by the "
                             "replay of one of its candidates, each at half the level; replay: the replay floor test "
                             "alone (blind to most damping and control-power changes). Rates measured by "
                             "benchmarks/diagnose_null.py")
    parser.add_argument("--quiet", action="store_true", help="no stage progress on stderr")
    parser.set_defaults(func=main)


def main(args):
    from harness.commands.checks import check_diagnose_arguments

    check_diagnose_arguments(args.aircraft, (args.measured, args.validation), args.root, args.out, args.workers,
                             args.max_samples)
    from harness.diagnose.pipeline import diagnose, summary_lines

    log = (lambda line: None) if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    result = diagnose(args.aircraft, args.measured, args.validation, args.root, args.out, workers=args.workers,
                      log=log, alpha=args.alpha, mismatch_test=args.mismatch_test)
    for line in summary_lines(result.report):
        print(line)
    print(f"wrote {args.out}/report.json, {args.out}/report.html" + (", and the extended model in "
                                                                       f"{args.out}/model" if result.report["extension"] else ""))
    return 0
