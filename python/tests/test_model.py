# The model from Python: SciPy integrates its right-hand side to the solver's own traces, the
# Jacobian is the derivative of the right-hand side, and the frequencies of a uniform clamped
# beam converge to Euler-Bernoulli's at order 2 in n.
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import rfem


def test_solve_ivp_on_the_rhs_agrees_with_run(scenes):
    scene = rfem.load(str(scenes / "spinup.toml"), {"time.end": 4})
    tight = scene.with_overrides({"solver.method": "dopri5", "solver.rtol": 1e-11, "solver.atol": 1e-13})
    r = rfem.run(tight)
    model = rfem.Model(scene)
    sol = solve_ivp(model.rhs, (0.0, 4.0), model.initial_state(), method="DOP853", rtol=1e-10, atol=1e-12, t_eval=r.t)
    assert sol.success
    tips = np.array([model.tip_outputs(sol.y[:, k].reshape(-1, 12)[:, :6].ravel()) for k in range(sol.y.shape[1])])
    for j, trace in enumerate([r.U2, r.U3, r.theta, r.U]):
        peak = abs(trace).max()
        assert abs(tips[:, j] - trace).max() < 1e-7 * peak, f"trace {j}"


def test_jacobian_is_the_derivative_of_the_rhs(scenes):
    for variant in ("nonlinear", "exact"):
        scene = rfem.load(str(scenes / "spinup.toml"), {"beam.n": 3, "model.variant": variant})
        model = rfem.Model(scene)
        rng = np.random.default_rng(1)
        y = 1e-2 * rng.standard_normal(model.state_size)
        J = model.jacobian(2.0, y)
        h = 1e-6
        fd = np.column_stack([(model.rhs(2.0, y + h * e) - model.rhs(2.0, y - h * e)) / (2 * h)
                              for e in np.eye(model.state_size)])
        assert abs(J - fd).max() < 1e-5 * abs(fd).max(), variant
        sparse = model.jacobian(2.0, y, sparse=True)
        assert np.array_equal(sparse.toarray(), J)


def euler_bernoulli_first(E, J, rho, F, L):
    beta = 1.8751040687119611 / L
    return beta ** 2 * math.sqrt(E * J / (rho * F))


def test_uniform_cantilever_frequency_converges_at_order_two():
    text = """
[time]
end = 1.0
[beam]
n = {n}
[[beam.segments]]
length = 2.0
E = 7e10
G = 2.6e10
rho = 2700.0
F = 1e-4
J1 = 8.33e-10
J2 = 8.33e-10
kappa = 1.4e-9
a1 = 1.2
a2 = 1.2
"""
    exact = euler_bernoulli_first(7e10, 8.33e-10, 2700.0, 1e-4, 2.0)
    errors = []
    for n in (6, 12, 24, 48):
        model = rfem.Model(rfem.Scene.from_toml(text.format(n=n)))
        omega = model.natural_frequencies(1)[0]
        errors.append(abs(omega - exact) / exact)
    orders = [math.log2(errors[k] / errors[k + 1]) for k in range(len(errors) - 1)]
    assert errors[-1] < 1e-3
    assert all(1.8 < p < 2.3 for p in orders), orders


def test_matrices_poses_and_modes(scenes):
    scene = rfem.load(str(scenes / "spinup.toml"), {"beam.n": 4})
    model = rfem.Model(scene)
    M, K = model.mass_matrix(), model.stiffness_matrix()
    assert M.shape == K.shape == (24, 24)
    assert np.array_equal(np.diag(M), model.mass_diagonal())
    assert np.array_equal(model.stiffness_matrix(sparse=True).toarray(), K)
    shapes = model.mode_shapes(3)
    assert np.allclose(shapes.T @ M @ shapes, np.eye(3), atol=1e-10)
    A0, A0dot, A0ddot = model.base_pose(20.0)
    assert np.allclose(A0[:3, :3].T @ A0[:3, :3], np.eye(3)) and A0[3, 3] == 1.0
    poses = model.element_poses(0.0, np.zeros(model.dofs))
    assert poses.shape == (5, 4, 4)
    for T in poses:  # rigid transforms; at rest RFE i's frame lies on the link's axis in {r}
        assert np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3)) and T[3, 3] == 1.0
    with pytest.raises(ValueError):
        model.rhs(0.0, np.zeros(5))


def test_help_documents_arguments_and_units():
    doc = rfem.run.__doc__
    for word in ("scene", "progress", "keep_states", "cancel", "check", "GIL", "[m, rad, m/s, rad/s]"):
        assert word in doc
    assert "[m]" in rfem.Result.U2.__doc__ and "[s]" in rfem.Result.t.__doc__
