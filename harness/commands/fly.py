"""``harness fly SCRIPT --out RECORD.csv``: fly an experiment, write its flight record."""

from harness.validate import MAX_FRAMES


def register(subparsers):
    parser = subparsers.add_parser("fly", help="fly an experiment and write a flight record from its sensors")
    parser.add_argument("script", help="the <runscript> XML file")
    parser.add_argument("--root", help="JSBSim root (a modified copy of the repository makes truth data)")
    parser.add_argument("--seed", type=int, help="seed of the sensor noise")
    parser.add_argument("--out", required=True, help="flight record CSV to write (sidecar JSON beside it)")
    parser.add_argument("--end-s", type=float, help="stop at this simulation time [s]")
    parser.add_argument("--max-frames", type=int, default=MAX_FRAMES,
                        help=f"refuse scripts of more integration steps than this (default {MAX_FRAMES:g})")
    parser.set_defaults(func=main)


def main(args):
    from harness.commands.run import check_run_arguments
    from harness.fly import fly_result, portable_source
    from harness.record import write_record
    from harness.validate import physical_state

    timing = check_run_arguments(args, args.out)
    record, meta = fly_result(timing["path"], args.root, args.seed, end_time_s=args.end_s)  # arrays: no pandas import
    physical_state(list(record.columns), record.values, timing["path"])
    if len(record.values) < 2:
        from harness.errors import SimulationError

        raise SimulationError(f"{timing['path']}: the run ended at once ({meta['source']['end_reason']}, {len(record.values)} "
                              "sample(s) after t = 0), expected a flight: check the initial conditions")
    path = write_record(record, args.out, meta["vehicle"], meta["rate_hz"], seed=args.seed,
                        source=portable_source(meta["source"], args.out))
    print(f"{meta['source']['script']}: {meta['vehicle']} flight record, {len(record.values)} samples at {meta['rate_hz']:.1f} Hz "
          f"({record.values[-1, 0]:.2f} s, seed {args.seed}) -> {path}")
    return 0
