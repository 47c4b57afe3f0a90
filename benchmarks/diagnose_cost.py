"""What a diagnosis costs: in plain runs of its record, per phase, and against the record's length.

Measures, never passes or fails. CPU time (user + system) is the measure: wall time on a shared
machine moves by a factor of two between runs of the same command. In one program:

1. the unit: CPU time of ``harness.run.run_script(scripts/eftv_pid_mach135.xml)`` (the ~90 s
   estimation experiment, nominal model) in this process, ``--plain-repeat`` runs before the first
   diagnosis and after each (this machine's speed moves by a factor of up to two within a minute: a
   loop of plain runs went from 0.29 to 0.17 s and back), so the unit is measured on both sides of
   what it divides; the cost is the median over the diagnoses of each one's CPU over the median of the
   plain runs just before and just after it;
2. truth records with one hidden effect (default: pitch damping -1.2; ``--kind null`` for
   none): estimation on that script, validation on the Mach 2 script (flying them is not part
   of the cost);
3. ``diagnose`` on them, ``--repeat`` times with ``--workers`` processes, writing its report into
   a scratch folder as the command does. The CPU of this process and of the output-error
   workers (``RUSAGE_CHILDREN``: the pools are shut down, and so counted, inside the stage that
   starts them) is split into the pipeline's stages (harness/diagnose/pipeline.py) at its own
   progress lines ``[  t s] stage: ...``, each printed when its stage ends:

   - records: reading the records (line "record");
   - checks: kinematic consistency and the reconstructed states ("checks");
   - mismatch: the nominal replay, its floor and the floor test ("replay");
   - evidence: equation-error evidence, the model's coefficients along the record ("evidence");
   - hypotheses: candidate causes and their screen ("candidate causes");
   - selection: forward selection, a variant replayed per candidate ("selection");
   - refine: output error with JSBSim in the loop, the term tests, the lack of fit ("output error");
   - gain: the validation replays with and without the causes ("gain");
   - derivatives: the derivatives cross-check, linear output error per axis ("derivatives");
   - report: report.json, report.html and the extended model written ("report");
   - rest: anything after the last progress line.

   A stage that does not run (no mismatch: no refine, no gain) has no row. The table also counts
   the replays each stage flew in this process (harness.diagnose.variant.replays_flown; those of
   the output-error pool, started for two parameters or more, are not in it).

   ``--blas-threads N`` sets the threads of numpy's BLAS inside the diagnosis
   (``harness.diagnose.pipeline.BLAS_THREADS``; default: the pipeline's own, one; 0: no limit), for
   the A/B against OpenBLAS's default of one thread per core.

   ``--profile N`` also runs one diagnosis under cProfile and prints its N costliest calls
   (this process only; the output-error workers are not in it).

4. ``--lengths 45,90,180``: the cost per simulated second of records of those lengths, each
   diagnosed in a fresh child process (its CPU and its workers', and peak RSS). The records are
   the same experiment: the estimation record cut short, or repeated back to back (the next copy
   starts one sample after the last one ends) and cut. Aim of issue 15: 180 s at most 2.2 times
   the 90 s record's cost.
5. ``--memory-minutes 30``: peak RSS of a diagnosis of a record of that many minutes (the
   experiment repeated), in a fresh child process (aim: below 1 GB).

Usage::

    python benchmarks/diagnose_cost.py [--repeat 3] [--workers 2] [--plain-repeat 5]
        [--kind pitch_damping --size -1.2] [--profile 25] [--lengths 45,90,180] [--memory-minutes 30]
"""

import argparse
import importlib
import json
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _truth import code_version, AIRCRAFT, ESTIMATION_SCRIPT, REPO, VALIDATION_SCRIPT  # noqa: E402

PEAKS = {}  # peak RSS of this process [MB] at the end of each phase of the last diagnosis
REPLAYS = {}  # replays flown in this process in each phase of the last diagnosis (not the output-error pool's)
# (phase, the stage name in the pipeline's progress line that ends it)
PHASES = [("records", "record"), ("checks", "checks"), ("mismatch", "replay"), ("evidence", "evidence"),
          ("hypotheses", "candidate causes"), ("selection", "selection"), ("refine", "output error"),
          ("gain", "gain"), ("derivatives", "derivatives"), ("report", "report")]
PROGRESS = re.compile(r"^\[\s*[-0-9.]+ s\] (?P<stage>[^:]+?)(?::|$)")


def stage_of(line):
    """The stage a pipeline progress line ``[  t s] stage: text`` closes, or None for any other line."""
    match = PROGRESS.match(line)
    return match.group("stage").strip() if match else None


def cpu_now():
    """(CPU of this process, CPU of its reaped children) [s]."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime, kids.ru_utime + kids.ru_stime


def memory_mb():
    """(peak RSS so far, RSS now) of this process [MB], from /proc (0 where it is not available)."""
    try:
        status = Path("/proc/self/status").read_text().splitlines()
    except OSError:
        return 0.0, 0.0
    fields = {line.split(":")[0]: line.split()[1] for line in status if line.startswith(("VmHWM", "VmRSS"))}
    return float(fields.get("VmHWM", 0)) / 1024.0, float(fields.get("VmRSS", 0)) / 1024.0


def plain_run_cpu(repeat):
    """CPU times [s] of plain runs of the estimation script (nominal model), in this process."""
    from harness.run import run_script

    times = []
    for _ in range(repeat):
        start = time.process_time()
        run_script(REPO / ESTIMATION_SCRIPT, root=REPO)
        times.append(time.process_time() - start)
    return times


def timed_diagnose(est, val, workers, out):
    """One diagnosis; returns (total {wall, cpu}, {phase: cpu s}, log lines)."""
    from harness.diagnose.pipeline import diagnose

    try:
        from harness.diagnose.variant import replays_flown
    except ImportError:  # code from before the count (an A/B against an older checkout)
        def replays_flown():
            return 0

    stamps = []

    def log(line):
        stamps.append((sum(cpu_now()), line, *memory_mb(), replays_flown()))

    wall = time.perf_counter()
    start = sum(cpu_now())
    flown0 = replays_flown()
    result = diagnose(AIRCRAFT, est, val, root=REPO, out=out, workers=workers, seed=0, log=log)
    end = sum(cpu_now())
    wall = time.perf_counter() - wall
    phases, last, last_flown = {}, start, flown0
    peaks = {}
    for name, stage in PHASES:
        hit = next(((t, hwm, n) for t, line, hwm, _, n in stamps if stage_of(line) == stage), None)
        if hit is not None:
            phases[name] = hit[0] - last
            peaks[name] = hit[1]
            REPLAYS[name] = hit[2] - last_flown
            last, last_flown = hit[0], hit[2]
    if end - last > 0.005 or not phases:
        phases["rest"] = end - last
        peaks["rest"] = memory_mb()[0]
        REPLAYS["rest"] = replays_flown() - last_flown
    PEAKS.clear()
    PEAKS.update(peaks)
    cause = result.report.get("cause")
    named = "none"
    if cause:
        estimates = ", ".join(f"{k} {v[0]:.4g} +- {v[1]:.2g}" for k, v in cause.get("parameters", {}).items())
        named = f"{cause['kind']}: {estimates}" if estimates else f"{cause['kind']}: {cause['summary']}"
    elif result.report.get("unexplained"):
        named = "unexplained: " + result.report.get("best_candidate", {}).get("summary", "")
    refinement = result.stages.get("refinement")
    method = getattr(refinement, "method", "") or (cause or {}).get("estimation_method", "")
    oe = method.split("(")[1].split(",")[0] if method.startswith("output error (") else (method or "no OE")[:24]
    return {"wall_s": wall, "cpu_s": end - start, "cause": named[:90], "oe": oe}, phases, \
        [line for _, line, _, _, _ in stamps]


def repeated(data, length_s):
    """The record cut to ``length_s``, or repeated back to back (time continued) and cut."""
    import numpy as np
    import pandas as pd

    step = float(np.median(np.diff(data["time_s"])))
    span = float(data["time_s"].iloc[-1] - data["time_s"].iloc[0]) + step
    copies = []
    for k in range(int(np.ceil(length_s / span)) + 1):
        copy = data.copy()
        copy["time_s"] = data["time_s"] + k * span
        copies.append(copy)
    whole = pd.concat(copies, ignore_index=True)
    return whole[whole["time_s"] - whole["time_s"].iloc[0] < length_s - 0.5 * step].reset_index(drop=True)


def write_length(est, length_s, out):
    """A record of ``length_s`` (see :func:`repeated`) with the estimation record's sidecar."""
    from harness.record import read_record, write_record

    data, meta = read_record(est)
    cut = repeated(data, length_s)
    write_record(cut, out, meta["vehicle"], meta["rate_hz"], seed=meta.get("seed"), source=meta.get("source"))
    return float(cut["time_s"].iloc[-1] - cut["time_s"].iloc[0]), len(cut)


def child_diagnose(est, val, workers, out):
    """One diagnosis in a fresh interpreter; returns its figures (CPU with workers, peak RSS)."""
    command = [sys.executable, str(Path(__file__).resolve()), "--child", str(est), str(val), str(out),
               "--workers", str(workers)]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(command, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"diagnosis of {est} failed: {done.stderr.strip()[-800:]}")
    figures = json.loads(done.stdout.strip().splitlines()[-1])
    figures["cpu_s"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return figures


def child_main(est, val, out, workers):
    """--child: diagnose and print one JSON line (wall, own and workers' peak RSS)."""
    wall = time.perf_counter()
    total, phases, _ = timed_diagnose(est, val, workers, out)
    print(json.dumps({"wall_s": time.perf_counter() - wall, "cause": total["cause"], "oe": total["oe"],
                      "phases_cpu_s": phases, "peak_rss_mb_after_phase": dict(PEAKS),
                      "maxrss_self_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
                      "maxrss_workers_mb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0}))
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="diagnoses timed in this process")
    parser.add_argument("--workers", type=int, default=2, help="processes inside the diagnosis")
    parser.add_argument("--plain-repeat", type=int, default=2, help="plain runs timed before the first diagnosis and after each")
    parser.add_argument("--blas-threads", type=int, default=None,
                        help="BLAS threads inside the diagnosis (default: the pipeline's BLAS_THREADS)")
    parser.add_argument("--kind", default="pitch_damping", help="hidden effect kind, or 'null'")
    parser.add_argument("--size", type=float, default=-1.2)
    parser.add_argument("--control", default=None)
    parser.add_argument("--profile", type=int, default=0,
                        help="also profile one diagnosis in this process (cProfile) and print its N costliest calls")
    parser.add_argument("--lengths", default="", help="record lengths [s] of the length study, e.g. 45,90,180")
    parser.add_argument("--memory-minutes", type=float, default=0.0,
                        help="peak RSS of a diagnosis of a record this many minutes long (0: skip)")
    parser.add_argument("--child", nargs=3, metavar=("EST", "VAL", "OUT"), help=argparse.SUPPRESS)
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args(argv)
    try:
        lengths = [float(v) for v in args.lengths.split(",") if v.strip()]
    except ValueError:
        parser.error(f"--lengths: expected record lengths in seconds separated by commas, got {args.lengths!r}")
    if any(not 1.0 <= v < float("inf") for v in lengths):
        parser.error(f"--lengths: every record length must be at least 1 s, got {args.lengths!r}")
    if args.child:
        return child_main(*args.child, args.workers)

    from harness.fly import fly_to_file
    from harness.testing.truth import HiddenEffect, make_truth_root

    version = code_version()
    print(f"code: {version}")
    if args.blas_threads is not None:
        pipeline = importlib.import_module("harness.diagnose.pipeline")
        pipeline.BLAS_THREADS = args.blas_threads or None  # 0: no limit (threadpoolctl)
        print(f"BLAS threads inside the diagnosis: {args.blas_threads}")
    plain = plain_run_cpu(args.plain_repeat)
    unit = statistics.median(plain)
    print(f"plain run of {ESTIMATION_SCRIPT}: median {unit:.3f} s CPU of {args.plain_repeat} "
          f"({', '.join(f'{t:.3f}' for t in plain)})")
    figures = {"code": version, "plain_cpu_s": [plain], "unit_cpu_s": unit, "workers": args.workers,
               "blas_threads": args.blas_threads}
    with tempfile.TemporaryDirectory(prefix="bench-cost-") as scratch:
        scratch = Path(scratch)
        root = REPO
        if args.kind != "null":
            control = args.control or (args.kind.rsplit("_", 1)[0] if args.kind.endswith(("_effectiveness", "_delay")) else None)
            root = make_truth_root(REPO, scratch / "truth", AIRCRAFT, HiddenEffect(args.kind, args.size, control))
        est, val = scratch / "est.csv", scratch / "val.csv"
        _, data, _ = fly_to_file(Path(root) / ESTIMATION_SCRIPT, est, root=root, seed=5)
        fly_to_file(Path(root) / VALIDATION_SCRIPT, val, root=root, seed=6)
        duration = float(data["time_s"].iloc[-1] - data["time_s"].iloc[0])
        print(f"truth: {args.kind} {args.size:g}; estimation record {duration:.1f} s ({len(data)} samples)")
        runs = []
        lines = []
        for i in range(args.repeat):
            total, phases, lines = timed_diagnose(est, val, args.workers, scratch / f"diag_{i}")
            after = plain_run_cpu(args.plain_repeat)  # the unit on both sides of each diagnosis (module docstring)
            unit_here = statistics.median(figures["plain_cpu_s"][-1] + after)
            figures["plain_cpu_s"].append(after)
            runs.append({**total, "phases_cpu_s": phases, "unit_cpu_s": unit_here})
            print(f"diagnose {i + 1}/{args.repeat} ({args.workers} workers): {total['cpu_s']:.2f} s CPU = "
                  f"{total['cpu_s'] / unit_here:.1f} plain runs of {unit_here:.3f} s; {total['wall_s']:.2f} s wall; "
                  f"{total['oe']} of output error; cause {total['cause']}")
        if runs:
            unit = statistics.median(r["unit_cpu_s"] for r in runs)
            figures["unit_cpu_s"] = unit
        print("\n".join(f"  log: {line}" for line in lines))
        if args.profile:
            import cProfile
            import io
            import pstats

            profiler = cProfile.Profile()
            profiler.enable()
            timed_diagnose(est, val, args.workers, scratch / "diag_profile")
            profiler.disable()
            for order in ("cumulative", "tottime"):
                text = io.StringIO()
                pstats.Stats(profiler, stream=text).sort_stats(order).print_stats(r"harness|jsbsim|scipy|numpy", args.profile)
                print(f"\nprofile of one diagnosis (this process only; output-error workers not included), by {order}:")
                print("\n".join(line for line in text.getvalue().splitlines() if line.strip())[:7000])
        if runs:
            median = statistics.median(r["cpu_s"] for r in runs)
            ratio = statistics.median(r["cpu_s"] / r["unit_cpu_s"] for r in runs)
            print(f"\n{'phase':<16} {'CPU s':>9} {'plain runs':>11} {'share':>6} {'replays':>8}")
            for name in runs[0]["phases_cpu_s"]:
                t = statistics.median(r["phases_cpu_s"].get(name, 0.0) for r in runs)
                print(f"{name:<16} {t:>9.2f} {t / unit:>11.1f} {100 * t / median:>5.0f} % {REPLAYS.get(name, 0):>8d}")
            print(f"{'total':<16} {median:>9.2f} {median / unit:>11.1f} {'':>7} {sum(REPLAYS.values()):>8d}")
            print("(replays: flown in this process in the last diagnosis; the output-error pool's are not counted)")
            wall = statistics.median(r["wall_s"] for r in runs)
            print(f"(phase table: median CPU over the diagnoses, in plain runs of the median unit {unit:.3f} s)")
            print(f"\ncost: {ratio:.1f} plain runs of CPU per diagnosis (aim: at most 30; median over the diagnoses of "
                  f"each one's CPU over its own unit), {wall:.2f} s wall = {wall / unit:.1f} plain runs; "
                  f"{args.workers} workers, median of {args.repeat}")
            figures.update({"diagnoses": runs, "ratio_cpu": ratio, "replays_in_process": dict(REPLAYS)})

        if lengths:
            print(f"\nlength study: the estimation record cut or repeated; one diagnosis each in a fresh process")
            print(f"{'record s':>9} {'samples':>8} {'CPU s':>8} {'ms CPU/sim s':>13} {'wall s':>7} {'RSS MB':>7} "
                  f"{'workers MB':>10} {'OE':>14} {'evid s':>6} {'sel s':>6} {'ref s':>6}  cause")
            study = []
            for length in lengths:
                path = scratch / f"est_{length:g}.csv"
                span, samples = write_length(est, length, path)
                result = child_diagnose(path, val, args.workers, scratch / f"diag_len_{length:g}")
                study.append({"length_s": span, "samples": samples, **result})
                print(f"{span:>9.1f} {samples:>8d} {result['cpu_s']:>8.2f} {1000 * result['cpu_s'] / span:>13.1f} "
                      f"{result['wall_s']:>7.1f} {result['maxrss_self_mb']:>7.0f} {result['maxrss_workers_mb']:>10.0f} "
                      f"{result['oe'][:14]:>14} {result['phases_cpu_s'].get('evidence', 0):>6.2f} "
                      f"{result['phases_cpu_s'].get('selection', 0):>6.2f} "
                      f"{result['phases_cpu_s'].get('refine', 0):>6.2f}  {result['cause'][:60]}")
                print("          peak RSS at the end of each phase: "
                      + ", ".join(f"{k} {v:.0f} MB" for k, v in result["peak_rss_mb_after_phase"].items()))
            by = {round(s["length_s"] / 5) * 5: s for s in study}
            if 90 in by and 180 in by:
                ratio = by[180]["cpu_s"] / by[90]["cpu_s"]
                print(f"180 s record / 90 s record: {ratio:.2f} times the CPU (aim: at most 2.2)")
            figures["lengths"] = study
        if args.memory_minutes > 0:
            path = scratch / "est_long.csv"
            span, samples = write_length(est, 60.0 * args.memory_minutes, path)
            result = child_diagnose(path, val, args.workers, scratch / "diag_long")
            print(f"\nmemory: a {span / 60:.1f}-minute record ({samples} samples): peak RSS {result['maxrss_self_mb']:.0f} MB "
                  f"(diagnosis process), {result['maxrss_workers_mb']:.0f} MB (largest worker); "
                  f"{result['cpu_s']:.1f} s CPU, {result['wall_s']:.0f} s wall; aim: below 1024 MB")
            print("   peak RSS of the diagnosis process at the end of each phase: "
                  + ", ".join(f"{k} {v:.0f} MB" for k, v in result["peak_rss_mb_after_phase"].items()))
            figures["memory"] = {"length_s": span, "samples": samples, **result}
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(figures, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
