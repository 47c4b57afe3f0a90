"""Python models for output error: linear state space with parameterised matrices.

A :class:`LinearStateSpaceModel` is a picklable callable ``model(theta) ->
outputs (N, ny)`` for :class:`harness.ident.output_error.OutputError`. The
continuous-time model

    dx/dt = A(theta) x + B(theta) u,   y = C(theta) x + D(theta) u

is discretised exactly on the uniform sample grid of the measured inputs,
with the inputs held constant between samples (``hold="zoh"``) or varying
linearly (``hold="foh"``, first-order hold), through the matrix exponential of
the augmented system (C. F. Van Loan, IEEE TAC 23(3), 1978). Biases in the
state equations (``Z0``, ``M0``) are columns of B with an input column of
ones; output biases are columns of D on such a column; initial conditions
are returned by ``build`` (the 5th element) when they are parameters.

Stabilised output error for unstable plants (Jategaonkar, "Flight Vehicle
System Identification", 2nd ed., AIAA 2015, ch. 9):

* ``stabilise="decoupled"`` (equation decoupling): each state equation keeps
  its own state from the integration and takes the other states from the
  measurements, ``dx/dt = A_d x + A_o x_m + B u`` with ``A_d`` the diagonal
  and ``A_o`` the off-diagonal part of ``A``. The coupling that makes the
  plant unstable is broken while every parameter still enters the model.
* ``stabilise=K`` (artificial stabilisation, an ``(nx, ny)`` gain): the
  measured output error is fed back, ``dx/dt = A x + B u + K (z - y)``, so
  the simulated trajectory stays near the measured one.
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np
import pandas as pd
from scipy.linalg import expm

from harness.errors import InputError, SimulationError

__all__ = ["LinearStateSpaceModel", "discretise", "delay_signal", "propagate"]


def delay_signal(time_s, signal, delay_s: float) -> np.ndarray:
    """Signal delayed by a (fractional) time, for time-delay parameters.

    Objective: ``y(t) = x(t - delay)`` by linear interpolation between
    samples, the first sample held before the record starts, so that a
    delay estimated by output error has a continuous sensitivity (a pure
    sample shift would make the cost piecewise constant; Jategaonkar 2015,
    ch. 3 on time delays).

    Parameters
    ----------
    time_s : array_like, shape (N,)
        Sample times, increasing [s].
    signal : array_like, shape (N,) or (N, m)
        Signal(s) to delay [any unit].
    delay_s : float
        Delay, >= 0 [s].

    Returns
    -------
    ndarray, same shape as ``signal``.
    """
    t = np.asarray(time_s, float)
    x = np.asarray(signal, float)
    if delay_s < 0:
        raise InputError(f"delay_signal: delay_s: expected >= 0 s, got {delay_s}")
    tq = t - float(delay_s)
    if x.ndim == 1:
        return np.interp(tq, t, x)
    return np.column_stack([np.interp(tq, t, x[:, k]) for k in range(x.shape[1])])


def discretise(a: np.ndarray, b: np.ndarray, dt_s: float, hold: str = "zoh"):
    """Exact discretisation of ``dx/dt = A x + B u`` over one sample.

    Objective: ``x(k+1) = Phi x(k) + G0 u(k) + G1 (u(k+1) - u(k))`` with
    ``Phi = exp(A dt)``, from the exponential of the augmented matrix
    ``[[A, B, 0], [0, 0, I/dt], [0, 0, 0]] dt`` (Van Loan 1978). For
    ``hold="zoh"`` ``G1`` is zero.

    Parameters
    ----------
    a : ndarray, shape (nx, nx)
        State matrix [1/s].
    b : ndarray, shape (nx, nu)
        Input matrix [state unit / (input unit s)].
    dt_s : float
        Sample time [s].
    hold : {"zoh", "foh"}
        Input hold between samples.

    Returns
    -------
    (Phi, G0, G1) : ndarrays of shapes (nx, nx), (nx, nu), (nx, nu)
    """
    nx, nu = b.shape
    if hold == "zoh":
        m = np.zeros((nx + nu, nx + nu))
        m[:nx, :nx] = a
        m[:nx, nx:] = b
        e = expm(m * dt_s)
        return e[:nx, :nx], e[:nx, nx:], np.zeros((nx, nu))
    if hold == "foh":
        m = np.zeros((nx + 2 * nu, nx + 2 * nu))
        m[:nx, :nx] = a
        m[:nx, nx : nx + nu] = b
        m[nx : nx + nu, nx + nu :] = np.eye(nu) / dt_s
        e = expm(m * dt_s)
        return e[:nx, :nx], e[:nx, nx : nx + nu], e[:nx, nx + nu :]
    raise InputError(f"discretise: hold: expected 'zoh' or 'foh', got {hold!r}")


def propagate(phi, x0, drive):
    """States of ``x(k+1) = Phi x(k) + w(k)`` from ``x(0) = x0``, by a doubling scan.

    Objective: ``x(k) = sum_j Phi^(k-j) z(j)`` with ``z(0) = x0``, ``z(j) = w(j-1)``, summed in
    ceil(log2 N) vectorised passes (pass s adds ``Phi^(2^s)`` times the partial sums 2^s samples
    earlier: Hillis & Steele 1986) instead of a Python loop over the samples; the same sums in another
    order (round-off apart).

    Parameters
    ----------
    phi : ndarray, shape (nx, nx)
        Transition matrix over one sample.
    x0 : ndarray, shape (nx,)
        Initial state [state units].
    drive : ndarray, shape (N - 1, nx)
        What the inputs add over each sample, ``w(k)`` [state units].

    Returns
    -------
    ndarray, shape (N, nx)
    """
    z = np.vstack([np.asarray(x0, float)[None, :], np.asarray(drive, float)])
    power = np.asarray(phi, float)
    shift = 1
    while shift < len(z):
        z[shift:] += z[:-shift] @ power.T
        shift *= 2
        if shift < len(z):  # (the last power is not needed: an unstable Phi would overflow in it)
            power = power @ power
    return z


class LinearStateSpaceModel:
    """Linear time-invariant model with parameterised matrices, simulated on a grid.

    Parameters
    ----------
    build : callable
        ``build(theta) -> (A, B, C, D)`` or ``(A, B, C, D, x0)``; ``x0`` of
        shape (nx,) or (n_segments, nx) overrides the ``x0`` argument. Must be
        a module-level function (or picklable object) for process pools.
    inputs : ndarray or DataFrame, shape (N, nu)
        Measured inputs, rows are time [input units].
    dt_s : float
        Sample time [s] (uniform grid).
    x0 : array_like, shape (nx,) or (n_segments, nx), optional
        Initial state of each segment [state units]. Default: zero.
    segments : sequence of int, optional
        Lengths of consecutive, separately initialised segments (several
        manoeuvres analysed together); they must add up to N. Default: one.
    hold : {"zoh", "foh"}, default "foh"
        Inputs held constant or interpolated linearly between samples.
    stabilise : None, "decoupled" or ndarray (nx, ny)
        Stabilised output error (see the module docstring). Default: none.
    measured_states : ndarray, shape (N, nx), optional
        Needed by ``stabilise="decoupled"`` [state units].
    measured_outputs : ndarray, shape (N, ny), optional
        Needed by a gain ``stabilise`` [output units].
    divergence_limit : float, default 1e8
        A state larger than this in magnitude raises SimulationError.

    Examples
    --------
    >>> import numpy as np
    >>> def build(theta):
    ...     a = np.array([[theta[0]]]); b = np.array([[1.0]])
    ...     return a, b, np.eye(1), np.zeros((1, 1))
    >>> model = LinearStateSpaceModel(build, np.ones((11, 1)), dt_s=0.1)
    >>> round(float(model(np.array([-1.0]))[-1, 0]), 4)   # 1 - exp(-1)
    0.6321
    """

    def __init__(
        self,
        build: Callable,
        inputs,
        dt_s: float,
        x0=None,
        segments: Sequence[int] | None = None,
        hold: str = "foh",
        stabilise=None,
        measured_states=None,
        measured_outputs=None,
        divergence_limit: float = 1e8,
    ):
        self.build = build
        self.inputs = inputs.to_numpy(float) if isinstance(inputs, pd.DataFrame) else np.asarray(inputs, float)
        if self.inputs.ndim == 1:
            self.inputs = self.inputs[:, None]
        self.dt_s = float(dt_s)
        self.x0 = x0
        n = self.inputs.shape[0]
        self.segments = list(segments) if segments is not None else [n]
        if sum(self.segments) != n or any(k < 1 for k in self.segments):
            raise InputError(f"LinearStateSpaceModel: segments: lengths {self.segments} must be positive and add up to N = {n}")
        if hold not in ("zoh", "foh"):
            raise InputError(f"LinearStateSpaceModel: hold: expected 'zoh' or 'foh', got {hold!r}")
        self.hold = hold
        if isinstance(stabilise, str) and stabilise != "decoupled":
            raise InputError(f"LinearStateSpaceModel: stabilise: expected None, 'decoupled' or a gain matrix, got {stabilise!r}")
        self.stabilise = stabilise
        self.measured_states = None if measured_states is None else np.asarray(measured_states, float)
        self.measured_outputs = None if measured_outputs is None else np.asarray(measured_outputs, float)
        if isinstance(stabilise, str) and (self.measured_states is None or self.measured_states.shape[0] != n):
            raise InputError("LinearStateSpaceModel: measured_states: stabilise='decoupled' needs measured states with N rows")
        if stabilise is not None and not isinstance(stabilise, str):
            if self.measured_outputs is None or self.measured_outputs.shape[0] != n:
                raise InputError("LinearStateSpaceModel: measured_outputs: a stabilising gain needs measured outputs with N rows")
        self.divergence_limit = divergence_limit

    def _matrices(self, theta):
        out = self.build(np.asarray(theta, float))
        if len(out) not in (4, 5):
            raise InputError("LinearStateSpaceModel: build: expected (A, B, C, D) or (A, B, C, D, x0)")
        a, b, c, d = (np.atleast_2d(np.asarray(m, float)) for m in out[:4])
        x0 = out[4] if len(out) == 5 else self.x0
        nx = a.shape[0]
        nu = self.inputs.shape[1]
        if a.shape != (nx, nx) or b.shape != (nx, nu) or c.shape[1] != nx or d.shape != (c.shape[0], nu):
            raise InputError(
                f"LinearStateSpaceModel: build: inconsistent shapes A{a.shape} B{b.shape} C{c.shape} D{d.shape} "
                f"for {nu} input column(s)"
            )
        nseg = len(self.segments)
        if x0 is None:
            x0 = np.zeros((nseg, nx))
        x0 = np.asarray(x0, float)
        if x0.ndim == 1:
            x0 = np.tile(x0, (nseg, 1))
        if x0.shape != (nseg, nx):
            raise InputError(f"LinearStateSpaceModel: x0: expected shape ({nx},) or ({nseg}, {nx}), got {x0.shape}")
        return a, b, c, d, x0

    def simulate(self, theta) -> np.ndarray:
        """Outputs of the model for parameters ``theta``.

        Objective: propagate the exactly discretised state equation from the
        initial state of each segment with the measured inputs (and, when
        stabilised, the measured states or output errors).

        Parameters
        ----------
        theta : array_like
            Parameter vector passed to ``build``.

        Returns
        -------
        ndarray, shape (N, ny)
            Model outputs [output units].

        Raises
        ------
        SimulationError
            When the state grows beyond ``divergence_limit``.
        """
        a, b, c, d, x0 = self._matrices(theta)
        u = self.inputs
        nx = a.shape[0]
        if self.stabilise is None:
            a_s, b_s, u_s, c_s = a, b, u, None
        elif isinstance(self.stabilise, str):  # equation decoupling
            diag = np.diag(np.diag(a))
            a_s = diag
            b_s = np.hstack([b, a - diag])
            u_s = np.hstack([u, self.measured_states])
        else:  # artificial stabilisation with an output-error gain K
            k = np.asarray(self.stabilise, float)
            if k.shape != (nx, c.shape[0]):
                raise InputError(f"LinearStateSpaceModel: stabilise: gain shape {k.shape}, expected ({nx}, {c.shape[0]})")
            a_s = a - k @ c
            b_s = np.hstack([b - k @ d, k])
            u_s = np.hstack([u, self.measured_outputs])
        phi, g0, g1 = discretise(a_s, b_s, self.dt_s, self.hold)
        n = u.shape[0]
        x = np.empty((n, nx))
        start = 0
        lim = self.divergence_limit
        for iseg, length in enumerate(self.segments):
            us = u_s[start : start + length]
            drive = us[:-1] @ g0.T  # what the inputs add over each sample
            if self.hold == "foh":
                drive += np.diff(us, axis=0) @ g1.T
            x[start : start + length] = propagate(phi, x0[iseg], drive)
            if not np.all(np.abs(x[start : start + length]) < lim):
                raise SimulationError(
                    f"LinearStateSpaceModel: segment {iseg}: state exceeded {lim:g} (unstable model; "
                    "consider stabilise='decoupled')"
                )
            start += length
        return x @ c.T + u @ d.T

    __call__ = simulate
