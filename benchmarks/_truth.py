"""Shared helpers of the diagnosis benchmarks: truth records with a hidden effect, and grading.

A case is one hidden effect (or none), built into a scratch copy of the repository
with :func:`harness.hidden_effects.make_truth_root`; an estimation record is flown
on ``scripts/eftv_pid_mach135.xml`` and a validation record on
``scripts/eftv_pid_mach2.xml``, each with its own sensor-noise seed. The diagnosis
runs on the nominal model and is told nothing; :func:`grade` compares its
report with the drawn effect.
"""

import math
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
GAIN_MIN_PCT = 70.0  # validation RMS cut on every excited channel

# kind -> (report cause kind, what "the right term" is)
EXPECTED = {
    "pitch_damping": ("aero", "Cm:qhat"),
    "cm_alpha": ("aero", "Cm:alpha"),
    "control_effectiveness": ("control", "effectiveness"),
    "control_delay": ("control", "delay"),
    "cg_shift": ("mass", "cg_shift_x_m"),
    "alpha_sensor_bias": ("sensor", "alpha_rad bias"),
}


def code_version():
    """The repository's commit and whether harness/ differs from it (the pipeline is under development)."""
    import subprocess

    def git(*args):
        return subprocess.run(["git", *args], cwd=REPO, capture_output=True, text=True).stdout.strip()

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = bool(git("status", "--porcelain", "--", "harness"))
    return f"{commit}{' + uncommitted changes in harness/' if dirty else ''}"


def truth_value(effect):
    """The value the report should state for the drawn effect (the realised delay for a delay)."""
    if effect.kind == "control_delay":
        return float(effect.extra["delay_s"])
    return float(effect.size)


def reported_estimate(effect_kind, cause):
    """(term found?, estimate, std, what the cause names) of the report's cause for an effect kind."""
    if cause is None:
        return False, math.nan, math.nan, "none"
    kind = cause["kind"]
    if kind == "aero":
        named = ", ".join(f"{t['coefficient']}:{t['regressor']}" for t in cause.get("terms", []))
    elif kind == "control":
        c = cause["control"]
        named = f"{c['name']} " + ("delay" if _is_delay(c) else "effectiveness")
    elif kind == "mass":
        named = "cg_shift_x_m"
    else:
        s = cause["sensor"]
        named = f"{s['channel']} " + ("bias" if s.get("bias_std", 0) > 0 else "scale")
    if effect_kind not in EXPECTED or EXPECTED[effect_kind][0] != kind:
        return False, math.nan, math.nan, named
    if kind == "aero":
        want = EXPECTED[effect_kind][1]
        for t in cause.get("terms", []):
            if f"{t['coefficient']}:{t['regressor']}" == want:
                return True, float(t["value"]), float(t["std"]), named
        return False, math.nan, math.nan, named
    if kind == "control":
        c = cause["control"]
        if effect_kind == "control_delay":
            return _is_delay(c), float(c["delay_s"]), float(c["delay_std_s"]), named
        return not _is_delay(c), float(c["effectiveness"]), float(c["effectiveness_std"]), named
    if kind == "mass":
        m = cause["mass"]
        return True, float(m["cg_shift_x_m"]), float(m["std_m"]), named
    s = cause["sensor"]
    return (s["channel"] == "alpha_rad" and s.get("bias_std", 0) > 0), float(s["bias"]), float(s["bias_std"]), named


def _is_delay(control):
    """A control block states a delay when it leaves the effectiveness at exactly 1 +- 0 (explain.cause_block)."""
    return control.get("effectiveness") == 1.0 and control.get("effectiveness_std") == 0.0


def grade(effect, report):
    """Grade one report against its hidden effect (``effect`` None: the null case).

    Returns a dict: kind_ok, term_ok, within_3std, gain_ok, hit (all of them), and the
    figures behind them (estimate, std, z = (estimate - truth) / std, the excited channels
    and their RMS cut). Foreign effects pass when no cause is named (unexplained or nothing).
    """
    cause = report.get("cause")
    out = {"cause_kind": cause["kind"] if cause else None,
           "cause_summary": cause["summary"] if cause else None,
           "unexplained": bool(report.get("unexplained")),
           "significant": bool(report["mismatch"]["significant"])}
    gain = report.get("gain")
    if gain:
        cuts = {c: float(gain["channels"][c]["reduction_pct"]) for c in gain["excited_channels"]}
        out["excited"] = cuts
    else:
        out["excited"] = None
    ee = report["mismatch"].get("equation_error") or {}
    out["equation_error_test"] = {k: ee.get(k) for k in ("t", "effect_over_noise", "coefficient", "significant")}
    out["replay_ratio_max"] = max(c["ratio_to_floor"] for c in report["mismatch"]["channels"].values())
    if effect is None or effect.kind not in EXPECTED:
        ok = cause is None
        out.update(kind_ok=ok, term_ok=ok, within_3std=ok, gain_ok=ok, hit=ok,
                   named=reported_estimate("none", cause)[3],
                   # a null record should also be called not significant, with nothing unexplained
                   false_alarm=bool(effect is None and (out["significant"] or out["unexplained"])))
        return out
    expected_kind, _ = EXPECTED[effect.kind]
    kind_ok = cause is not None and cause["kind"] == expected_kind
    term_ok, value, std, named = reported_estimate(effect.kind, cause)
    if term_ok and effect.kind == "control_effectiveness":
        term_ok = cause["control"]["name"] == effect.control
    truth = truth_value(effect)
    z = (value - truth) / std if term_ok and std > 0 else math.nan
    within = bool(term_ok and abs(z) <= WITHIN_STD)
    gain_ok = bool(gain is not None and all(v >= GAIN_MIN_PCT for v in out["excited"].values()))
    out.update(kind_ok=bool(kind_ok), term_ok=bool(term_ok), within_3std=within, gain_ok=gain_ok,
               hit=bool(kind_ok and term_ok and within and gain_ok), named=named,
               truth=truth, estimate=value, std=std, z=z, vacuous_gain=bool(gain is not None and not out["excited"]))
    return out


def run_case(effect, seed_estimation, seed_validation, workers=1, diagnose_seed=0, keep=None, aircraft=AIRCRAFT):
    """Make the truth records of one case and diagnose them; never raises.

    Parameters
    ----------
    effect : harness.hidden_effects.HiddenEffect or None
        None flies the nominal model (null case).
    seed_estimation, seed_validation : int
        Sensor-noise seeds of the two records.
    workers : int
        Processes inside the diagnosis (1 when cases run in parallel).
    keep : path, optional
        Folder to keep the records in (default: a scratch folder removed afterwards).
    aircraft : str
        A key of :data:`EXPERIMENTS`.

    Returns
    -------
    dict
        effect, seeds, report (or None), log lines, error (traceback or None), wall times [s].
    """
    from harness.diagnose.pipeline import diagnose
    from harness.fly import fly_to_file
    from harness.hidden_effects import make_truth_root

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
