"""Output error's nuisance parameters: the initial state of every replay segment, fitted and projected out.

Each output-error segment starts from the measured (reconstructed, smoothed) state, which carries the
sensors' noise. In closed loop that noise is correlated with the surfaces' later motion (the control law
answered the same noisy measurements), so the transient it starts in each segment is partly explained by
the parameters of the cause: output error then biases them. Measured on the family draws at the default
seed (2 s segments): EFTV aileron effectiveness 0.876 +- 0.008 for 0.908 drawn (-4.0 standard errors),
0.906 +- 0.003 with the initial states fitted; ARES Cm-alpha -0.0557 +- 0.0012 for -0.0513 (-3.7),
-0.0514 +- 0.0004 fitted. The flight-test practice is to estimate each manoeuvre's initial conditions with
the parameters (Jategaonkar 2015, ch. 4; Klein & Morelli 2006, ch. 6).

Method: variable projection (Golub & Pereyra, SIAM J. Numer. Anal. 10(2), 1973) on a linearisation. The
outputs of segment j with its initial state moved by ``e_j`` are ``y_j(theta) + Phi_j e_j``, ``Phi_j`` the
sensitivity of that segment's outputs to its initial state: forward differences at the start values, one
replay per state component of :data:`STATE_STEPS` (all segments at once: each starts from its own state).
For any ``theta`` the best ``e_j`` (least squares on the measured outputs, each channel weighted by the
inverse variance of its residual at the start values) is added, so that output error fits ``theta`` to what
the initial states cannot explain; its sensitivities, taken through this function, are projected the same
way, and its Cramer-Rao bounds include what estimating the initial states costs.

Which components are freed: those of the axes the causes act on (:func:`freed_for`). A cause whose
equation-error sensitivities are zero in the lateral coefficients (CY, Cl, Cn) changes the lateral
transients only through the coupling of the motion, so the lateral states' noise starts transients
it cannot fit, and their sensitivities (four replays) are not flown; likewise the longitudinal ones
for a lateral cause. A cause acting on both axes frees all eight.
"""

import numpy as np

from harness.diagnose.replay import segment_bounds

__all__ = ["SegmentStates", "STATE_STEPS", "AXES", "freed_for"]

# the state components freed in every segment, and their forward-difference steps (record units): far
# above round-off, inside the linear range (the sensors' noise is 1e-3 rad, rad/s and 0.1 m/s and below)
STATE_STEPS = {"alpha_rad": 1e-4, "beta_rad": 1e-4, "p_radps": 1e-4, "q_radps": 1e-4, "r_radps": 1e-4,
               "phi_rad": 1e-4, "theta_rad": 1e-4, "vt_mps": 0.05}
RCOND = 1e-8  # a state no output of a segment answers to is left as measured (pseudo-inverse cut)
# the coefficients of each axis of the motion, and the state components its transients start from
AXES = {"longitudinal": (("CL", "CD", "Cm"), ("alpha_rad", "q_radps", "theta_rad", "vt_mps")),
        "lateral": (("CY", "Cl", "Cn"), ("beta_rad", "p_radps", "r_radps", "phi_rad"))}


def freed_for(coefficients):
    """The state components to free for causes acting on ``coefficients`` (names of
    :data:`harness.diagnose.coefficients.COEFFICIENTS`): every component of each axis one of them belongs
    to, in the order of :data:`STATE_STEPS`."""
    wanted = {s for names, states in AXES.values() if set(coefficients) & set(names) for s in states}
    return tuple(s for s in STATE_STEPS if s in wanted)


def _fly_each(flights, theta, executor=None):
    """Each of ``flights`` flown at ``theta``, yielded in order (all submitted at once to ``executor`` when
    given); no result is held once yielded."""
    if executor is None:
        for fly in flights:
            yield fly(theta)
        return
    futures = [executor.submit(fly, theta) for fly in flights]
    for k in range(len(futures)):
        future, futures[k] = futures[k], None
        yield future.result()


class SegmentStates:
    """``simulate(theta) -> outputs`` with every segment's initial state fitted to the measured outputs.

    Parameters
    ----------
    simulate : callable
        ``simulate(theta) -> ndarray (N, ny)`` flying the segments from ``simulate.states`` (a DataFrame
        of initial states, one row per sample); ``simulate.with_states(frame)`` returns the same
        simulation from other initial states (:class:`harness.diagnose.variant.CausesReplay`).
    measured : ndarray (N, ny)
        The record's outputs [record units].
    theta0 : array_like
        Start values, where the state sensitivities are taken.
    per_segment : int
        Samples per segment (as the simulation flies them).
    executor : concurrent.futures.Executor, optional
        Flies the perturbed replays in parallel.
    start : ndarray (N, ny), optional
        The replay at ``theta0`` when already at hand (deterministic: not flown again).
    freed : iterable of str, optional
        The state components to fit (:func:`freed_for`); default every one of :data:`STATE_STEPS` the
        states have.

    Attributes
    ----------
    names : list of str
        Those of ``simulate``.
    freed : list of str
        The state components fitted in every segment.
    blocks : list of (int, int)
        The segments' sample ranges.
    """

    def __init__(self, simulate, measured, theta0, per_segment, executor=None, start=None, freed=None):
        self.simulate = simulate
        self.names = list(getattr(simulate, "names", []))
        self.measured = np.asarray(measured, dtype=float)
        self.theta0 = np.asarray(theta0, dtype=float)
        columns = simulate.states.columns
        self.freed = [s for s in STATE_STEPS if s in columns and (freed is None or s in freed)]
        flown = _fly_each(([] if start is not None else [simulate]) + self._moved(self.freed), self.theta0, executor)
        start = np.asarray(next(flown) if start is None else start, dtype=float)
        self._first = (self.theta0.copy(), start)  # output error's first call is at theta0: flown once (deterministic)
        # each perturbed replay is taken into Phi and let go (a 30-minute record's nine replays are 57 MB)
        self.phi = np.empty(start.shape + (len(self.freed),))  # (N, ny, n_freed)
        for k, (s, y) in enumerate(zip(self.freed, flown)):
            self.phi[:, :, k] = (np.asarray(y, dtype=float) - start) / STATE_STEPS[s]
        self.scale = 1.0 / np.sqrt(np.maximum(np.var(self.measured - start, axis=0), 1e-300))  # per channel
        self.blocks = segment_bounds(len(self.measured), per_segment)
        self._firsts = np.array([a for a, _ in self.blocks])
        self._normal_equations()

    def _moved(self, freed):
        """The simulation from the initial states with each of ``freed`` stepped, one per component."""
        moved = []
        for s in freed:
            frame = self.simulate.states.copy()
            frame[s] = frame[s] + STATE_STEPS[s]
            moved.append(self.simulate.with_states(frame))
        return moved

    def _normal_equations(self):
        # the normal equations of every segment: A = the weighted Phi, (A^T A)^+ per segment (small matrices
        # only: a 30-minute record's per-segment pseudo-inverses would be 50 MB, sent to every worker), a
        # segment at a time (the weighted Phi and the per-sample products of a whole record are 90 MB)
        w2 = self.scale**2
        if not self.freed:
            self._inverse = np.zeros((len(self.blocks), 0, 0))
            return
        normal = np.stack([np.einsum("iak,a,ial->kl", self.phi[a:b], w2, self.phi[a:b]) for a, b in self.blocks])
        self._inverse = np.linalg.pinv(normal, rcond=RCOND, hermitian=True)  # (n_segments, n_freed, n_freed)

    def with_freed(self, freed, executor=None):
        """The same fit with exactly the components ``freed`` (those of them the states have): the
        sensitivities already taken are reused, the others flown now (at the start values)."""
        wanted = [s for s in STATE_STEPS if s in freed and s in self.simulate.states.columns]
        if wanted == self.freed:
            return self
        missing = [s for s in wanted if s not in self.freed]
        start = self._first[1] if self._first is not None else self.simulate(self.theta0)
        new = {s: (np.asarray(y, dtype=float) - start) / STATE_STEPS[s]
               for s, y in zip(missing, _fly_each(self._moved(missing), self.theta0, executor))}
        other = SegmentStates.__new__(SegmentStates)
        other.__dict__.update(self.__dict__)
        other.freed = wanted
        other.phi = np.stack([new[s] if s in new else self.phi[:, :, self.freed.index(s)] for s in wanted], axis=2) \
            if wanted else np.empty(start.shape + (0,))
        other._normal_equations()
        return other

    def reused_for(self, simulate):
        """The same state sensitivities and weights with another simulation of the same record (a refit
        after dropping parameters: the sensitivities at the first optimum stand for the refit's)."""
        other = SegmentStates.__new__(SegmentStates)
        other.__dict__.update(self.__dict__)
        other.simulate = simulate
        other.names = list(getattr(simulate, "names", []))
        other._first = None
        return other

    def initial_state_corrections(self, outputs):
        """``(n_segments, n_freed)``: the fitted change of each segment's initial state for ``outputs``."""
        residual = (self.measured - outputs) * self.scale[None, :] ** 2
        right = np.add.reduceat(np.einsum("iak,ia->ik", self.phi, residual), self._firsts, axis=0)
        return np.einsum("jkl,jl->jk", self._inverse, right)

    def fitted(self, outputs):
        """``outputs`` (N, ny) of a replay of the same segments with each segment's initial state fitted
        (the linearisation at the start values: any replay close to them)."""
        outputs = np.asarray(outputs, dtype=float)
        corrections = self.initial_state_corrections(outputs)
        lengths = [b - a for a, b in self.blocks]
        return outputs + np.einsum("iak,ik->ia", self.phi, np.repeat(corrections, lengths, axis=0))

    def __call__(self, theta):
        first = self._first
        if first is not None and np.array_equal(np.asarray(theta, dtype=float), first[0]):
            return self.fitted(first[1])
        return self.fitted(self.simulate(theta))
