"""Stage 9 of the diagnosis: report.json (the contract: docs/report.md), report.html and the extended model.

Everything is written into a temporary folder beside ``--out`` and renamed into place at the end, so
that an interrupted or failed diagnosis leaves no report beside a model it does not describe.
Angles and rates are shown in degrees and deg/s; report.json keeps SI (radians).
"""

import base64
import dataclasses
import datetime
import html
import io
import json
import math
import os
import shutil
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from harness.diagnose.cause import DEG  # noqa: E402
from harness.diagnose.coefficients import COEFFICIENTS  # noqa: E402
from harness.diagnose.explain import residual_location  # noqa: E402
from harness.diagnose.extend import write_variant  # noqa: E402
from harness.diagnose.hypotheses import detectability  # noqa: E402
from harness.diagnose.lack_of_fit import remaining_block  # noqa: E402
from harness.errors import InputError  # noqa: E402

__all__ = ["build_report", "write_outputs", "check_out", "summary_lines"]

LABELS = {"alpha_rad": ("alpha", "deg", np.degrees), "beta_rad": ("beta", "deg", np.degrees),
          "p_radps": ("p", "deg/s", np.degrees), "q_radps": ("q", "deg/s", np.degrees),
          "r_radps": ("r", "deg/s", np.degrees), "phi_rad": ("phi", "deg", np.degrees),
          "theta_rad": ("theta", "deg", np.degrees), "vt_mps": ("V", "m/s", lambda v: v),
          "ax_mps2": ("ax", "m/s2", lambda v: v), "ay_mps2": ("ay", "m/s2", lambda v: v),
          "az_mps2": ("az", "m/s2", lambda v: v)}


def _png(fig):
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=90)
    plt.close(fig)
    return base64.b64encode(buffer.getvalue()).decode()


def _time_histories(diagnosis, channels):
    valid = diagnosis.validation
    gain = diagnosis.stages["gain"]
    names = list(diagnosis.stages["records"].channels)
    fig, axes = plt.subplots(len(channels), 2, figsize=(11, 2.0 * len(channels) + 0.6), sharex=True, squeeze=False)
    t = valid["time_s"].to_numpy()
    for row, c in enumerate(channels):
        label, unit, f = LABELS.get(c, (c, "", lambda v: v))
        j = names.index(c)
        nominal, extended, measured = gain.nominal[:, j], gain.extended[:, j], valid[c].to_numpy()
        ax = axes[row, 0]
        ax.plot(t, f(measured), color="0.4", lw=0.8, label="measured")
        ax.plot(t, f(nominal), color="tab:red", lw=0.9, label="nominal model")
        ax.plot(t, f(extended), color="tab:blue", lw=0.9, label="extended model")
        ax.set_ylabel(f"{label} [{unit}]", fontsize=8)
        ax = axes[row, 1]
        ax.plot(t, f(measured - nominal), color="tab:red", lw=0.8, label="residual, nominal")
        ax.plot(t, f(measured - extended), color="tab:blue", lw=0.8, label="residual, extended")
        ax.set_ylabel(f"residual [{unit}]", fontsize=8)
        for a in axes[row]:
            a.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    axes[0, 1].legend(fontsize=7)
    axes[0, 0].set_title("validation record: measured, nominal and extended (replay)", fontsize=9)
    axes[0, 1].set_title("residuals before and after", fontsize=9)
    for a in axes[-1]:
        a.set_xlabel("time [s]")
    fig.tight_layout()
    return _png(fig)



def _in_units(channel, value):
    """A channel's value as the report shows it (degrees and deg/s for angles and rates) and its unit."""
    label, unit, f = LABELS.get(channel, (channel, "SI", lambda v: v))
    return float(f(value)), unit


def _terms_plot(causes):
    """The identified parameters with 3-sigma bars (only parameters that were estimated)."""
    rows = []
    for cause in causes:
        for t in cause["terms"]:
            value, std, unit = t["value"], t["std"], ""
            if cause.get("cause_kind") == "sensor_bias":
                value, std, unit = value * DEG, std * DEG, " [deg]"
            elif cause.get("cause_kind") == "control_delay":
                value, std, unit = value * 1000, std * 1000, " [ms]"
            elif cause.get("cause_kind") == "cg_shift":
                value, std, unit = value * 100, std * 100, " [cm]"
            rows.append((f"{t['name']}{unit}", value, std))
    fig, ax = plt.subplots(figsize=(6, 0.6 * len(rows) + 1.2))
    y = np.arange(len(rows))
    ax.errorbar([r[1] for r in rows], y, xerr=[3 * r[2] for r in rows], fmt="o", capsize=4)
    ax.set_yticks(y, [r[0] for r in rows])
    ax.axvline(0, color="0.5", lw=0.8)
    ax.set_title("identified parameters (error bars: 3 standard errors)", fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return _png(fig)


def _channels_block(table):
    return {c: {"rms": s["rms"], "theil_u": s["theil_u"], "floor": s["floor"], "ratio_to_floor": s["ratio_to_floor"],
                "n_effective": s["n_effective"], "p_value": s["p_value"], "significant": bool(s["significant"])}
            for c, s in table.items()}


def _alternatives(selection, chosen_labels):
    """The candidates of the first selection step that did not enter, with the numbers why."""
    if not selection.steps:
        return []
    out = []
    for t in sorted(selection.steps[0], key=lambda t: t["bic"]):
        if t["label"] in chosen_labels:
            continue
        if t["passed"]:
            why = (f"passes the test (p = {t['p_value']:.2g}) but a candidate with a lower BIC entered first, and "
                   f"this one adds nothing significant after it")
        elif t["lr"] <= 0:
            why = f"with its equation-error estimate the replayed outputs fit worse (LR {t['lr']:.1f})"
        else:
            why = (f"its improvement of the replayed outputs is not significant (LR {t['lr']:.1f}, "
                   f"p = {t['p_value']:.2g})")
        out.append({"summary": t.get("summary", t["label"]), "label": t["label"], "why_rejected": why})
        if len(out) == 3:
            break
    return out


def build_report(records, checks, mismatch, candidates, selection, refinement, gain, level, derivatives=None):
    """The report.json dictionary (docs/report.md) from the stages' results (``derivatives``: the
    :class:`harness.diagnose.derivatives.Derivatives` cross-check, optional)."""
    causes = refinement.causes
    named = bool(causes) and not refinement.lack_of_fit and not selection.inconsistent
    significant = mismatch.significant
    report = {
        "aircraft": records.aircraft,
        "estimation_record": records.estimation_name,
        "validation_record": records.validation_name,
        "test_level": {"alpha": level.alpha,
                       "applies_to": ("the mismatch of the record: the replay floor test (Holm over the channels) "
                                      + ("or the equation-error screen of the candidates (Holm over the candidates) "
                                         "confirmed by the replay of one of them, each at half the level (Bonferroni)"
                                         if mismatch.equation_error is not None
                                         else "at the level (the equation-error screen proposes candidates only)")
                                      + "; a cause is looked for only when the mismatch is significant, and each "
                                        "selection step, the split-record consistency test and the output-error term "
                                        "tests are at the full level (Holm within each)"),
                       "mismatch_test": "union" if mismatch.equation_error is not None else "replay",
                       "text": f"false-alarm rate {level.text()}"},
        "mismatch": {"significant": bool(significant),
                     "channels": _channels_block(mismatch.channels), "test": mismatch.test_text(),
                     "replay_significant": bool(mismatch.replay_significant),
                     "replay_level": mismatch.level.alpha,
                     "equation_error_test": mismatch.equation_error},
        "cause": None,
        "causes": [],
        "unexplained": False,
        "extension": None,
        "gain": None,
        "consistency": checks.consistency,
        "notes": list(records.notes),
        "model": records.vehicle.inferred,  # what was inferred from a model without manifest; mass properties used
        "derivatives": derivatives.block() if derivatives is not None else None,
    }
    report["equation_error"] = {
        "noise_levels": dict(zip(COEFFICIENTS, map(float, candidates.evidence.scale))),
        "n_effective": dict(zip(COEFFICIENTS, map(float, candidates.n_each))),
        "screen": f"a candidate passes when its parameter differs from zero (coloured-residual bound, two-sided) "
                  f"at {candidates.level.text()}, Holm over the {len(candidates.screened) + len(candidates.rejected)} "
                  f"candidates",
        "hypotheses": [{"key": h.key, "kind": h.cause.family, "cause_kind": h.cause.kind,
                        "parameters": {k: float(v) for k, v in h.cause.values.items()},
                        "std": {k: float(v) for k, v in h.cause.stds.items()}, "z": h.z, "p_value": h.p_value,
                        "explained": float(h.explained), "screened": True} for h in candidates.screened[:12]],
        # screened candidates whose estimate no aircraft can have (harness.diagnose.cause.PHYSICAL_RANGES)
        "outside_physical_range": list(candidates.notes),
    }
    report["notes"] += [f"not named: {d['summary']} ({d['reason']})" for d in candidates.notes]
    report["selection"] = {"test": f"forward selection among the candidates of the equation-error screen (re-screened "
                                   f"after each step on what the chosen causes leave): a candidate is confirmed when "
                                   f"its likelihood-ratio statistic on the replayed outputs of every channel passes "
                                   f"chi-squared at {selection.level.text()} (Holm over the step's candidates); among "
                                   f"those confirmed, the lowest BIC on the replay enters if its values agree between "
                                   f"the parts of the record and, for an air-data sensor cause, the flight-path "
                                   f"reconstruction confirms it; it stops when none enters",
                           "steps": selection.steps, "dropped": selection.dropped,
                           "split_consistency": selection.split, "refused": selection.refused}
    if refinement.failures:
        report["notes"] += refinement.failures
    if refinement.dropped_terms:
        report["notes"].append("output error could not tell from zero: " + ", ".join(
            f"{d['name']} ({d['value']:.3g} +- {d['std']:.2g}, p = {d['p_value']:.2g})" for d in refinement.dropped_terms))
    if not significant:
        ee = mismatch.equation_error or {}
        if ee.get("significant") and not ee.get("confirmed", True):
            report["notes"].append(f"no significant mismatch between the nominal model and the record: the "
                                   f"equation-error screen passed {ee['candidates']} candidate(s) (strongest "
                                   f"{ee['best']['key']}, z = {ee['best']['z']:.1f}) but the replayed outputs "
                                   f"confirmed none")
        else:
            report["notes"].append("no significant mismatch between the nominal model and the record: nothing proposed")
        report["detectability"] = _detectability(candidates, records, candidates.level)
        return _stamp(report)
    if not named:
        report["unexplained"] = True
        best = (refinement.causes or selection.causes or [h.cause for h in candidates.screened[:1]])
        if selection.inconsistent:
            best = [h.cause for h in candidates.screened if h.key == selection.refused[0]["label"]][:1] or best
        residual = residual_location(candidates.evidence, candidates.screened[0] if candidates.screened else None)
        report["residual_location"] = residual
        if selection.inconsistent:
            first = selection.refused[0]
            why = (f"the replayed outputs confirm {first['label']}, but {first['why']}: it approximates an effect "
                   f"of another form, or the equation error's own bias")
        elif refinement.lack_of_fit:
            why = (f"with it the replay residual is still above its floor in {', '.join(refinement.lack_of_fit)}: "
                   f"structure remains that no candidate of the library expresses")
        elif selection.causes:
            why = "output error could not tell its parameters from zero"
        else:
            why = "no candidate cause improves the replayed outputs significantly"
        report["best_candidate"] = {"summary": " ".join(c.sentence() for c in best) if best else "none",
                                    "why_not": why}
        if refinement.after:
            report["best_candidate"]["channels_after"] = _channels_block(refinement.after)
        _remaining(report, records, mismatch, selection, refinement, level, gain, named=False)  # what they explain in part
        report["notes"].append("significant mismatch that no cause of the library explains: see residual_location")
        report["detectability"] = _detectability(candidates, records, candidates.level)
        return _stamp(report)
    if selection.refused:
        first = {}
        for r in selection.refused:
            first.setdefault(r["label"], r)
        report["notes"].append("structure left that no cause of the library explains in a consistent form: "
                               + ", ".join(f"{r['label']} ({r['why']})" for r in first.values()))
    if refinement.untouched:
        report["notes"].append("the replay residual stays above its floor in " + ", ".join(refinement.untouched)
                               + ", which the named causes do not act on: a mismatch they do not explain")
    blocks = []
    labels = [h.key for h in selection.chosen]
    for cause in causes:
        block = cause.block()
        block["estimation_method"] = refinement.method
        block["equation_error_estimate"] = {k: [float(v), float(c.stds.get(k, math.nan))]
                                            for c in selection.causes for k, v in c.values.items() if k in cause.values}
        flagged = checks.flagged(cause.channel) if cause.kind == "sensor_bias" else None
        if flagged:
            block["kinematic_check"] = flagged
            block["summary"] += (f" The flight-path reconstruction, independent of any aerodynamic model, finds "
                                 f"{flagged['bias'] * DEG:.3f} +- {flagged['bias_std'] * DEG:.3f} deg.")
        blocks.append(block)
    merged = _merge_aero(blocks)
    report["causes"] = merged
    report["cause"] = dict(merged[0])
    report["cause"]["alternatives"] = _alternatives(selection, labels)
    report["channels_after"] = _channels_block(refinement.after)
    _remaining(report, records, mismatch, selection, refinement, level, None, named=True)
    if gain is not None:
        report["gain"] = gain.block
        if gain.failure:
            report["notes"].append(gain.failure)
    return _stamp(report)


def _remaining(report, records, mismatch, selection, refinement, level, gain, named):
    """report["remaining"] (harness.diagnose.lack_of_fit): per channel what the refined causes leave; for causes
    not named (lack of fit where they act) also their validation gain, there and not in report["gain"]."""
    if not refinement.causes or refinement.replayed is None or refinement.after is None:
        return
    blocks = []
    for cause in refinement.causes:
        block = cause.block()
        block["estimation_method"] = refinement.method
        block["equation_error_estimate"] = {k: [float(v), float(c.stds.get(k, math.nan))]
                                            for c in selection.causes for k, v in c.values.items() if k in cause.values}
        blocks.append(block)
    report["remaining"] = remaining_block(records.estimation, mismatch.replayed, refinement.replayed, records.channels,
                                          mismatch.floor, level, refinement.acted, _merge_aero(blocks), named=named)
    if gain is not None and gain.block is not None:
        report["remaining"]["gain"] = gain.block


def _merge_aero(blocks):
    """Aero terms that entered one by one are one cause of kind aero (its terms every term)."""
    aero = [b for b in blocks if b["cause_kind"] == "aero"]
    others = [b for b in blocks if b["cause_kind"] != "aero"]
    if len(aero) > 1:
        first = dict(aero[0])
        first["terms"] = [t for b in aero for t in b["terms"]]
        first["parameters"] = {k: v for b in aero for k, v in b["parameters"].items()}
        first["equation_error_estimate"] = {k: v for b in aero for k, v in b["equation_error_estimate"].items()}
        text = "; ".join(b["summary"].rstrip(".") for b in aero)
        first["summary"] = text + "."
        aero = [first]
    order = [b["cause_kind"] for b in blocks]
    merged = aero + others
    return sorted(merged, key=lambda b: order.index(b["cause_kind"]))


def _detectability(candidates, records, level):
    m = len(candidates.screened) + len(candidates.rejected)
    rows = detectability(candidates.evidence, records.surfaces, level, m)
    block = {"definition": (f"the smallest effect that the candidate screen would reveal in half the records like "
                           f"this one: the two-sided critical value at {level.split(max(1, m)).text()} "
                           f"(the screen's level, alpha / 2, at the first step of Holm over {m} candidates) times the parameter's "
                           f"coloured-residual standard error on this record; a necessary condition, since a cause "
                           f"must also pass the selection on the outputs"),
             "parameters": rows}
    block["sentence"] = detectability_sentence(block)
    return block


def _stamp(report):
    report["created_utc"] = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    return report


def check_out(out):
    """``--out`` before any work: not a file, its parent creatable and writable. Returns a Path or None."""
    if out is None:
        return None
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: --out is a file, expected a folder (or a path that does not exist yet)")
    parent = out.resolve().parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(f"{out}: cannot create the folder for --out ({error.strerror})") from None
    if not os.access(parent, os.W_OK):
        raise InputError(f"{parent}: not writable, expected a folder where --out can be written")
    return out


def summary_lines(report):
    """The short summary the command prints: the mismatch, the cause(s), the gain."""
    lines = []
    mm = report["mismatch"]
    worst = max(mm["channels"].items(), key=lambda kv: kv[1]["ratio_to_floor"])
    lines.append(f"mismatch: {'significant' if mm['significant'] else 'not significant'} at "
                 f"{report['test_level']['alpha'] * 100:g} % (largest in {worst[0]}: {worst[1]['ratio_to_floor']:.1f} "
                 f"times its floor)")
    if report["cause"]:
        for cause in report["causes"]:
            lines.append(f"cause ({cause['kind']}): {cause['summary']}")
    elif report["unexplained"]:
        lines.append("cause: unexplained by the library; " + report["best_candidate"]["why_not"])
    else:
        lines.append("cause: none (nothing proposed)")
    if report.get("remaining") and report["remaining"]["lack_of_fit"]:
        lines.append("remaining: " + report["remaining"]["sentence"])
    if report["gain"]:
        g = report["gain"]
        parts = [f"{c} {g['channels'][c]['reduction_pct']:.0f} %" for c in g["excited_channels"]]
        lines.append(f"gain on validation: RMS cut {', '.join(parts) or 'on no excited channel'}; Theil's U "
                     f"{g['theil_u_before']:.3f} -> {g['theil_u_after']:.3f}")
    return lines


def _table(headers, rows):
    return ("<table border=1 cellpadding=3><tr>" + "".join(f"<th>{h}</th>" for h in headers) + "</tr>"
            + "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in rows) + "</table>")


DEFINITIONS = ("<p><small><b>RMS</b>: root mean square of the residual (measured minus replayed). "
               "<b>floor</b>: the RMS the residual would have if the model were right (sensor noise and the "
               "replay's own spread under fresh input and initial-state noise). <b>ratio</b>: RMS over floor. "
               "<b>p</b>: probability of a ratio this large from noise alone (chi-squared on the residual's "
               "effective sample size <b>N_eff</b>). <b>Theil's U</b>: 0 a perfect match, 1 no better than a naive "
               "prediction.</small></p>")


def _html(diagnosis):
    report = diagnosis.report
    e = html.escape
    parts = [f"<h1>Diagnosis of {e(report['aircraft'])}</h1>",
             f"<p>Estimation record: {e(report['estimation_record'])}<br>"
             f"Validation record: {e(str(report['validation_record']))}<br>"
             f"Test level: {e(report['test_level']['text'])} ({e(report['test_level']['applies_to'])})</p>"]
    parts.append("<ul>" + "".join(f"<li>{e(line)}</li>" for line in summary_lines(report)) + "</ul>")
    for note in report.get("notes", []):
        parts.append(f"<p><em>{e(note)}</em></p>")
    rows = []
    for c, s in report["mismatch"]["channels"].items():
        rms, unit = _in_units(c, s["rms"])
        floor, _ = _in_units(c, s["floor"])
        rows.append([e(LABELS.get(c, (c,))[0]), unit, f"{rms:.4g}", f"{floor:.4g}", f"{s['ratio_to_floor']:.2f}",
                     f"{s['n_effective']:.0f}", f"{s['p_value']:.2g}", "yes" if s["significant"] else "",
                     f"{s['theil_u']:.3f}"])
    parts.append("<h2>Mismatch of the nominal model (estimation record)</h2>" + DEFINITIONS + _table(
        ["channel", "unit", "RMS", "floor", "ratio", "N_eff", "p", "significant", "Theil's U"], rows))
    cons = []
    for c in report.get("consistency", []):
        bias, unit = _in_units(c["channel"], c["bias"])
        bias_std, _ = _in_units(c["channel"], c["bias_std"])
        cons.append([e(LABELS.get(c["channel"], (c["channel"],))[0]), f"{bias:.3g} &plusmn; {bias_std:.2g} {unit}",
                     f"{c['scale']:.4f} &plusmn; {c['scale_std']:.2g}", "yes" if c["consistent"] else "NO"])
    parts.append("<h2>Kinematic consistency (flight-path reconstruction)</h2><p><small>Each sensor against the "
                 "rigid-body kinematics (GPS velocity and attitude, attitude rates), independent of any "
                 "aerodynamic model.</small></p>" + _table(["channel", "bias", "scale", "consistent"], cons))
    if report.get("cause"):
        parts.append("<h2>Causes</h2>" + "".join(f"<p><b>{e(c['kind'])}</b>: {e(c['summary'])}</p>"
                                                 for c in report["causes"]))
        parts.append(f"<p><small>{e(report['selection']['test'])}</small></p>")
        parts.append("<h3>Alternatives</h3><ul>" + "".join(
            f"<li>{e(a['summary'])} <em>Rejected: {e(a['why_rejected'])}</em></li>"
            for a in report["cause"].get("alternatives", [])) + "</ul>")
        parts.append(f'<img src="data:image/png;base64,{_terms_plot(report["causes"])}">')
    if report.get("unexplained"):
        parts.append("<h2>Unexplained</h2><p>" + e(report["best_candidate"]["why_not"]) + "</p>")
        loc = report["residual_location"]
        parts.append("<p><small>RMS / noise: the equation-error residual of each coefficient over its white-noise "
                     "level; correlates with: the library terms it follows most.</small></p>" + _table(
                         ["coefficient", "RMS / noise", "correlates with"],
                         [[k, f"{v['rms_over_noise']:.2f}", ", ".join(f"{t['term']} ({t['abs_correlation']:.2f})"
                                                                      for t in v["most_correlated_terms"])]
                          for k, v in loc.items()]))
    if report.get("remaining"):
        rem = report["remaining"]
        parts.append("<h2>What the causes explain, what remains</h2><p>" + e(rem["sentence"]) + "</p><p><small>"
                     + e(rem["test"]) + "</small></p>" + _table(
                         ["channel", "ratio nominal", "ratio extended", "explained", "acted on", "remains"],
                         [[e(LABELS.get(c, (c,))[0]), f"{r['ratio_nominal']:.3g}", f"{r['ratio_extended']:.3g}",
                           "&ndash;" if r["explained_share"] is None else f"{r['explained_share'] * 100:.0f} %",
                           "yes" if r["acted"] else "", "yes" if r["significant"] else ""]
                          for c, r in rem["channels"].items()]))
    if report.get("detectability"):
        d = report["detectability"]
        rows = [[e(k), e(v["parameter"]), f"{v['smallest_detectable']:.3g}", e(v["unit"])]
                for k, v in d["parameters"].items()]
        parts.append("<h2>What this record could not see</h2><p>" + e(detectability_sentence(d)) + "</p><p><small>"
                     + e(d["definition"]) + "</small></p>" + _table(["cause", "parameter", "smallest detectable",
                                                                    "unit"], rows))
    if report.get("gain"):
        gain = report["gain"]
        rows = []
        for c, g in gain["channels"].items():
            before, unit = _in_units(c, g["rms_before"])
            after, _ = _in_units(c, g["rms_after"])
            floor, _ = _in_units(c, g["floor"])
            rows.append([e(LABELS.get(c, (c,))[0]), unit, f"{before:.4g}", f"{after:.4g}", f"{floor:.4g}",
                         f"{g['reduction_pct']:.0f} %", f"{g['attainable_pct']:.0f} %", "yes" if g["excited"] else ""])
        parts.append("<h2>Gain on the validation record</h2><p><small>" + e(gain["definition"]) + "</small></p>"
                     + _table(["channel", "unit", "RMS before", "RMS after", "floor", "reduction", "attainable",
                               "excited"], rows))
        shown = gain["excited_channels"] or list(gain["channels"])[:4]
        if diagnosis.stages.get("gain") is not None and diagnosis.stages["gain"].nominal is not None:
            parts.append(f'<img src="data:image/png;base64,{_time_histories(diagnosis, shown[:6])}">')
    if report.get("derivatives"):
        parts.append(_derivatives_html(report["derivatives"]))
    if report.get("extension"):
        parts.append(f"<h2>Extended model</h2><p>{e(report['extension']['aircraft_file'])}: "
                     + ", ".join(map(e, report["extension"]["functions"])) + "</p>")
    return ("<!doctype html><html><head><meta charset='utf-8'><title>diagnosis</title></head>"
            "<body style='font-family:sans-serif'>" + "\n".join(parts) + "</body></html>")


def _derivatives_html(block):
    """The derivatives table: per rad (rates: per non-dimensional rate), the condition in degrees."""
    e = html.escape
    c = block["condition"]
    where = (f"V {c['vt_mps']:.1f} m/s, h {c['alt_m']:.0f} m, alpha {c['alpha_rad'] * DEG:.2f} deg, "
             f"beta {c['beta_rad'] * DEG:.2f} deg, theta {c['theta_rad'] * DEG:.2f} deg"
             + "".join(f", {name} {value * DEG:.2f} deg" for name, value in c["controls"].items()
                       if not name.startswith("throttle")))

    def cell(value):
        return "&ndash;" if value is None else f"{value:+.4g}"

    rows = []
    for name, d in block["values"].items():
        ident = d["identified"]
        rows.append([e(name), "-" if name.rsplit("_", 1)[-1] in ("phat", "qhat", "rhat") else "1/rad",
                     cell(d["nominal"]), cell(d["extended"]),
                     "&ndash;" if ident is None else f"{ident[0]:+.4g} &plusmn; {ident[1]:.2g}"])
    omitted = ("<p><small>Left out: " + e("; ".join(block["omitted"])) + "</small></p>") if block["omitted"] else ""
    return ("<h2>Stability and control derivatives (cross-check)</h2><p>At the estimation record's mean "
            f"condition: {e(where)}.</p><p><small>{e(block['method'])}. Units: {e(block['units'])}. "
            "Identified: value &plusmn; one standard error.</small></p>"
            + _table(["derivative", "unit", "nominal", "extended", "identified"], rows) + omitted)


def detectability_sentence(block):
    """"Nothing larger than X in Clp, Y in Cmq ... is present" from the detectability block."""
    parts = []
    for name, row in block["parameters"].items():
        value = row["smallest_detectable"]
        if row["unit"] == "rad":
            parts.append(f"{value * DEG:.2g} deg in {name}")
        elif row["unit"] == "s":
            parts.append(f"{value * 1000:.2g} ms in {name}")
        elif row["unit"] == "m":
            parts.append(f"{value * 100:.2g} cm in {name}")
        else:
            parts.append(f"{value:.2g} ({row['unit']}) in {name}")
    return ("No cause is named. The smallest effects this record resolves (found in half the records like it, "
            "more often when larger): " + ", ".join(parts) + ". A cause must also show in the replayed outputs.")


def write_outputs(diagnosis, out):
    """Write report.json, report.html and (with causes) the extended model into ``out``, atomically.

    Returns
    -------
    pathlib.Path
        ``out``.
    """
    out = Path(out)
    report = diagnosis.report
    stages = diagnosis.stages
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.resolve().parent))
    try:
        if report.get("cause"):
            records = stages["records"]
            method = {"record": records.estimation_name,
                      "method": f"equation error, then {stages['refinement'].method} with JSBSim in the loop"}
            causes = [dataclasses.replace(c, provenance={**c.provenance, **method})
                      for c in stages["refinement"].causes]
            info = write_variant(records.root, tmp / "model", records.aircraft, causes, records.vehicle.mach_property,
                                 records.control_properties, dt_s=records.dt_s,
                                 sensor_properties=records.sensor_properties)
            relative = Path(info["aircraft_file"]).relative_to(tmp)
            report["extension"] = {"aircraft_file": str(out / relative), "functions": info["functions"],
                                   "root": str(out / "model"), "variant": info["variant"]}
        (tmp / "report.json").write_text(json.dumps(report, indent=2, default=float) + "\n")
        (tmp / "report.html").write_text(_html(diagnosis))
        old = None
        if out.exists():
            old = out.resolve().parent / f".{out.name}.old-{os.getpid()}"
            out.rename(old)
        tmp.rename(out)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out
