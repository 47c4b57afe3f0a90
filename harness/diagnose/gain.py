"""Stage 8 of the diagnosis: the gain of the extended model on the validation record.

Both the nominal and the extended model are replayed against the validation record (not used for
any fit), with the validation record's own mass properties and thrust (``Records.for_validation``). Per channel: RMS before and after, its reduction, Theil's U before and after (0 a perfect
match, 1 no better than a naive prediction), the floor. A channel is *excited* when the nominal
model's residual is above its floor at the test level (the test of :mod:`harness.diagnose.mismatch`)
and at least ``1 / (1 - TARGET_CUT)`` times the floor, so that a cut of ``TARGET_CUT`` of its RMS is
attainable at all: a channel at its floor cannot be improved, whatever the model.

The RMS holds the floor (noise and the replay's own spread, independent of the model error) in
quadrature: ``rms^2 = error^2 + floor^2``. ``reduction_pct`` is the cut of the whole RMS;
``error_reduction_pct`` the cut of the model error alone, ``100 (1 - e_after / e_before)`` with
``e = sqrt(max(rms^2 - floor^2, 0))``: on a channel a few floors above its floor, an extension that
removes nearly all the model error cuts the RMS by less than 70 % (3.6 floors before, the floor
after: 72 % at most), while its error cut is near 100 %.
"""

import math
from dataclasses import dataclass

import numpy as np

from harness.diagnose.mismatch import channel_table, floor_of
from harness.diagnose.noise import channel_noise
from harness.diagnose.variant import CausesReplay
from harness.errors import HarnessError
from harness.ident.metrics import theil_u

__all__ = ["Gain", "measure_gain", "TARGET_CUT"]

TARGET_CUT = 0.7  # the RMS cut a repair should reach on a channel the manoeuvre excites


@dataclass
class Gain:
    """The gain block of the report and the replays it comes from.

    Attributes
    ----------
    block : dict or None
        report.json ``gain`` (None when the validation replay failed).
    nominal, extended : ndarray (N, ny)
        Validation replays.
    failure : str or None
    """

    block: dict
    nominal: np.ndarray = None
    extended: np.ndarray = None
    failure: str = None


def measure_gain(causes, records, checks, level, seed=0):
    """Replay the validation record with and without ``causes``."""
    valid, channels = records.validation, records.channels
    # the validation record is flown on its own mass properties and thrust (records.for_validation)
    sim = CausesReplay(records.for_validation, causes, valid, checks.states_validation)
    try:
        before = sim.nominal()
        after = sim([v for c in causes for v in c.values.values()])
    except (HarnessError, ValueError) as error:  # a replay diverged, a variant not writable
        return Gain(None, failure=f"the validation replay failed: {error}")
    floor = floor_of(sim.without_causes(), valid, channels, records.documented, seed + 1, base=before)
    table = channel_table(valid, before, channels, floor, level)
    noise = channel_noise(valid[channels + ["time_s"]], records.documented)
    out = {}
    for j, c in enumerate(channels):
        m = valid[c].to_numpy(float)
        rb, ra = float(np.sqrt(np.mean((m - before[:, j]) ** 2))), float(np.sqrt(np.mean((m - after[:, j]) ** 2)))
        eb, ea = math.sqrt(max(rb**2 - floor[j] ** 2, 0.0)), math.sqrt(max(ra**2 - floor[j] ** 2, 0.0))
        out[c] = {"rms_before": rb, "rms_after": ra, "reduction_pct": 100.0 * (1 - ra / rb) if rb else 0.0,
                  "error_reduction_pct": 100.0 * (1 - ea / eb) if eb else 0.0,
                  "floor": float(floor[j]), "noise": float(noise[c]),
                  "attainable_pct": 100.0 * max(0.0, 1 - floor[j] / rb) if rb else 0.0,
                  "excited": bool(table[c]["significant"] and rb * (1 - TARGET_CUT) >= floor[j]),
                  "theil_u_before": float(theil_u(m, before[:, j])), "theil_u_after": float(theil_u(m, after[:, j]))}
    excited = [c for c, g in out.items() if g["excited"]]
    shown = excited or list(out)
    block = {"channels": out,
             "theil_u_before": float(np.mean([out[c]["theil_u_before"] for c in shown])),
             "theil_u_after": float(np.mean([out[c]["theil_u_after"] for c in shown])),
             "excited_channels": excited,
             "definition": (f"excited: the nominal model's validation residual is above its floor at the test level "
                            f"({level.text()}, Holm over the channels) and at least {1 / (1 - TARGET_CUT):.2f} times "
                            f"the floor, so that a {TARGET_CUT * 100:.0f} % cut is attainable; floor: the RMS the "
                            f"residual would have from sensor noise and the replay's own spread alone; attainable: "
                            f"the largest cut the floor allows; error_reduction_pct: the cut of the model error alone, the floor taken "
                            f"out of both RMS in quadrature; Theil's U (0 a perfect match, 1 no better than a "
                            f"naive prediction) averaged over the excited channels")}
    return Gain(block, before, after)
