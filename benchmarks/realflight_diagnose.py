"""The main job on real data: JSBSim's own DHC-6 against NASA Glenn's Twin Otter flights (SIDPAC).

Imports the SIDPAC Twin Otter records (``harness import sidpac``), diagnoses the stock DHC6
of the jsbsim package (no manifest: everything the harness needs is inferred from the model)
on the lateral run totter_f1_017 with totter_f1_014 as validation, and on the longitudinal
run 9752ed20 on its own (last 30 % held out), then prints one table per run:

* the named causes (or "unexplained") of the diagnosis, and when the best causes explain the record only
  in part (lack of fit where they act: not named), those causes and per channel what remains (report
  ``remaining``: ratio to the floor with the nominal and the extended model, share of the error explained);
* the stability and control derivatives at the record's mean condition of the nominal
  model and of the extended one (central differences on the JSBSim model with the record's
  mass properties), beside two independent linear identifications of the same record by
  harness.ident: equation error on the coefficients computed from the record, and output
  error on a linear non-dimensional model of each axis (lateral: SIDPAC's structure;
  longitudinal: short period; a bias on every state equation and output), with their
  standard errors. All four columns are the diagnosis's own derivatives stage
  (harness.diagnose.derivatives, harness.diagnose.linear_oe: the report's ``derivatives``);
* the candidates not named because their estimate is outside its physical range
  (harness.diagnose.cause.PHYSICAL_RANGES), and the mass properties used per record;
* the validation RMS and Theil's U before and after, per channel.

Aileron sign: the flight-record convention (positive rolling the right wing down), so Cl_da
is positive here where SIDPAC's own tables (its aileron sign) give it negative.

The records are not part of this project (their terms forbid redistribution): obtain SIDPAC
from the NASA software catalogue (LAR-16100-1). They are read where they are, never copied.

Usage::

    python benchmarks/realflight_diagnose.py --data-dir DIR --out OUT [--workers 2]

``DIR`` holds ``twin_otter/totter_f1_017_data.mat`` (and 014, 9752ed20); ``OUT`` receives the
imported records, the two diagnoses (report.json, report.html, models) and ``summary.json``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from harness.diagnose.derivatives import LATERAL, LONGITUDINAL
from harness.diagnose.pipeline import diagnose
from harness.diagnose.reconstruct import model_gravity_mps2
from harness.diagnose.replay import initial_states, replay
from harness.errors import HarnessError
from harness.ident import theil_u
from harness.importers import import_sidpac
from harness.static import StaticModel

AIRCRAFT = "DHC6"
RUNS = {"lateral": ("totter_f1_017", "totter_f1_014"), "longitudinal": ("totter_9752ed20", None)}


# ------------------------------------------------------------------ validation without an extension
def nominal_validation(vehicle, data, rate_hz, channels):
    """RMS and Theil's U of the nominal model's replay on a record (used when the diagnosis extends nothing)."""
    model = StaticModel(vehicle.name, vehicle.root)
    states = initial_states(data, rate_hz, model_gravity_mps2(model, data["alt_m"]))
    controls = [c for c in vehicle.controls if f"{c}_rad" in data.columns]
    out = replay(model, data, rate_hz, controls, channels=channels, states=states).outputs
    return {c: {"rms_before": float(np.sqrt(np.mean((data[c] - out[c]) ** 2))),
                "theil_u_before": float(theil_u(data[c].to_numpy(), out[c].to_numpy()))} for c in out.columns}


def run(name, estimation, validation, out, workers, log):
    t0 = time.perf_counter()
    diagnosis = diagnose(AIRCRAFT, estimation, validation, root=None, out=out / name, workers=workers,
                         log=lambda *a: None)
    report = diagnosis.report
    records = diagnosis.stages["records"]
    pairs = LATERAL if name == "lateral" else LONGITUDINAL
    # the diagnosis's derivatives stage: nominal and extended model, equation error and output error on a
    # linear model (its estimation part: without a validation record the last 30 % are held out there too)
    derivatives = diagnosis.stages["derivatives"]
    if derivatives is None:
        raise HarnessError(f"{estimation}: the diagnosis's derivatives stage failed (see its report's notes)")
    names = [f"{c}_{t}" for c, t in pairs if f"{c}_{t}" in derivatives.nominal]
    condition = derivatives.condition
    nominal = {k: derivatives.nominal[k] for k in names}
    extended = derivatives.extended
    ee = derivatives.identified
    oe = derivatives.output_error
    remaining = report.get("remaining")
    # the gain of the named causes, or (lack of fit where they act: not named) of the causes explaining it in part
    gain = report.get("gain") or (remaining or {}).get("gain")
    if gain:
        channels = {c: {k: g[k] for k in ("rms_before", "rms_after", "theil_u_before", "theil_u_after")}
                    for c, g in gain["channels"].items()}
    else:  # the validation record (or held-out part) on its own mass properties, as the gain stage flies it
        channels = nominal_validation(records.for_validation.vehicle, records.validation, records.rate_hz,
                                      list(report["mismatch"]["channels"]))
    causes = []
    if report.get("cause"):
        causes.append(report["cause"]["summary"])
    for extra in report.get("causes", []) or []:
        if isinstance(extra, dict) and extra.get("summary") and extra["summary"] not in causes:
            causes.append(extra["summary"])
    if not causes:
        causes.append("unexplained: " + report["best_candidate"]["why_not"] if report.get("unexplained")
                      else "none named")
    if remaining and not remaining["named"]:
        causes += [f"explains in part (not named): {b['summary']}" for b in remaining["explained_by"]]
    summary = {"estimation": str(estimation), "validation": str(validation or "last 30 % held out"),
               "condition": condition, "causes": causes, "unexplained": bool(report.get("unexplained")),
               "derivatives": {k: {"nominal": nominal[k], "extended": (extended or {}).get(k),
                                   "equation_error": ee.get(k), "output_error": oe.get(k)} for k in nominal},
               "validation_channels": channels,
               "remaining": None if remaining is None else
               {"named": remaining["named"], "sentence": remaining["sentence"],
                "channels": {c: {k: r[k] for k in ("ratio_nominal", "ratio_extended", "explained_share", "floor",
                                                   "significant", "acted")}
                             for c, r in remaining["channels"].items()}},
               "mass_properties": {k: report.get("model", {}).get(k) for k in ("record_model", "record_model_validation")},
               "outside_physical_range": report["equation_error"].get("outside_physical_range", []),
               "notes": report.get("notes", []),
               "seconds": time.perf_counter() - t0}
    print_table(name, summary, log)
    return summary


def _fmt(value, std=None):
    if value is None:
        return "-"
    return f"{value:+.4f}" + (f" +- {std:.4f}" if std is not None else "")


def print_table(name, s, log):
    log(f"\n=== {name}: {AIRCRAFT} (jsbsim package) against {s['estimation']}; validation {s['validation']}")
    c = s["condition"]
    log(f"mean condition: V {c['vt_mps']:.1f} m/s, h {c['alt_m']:.0f} m, alpha {math.degrees(c['alpha_rad']):.2f} deg")
    for cause in s["causes"]:
        log(f"cause: {cause}")
    for d in s["outside_physical_range"]:
        log(f"not named: {d['summary']} ({d['reason'].split(' (')[0]})")
    for key, label in (("record_model", "estimation"), ("record_model_validation", "validation")):
        used = (s["mass_properties"] or {}).get(key) or {}
        mass = used.get("mass_properties_used")
        text = f"{mass['mass_kg']:.1f} kg, Iyy {mass['iyy_kgm2']:.0f} kg m2" if isinstance(mass, dict) else mass
        log(f"mass properties ({label} record): {text}; thrust: {used.get('thrust')}")
    log(f"{'derivative (1/rad)':<20}{'nominal':>10}{'extended':>10}{'equation error':>22}{'output error':>22}")
    for k, d in s["derivatives"].items():
        ee, oe = d["equation_error"] or (None, None), d["output_error"] or (None, None)
        log(f"{k:<20}{_fmt(d['nominal']):>10}{_fmt(d['extended']):>10}{_fmt(*ee):>22}{_fmt(*oe):>22}")
    if s.get("remaining"):
        log(f"{'estimation channel':<20}{'floor':>11}{'nominal/floor':>15}{'extended/floor':>16}{'explained':>11}"
            f"{'remains':>9}")
        for ch, r in s["remaining"]["channels"].items():
            share = "-" if r["explained_share"] is None else f"{r['explained_share'] * 100:.0f} %"
            log(f"{ch:<20}{r['floor']:>11.3g}{r['ratio_nominal']:>15.0f}{r['ratio_extended']:>16.0f}{share:>11}"
                f"{'yes' if r['significant'] else 'no':>9}")
    log(f"{'validation channel':<20}{'RMS before':>12}{'RMS after':>12}{'U before':>10}{'U after':>10}")
    for ch, g in s["validation_channels"].items():
        after = "-" if g.get("rms_after") is None else f"{g['rms_after']:.4g}"
        u_after = "-" if g.get("theil_u_after") is None else f"{g['theil_u_after']:.3f}"
        log(f"{ch:<20}{g['rms_before']:>12.4g}{after:>12}{g['theil_u_before']:>10.3f}{u_after:>10}")
    if not any(g.get("rms_after") is not None for g in s["validation_channels"].values()):
        log("(no extension written: 'after' equals 'before')")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data-dir", required=True, type=Path, help="folder with twin_otter/ (read there, never copied)")
    parser.add_argument("--out", required=True, type=Path, help="folder for the records, reports and summary.json")
    parser.add_argument("--workers", type=int, default=2, help="processes for the output-error sensitivities")
    args = parser.parse_args(argv)
    folder = args.data_dir / "twin_otter"
    if not folder.is_dir():
        print(f"realflight_diagnose: error: {folder}: folder not found (expected the SIDPAC Twin Otter records)",
              file=sys.stderr)
        return 2
    try:
        records = {}
        for stem in ("totter_f1_017", "totter_f1_014", "totter_9752ed20"):
            path, _ = import_sidpac(folder / f"{stem}_data.mat", args.out / "records" / f"{stem}.csv", vehicle=AIRCRAFT)
            records[stem] = path
        summary = {}
        for name, (est, val) in RUNS.items():
            summary[name] = run(name, records[est], records[val] if val else None, args.out, args.workers, print)
    except HarnessError as exc:
        print(f"realflight_diagnose: error: {exc}", file=sys.stderr)
        return 2
    (args.out / "summary.json").write_text(json.dumps(summary, indent=1, default=float))
    print(f"\nwrote {args.out / 'summary.json'} and the reports in {args.out / 'lateral'}, {args.out / 'longitudinal'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
