"""How sweeps scale: 1 and 2 local workers and a Dask LocalCluster of 2, and the runner's per-case overhead.

Measures, never passes or fails. Every sweep is the ``harness sweep`` command in a child process
(``--workers 1``, ``--workers 2``, ``--scheduler local --workers 2``: a Dask LocalCluster of 2
single-thread worker processes) on a spec of sensor-noise seeds on ``--script`` cut to
``--end-s`` simulated seconds, at two case counts (``--cases``, e.g. 8,24), alternating, ``--repeat``
times. For each configuration:

* wall time and CPU time (the child and its workers: ``RUSAGE_CHILDREN``; pool and Dask workers
  are joined before the command exits, so their CPU is counted);
* speed-up = wall(1 worker) / wall(configuration) at the larger count (wall time is the only
  measure of a speed-up; on this shared machine it is a lower bound when other processes hold a
  core, see the CPU-busy column);
* marginal CPU per case = (cpu(N2) - cpu(N1)) / (N2 - N1) and the fixed CPU (start-up: imports,
  pool or cluster, consolidation) apart;
* per-case overhead = marginal CPU per case / CPU of one in-process run of the same case
  (:func:`harness.run.run_script`, three runs after each of that configuration's sweeps, median) - 1;
  aim of issue 15: under 5 %.

The runner's own per-case overhead is also measured in this one process, free of interpreter,
pool and pickling costs (``--in-process-only`` measures nothing else): a sweep of the larger
count run by :class:`harness.sweep.runner.SerialExecutor` (cases, history and row writes,
consolidation) at both counts against the larger number of :func:`harness.run.run_script` calls,
alternating, ``--repeat`` times: the marginal CPU per case, from the minima and from the medians.
Both move by several per cent on a loaded machine, so the CPU of a case outside its run is also
measured directly (the run replaced by a result computed once; see :func:`outside_the_run`).

Usage::

    python benchmarks/sweep_scaling.py [--script scripts/eftv_pid_mach135.xml] [--root .] [--cases 8,24]
                                       [--end-s 20] [--repeat 3] [--no-dask] [--in-process-only]
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
FALLBACK_ROOT = REPO / "tests" / "sweep_fixtures"
FALLBACK_SCRIPT = "scripts/sweepball_long.xml"
OUTPUTS = ["alt_m", "vt_mps", "mach"]


def write_spec(path, script, root, cases, end_s):
    """A sweep spec of ``cases`` sensor-noise seeds."""
    seeds = ", ".join(str(s) for s in range(1, cases + 1))
    Path(path).write_text(
        "[sweep]\n"
        f'name = "bench{cases}"\n'
        f'script = "{script}"\n'
        f'root = "{root}"\n'
        + (f"end_time_s = {end_s!r}\n" if end_s is not None else "")
        + f"outputs = {json.dumps(OUTPUTS)}\n"
        + 'summary = ["final"]\n\n'
        + "[grid]\n"
        + f"seed = [{seeds}]\n"
    )
    return path


def sweep_cpu(spec, out, extra):
    """(wall [s], CPU [s] of the command and its workers) of one ``harness sweep``."""
    command = [sys.executable, "-m", "harness", "sweep", str(spec), "--out", str(out), "--quiet", "--no-plots", *extra]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed ({done.returncode}): {done.stderr.strip()[-600:]}")
    import pandas as pd

    table = pd.read_parquet(Path(out) / "results.parquet") if (Path(out) / "results.parquet").is_file() else None
    if table is not None and (table["status"] != "ok").any():
        raise SystemExit(f"{spec}: a case is not ok: {table[table['status'] != 'ok'].iloc[0]['error']}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def in_process_cpu(script, root, end_s, repeat):
    """CPU [s] of one in-process run of a case (the same script, seed and end), median of ``repeat``."""
    from harness.run import run_script

    times = []
    for _ in range(repeat + 1):
        start = time.process_time()
        run_script(Path(root) / script, root, seed=1, end_time_s=end_s)
        times.append(time.process_time() - start)
    return statistics.median(times[1:])  # the first pays the imports


def in_process_sweep(script, root, end_s, counts, repeat, scratch):
    """The runner's marginal CPU [s] per case in this process, and one run_script's.

    Sweeps of ``counts[0]`` and ``counts[1]`` cases (:class:`SerialExecutor`) and ``counts[1]``
    run_script calls alternate ``repeat`` times; per case = (cpu(N2) - cpu(N1)) / (N2 - N1), so that
    what a sweep pays once (the spec check, consolidation) is left out. Returns
    ``{"min": (case, alone), "median": (case, alone), "fixed_s": ...}`` from the minima and medians.
    """
    from harness.run import run_script
    from harness.sweep.runner import SerialExecutor, run_sweep
    from harness.sweep.spec import load_spec

    specs = {n: load_spec(write_spec(Path(scratch) / f"inproc{n}.toml", script, root, n, end_s)) for n in counts}
    run_script(Path(root) / script, root, seed=1, end_time_s=end_s)  # the imports and first-load costs, once
    run_sweep(load_spec(write_spec(Path(scratch) / "warm.toml", script, root, 1, end_s)), Path(scratch) / "warm",
              executor=SerialExecutor(), progress=False)
    sweep = {n: [] for n in counts}
    alone = []
    for rep in range(repeat):
        for n in counts if rep % 2 == 0 else counts[::-1]:
            start = time.process_time()
            run_sweep(specs[n], Path(scratch) / f"inproc_{n}_{rep}", executor=SerialExecutor(), progress=False)
            sweep[n].append(time.process_time() - start)
        start = time.process_time()
        for seed in range(1, counts[1] + 1):
            run_script(Path(root) / script, root, seed=seed, end_time_s=end_s)
        alone.append((time.process_time() - start) / counts[1])
    n1, n2 = counts
    figures = {}
    for name, pick in (("min", min), ("median", statistics.median)):
        per_case = (pick(sweep[n2]) - pick(sweep[n1])) / (n2 - n1)
        figures[name] = (per_case, pick(alone))
        figures.setdefault("fixed_s", pick(sweep[n1]) - per_case * n1)
    return figures


def outside_the_run(script, root, end_s, cases, scratch):
    """Median CPU [s] of one case outside its run, and of writing it (low-noise: no simulation timed).

    :func:`harness.sweep.runner.run_case_encoded` (what a worker does) with the run replaced by a
    result computed once, then :meth:`SweepStore.write_case` (what the sweep process does); the
    median over ``cases`` cases. Returns (case, write, one run) CPU [s].
    """
    from harness.sweep import runner
    from harness.sweep.spec import check_spec, load_spec
    from harness.sweep.store import SweepStore

    spec = load_spec(write_spec(Path(scratch) / f"outside{cases}.toml", script, root, cases, end_s))
    check = check_spec(spec)
    tasks = runner.make_tasks(spec, check, check.cases, "bench")
    start = time.process_time()
    cached = runner._run(tasks[0], tasks[0].script)
    run_cpu = time.process_time() - start
    store = SweepStore(Path(scratch) / f"outside{cases}")
    store.prepare(spec, check.cases, False, check.model_digest)
    real, runner._run = runner._run, lambda task, script: cached
    case, write = [], []
    try:
        for task in tasks[:3]:
            runner.run_case_encoded(task)  # warm
        for task in tasks:
            start = time.process_time()
            row, history = runner.run_case_encoded(task)
            case.append(time.process_time() - start)
            start = time.process_time()
            store.write_case(row, history)
            write.append(time.process_time() - start)
    finally:
        runner._run = real
        store.unlock()
    return statistics.median(case), statistics.median(write), run_cpu


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--script", default="scripts/eftv_pid_mach135.xml")
    parser.add_argument("--root", default=str(REPO))
    parser.add_argument("--cases", default="8,24", help="the two case counts (default 8,24)")
    parser.add_argument("--end-s", type=float, default=None, help="cut each case to this simulated time [s] (default: the whole script)")
    parser.add_argument("--repeat", type=int, default=3, help="repetitions, alternating (default 3)")
    parser.add_argument("--no-dask", action="store_true")
    parser.add_argument("--in-process-only", action="store_true", help="only the in-process per-case overhead")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args(argv)

    root = Path(args.root).resolve()
    script = args.script
    if not (root / script).is_file():
        print(f"sweep_scaling: {script} not found under {root}; using the test fixture {FALLBACK_SCRIPT}", file=sys.stderr)
        root, script = FALLBACK_ROOT, FALLBACK_SCRIPT
    counts = [int(c) for c in args.cases.split(",")]
    if len(counts) != 2 or not 0 < counts[0] < counts[1]:
        print(f"sweep_scaling: --cases {args.cases}: expected two increasing counts", file=sys.stderr)
        return 2
    configs = {"local pool, 1 worker": ["--workers", "1"], "local pool, 2 workers": ["--workers", "2"]}
    if not args.no_dask:
        configs["Dask LocalCluster, 2 workers"] = ["--scheduler", "local", "--workers", "2"]
    print(f"script {script} (root {root}), cases of {'the whole script' if args.end_s is None else f'{args.end_s:g} s simulated'}, {os.cpu_count()} CPUs, "
          f"load average at start {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as scratch:
        inproc = in_process_sweep(script, root, args.end_s, counts, args.repeat, scratch)
    print(f"in one process (SerialExecutor, {counts[0]} and {counts[1]} cases, {args.repeat} alternating), marginal CPU "
          f"per case against one run_script (aim: overhead under 5 %):")
    for name in ("min", "median"):
        case_cpu, alone_cpu = inproc[name]
        print(f"  from the {name + 's':<7}: a sweep case {1000 * case_cpu:.1f} ms, one run_script {1000 * alone_cpu:.1f} ms: "
              f"per-case overhead {100 * (case_cpu / alone_cpu - 1):+.1f} %")
    print(f"  fixed CPU of an in-process sweep (spec check, consolidation): {inproc['fixed_s']:.3f} s")
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as scratch:
        case_s, write_s, run_s = outside_the_run(script, root, args.end_s, 100, scratch)
    inproc["outside_run"] = {"case_s": case_s, "write_s": write_s, "run_s": run_s}
    print(f"  a case outside its run (median of 100, the run itself not timed): {1000 * case_s:.2f} ms in the worker "
          f"+ {1000 * write_s:.2f} ms writing it = {100 * (case_s + write_s) / run_s:.1f} % of one run ({1000 * run_s:.0f} ms)")
    if args.in_process_only:
        if args.json:
            Path(args.json).write_text(json.dumps({"in_process": inproc}, indent=1) + "\n")
        return 0
    wall = {(name, n): [] for name in configs for n in counts}
    cpu = {(name, n): [] for name in configs for n in counts}
    # the in-process reference is timed right after every sweep (3 runs): this machine's speed moves by up to
    # a factor of two within a minute, and a reference timed once before moved the overhead by tens of per cent
    reference = {name: [] for name in configs}
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as scratch:
        specs = {n: write_spec(Path(scratch) / f"spec{n}.toml", script, root, n, args.end_s) for n in counts}
        runs = [(name, n) for name in configs for n in counts]
        for rep in range(args.repeat):
            for k, (name, n) in enumerate(runs if rep % 2 == 0 else runs[::-1]):
                w, c = sweep_cpu(specs[n], Path(scratch) / f"out_{rep}_{k}", configs[name])
                wall[(name, n)].append(w)
                cpu[(name, n)].append(c)
                reference[name].append(in_process_cpu(script, root, args.end_s, 3))
    n1, n2 = counts
    one_case = statistics.median(t for times in reference.values() for t in times)
    print(f"\none in-process run of a case (run_script): {1000 * one_case:.1f} ms CPU (median over the sweeps of the "
          f"median of 3 runs after each; {1000 * min(min(t) for t in reference.values()):.1f} to "
          f"{1000 * max(max(t) for t in reference.values()):.1f} ms)")
    print(f"\n{'configuration':<30} {'wall s @' + str(n2):>10} {'speed-up':>8} {'CPU s @' + str(n1):>10} "
          f"{'CPU s @' + str(n2):>10} {'ms CPU/case':>11} {'fixed CPU s':>11} {'overhead':>9} {'cores used':>10}")
    base = statistics.median(wall[("local pool, 1 worker", n2)])
    figures = {"one_case_cpu_s": one_case, "in_process": inproc, "configs": {}}
    for name in configs:
        w2 = statistics.median(wall[(name, n2)])
        c1, c2 = statistics.median(cpu[(name, n1)]), statistics.median(cpu[(name, n2)])
        per_case = (c2 - c1) / (n2 - n1)
        fixed = c1 - per_case * n1
        overhead = per_case / statistics.median(reference[name]) - 1.0  # against the runs beside its own sweeps
        busy = c2 / w2
        print(f"{name:<30} {w2:>10.2f} {base / w2:>8.2f} {c1:>10.2f} {c2:>10.2f} {1000 * per_case:>11.1f} "
              f"{fixed:>11.2f} {100 * overhead:>8.1f}% {busy:>10.2f}")
        figures["configs"][name] = {"wall_s": wall_list(wall, name, counts), "cpu_s": wall_list(cpu, name, counts),
                                    "speed_up": base / w2, "cpu_per_case_s": per_case, "fixed_cpu_s": fixed,
                                    "overhead": overhead}
    print(f"\nper-case overhead = marginal CPU per case / one in-process run - 1 (aim: under 5 %); fixed CPU is "
          f"what a sweep pays once (interpreter, imports, pool or cluster start-up, consolidation).\n"
          f"cores used = CPU / wall at the larger count: below the number of workers means they waited (for a core "
          f"held by another process, or for the sweep process), and the speed-up is then a lower bound. "
          f"Load average at the end {os.getloadavg()[0]:.2f}.")
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=1) + "\n")
    return 0


def wall_list(table, name, counts):
    return {str(n): table[(name, n)] for n in counts}


if __name__ == "__main__":
    raise SystemExit(main())
