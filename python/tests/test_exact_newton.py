# Why the collocation methods' simplified Newton contracts slowly on the exact variant at long
# steps (README, "the exact variant"): one matrix serves all three stages, and where the stages'
# own Jacobians differ, the iteration's error map M = I − S⁻¹ S_true (S: gauss6's stage system
# with every stage's Jacobian the middle stage's; S_true: with each its own, taken at the solved
# stages, so that neither the predictor nor where the matrix was taken plays a part) contracts
# slowly and grows errors for a few iterations before it does. On WII at dt 0.2 s that spread
# is harmful through the shear-centre offset e of segment 2, which ties the tiny twist inertia
# to the stiff shear springs; with e = 0 the same step contracts as it does at dt 50 ms.
import numpy as np

import rfem

R15 = np.sqrt(15.0)
GAUSS_A = np.array([[5 / 36, 2 / 9 - R15 / 15, 5 / 36 - R15 / 30],
                    [5 / 36 + R15 / 24, 2 / 9, 5 / 36 - R15 / 24],
                    [5 / 36 + R15 / 30, 2 / 9 + R15 / 15, 5 / 36]])
GAUSS_C = np.array([0.5 - R15 / 10, 0.5, 0.5 + R15 / 10])


def iteration_matrix(scenes, overrides, t0=2.0, h=0.2):
    """M of gauss6's step of h from WII's state at t0 (from a tight radau5 run), its stages solved by full Newton."""
    settings = {"solver.method": "radau5", "solver.dt": 0.005, "solver.rtol": 1e-10, "solver.atol": 1e-12,
                "time.end": t0 + 0.01}
    settings.update(overrides)
    scene = rfem.load(str(scenes / "spinup.toml"), settings)
    run = rfem.run(scene, keep_states=True)
    k = int(round(t0 / 0.01))
    q0, v0, t0 = np.array(run.q[k]), np.array(run.qdot[k]), run.t[k]
    model = rfem.Model(scene)
    dofs = model.dofs
    rows_q = np.concatenate([np.arange(12 * b, 12 * b + 6) for b in range(dofs // 6)])
    rows_v = rows_q + 6
    A, c = GAUSS_A, GAUSS_C

    def state(q, v):
        y = np.zeros(2 * dofs)
        y[rows_q], y[rows_v] = q, v
        return y

    def stages(Z):  # Z: 3 × dofs stage velocity increments
        return [q0 + h * c[i] * v0 + h * (A[i] @ Z) for i in range(3)], [v0 + Z[i] for i in range(3)]

    def residual(Z):
        Q, V = stages(Z)
        F = np.array([np.asarray(model.rhs(t0 + c[i] * h, state(Q[i], V[i])))[rows_v] for i in range(3)])
        return Z - h * (A @ F)

    def jacobians(Z):  # (∂q̈/∂q, ∂q̈/∂q̇) at each stage
        Q, V = stages(Z)
        out = []
        for i in range(3):
            J = np.asarray(model.jacobian(t0 + c[i] * h, state(Q[i], V[i])))
            out.append((J[np.ix_(rows_v, rows_q)], J[np.ix_(rows_v, rows_v)]))
        return out

    def system(J):  # ∂residual/∂Z for stage Jacobians J: I − h(A ⊗ I)[D_v + D_q h(A ⊗ I)]
        S = np.eye(3 * dofs)
        for i in range(3):
            for j in range(3):
                S[i * dofs:(i + 1) * dofs, j * dofs:(j + 1) * dofs] -= h * A[i, j] * J[j][1]
                for m in range(3):
                    S[i * dofs:(i + 1) * dofs, m * dofs:(m + 1) * dofs] -= h * A[i, j] * h * A[j, m] * J[j][0]
        return S

    Z = np.zeros((3, dofs))
    for _ in range(20):
        step = np.linalg.solve(system(jacobians(Z)), -residual(Z).ravel()).reshape(3, dofs)
        Z += step
        if abs(step).max() < 1e-12:
            break
    assert abs(residual(Z)).max() < 1e-9
    J = jacobians(Z)
    return np.eye(3 * dofs) - np.linalg.solve(system([J[1]] * 3), system(J))


def spectral_radius(M):
    return max(abs(np.linalg.eigvals(M)))


def growth_after(M, k):
    return np.linalg.norm(np.linalg.matrix_power(M, k), 2)


def test_one_matrix_for_three_stages_contracts_slowly_through_the_shear_centre_offset(scenes):
    exact = {"model.variant": "exact"}
    offset = iteration_matrix(scenes, exact)
    no_offset = iteration_matrix(scenes, dict(exact, **{"beam.segments[1].e": 0.0}))
    paper = iteration_matrix(scenes, {"model.variant": "nonlinear"})
    short = iteration_matrix(scenes, exact, h=0.05)
    # measured: ρ 0.55 and ‖M⁴‖ 290 with the offset; 0.17 and 0.11 without; the paper's model
    # 1e-3 and 3e-8 (its stiff springs act in fixed coordinates); dt 50 ms 0.046 and 1.2e-3
    assert 0.3 < spectral_radius(offset) < 1.0
    assert growth_after(offset, 4) > 10.0
    assert spectral_radius(no_offset) < 0.25
    assert growth_after(no_offset, 4) < 1.0
    assert spectral_radius(paper) < 0.01
    assert spectral_radius(short) < 0.1
    assert growth_after(short, 4) < 0.1
