"""Where a residual that no cause explains lives: per coefficient, its size and the terms it follows."""

import numpy as np

from harness.diagnose.coefficients import COEFFICIENTS

__all__ = ["residual_location"]


def residual_location(evidence, hypothesis=None):
    """RMS per coefficient (in noise units) and the library terms it correlates with most.

    Parameters
    ----------
    evidence : harness.diagnose.evidence.Evidence
    hypothesis : harness.diagnose.hypotheses.Hypothesis, optional
        When given, the residual it leaves; else the nominal one.
    """
    residual = evidence.residual if hypothesis is None else hypothesis.residual_left(evidence)
    out = {}
    terms = evidence.terms
    for j, name in enumerate(COEFFICIENTS):
        r = residual[:, j]
        corr = {t: float(abs(np.corrcoef(r, terms[t])[0, 1])) if np.std(terms[t]) > 0 and np.std(r) > 0 else 0.0
                for t in terms.columns}
        best = sorted(corr.items(), key=lambda kv: -kv[1])[:3]
        rms = float(np.sqrt(np.mean(r**2)))
        out[name] = {"rms": rms, "rms_over_noise": rms / float(evidence.scale[j]),
                     "most_correlated_terms": [{"term": t, "abs_correlation": c} for t, c in best]}
    return out
