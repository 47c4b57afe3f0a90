"""Parameter covariance of least-squares and output-error estimates.

Two estimates of the covariance of an estimated parameter vector are used by
the identification engine:

* the Cramer-Rao bound, the inverse of the Fisher information matrix, which
  assumes white measurement noise;
* the bound corrected for coloured (autocorrelated) residuals, after
  E. A. Morelli and V. Klein, "Determining the accuracy of maximum likelihood
  parameter estimates with colored residuals", NASA CR-194893, 1994, and
  Klein & Morelli, "Aircraft System Identification", AIAA 2006, ch. 5
  (least squares) and ch. 6 (output error); for least squares also E. A.
  Morelli and V. Klein, "Accuracy of aerodynamic model parameters estimated
  from flight test data", J. Guidance, Control, and Dynamics 20(1), 1997.

Both cases share one formula. With the sensitivities ``S(i)`` (ny x np) of
the model outputs to the parameters, the residual weighting ``W`` (ny x ny,
the inverse of the measurement-noise covariance for output error, the
identity for least squares) and the residual autocorrelation estimate
``Rvv(k)`` (ny x ny),

    M      = sum_i S(i)^T W S(i)
    Cov    = M^-1 [ sum_i sum_j S(i)^T W Rvv(i - j) W S(j) ] M^-1

For least squares (``S(i) = x(i)^T``, ``W = 1``) this is the expression of
Morelli and Klein for equation error with coloured residuals.
"""

from __future__ import annotations

import numpy as np
from scipy.fft import next_fast_len

__all__ = ["residual_autocorrelation", "coloured_covariance", "fisher_information"]


def residual_autocorrelation(residuals: np.ndarray, max_lag: int | None = None) -> np.ndarray:
    """Biased sample auto- and cross-correlation of residual sequences.

    Objective: estimate ``Rvv(k)[a, b] = E[v_a(m + k) v_b(m)]`` for
    ``k = -(N-1) .. N-1`` with the biased estimator ``(1/N) sum_m
    v_a(m + k) v_b(m)`` (Klein & Morelli 2006, ch. 5 and 6).

    Parameters
    ----------
    residuals : ndarray, shape (N, ny)
        Residual time histories, rows are time [unit of each channel].
    max_lag : int, optional
        Lags with ``|k| > max_lag`` are set to zero. Default: all lags.

    Returns
    -------
    ndarray, shape (2N - 1, ny, ny)
        Element ``[k + N - 1, a, b]`` is ``Rvv(k)[a, b]`` [unit_a * unit_b].
    """
    v = np.asarray(residuals, dtype=float)
    if v.ndim == 1:
        v = v[:, None]
    n, ny = v.shape
    if max_lag is not None:
        # only the lags kept: one (ny, ny) product per lag, O(N max_lag) instead of the O(N^2) of all lags
        out = np.zeros((2 * n - 1, ny, ny))
        for k in range(min(int(max_lag), n - 1) + 1):
            block = v[k:].T @ v[: n - k] / n  # [a, b] = sum_m v_a(m + k) v_b(m)
            out[n - 1 + k] = block
            out[n - 1 - k] = block.T  # Rvv(-k)[a, b] = Rvv(k)[b, a]
        return out
    out = np.empty((2 * n - 1, ny, ny))
    for a in range(ny):
        for b in range(ny):
            # correlate(x, y, 'full')[j] = sum_m x[m + k] y[m], k = j - (N - 1)
            out[:, a, b] = np.correlate(v[:, a], v[:, b], mode="full") / n
    return out


def fisher_information(sensitivities: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Fisher information matrix ``M = sum_i S(i)^T W S(i)``.

    Objective: the information matrix of the output-error (or least-squares)
    likelihood (Jategaonkar 2015, ch. 4; Klein & Morelli 2006, ch. 6).

    Parameters
    ----------
    sensitivities : ndarray, shape (N, ny, np)
        Output sensitivities dy/dtheta [output unit / parameter unit].
    weight : ndarray, shape (ny, ny)
        Inverse measurement-noise covariance [1 / output unit^2].

    Returns
    -------
    ndarray, shape (np, np)
    """
    s = np.asarray(sensitivities, dtype=float)
    npar = s.shape[-1]
    weighted = np.asarray(weight, dtype=float) @ s  # W S(i), (N, ny, np)
    return s.reshape(-1, npar).T @ weighted.reshape(-1, npar)


def coloured_covariance(
    sensitivities: np.ndarray,
    residuals: np.ndarray,
    weight: np.ndarray | None = None,
    max_lag: int | None = None,
    segments=None,
) -> np.ndarray:
    """Parameter covariance corrected for coloured residuals.

    Objective: ``Cov = M^-1 [sum_i sum_j S(i)^T W Rvv(i-j) W S(j)] M^-1``
    (Morelli & Klein, NASA CR-194893, 1994; Morelli & Klein, JGCD 1997;
    Klein & Morelli 2006, ch. 5 and 6). The double sum is evaluated with FFTs (Parseval), so the
    cost grows as N log N.

    Parameters
    ----------
    sensitivities : ndarray, shape (N, ny, np) or (N, np)
        Output sensitivities, or the regressor matrix of least squares
        (then ``ny = 1``) [output unit / parameter unit].
    residuals : ndarray, shape (N, ny) or (N,)
        Residuals at the estimate [output unit].
    weight : ndarray, shape (ny, ny), optional
        Residual weighting ``W`` (inverse noise covariance for output error).
        Default: identity (least squares).
    max_lag : int, optional
        Truncate the residual autocorrelation beyond this lag. Default: none.
    segments : sequence of int, optional
        Lengths of independent time segments (separate manoeuvres) adding up
        to N: residuals are correlated within a segment only, and the
        autocorrelation is pooled over the segments. Default: one segment.

    Returns
    -------
    ndarray, shape (np, np)
        Parameter covariance [parameter unit^2].
    """
    s = np.asarray(sensitivities, dtype=float)
    if s.ndim == 2:
        s = s[:, None, :]
    n, ny, npar = s.shape
    w = np.eye(ny) if weight is None else np.asarray(weight, dtype=float)
    v = np.asarray(residuals, dtype=float).reshape(n, ny)
    lengths = [n] if segments is None else [int(k) for k in segments]
    if sum(lengths) != n or min(lengths) < 1:
        raise ValueError(f"coloured_covariance: segments {lengths} must be positive and add up to N = {n}")
    bounds = np.cumsum([0] + lengths)
    longest = max(lengths)
    # pooled autocorrelation over segments, lags -L..L (L: max_lag, or all lags of the longest segment);
    # only the kept lags are formed (a (2N-1, ny, ny) array of all of them is 140 MB at N = 72 000, ny = 11).
    # Both sums go through FFTs of length >= segment + lag (no wrap-around): the autocorrelation as the
    # inverse transform of V(f) V(f)^H, the double sum by Parseval as sum_f G(f)^H R(f) G(f). Both are
    # formed one output channel (row) at a time: the (F, ny, ny) spectra of all pairs at once held 70 MB
    # each on a 30-minute record of 11 channels, four of them alive together.
    top = longest - 1 if max_lag is None else min(int(max_lag), longest - 1)
    rvv = np.zeros((2 * top + 1, ny, ny))
    for a0, a1 in zip(bounds[:-1], bounds[1:]):
        seg = a1 - a0
        lag = min(top, seg - 1)
        size = next_fast_len(seg + lag, real=True)
        spectrum = np.fft.rfft(v[a0:a1], size, axis=0)  # (F, ny)
        c = np.empty((lag + 1, ny, ny))  # c[k, a, b] = sum_m v_a(m + k) v_b(m)
        for a in range(ny):
            c[:, a, :] = np.fft.irfft(spectrum[:, a, None] * np.conj(spectrum), size, axis=0)[: lag + 1]
        rvv[top : top + lag + 1] += c
        rvv[top - lag : top][::-1] += np.transpose(c[1:], (0, 2, 1))  # Rvv(-k)[a, b] = Rvv(k)[b, a]
    rvv /= n
    m_inv = np.linalg.pinv(fisher_information(s, w))
    g = w @ s  # W S(i), shape (N, ny, np)
    middle = np.zeros((npar, npar))
    for a0, a1 in zip(bounds[:-1], bounds[1:]):
        seg = a1 - a0
        lag = min(top, seg - 1)
        size = next_fast_len(seg + lag, real=True)
        g_f = np.fft.rfft(g[a0:a1], size, axis=0)  # (F, ny, np)
        weight = np.full(len(g_f), 2.0)  # the one-sided spectrum counts each pair of bins once
        weight[0] = 1.0
        if size % 2 == 0:
            weight[-1] = 1.0
        # sum_i sum_j g(i)^T Rvv(i - j) g(j) = (1/size) sum_f weight g_f^H R_f g_f, row a of R_f at a time
        for a in range(ny):
            circular = np.zeros((size, ny))  # Rvv[:, a, :] at lags 0..lag, then -lag..-1 at the end
            circular[: lag + 1] = rvv[top : top + lag + 1, a]
            if lag:
                circular[size - lag :] = rvv[top - lag : top, a]
            row = np.einsum("fb,fbp->fp", np.fft.rfft(circular, axis=0), g_f)  # (R_f g_f)[a], (F, np)
            middle += np.real(np.conj(g_f[:, a, :] * weight[:, None]).T @ row) / size
    middle = 0.5 * (middle + middle.T)
    cov = m_inv @ middle @ m_inv
    return 0.5 * (cov + cov.T)
