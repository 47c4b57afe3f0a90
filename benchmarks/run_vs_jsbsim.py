"""CPU cost of `harness run`, `harness fly` and a sweep case against the bare `jsbsim` command, on the same work.

Measures, never passes or fails. "The same work" means the same frames and the same channels
written at the same rate: the bare command is the wheel's ``jsbsim`` program given

* a copy of the script without its own ``<output>`` elements (in a scratch folder), and
* ``--logdirectivefile``: an output directive with exactly the properties the harness logs
  (for ``run``: the standard channels and the vehicle's own at ``--rate-hz``; for ``fly``: the
  manifest's record columns at the record rate), at the rate the harness uses,

so that both write the same CSV rows; ``--end`` stops it at the same frame as ``--end-s``.

Each measurement is the CPU time (user + system) of one child process, read with
``resource.getrusage(RUSAGE_CHILDREN)`` around it; the commands alternate, ``--repeat`` times at
each of two simulated lengths (``--lengths``). For each command::

    marginal cost [ms per simulated s] = (cpu(L2) - cpu(L1)) / (L2 - L1)
    fixed cost [s]                     = cpu(L1) - marginal * L1

and the ratio harness / bare of the marginal cost and the difference of the fixed cost (targets
of issue 15: marginal at most 1.05 times, fixed overhead at most 0.10 s), each taken within one
repetition (its four runs are seconds apart; this machine's speed moves by up to a factor of two
over tens of seconds) and then the median over the repetitions; the table and the ratio of the
medians are printed beside it.

The sweep runner is measured as a sweep worker runs it: in this (warm) process, the CPU time
(``time.process_time``) of one :func:`harness.sweep.runner.run_case` against a bare loop doing the
same work in the same process (FGFDMExec, load_script of the stripped copy, the same output
directive, run_ic, ``while fdm.run()``), so that its per-case cost is told apart from the
interpreter start-up, the imports and the pool or Dask start-up, which a worker pays once and
benchmarks/sweep_scaling.py measures.

A component table (in this process, the longer length) splits a logged run into its parts: frames
alone, frames with JSBSim's C++ output of the run's channels, frames with the same values read
through their property nodes (what harness.run does), parsing the C++ CSV back and writing the SI
CSV. It is why harness.run reads the nodes rather than letting JSBSim write the channels.

Usage::

    python benchmarks/run_vs_jsbsim.py [--script scripts/eftv_descent.xml] [--lengths 20,180] [--repeat 8]
                                       [--modes run,fly,sweep] [--root .] [--no-components] [--json FILE]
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

from lxml import etree

REPO = Path(__file__).resolve().parents[1]
DEFAULT_SCRIPT = "scripts/eftv_descent.xml"



def script_dt(path):
    """The dt [s] of a <runscript>'s <run> element."""
    run = etree.parse(str(path)).getroot().find("run")
    if run is None or run.get("dt") is None:
        raise SystemExit(f"{path}: <run dt=...> missing, cannot match the simulation rate")
    return float(run.get("dt"))


def stripped_script(script, out):
    """A copy of ``script`` without its <output> elements (the bare command then writes only the directive's)."""
    tree = etree.parse(str(script))
    for element in tree.getroot().findall("output"):
        element.getparent().remove(element)
    tree.write(str(out))
    return out


def work(mode, root, script, rate_hz):
    """(properties, logging rate [Hz]) that ``mode`` logs for ``script``: the harness's own channel lists."""
    from harness.channels import standard_channels
    from harness.fdm import _referenced_aircraft
    from harness.vehicle import load_vehicle

    aircraft, _ = _referenced_aircraft(script)
    vehicle = load_vehicle(root, aircraft)
    if mode == "fly":
        return ["simulation/sim-time-sec"] + [c.prop for c in vehicle.record], vehicle.record_rate_hz or 40.0
    return [c.prop for c in standard_channels(vehicle) + list(vehicle.channels)], rate_hz


def directive(properties, rate_hz, dt_s, path, name):
    """An <output> directive writing ``properties`` every whole number of frames nearest ``rate_hz``."""
    every = max(1, int(round(1.0 / (rate_hz * dt_s))))
    lines = [f'<output name="{name}" type="CSV" rate="{1.0 / (every * dt_s)!r}">']
    lines += [f"  <property>{p}</property>" for p in properties]
    lines.append("</output>")
    Path(path).write_text("\n".join(lines) + "\n")
    return path


def child_cpu(command, cwd):
    """CPU time [s] (user + system) of one child process and its own children."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(command, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, command))} failed ({done.returncode}): {done.stderr.strip()[-600:]}")
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def commands(mode, root, script, length_s, dt_s, rate_hz, scratch):
    """(bare command, harness command) doing the same work for ``length_s`` simulated seconds."""
    scratch = Path(scratch)
    properties, log_rate = work(mode, root, script, rate_hz)
    plain = stripped_script(script, scratch / f"bare_{script.name}")
    directive(properties, log_rate, dt_s, scratch / f"directive_{mode}.xml", f"bare_{mode}.csv")
    jsbsim_cmd = Path(sys.executable).with_name("jsbsim")
    # the wheel's loop runs while sim time <= --end: end half a frame early to stop at the harness's frame
    bare = [str(jsbsim_cmd), "--root", str(root), "--script", str(plain), f"--simulation-rate={1.0 / dt_s:.12g}",
            "--logdirectivefile", str(scratch / f"directive_{mode}.xml"), "--outputpath", str(scratch),
            "--nohighlight", f"--end={length_s - 0.5 * dt_s:.12g}"]
    python = sys.executable
    if mode == "run":
        harness = [python, "-m", "harness", "run", str(script), "--root", str(root), "--out", str(scratch / "h.csv"),
                   "--rate-hz", f"{rate_hz:g}", "--end-s", f"{length_s:g}"]
    elif mode == "fly":
        harness = [python, "-m", "harness", "fly", str(script), "--root", str(root), "--out", str(scratch / "f.csv"),
                   "--end-s", f"{length_s:g}"]
    else:
        return (lambda: bare_loop(root, plain, scratch / f"directive_{mode}.xml", length_s, dt_s, scratch),
                lambda: sweep_case(root, script, length_s, rate_hz))
    return bare, harness


def bare_loop(root, script, directive_path, length_s, dt_s, scratch):
    """The bare command's work inside this process: load, directive, run_ic, step to ``length_s``."""
    import jsbsim

    fdm = jsbsim.FGFDMExec(str(root), None)
    fdm.set_debug_level(0)
    fdm.set_output_path(str(scratch))
    fdm.load_script(str(script))
    fdm.set_output_directive(str(directive_path))
    fdm.run_ic()
    run = fdm.run
    for _ in range(int(round(length_s / dt_s))):
        if not run():
            break
    del fdm


def sweep_case(root, script, length_s, rate_hz):
    """One case as a sweep worker runs it (no outputs named: every channel is kept)."""
    from harness.sweep.runner import make_tasks, run_case
    from harness.sweep.spec import SweepSpec, check_spec

    spec = SweepSpec(script=str(script), root=str(root), name="bench", grid={"seed": [1]}, outputs=[],
                     summary=["final"], end_time_s=length_s, rate_hz=rate_hz)
    check = check_spec(spec)
    row, _ = run_case(make_tasks(spec, check, check.cases, "bench")[0])
    if row["status"] != "ok":
        raise SystemExit(f"sweep case failed: {row['error']}")


def measure(command, cwd):
    """CPU time [s]: of a child process for a command line, of this process for a callable."""
    if callable(command):
        start = time.process_time()
        command()
        return time.process_time() - start
    return child_cpu(command, cwd)


def components(root, script, length_s, dt_s, rate_hz, scratch, repeat=3):
    """In-process CPU [ms per simulated s] of what a logged run is made of (minimum of ``repeat``).

    frames only; frames with JSBSim's C++ output of the run's channels (the directive above);
    frames with the same values read through their property nodes every N frames (what
    harness.run does); parsing the C++ CSV back (numpy.loadtxt); writing the SI CSV
    (harness.csv_text).
    """
    import jsbsim
    import numpy as np

    from harness.csv_text import write_csv

    properties, log_rate = work("run", root, script, rate_hz)
    every = max(1, int(round(1.0 / (log_rate * dt_s))))
    plain = stripped_script(script, Path(scratch) / f"parts_{script.name}")
    frames = int(round(length_s / dt_s))
    cost = {}

    def one(kind):
        out = Path(scratch) / f"parts_{kind}"
        out.mkdir(exist_ok=True)
        fdm = jsbsim.FGFDMExec(str(root), None)
        fdm.set_debug_level(0)
        fdm.set_output_path(str(out))
        fdm.load_script(str(plain))
        if kind == "directive":
            fdm.set_output_directive(str(directive(properties, log_rate, dt_s, out / "d.xml", str(out / "c.csv"))))
        fdm.run_ic()
        manager = fdm.get_property_manager()
        readers = [manager.get_node(p, False).get_double_value for p in properties]
        run, rows = fdm.run, []
        start = time.process_time()
        if kind == "reads":
            for _ in range(frames // every):
                rows.append([read() for read in readers])
                for _ in range(every):
                    run()
        else:
            for _ in range(frames):
                run()
        spent = {kind: time.process_time() - start}
        del fdm
        if kind == "directive":
            start = time.process_time()
            values = np.loadtxt(out / "c.csv", delimiter=",", skiprows=1, ndmin=2)
            spent["parse"] = time.process_time() - start
            start = time.process_time()
            write_csv(out / "si.csv", ["Time"] + properties, values)
            spent["write"] = time.process_time() - start
        return spent

    for _ in range(repeat):
        for kind in ("frames", "directive", "reads"):
            for name, value in one(kind).items():
                cost[name] = min(cost.get(name, value), value)
    scale = 1000.0 / length_s
    return {name: value * scale for name, value in cost.items()}, len(properties), log_rate


def fit(lengths, cpu):
    """(marginal [s per simulated s], fixed [s]) through the medians at two lengths."""
    (l1, l2), (c1, c2) = lengths, cpu
    marginal = (c2 - c1) / (l2 - l1)
    return marginal, c1 - marginal * l1


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--script", default=DEFAULT_SCRIPT, help=f"the <runscript> (default {DEFAULT_SCRIPT})")
    parser.add_argument("--root", default=str(REPO), help="JSBSim root (default: this repository)")
    parser.add_argument("--repeat", type=int, default=8, help="repetitions of each measurement (default 8)")
    parser.add_argument("--lengths", default="20,180", help="the two simulated lengths [s] (default 20,180)")
    parser.add_argument("--rate-hz", type=float, default=40.0, help="logging rate of harness run [Hz]")
    parser.add_argument("--modes", default="run,fly,sweep", help="what to compare: run, fly, sweep (default all)")
    parser.add_argument("--no-components", action="store_true", help="skip the in-process component table")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args(argv)
    root = Path(args.root).resolve()
    script = Path(args.script)
    script = script if script.is_absolute() else (root / script if (root / script).is_file() else Path.cwd() / script)
    if not script.is_file():
        print(f"run_vs_jsbsim: {args.script}: script not found under {root} (pass --script)", file=sys.stderr)
        return 2
    lengths = [float(v) for v in args.lengths.split(",")]
    if len(lengths) != 2 or not 0 < lengths[0] < lengths[1]:
        print(f"run_vs_jsbsim: --lengths {args.lengths}: expected two increasing positive lengths", file=sys.stderr)
        return 2
    modes = [m.strip() for m in args.modes.split(",") if m.strip()]
    dt = script_dt(script)
    figures = {}
    with tempfile.TemporaryDirectory(prefix="bench-run-") as scratch:
        pairs = {(m, length): commands(m, root, script, length, dt, args.rate_hz, Path(scratch)) for m in modes for length in lengths}
        cpu = {(m, length, side): [] for m in modes for length in lengths for side in ("bare", "harness")}
        for (m, length), (bare, harness) in pairs.items():  # warm the file cache, check that both run
            measure(bare, scratch)
            measure(harness, scratch)
        for rep in range(args.repeat):
            for (m, length), (bare, harness) in pairs.items():
                order = [("bare", bare), ("harness", harness)]
                for side, command in order if rep % 2 == 0 else order[::-1]:
                    cpu[(m, length, side)].append(measure(command, scratch))
    print(f"script {script} (dt = {dt:.6g} s), lengths {lengths[0]:g} and {lengths[1]:g} s simulated, "
          f"{args.repeat} repetitions alternating, CPU time of each child process (user + system)")
    print(f"{os.cpu_count()} CPUs, python {sys.version.split()[0]}, load average {os.getloadavg()[0]:.2f}")
    print(f"\n{'mode':<6} {'command':<8} " + " ".join(f"{'cpu s @' + format(v, 'g'):>11}" for v in lengths)
          + f" {'ms/sim s':>9} {'fixed s':>8}")
    for m in modes:
        fits = {}
        for side in ("bare", "harness"):
            med = [statistics.median(cpu[(m, length, side)]) for length in lengths]
            fits[side] = fit(lengths, med)
            print(f"{m:<6} {side:<8} " + " ".join(f"{v:>11.3f}" for v in med)
                  + f" {1000 * fits[side][0]:>9.3f} {fits[side][1]:>8.3f}")
        ratio_of_medians = fits["harness"][0] / fits["bare"][0]
        # each repetition's four runs are adjacent in time (seconds apart), while this machine's speed moves by up
        # to a factor of two over tens of seconds: the ratio within each repetition, then the median of those
        each = [fit(lengths, [cpu[(m, length, "harness")][k] for length in lengths]) for k in range(args.repeat)]
        each_bare = [fit(lengths, [cpu[(m, length, "bare")][k] for length in lengths]) for k in range(args.repeat)]
        ratio = statistics.median(h[0] / b[0] for h, b in zip(each, each_bare))
        extra = statistics.median(h[1] - b[1] for h, b in zip(each, each_bare))
        verdict = "met" if ratio <= 1.05 and extra <= 0.10 else "NOT met"
        print(f"{m:<6} harness/bare: marginal cost {ratio:.3f} times (target <= 1.05), fixed overhead "
              f"{extra:+.3f} s (target <= 0.10 s): {verdict}  [median of the {args.repeat} repetitions' own ratios, "
              f"{min(h[0] / b[0] for h, b in zip(each, each_bare)):.3f} to "
              f"{max(h[0] / b[0] for h, b in zip(each, each_bare)):.3f}; ratio of the medians {ratio_of_medians:.3f}]")
        figures[m] = {"marginal_ratio": ratio, "marginal_ratio_of_medians": ratio_of_medians, "fixed_overhead_s": extra,
                      "bare_ms_per_sim_s": 1000 * fits["bare"][0], "harness_ms_per_sim_s": 1000 * fits["harness"][0],
                      "bare_fixed_s": fits["bare"][1], "harness_fixed_s": fits["harness"][1],
                      "cpu_s": {side: {f"{length:g}": cpu[(m, length, side)] for length in lengths} for side in ("bare", "harness")}}
    if not args.no_components:
        with tempfile.TemporaryDirectory(prefix="bench-parts-") as scratch:
            parts, count, log_rate = components(root, script, lengths[1], dt, args.rate_hz, scratch)
        print(f"\ncomponents in this process, {lengths[1]:g} s simulated, {count} channels at {log_rate:g} Hz "
              f"(ms CPU per simulated s, minimum of 3):")
        print(f"  frames only (fdm.run)                        {parts['frames']:7.3f}")
        print(f"  frames + JSBSim C++ CSV output of the channels {parts['directive']:5.3f}  "
              f"(output {parts['directive'] - parts['frames']:+.3f})")
        print(f"  frames + property-node reads (harness.run)   {parts['reads']:7.3f}  (reads {parts['reads'] - parts['frames']:+.3f})")
        print(f"  parsing the C++ CSV back (numpy.loadtxt)     {parts['parse']:7.3f}")
        print(f"  writing the SI CSV (harness.csv_text)        {parts['write']:7.3f}")
        figures["components_ms_per_sim_s"] = parts
    print("\nThe bare command is the wheel's jsbsim program (a Python loop around the same binding: it pays a\n"
          "Python start-up too, and four binding calls per frame). 'sweep' compares one run_case with a bare loop in this warm process.")
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
