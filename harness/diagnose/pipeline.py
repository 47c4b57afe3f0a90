"""The diagnosis pipeline, from a flight record to a report and an extended model, stage by stage.

====  ==========================  ==============================================  ==================
 #    stage                       function                                        returns
====  ==========================  ==============================================  ==================
 1    record                      :func:`harness.diagnose.records.read_records`   ``Records``
 2    checks                      :func:`harness.diagnose.checks.run_checks`      ``Checks``
 3    replay (mismatch)           :func:`harness.diagnose.mismatch.replay_nominal`  ``Mismatch``
 4    evidence (equation error)   :func:`harness.diagnose.evidence.gather_evidence`  ``Evidence``
 5    candidate causes            :func:`harness.diagnose.hypotheses.propose`     ``Candidates``
 6    selection                   :func:`harness.diagnose.selection.select`       ``Selection``
 7    extension + output error    :func:`harness.diagnose.refine.refine`          ``Refinement``
 8    gain                        :func:`harness.diagnose.gain.measure_gain`      ``Gain``
 9    derivatives (cross-check)   :func:`harness.diagnose.derivatives.compare_derivatives`  ``Derivatives``
10    report                      :func:`harness.diagnose.report.build_report`,   report dict, files
                                  :func:`harness.diagnose.report.write_outputs`
====  ==========================  ==============================================  ==================

Every decision is a statistical test at the stated false-alarm rate ``alpha``
(:mod:`harness.diagnose.significance`). The mismatch of the record is significant when the replay
floor test (Holm over the channels) rejects at ``alpha`` (``mismatch_test="replay"``), or,
with ``mismatch_test="union"`` (the default), when the replay test or the equation-error screen of the candidates
(Holm over the candidates) rejects, each at ``alpha / 2`` (Bonferroni), the screen counting only when
the replayed outputs confirm one of its candidates (:func:`harness.diagnose.mismatch.confirm`), so that
a record of the nominal model is called mismatched, and can get a cause, at most at rate ``alpha``.
The union is far more sensitive to damping and effectiveness changes, which the replay floor test
misses because every replay segment restarts from measured states. Given a mismatch, a screened
candidate enters when the replayed outputs confirm it (likelihood ratio at ``alpha``, Holm over the
step's candidates); the chosen causes must take the same values in both halves of the record
(Wald at ``alpha``) and output error must tell each parameter from zero (Holm at ``alpha``), else the
mismatch is "unexplained".

The diagnosis runs its linear algebra on one BLAS thread (:data:`BLAS_THREADS`): its parallelism is its
``workers`` processes, and OpenBLAS's own threads on a small machine spin beside them, doubling the
CPU time of the matrix stages (the derivatives cross-check, the coloured-residual bounds) for no gain in
wall time (benchmarks/diagnose_cost.py: 37.9 plain runs of CPU per diagnosis with the default threads,
20.3 with one, the same 7-8 s wall).
"""

import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from threadpoolctl import threadpool_limits

from harness.diagnose.checks import run_checks
from harness.diagnose.derivatives import compare_derivatives
from harness.diagnose.evidence import gather_evidence
from harness.diagnose.gain import measure_gain
from harness.diagnose.hypotheses import propose
from harness.diagnose.mismatch import combine, confirm, replay_nominal
from harness.diagnose.records import read_records
from harness.diagnose.refine import Refinement, refine
from harness.diagnose.report import build_report, check_out, summary_lines, write_outputs
from harness.diagnose.selection import select
from harness.diagnose.significance import DEFAULT_ALPHA, TestLevel
from harness.errors import HarnessError

__all__ = ["BLAS_THREADS", "Diagnosis", "diagnose", "summary_lines"]

BLAS_THREADS = 1  # threads of numpy's BLAS inside a diagnosis (module docstring)


@dataclass
class Diagnosis:
    """Every stage's result, and the report built from them."""

    report: dict
    estimation: pd.DataFrame = None
    validation: pd.DataFrame = None
    stages: dict = field(default_factory=dict)


class _Progress:
    """One line per stage on ``log``, with its time."""

    def __init__(self, log):
        self.log, self.t = log, time.perf_counter()

    def __call__(self, stage, text=""):
        now = time.perf_counter()
        self.log(f"[{now - self.t:6.1f} s] {stage}" + (f": {text}" if text else ""))
        self.t = now


MISMATCH_TESTS = ("replay", "union")


def diagnose(aircraft, measured, validation=None, root=None, out=None, workers=2, seed=0, log=print,
             alpha=DEFAULT_ALPHA, mismatch_test="union"):
    """Run the whole pipeline; write report.json, report.html and the extended model into ``out``.

    Nothing is written to ``out`` unless the whole diagnosis succeeds (a temporary folder beside it
    is renamed at the end). Returns the :class:`Diagnosis`.
    """
    with threadpool_limits(limits=BLAS_THREADS, user_api="blas"):
        return _diagnose(aircraft, measured, validation, root, out, workers, seed, log, alpha, mismatch_test)


def _diagnose(aircraft, measured, validation, root, out, workers, seed, log, alpha, mismatch_test):
    level = TestLevel(alpha)
    out = check_out(out)
    step = _Progress(log)
    records = read_records(aircraft, measured, validation, root)
    step("record", f"{len(records.estimation)} samples at {records.rate_hz:g} Hz for estimation, "
                   f"{len(records.validation)} for validation")
    checks = run_checks(records)
    step("checks", ", ".join(c["channel"] for c in checks.consistency if not c["consistent"]) or "consistent")
    if mismatch_test not in MISMATCH_TESTS:
        raise ValueError(f"mismatch_test: expected one of {MISMATCH_TESTS}, got {mismatch_test!r}")
    # "union": the replay test and the equation-error screen share the stated level (Bonferroni)
    first = level.split(2) if mismatch_test == "union" else level
    mismatch = replay_nominal(records, checks, first, seed)
    step("replay", ", ".join(f"{c} {s['ratio_to_floor']:.2f}" for c, s in mismatch.channels.items()))
    evidence = gather_evidence(records, checks)
    step("evidence")
    candidates = propose(evidence, records.surfaces, first)
    if mismatch_test == "union":
        mismatch = combine(mismatch, candidates, level)
    step("candidate causes", f"{len(candidates.screened)} of {len(candidates.screened) + len(candidates.rejected)}"
                             f" pass the screen; mismatch "
                             + ("significant" if mismatch.significant else "not significant")
                             + (f" (replay {'yes' if mismatch.replay_significant else 'no'}, "
                                f"equation error {'yes' if candidates.screened else 'no'})"
                                if mismatch_test == "union" else " (replay test)"))
    selection = select(candidates, mismatch, records, checks, level, log=log)  # nothing without a mismatch
    mismatch = confirm(mismatch, selection)  # the union: a screen the replay does not confirm is no mismatch
    step("selection", ", ".join(c.label for c in selection.causes) or "no cause")
    refinement, gain = Refinement([], "none"), None
    if selection.causes:
        refinement = refine(selection, mismatch, records, checks, level, workers, log=log)
        step("output error", refinement.method)
        if refinement.causes:  # with lack of fit too: the gain of what the causes explain (report "remaining")
            gain = measure_gain(refinement.causes, records, checks, level, seed)
            step("gain", gain.failure or "")
    try:  # a cross-check: its failure is said in the report, the diagnosis stands
        derivatives = compare_derivatives(records, refinement, checks)
        step("derivatives", f"{len(derivatives.nominal)} at the mean condition"
                            + (", extended model too" if derivatives.extended is not None else ""))
    except (HarnessError, ValueError, np.linalg.LinAlgError) as exc:
        derivatives = None
        records.notes.append(f"derivatives cross-check failed: {exc}")
        step("derivatives", f"failed: {exc}")
    report = build_report(records, checks, mismatch, candidates, selection, refinement, gain, level, derivatives)
    diagnosis = Diagnosis(report, records.estimation, records.validation,
                          {"records": records, "checks": checks, "mismatch": mismatch, "evidence": evidence,
                           "candidates": candidates, "selection": selection, "refinement": refinement,
                           "gain": gain, "derivatives": derivatives})
    if out is not None:
        write_outputs(diagnosis, out)
        step("report", str(out))
    return diagnosis
