"""Output error on simulated linear short-period data; stabilised output error
on an unstable plant; the parallel executor path.

Truth parameters are drawn at random (seeded) around typical transport
short-period values; the data come from a separate, finely sub-stepped
simulation written in this file, not from the model class under test.
"""

from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest
from scipy.linalg import expm

from harness.errors import SimulationError
from harness.ident import LinearStateSpaceModel, OutputError, theil_u

NAMES = ["Zal", "Zq", "Zde", "Mal", "Mq", "Mde"]
DT = 0.04


def short_period(theta):
    """alpha-dot = Zal a + (1 + Zq) q + Zde de; q-dot = Mal a + Mq q + Mde de."""
    zal, zq, zde, mal, mq, mde = theta
    a = np.array([[zal, 1.0 + zq], [mal, mq]])
    b = np.array([[zde], [mde]])
    return a, b, np.eye(2), np.zeros((2, 1))


def multistep(n, dt, amp, t0=1.0, width=0.5):
    """Smoothed 3-2-1-1 elevator input [rad]."""
    t = np.arange(n) * dt
    u = np.zeros(n)
    edges = np.cumsum([0, 3, 2, 1, 1]) * width + t0
    for k, sign in enumerate([1, -1, 1, -1]):
        u[(t >= edges[k]) & (t < edges[k + 1])] = sign * amp
    ramp = np.ones(3) / 3
    return np.convolve(u, ramp, mode="same")


def truth_sim(theta, de_of_t, n, dt, feedback=None, nsub=20):
    """Reference simulation: exact ZOH over nsub sub-steps per sample."""
    a, b, _, _ = short_period(theta)
    h = dt / nsub
    m = np.zeros((3, 3))
    m[:2, :2] = a
    m[:2, 2:] = b
    e = expm(m * h)
    x = np.zeros(2)
    xs, us = np.empty((n, 2)), np.empty(n)
    for k in range(n):
        xs[k] = x
        us[k] = de_of_t(k * dt) + (feedback @ x if feedback is not None else 0.0)
        for j in range(nsub):
            de = de_of_t(k * dt + (j + 0.5) * h) + (feedback @ x if feedback is not None else 0.0)
            x = e[:2, :2] @ x + e[:2, 2] * de
    return xs, us


def draw_truth(rng):
    return np.array([
        -rng.uniform(0.6, 1.4),    # Zal [1/s]
        -rng.uniform(0.0, 0.1),    # Zq [-]
        -rng.uniform(0.05, 0.2),   # Zde [1/s]
        -rng.uniform(2.0, 6.0),    # Mal [1/s2]
        -rng.uniform(0.8, 2.0),    # Mq [1/s]
        -rng.uniform(3.0, 8.0),    # Mde [1/s2]
    ])


def make_case(seed, n=400, noise=(3e-4, 6e-4), coloured_rho=0.0):
    rng = np.random.default_rng(seed)
    truth = draw_truth(rng)
    t = np.arange(n) * DT
    u_samples = multistep(n, DT, 0.02)
    de = lambda tt: np.interp(tt, t, u_samples)  # noqa: E731
    x, u = truth_sim(truth, de, n, DT)
    e = rng.normal(size=(n, 2)) * np.asarray(noise)
    if coloured_rho:
        v = np.empty_like(e)
        v[0] = e[0]
        for i in range(1, n):
            v[i] = coloured_rho * v[i - 1] + np.sqrt(1 - coloured_rho**2) * e[i]
        e = v
    return truth, u, x + e


def start_values(truth, rng):
    return truth * rng.uniform(0.7, 1.3, truth.size)


def test_recovers_short_period_within_cramer_rao_bounds():
    truth, u, z = make_case(101)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=DT)
    oe = OutputError(model, start_values(truth, np.random.default_rng(0)), names=NAMES)
    assert oe.fit(z) is oe
    assert oe.converged_, oe.status_
    err = (oe.theta_ - truth) / oe.std_
    assert np.all(np.abs(err) < 3.0), dict(zip(NAMES, err))
    # R estimate against the injected noise variances (400 samples: +-15 %)
    np.testing.assert_allclose(np.sqrt(np.diag(oe.R_)), [3e-4, 6e-4], rtol=0.15)
    assert oe.cost_history_[-1] < oe.cost_history_[0]
    assert oe.correlation_.shape == (6, 6)
    np.testing.assert_allclose(np.diag(oe.correlation_), 1.0)
    assert np.all(theil_u(z, oe.y_) < 0.1)


def test_cramer_rao_bounds_match_scatter_over_seeds():
    """Loose check on 8 seeds: the sample scatter of the estimates agrees with
    the mean CR bound within a factor 2 (8 samples give a std with about 25 %
    relative error; the bound is a lower bound that OE attains for white
    noise, Jategaonkar 2015 ch. 4)."""
    rng0 = np.random.default_rng(7)
    truth = draw_truth(rng0)
    n = 300
    t = np.arange(n) * DT
    u_samples = multistep(n, DT, 0.02)
    x, u = truth_sim(truth, lambda tt: np.interp(tt, t, u_samples), n, DT)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=DT)
    est, crb = [], []
    for seed in range(8):
        rng = np.random.default_rng(1000 + seed)
        z = x + rng.normal(size=x.shape) * [1e-3, 2e-3]
        oe = OutputError(model, truth * 1.1, names=NAMES, tol_cost=1e-7).fit(z)
        est.append(oe.theta_)
        crb.append(oe.std_)
    ratio = np.std(est, axis=0, ddof=1) / np.mean(crb, axis=0)
    assert np.all((ratio > 0.4) & (ratio < 2.0)), dict(zip(NAMES, ratio))


def test_coloured_residuals_increase_the_bound():
    truth, u, z = make_case(202, coloured_rho=0.95)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=DT)
    oe = OutputError(model, truth, names=NAMES).fit(z)
    assert np.all(oe.std_coloured_ > 1.5 * oe.std_), oe.std_coloured_ / oe.std_
    truth_w, u_w, z_w = make_case(202)
    oe_w = OutputError(LinearStateSpaceModel(short_period, u_w[:, None], dt_s=DT), truth_w, names=NAMES).fit(z_w)
    ratio_w = oe_w.std_coloured_ / oe_w.std_
    assert np.all((ratio_w > 0.6) & (ratio_w < 1.5)), ratio_w


def test_parallel_executors_give_serial_result():
    truth, u, z = make_case(303, n=250)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=DT)
    theta0 = truth * 1.2
    serial = OutputError(model, theta0, names=NAMES).fit(z)
    with ThreadPoolExecutor(2) as pool:
        threaded = OutputError(model, theta0, names=NAMES, executor=pool).fit(z)
    with ProcessPoolExecutor(2) as pool:
        processed = OutputError(model, theta0, names=NAMES, executor=pool, max_iter=3).fit(z)
    serial3 = OutputError(model, theta0, names=NAMES, max_iter=3).fit(z)
    np.testing.assert_allclose(threaded.theta_, serial.theta_, rtol=1e-12)
    np.testing.assert_allclose(threaded.std_, serial.std_, rtol=1e-10)
    np.testing.assert_allclose(processed.theta_, serial3.theta_, rtol=1e-12)


def test_fixed_parameters_and_bounds():
    truth, u, z = make_case(404, n=300)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=DT)
    theta0 = truth.copy()
    theta0[[0, 3]] *= 1.2
    oe = OutputError(model, theta0, names=NAMES, fixed=["Zq"],
                     bounds={"Mq": (None, truth[4] + 1e-3)}).fit(z)
    assert oe.theta_[1] == theta0[1] and oe.std_[1] == 0.0
    assert oe.free_ == [n for n in NAMES if n != "Zq"]
    assert oe.theta_[4] <= truth[4] + 1e-3


def test_diverging_start_is_simulation_error():
    truth, u, z = make_case(505, n=300)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=DT, divergence_limit=10.0)
    bad = truth.copy()
    bad[3] = +40.0  # strongly unstable: state grows beyond the limit
    with pytest.raises(SimulationError, match="theta0"):
        OutputError(model, bad, names=NAMES).fit(z)


def unstable_case(seed):
    """Positive Malpha (statically unstable) flown closed loop in the truth
    simulation; the recorded surface deflection is the input."""
    rng = np.random.default_rng(seed)
    truth = np.array([-rng.uniform(0.8, 1.2), -0.05, -0.15, rng.uniform(2.0, 4.0), -1.0, -6.0])
    a = short_period(truth)[0]
    assert np.max(np.linalg.eigvals(a).real) > 0.4  # unstable by construction
    n, dt = 750, 0.02
    t = np.arange(n) * dt
    ext = multistep(n, dt, 0.05, width=0.4)
    feedback = np.array([1.0, 0.4])  # de = ext + 1.0 alpha + 0.4 q stabilises (Mde < 0)
    x, u = truth_sim(truth, lambda tt: np.interp(tt, t, ext), n, dt, feedback=feedback)
    noise = np.array([2e-4, 4e-4])
    z = x + rng.normal(size=x.shape) * noise
    theta0 = truth * rng.uniform(0.7, 1.3, 6)
    return truth, u, z, noise, theta0, dt


def test_stabilised_output_error_on_unstable_plant():
    """Plain output error integrates the unstable open-loop model and cannot
    follow the data; equation decoupling (Jategaonkar 2015, ch. 9) recovers
    the parameters."""
    truth, u, z, noise, theta0, dt = unstable_case(606)
    plain = OutputError(LinearStateSpaceModel(short_period, u[:, None], dt_s=dt), theta0, names=NAMES).fit(z)
    # the unstable open-loop simulation leaves residuals far above the noise
    assert np.all(np.sqrt(np.diag(plain.R_)) > 5 * noise)
    stab_model = LinearStateSpaceModel(short_period, u[:, None], dt_s=dt, stabilise="decoupled", measured_states=z)
    stab = OutputError(stab_model, theta0, names=NAMES).fit(z)
    assert stab.converged_, stab.status_
    np.testing.assert_allclose(np.sqrt(np.diag(stab.R_)), noise, rtol=0.2)
    # 4 sigma: measured states used as inputs add a small errors-in-variables bias
    err = (stab.theta_ - truth) / stab.std_coloured_
    assert np.all(np.abs(err) < 4.0), dict(zip(NAMES, err))
    # and its estimates are wrong: some parameter off by more than 30 %
    assert np.max(np.abs(plain.theta_ - truth) / np.abs(truth)) > 0.3


def test_output_bias_and_initial_state_as_parameters():
    """build() may return x0 and use an input column of ones for biases."""
    truth, u, z = make_case(707, n=300)
    bias = np.array([0.01, -0.005])
    x0 = np.array([0.003, -0.002])
    n = len(u)
    z = z.copy()
    # shift the data: a state offset at t = 0 decays through the true dynamics
    a, b, _, _ = short_period(truth)
    from scipy.linalg import expm as _expm
    z += np.array([_expm(a * k * DT) @ x0 for k in range(n)]) + bias

    def build(theta):
        a_, b_, c_, d_ = short_period(theta[:6])
        b_ = np.hstack([b_, np.zeros((2, 1))])
        d_ = np.hstack([d_, theta[6:8, None]])
        return a_, b_, c_, d_, theta[8:10]

    inputs = np.column_stack([u, np.ones(n)])
    model = LinearStateSpaceModel(build, inputs, dt_s=DT)
    names = NAMES + ["bias_alpha", "bias_q", "alpha0", "q0"]
    oe = OutputError(model, np.r_[truth * 1.1, 0, 0, 0, 0], names=names, abs_step=1e-5).fit(z)
    want = np.r_[truth, bias, x0]
    err = (oe.theta_ - want) / oe.std_
    assert np.all(np.abs(err) < 3.0), dict(zip(names, err))


def test_artificial_stabilisation_gain_on_unstable_plant():
    """Output-error feedback dx/dt = A x + B u + K (z - y) (Jategaonkar 2015,
    ch. 9, artificial stabilisation) keeps the simulation on the data; with a
    moderate gain the estimates stay within 3 Cramer-Rao bounds."""
    truth, u, z, noise, theta0, dt = unstable_case(707)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=dt, stabilise=np.eye(2), measured_outputs=z)
    oe = OutputError(model, theta0, names=NAMES).fit(z)
    assert oe.converged_, oe.status_
    # the feedback lets the model follow part of the noise: R a little below it
    np.testing.assert_allclose(np.sqrt(np.diag(oe.R_)), noise, rtol=0.2)
    err = (oe.theta_ - truth) / oe.std_
    assert np.all(np.abs(err) < 3.0), dict(zip(NAMES, err))


def test_delay_signal_fractional_and_delay_estimate():
    from harness.ident import delay_signal

    t = np.arange(6) * 0.1
    x = np.array([0.0, 1.0, 4.0, 9.0, 16.0, 25.0])
    np.testing.assert_allclose(delay_signal(t, x, 0.2), [0, 0, 0, 1, 4, 9])
    np.testing.assert_allclose(delay_signal(t, x, 0.05)[1:3], [0.5, 2.5])  # midpoints by hand
    # a delay as an output-error parameter: first-order lag driven by a delayed step
    n, dt = 300, 0.02
    tt = np.arange(n) * dt
    u = multistep(n, dt, 1.0, width=0.3)
    rng = np.random.default_rng(9)
    true_delay, true_tau = rng.uniform(0.05, 0.15), rng.uniform(0.2, 0.5)

    class Lag:
        def __call__(self, theta):
            ud = delay_signal(tt, u, max(theta[1], 0.0))
            a = np.exp(-dt / theta[0])
            y = np.zeros(n)
            for k in range(1, n):
                y[k] = a * y[k - 1] + (1 - a) * 0.5 * (ud[k] + ud[k - 1])
            return y[:, None]

    lag = Lag()
    z = lag([true_tau, true_delay]) + rng.normal(0, 0.01, (n, 1))
    oe = OutputError(lag, [0.35, 0.1], names=["tau_s", "delay_s"], abs_step=1e-4).fit(z)
    assert np.all(np.abs(oe.theta_ - [true_tau, true_delay]) < 3 * oe.std_), (oe.theta_, oe.std_)


def test_broyden_sensitivities_reach_the_same_optimum_with_fewer_simulations():
    """Broyden-updated forward-difference sensitivities (one simulation per iteration) end at the optimum
    that central differences at every iteration find, to a small fraction of the Cramer-Rao bound, and
    a refit handed the previous optimum's sensitivities starts from them."""
    truth, u, z = make_case(107)
    model = LinearStateSpaceModel(short_period, u[:, None], dt_s=DT)
    theta0 = start_values(truth, np.random.default_rng(3))
    central = OutputError(model, theta0, names=NAMES, tol_cost=1e-8).fit(z)
    broyden = OutputError(model, theta0, names=NAMES, tol_cost=1e-8, difference="forward",
                          jacobian="broyden").fit(z)
    assert central.converged_ and broyden.converged_, (central.status_, broyden.status_)
    assert np.all(np.abs(broyden.theta_ - central.theta_) < 0.05 * central.std_)
    assert np.allclose(broyden.std_, central.std_, rtol=0.02)
    assert broyden.n_simulations_ < central.n_simulations_
    # a refit from the optimum with its sensitivities: no finite differences before the statistics'
    again = OutputError(model, broyden.theta_, names=NAMES, difference="forward", jacobian="broyden",
                        initial_sensitivities=broyden.sensitivities_).fit(z)
    assert again.n_jacobians_ <= 2
    assert np.all(np.abs(again.theta_ - broyden.theta_) < 0.05 * central.std_)
    with pytest.raises(Exception, match="initial_sensitivities"):
        OutputError(model, theta0, names=NAMES, initial_sensitivities=broyden.sensitivities_).fit(z)


@pytest.mark.parametrize("n", [1, 2, 37, 1200])
def test_propagate_matches_the_recursion(n):
    """The doubling scan gives the states of x(k+1) = Phi x(k) + w(k) step by step, round-off apart,
    for a lightly damped oscillator (poles at 0.999 +- 0.03j) and a slightly unstable one."""
    from harness.ident.models import propagate

    rng = np.random.default_rng(7)
    for radius in (0.999, 1.002):
        phi = radius * np.array([[np.cos(0.03), -np.sin(0.03)], [np.sin(0.03), np.cos(0.03)]])
        x0, drive = rng.normal(size=2), rng.normal(size=(n - 1, 2))
        expected = [x0]
        for w in drive:
            expected.append(phi @ expected[-1] + w)
        expected = np.array(expected)
        np.testing.assert_allclose(propagate(phi, x0, drive), expected, rtol=0, atol=1e-11 * np.abs(expected).max())
