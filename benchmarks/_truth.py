"""Shared helpers of the diagnosis benchmarks: truth records with a hidden effect, and grading.

A case is one hidden effect (or none), built into a scratch copy of the repository
with :func:`harness.testing.truth.make_truth_root`; an estimation record is flown
on ``scripts/eftv_pid_mach135.xml`` and a validation record on
``scripts/eftv_pid_mach2.xml``, each with its own sensor-noise seed. The diagnosis
runs on the nominal model and is told nothing; :func:`grade` compares its
report with the drawn effect.
"""

import math
import shutil
import tempfile
import time
import traceback
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
AIRCRAFT = "eftv"
ESTIMATION_SCRIPT = "scripts/eftv_pid_mach135.xml"
VALIDATION_SCRIPT = "scripts/eftv_pid_mach2.xml"
# aircraft -> (estimation script, validation script, frame time of the scripts [s])
EXPERIMENTS = {
    "eftv": (ESTIMATION_SCRIPT, VALIDATION_SCRIPT, 1.0 / 120.0),
    "ares": ("scripts/ares_pid_multistep.xml", "scripts/ares_pid_multisine.xml", 0.01),
}
WITHIN_STD = 3.0  # estimate within 3 reported standard errors of the injected value
GAIN_MIN_PCT = 70.0  # validation cut of the model error (error_reduction_pct) on every excited channel

def code_version():
    """The repository's commit and whether harness/ differs from it (the pipeline is under development)."""
    import subprocess

    def git(*args):
        return subprocess.run(["git", *args], cwd=REPO, capture_output=True, text=True).stdout.strip()

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = bool(git("status", "--porcelain", "--", "harness"))
    return f"{commit}{' + uncommitted changes in harness/' if dirty else ''}"


def truth_value(effect):
    """The value the report should state for a single drawn effect (the realised delay for a delay)."""
    expected = effect.expected()
    return float(expected[0].value) if expected else math.nan


def grade(effect, report):
    """Grade one report against its hidden effect (``effect`` None: the null case).

    Returns a dict: kind_ok (every injected cause kind named), term_ok (every injected
    parameter named), within_3std, gain_ok, hit (all of them), and the figures behind them
    (per injected parameter: truth, estimate, std, z = (estimate - truth) / std; the excited
    channels and their RMS cut). Foreign effects and null records pass when no cause is named.
    """
    from harness.testing.grade import find, named_parameters, named_text

    cause = report.get("cause")
    named = named_parameters(report)
    out = {"cause_kind": cause["kind"] if cause else None,
           "cause_summary": cause["summary"] if cause else None,
           "named": named_text(report),
           "unexplained": bool(report.get("unexplained")),
           "significant": bool(report["mismatch"]["significant"])}
    gain = report.get("gain")
    # the cut of the model error, the floor taken out (harness.diagnose.gain): on a channel a few floors above
    # its floor a right extension cuts the RMS by less than 70 % (EFTV beta bias named within 1.1 standard
    # errors: p 58 %, r 65 %, ay 66 %)
    out["excited"] = ({c: float(gain["channels"][c]["error_reduction_pct"]) for c in gain["excited_channels"]}
                      if gain else None)
    ratios = [c.get("ratio_to_floor", math.nan) for c in report["mismatch"].get("channels", {}).values()]
    out["replay_ratio_max"] = max(ratios) if ratios else math.nan
    expected = effect.expected() if effect is not None else []
    if not expected:
        ok = cause is None and not named
        out.update(kind_ok=ok, term_ok=ok, within_3std=ok, gain_ok=ok, hit=ok, parameters=[],
                   # a null record should also be called not significant, with nothing unexplained
                   false_alarm=bool(effect is None and (out["significant"] or out["unexplained"])),
                   false_cause=bool(not ok))
        return out
    kinds_named = {k for k, *_ in named}
    parameters = []
    for e in expected:
        got = find(report, e)
        value, std = got if got else (math.nan, math.nan)
        z = (value - e.value) / std if got and std > 0 else math.nan
        parameters.append({"parameter": e.parameter, "cause_kind": e.kind, "truth": e.value, "estimate": value,
                           "std": std, "z": z, "named": got is not None})
    kind_ok = all(e.kind in kinds_named for e in expected)
    term_ok = all(p["named"] for p in parameters)
    within = bool(term_ok and all(abs(p["z"]) <= WITHIN_STD for p in parameters))
    gain_ok = bool(gain is not None and all(v >= GAIN_MIN_PCT for v in out["excited"].values()))
    first = parameters[0]
    out.update(kind_ok=bool(kind_ok), term_ok=bool(term_ok), within_3std=within, gain_ok=gain_ok,
               hit=bool(kind_ok and term_ok and within and gain_ok), parameters=parameters,
               truth=first["truth"], estimate=first["estimate"], std=first["std"], z=first["z"],
               vacuous_gain=bool(gain is not None and not out["excited"]))
    return out


def run_case(effect, seed_estimation, seed_validation, workers=1, diagnose_seed=0, keep=None, aircraft=AIRCRAFT,
             excitation_scale=None):
    """Make the truth records of one case and diagnose them; never raises.

    Parameters
    ----------
    effect : harness.testing.truth.HiddenEffect or None
        None flies the nominal model (null case).
    seed_estimation, seed_validation : int
        Sensor-noise seeds of the two records.
    workers : int
        Processes inside the diagnosis (1 when cases run in parallel).
    keep : path, optional
        Folder to keep the records in (default: a scratch folder removed afterwards).
    aircraft : str
        A key of :data:`EXPERIMENTS`.
    excitation_scale : float, optional
        Factor on the excitation programme's amplitudes of the truth (a fresh input realisation;
        :func:`harness.testing.truth.scale_excitation`).

    Returns
    -------
    dict
        effect, seeds, report (or None), log lines, error (traceback or None), wall times [s].
    """
    from harness.diagnose.pipeline import diagnose
    from harness.fly import fly_to_file
    from harness.testing.truth import make_truth_root, scale_excitation

    estimation_script, validation_script, frame_s = EXPERIMENTS[aircraft]
    lines = []
    result = {"effect": effect.to_dict() if effect is not None else None,
              "seed_estimation": seed_estimation, "seed_validation": seed_validation,
              "report": None, "log": lines, "error": None}
    with tempfile.TemporaryDirectory(prefix="bench-diag-") as scratch:
        scratch = Path(scratch)
        try:
            start = time.perf_counter()
            if effect is not None:
                root = make_truth_root(REPO, scratch / "truth", aircraft, effect, dt_s=frame_s)
            else:
                root = REPO
            if excitation_scale is not None:
                if root == REPO:
                    root = scratch / "truth"
                    for folder in ("aircraft", "systems", "scripts", "engine"):
                        if (REPO / folder).is_dir():
                            shutil.copytree(REPO / folder, root / folder, dirs_exist_ok=True)
                scale_excitation(root, aircraft, excitation_scale)
            folder = Path(keep) if keep else scratch
            folder.mkdir(parents=True, exist_ok=True)
            est = folder / f"est_{seed_estimation}.csv"
            val = folder / f"val_{seed_validation}.csv"
            fly_to_file(Path(root) / estimation_script, est, root=root, seed=seed_estimation)
            fly_to_file(Path(root) / validation_script, val, root=root, seed=seed_validation)
            result["fly_s"] = time.perf_counter() - start
            if effect is not None:
                result["effect"] = effect.to_dict()  # make_truth_root records the realised delay in extra
            start = time.perf_counter()
            d = diagnose(aircraft, est, val, root=REPO, out=None, workers=workers, seed=diagnose_seed,
                         log=lines.append)
            result["diagnose_s"] = time.perf_counter() - start
            result["report"] = _plain(d.report)
        except Exception:  # a crash is a result of the benchmark, not its end
            result["error"] = traceback.format_exc()
    return result


def _plain(value):
    """The report with numpy scalars made plain (JSON-ready)."""
    import json

    import numpy as np

    def default(o):
        if isinstance(o, np.generic):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        return str(o)

    return json.loads(json.dumps(value, default=default))


def run_resumable(cases, folder, jobs, one):
    """Run ``one(case)`` for every case not yet done, in ``jobs`` processes; one JSON file per case.

    Parameters
    ----------
    cases : list of (key, args)
        ``key`` names the case file ``<folder>/<key>.json``; ``args`` is passed to ``one``.
    folder : path
        Where the case files are kept: a rerun skips the cases whose file exists (resume after
        an interruption, or extend a run with more cases).
    jobs : int
        Processes.
    one : callable
        Picklable function of ``args`` returning a JSON-ready dict.

    Returns
    -------
    list of dict
        The results in the order of ``cases`` (read back from the case files).
    """
    import json
    from concurrent.futures import ProcessPoolExecutor, as_completed

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    todo = [(key, args) for key, args in cases if not (folder / f"{key}.json").is_file()]
    print(f"{len(cases) - len(todo)} of {len(cases)} cases already in {folder}; running {len(todo)} in {jobs} "
          f"process(es)", flush=True)

    def save(key, result):
        tmp = folder / f".{key}.json.tmp"
        tmp.write_text(json.dumps(result, indent=1, default=str))
        tmp.replace(folder / f"{key}.json")  # a case file is whole or absent

    if jobs <= 1:
        for key, args in todo:
            save(key, one(args))
            print(f"  done {key}", flush=True)
    else:
        with ProcessPoolExecutor(jobs) as pool:
            futures = {pool.submit(one, args): key for key, args in todo}
            for future in as_completed(futures):
                save(futures[future], future.result())
                print(f"  done {futures[future]}", flush=True)
    return [json.loads((folder / f"{key}.json").read_text()) for key, _ in cases]
