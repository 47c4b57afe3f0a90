"""What the causes explain and what remains: the replay of the extended model against the floor, per channel.

A diagnosis on real data rarely ends with every channel at its floor: the named causes explain part
of the mismatch and a lack of fit remains. This module states both, channel by channel, from the
replays the pipeline has already flown (the nominal model's and the extended model's, on the
estimation record) and the floors of :func:`harness.diagnose.mismatch.floor_of`. It decides nothing
of its own: a channel *remains* when its extended replay residual is above its floor by the same
test as the nominal model's mismatch (:func:`harness.diagnose.mismatch.channel_table`:
:func:`harness.diagnose.significance.floor_test` on the residual's effective sample size, Holm over
the channels, at the test level).

Per channel it gives the ratio of the residual RMS to the floor before and after, and the share of
the nominal model's error that the causes explain, the floor taken out of both mean squares
(``rms^2 = error^2 + floor^2``, as in :mod:`harness.diagnose.gain`)::

    explained_share = 1 - max(rms_after^2 - floor^2, 0) / (rms_before^2 - floor^2)

(1: the causes explain the whole error above the floor; 0: nothing; negative: the channel fits
worse; None when the nominal residual is at its floor).
"""

import math

import numpy as np

from harness.diagnose.mismatch import channel_table

__all__ = ["remaining_block", "explained_share"]


def explained_share(rms_before, rms_after, floor):
    """Share of the nominal model's error (mean square above the floor) that the causes remove.

    Parameters
    ----------
    rms_before, rms_after : float
        Residual RMS of the nominal and the extended model [SI].
    floor : float
        The channel's floor [SI].

    Returns
    -------
    float or None
        ``1 - max(rms_after^2 - floor^2, 0) / (rms_before^2 - floor^2)``; None when
        ``rms_before <= floor`` (no error above the floor to explain).
    """
    before = rms_before**2 - floor**2
    if not before > 0:
        return None
    return float(1.0 - max(rms_after**2 - floor**2, 0.0) / before)


def remaining_block(measured, nominal, extended, channels, floor, level, acted=(), causes=(), named=True):
    """The report's ``remaining`` block (docs/report.md): per channel the mismatch left by the causes.

    Parameters
    ----------
    measured : pandas.DataFrame
        The estimation record.
    nominal, extended : ndarray (N, ny)
        Replays of the nominal and the extended model, columns ``channels``.
    channels : list of str
    floor : ndarray (ny,)
        The floors of the nominal model's mismatch test [SI].
    level : harness.diagnose.significance.TestLevel
    acted : iterable of str
        The channels whose fit the causes change significantly (:func:`harness.diagnose.refine.acted_on`).
    causes : list of dict
        Report blocks of the causes the extended replay holds.
    named : bool
        Whether those causes are the report's named ``causes`` (else they explain the record only in
        part and the report calls the mismatch unexplained).

    Returns
    -------
    dict
        ``lack_of_fit`` (bool: some channel remains above its floor), ``named``, ``explained_by``,
        ``channels`` (per channel ``rms_nominal``, ``rms_extended``, ``floor``, ``ratio_nominal``,
        ``ratio_extended``, ``p_value``, ``significant``, ``acted``, ``explained_share``),
        ``remaining`` (the channels still above their floor, worst first), ``test``, ``sentence``.
    """
    before = channel_table(measured, np.asarray(nominal, dtype=float), channels, floor, level)
    after = channel_table(measured, np.asarray(extended, dtype=float), channels, floor, level)
    acted = set(acted)
    rows = {}
    for c in channels:
        b, a = before[c], after[c]
        rows[c] = {"rms_nominal": b["rms"], "rms_extended": a["rms"], "floor": a["floor"],
                   "ratio_nominal": b["ratio_to_floor"], "ratio_extended": a["ratio_to_floor"],
                   "p_value": a["p_value"], "significant": bool(a["significant"]), "acted": c in acted,
                   "explained_share": explained_share(b["rms"], a["rms"], a["floor"])}
    remaining = sorted((c for c, r in rows.items() if r["significant"]), key=lambda c: -rows[c]["ratio_extended"])
    block = {"lack_of_fit": bool(remaining), "named": bool(named), "explained_by": list(causes),
             "channels": rows, "remaining": remaining,
             "test": (f"a channel remains when the extended model's replay residual is above its floor by the "
                      f"mismatch test (chi-squared on the residual's effective sample size, {level.text()}, Holm "
                      f"over the channels); explained_share: 1 - (rms_extended^2 - floor^2) / "
                      f"(rms_nominal^2 - floor^2), the floor taken out of both")}
    block["sentence"] = _sentence(block)
    return block


def _sentence(block):
    rows = block["channels"]
    if not block["remaining"]:
        return "With the causes every channel's replay residual is at its floor: nothing remains."
    parts = []
    for c in block["remaining"]:
        r = rows[c]
        share = r["explained_share"]
        if share is None or not math.isfinite(share):
            said = ""
        elif share < 0:
            said = ", fits worse"
        else:
            said = f", {share * 100:.0f} % of the error explained"
        parts.append(f"{c} {r['ratio_extended']:.3g} times its floor (nominal {r['ratio_nominal']:.3g}" + said
                     + ("" if r["acted"] else ", not acted on") + ")")
    who = "the named causes" if block["named"] else "the best candidates (not named: they leave lack of fit where they act)"
    return f"With {who} the replay residual remains above its floor in " + "; ".join(parts) + "."
