# test_derivation_arm.py - Fig. 1 and the Lagrange equations (SymPy) against the numeric model
"""The symbolic derivation of the arm: identities, and agreement with kinematics.py and dynamics.py.

Every symbolic result is lambdified once (module fixtures) and compared with
the numeric code at seeded random points; the unforced, frictionless robot
integrated with the derived equations conserves its energy.
"""

import inspect
import time

import numpy as np
import pytest
import sympy as sp
from conftest import random_joint_states
from scipy.integrate import solve_ivp

from optaccel import dynamics, kinematics
from optaccel.derivation import arm

N_RANDOM = 400
DERIVATION_BUDGET_S = 20.0


@pytest.fixture(scope="module")
def symbols():
    return arm.arm_symbols()


def evaluate(function, n, *args):
    """Call a lambdified list of expressions on arrays; return shape (n, entries)."""
    return np.stack([np.broadcast_to(np.asarray(value, dtype=float), (n,)) for value in function(*args)], -1)


@pytest.fixture(scope="module")
def compiled(params, symbols):
    """Every symbolic result with the parameters' values, lambdified once."""
    s, values = symbols, arm.numeric_values(params)

    def numeric(expressions, *args):
        return sp.lambdify(args, [sp.sympify(e).xreplace(values) for e in expressions], "numpy", cse=True)

    za, xc = s.joints[1], s.joints[2]
    beta, alpha = arm.arm_angles()
    return {
        "angles": numeric([alpha, beta], za, xc),
        "angles_printed": numeric(list(reversed(arm.arm_angles_printed())), za, xc),
        "sliders": numeric(list(arm.slider_positions()), s.q[1], s.q[2]),
        "jacobian": numeric(list(arm.arm_angle_jacobian()), za, xc),
        "points": numeric([c for name in "ABCDEF" for c in arm.points()[name]], s.q[1], s.q[2]),
        "mass_matrix": numeric(list(arm.mass_matrix()), s.q),
        "velocity_terms": numeric(list(arm.velocity_terms()), s.q, s.qd),
        "gravity": numeric(list(arm.gravity_vector()), s.q),
        "energy": numeric([arm.kinetic_energy(), arm.potential_energy()], s.q, s.qd),
        "waist_inertia": numeric([arm.waist_inertia()], s.q),
        "joint_forces": numeric(list(arm.joint_forces()), s.joints, s.joints_d, s.joints_dd),
        "motor_torques": numeric(list(arm.motor_torques()), s.joints, s.joints_d, s.joints_dd),
    }


def arm_coordinates(params, q):
    """(theta, alpha, beta, psi) of joint positions, via the numeric eqs. 2-3."""
    alpha, beta = kinematics.arm_angles(params, q[:, 1], q[:, 2])
    return np.stack([q[:, 0], alpha, beta, q[:, 3]], -1)


def test_derivation_time_within_budget():
    """Check that every derivation, from cold caches, takes less than 20 s together."""
    functions = [getattr(arm, name) for name in arm.__all__
                 if hasattr(getattr(arm, name), "cache_clear")]
    for function in functions:
        function.cache_clear()
    start = time.perf_counter()
    for function in functions:
        function()
    elapsed = time.perf_counter() - start
    print(f"derivation time {elapsed:.2f} s")
    assert elapsed < DERIVATION_BUDGET_S
    assert all(not inspect.signature(f).parameters for f in functions)


# -- Fig. 1 and eqs. 2-3 -------------------------------------------------------------------------

def test_parallelogram_and_pins(symbols):
    """Check that BCED closes (E = D + lc v) and the pins sit on their slider axes."""
    s, p = symbols, arm.points()
    u = sp.Matrix([sp.sin(s.q[1]), sp.cos(s.q[1])])
    v = sp.Matrix([sp.cos(s.q[2]), -sp.sin(s.q[2])])
    assert sp.expand(p["E"] - (p["D"] + s.lc * v)) == sp.zeros(2, 1)
    assert sp.expand(p["D"] - p["B"] - s.lb * u) == sp.zeros(2, 1)
    za, xc = arm.slider_positions()
    assert sp.expand(p["A"] - sp.Matrix([0, -za])) == sp.zeros(2, 1)
    assert sp.expand(p["C"] - sp.Matrix([xc, 0])) == sp.zeros(2, 1)


def test_derived_eqs_2_3_equal_the_printed(symbols):
    """Check that eqs. 2-3 from the geometry equal the printed ones, symbolically."""
    for derived, printed in zip(arm.arm_angles(), arm.arm_angles_printed(), strict=True):
        assert sp.simplify(derived - printed) == 0


def test_eqs_2_3_invert_the_chain_and_match_numeric(params, compiled):
    """Check eqs. 2-3 against the chain's slider positions and kinematics.arm_angles."""
    rng = np.random.default_rng(201)
    alpha = rng.uniform(-0.3, 0.8, N_RANDOM)
    beta = rng.uniform(-0.5, 0.8, N_RANDOM)
    za, xc = evaluate(compiled["sliders"], N_RANDOM, alpha, beta).T
    keep = (xc > 0.05) & (za > 0.0)  # the symbols' domain: za, xc > 0
    n = int(keep.sum())
    assert n > N_RANDOM // 2
    back = evaluate(compiled["angles"], n, za[keep], xc[keep])
    np.testing.assert_allclose(back, np.stack([alpha[keep], beta[keep]], -1), rtol=0, atol=1e-9)
    printed = evaluate(compiled["angles_printed"], n, za[keep], xc[keep])
    np.testing.assert_allclose(printed, back, rtol=0, atol=1e-12)
    numeric = np.stack(kinematics.arm_angles(params, za[keep], xc[keep]), -1)
    np.testing.assert_allclose(numeric, back, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.stack(kinematics.slider_positions(params, alpha, beta), -1),
                               np.stack([za, xc], -1), rtol=0, atol=1e-14)


def test_points_match_numeric(params, compiled):
    """Check the symbolic points A-F against kinematics.arm_points."""
    rng = np.random.default_rng(202)
    alpha, beta = rng.uniform(-0.3, 0.8, N_RANDOM), rng.uniform(-0.5, 0.8, N_RANDOM)
    symbolic = evaluate(compiled["points"], N_RANDOM, alpha, beta).reshape(N_RANDOM, 6, 2)
    numeric = kinematics.arm_points(params, alpha, beta)
    for k, name in enumerate("ABCDEF"):
        np.testing.assert_allclose(symbolic[:, k], numeric[name], rtol=0, atol=1e-13, err_msg=name)


def test_jacobian_of_eqs_2_3(params, compiled):
    """Check the Jacobian of eqs. 2-3 against kinematics and against the chain's inverse Jacobian."""
    rng = np.random.default_rng(203)
    q, _, _ = random_joint_states(params, rng, N_RANDOM)
    za, xc = q[:, 1], q[:, 2]
    symbolic = evaluate(compiled["jacobian"], N_RANDOM, za, xc).reshape(N_RANDOM, 2, 2)
    alpha, beta = kinematics.arm_angles(params, za, xc)
    np.testing.assert_allclose(symbolic, kinematics.arm_angle_jacobian(params, alpha, beta),
                               rtol=1e-10, atol=1e-10)
    s = arm.arm_symbols()
    chain = sp.lambdify((s.q[1], s.q[2]), arm.slider_positions().jacobian([s.q[1], s.q[2]]).xreplace(
        arm.numeric_values(params)))
    for i in range(0, N_RANDOM, 40):
        np.testing.assert_allclose(symbolic[i] @ np.array(chain(alpha[i], beta[i]), dtype=float), np.eye(2),
                                   atol=1e-10, err_msg=f"za, xc = {za[i]}, {xc[i]}")


def test_pantograph_condition_and_end_point(params, symbols):
    """Check B's weight in F, the condition la ld = lb lc, and F = ((1 + r) xc, r za)."""
    s = symbols
    _, _, coefficient = arm.end_point()
    assert sp.simplify(coefficient - (s.lb / s.la - s.ld / s.lc)) == 0
    condition = arm.pantograph_condition()
    assert sp.simplify(condition.lhs - s.la * s.ld) == 0 and sp.simplify(condition.rhs - s.lb * s.lc) == 0
    za, xc = s.joints[1], s.joints[2]
    expected = sp.Matrix([(1 + s.lb / s.la) * xc, s.lb / s.la * za])
    assert sp.simplify(arm.pantograph_end_point() - expected) == sp.zeros(2, 1)
    gains = tuple(float(c.xreplace(arm.numeric_values(params)).subs({xc: 1, za: 1})) for c in expected)
    assert kinematics.pantograph_gains(params) == pytest.approx(gains, rel=1e-15)


def test_without_the_condition_b_stays_in_f(params, symbols):
    """Check that with ld != lb lc / la, F from the chain differs from the pantograph image."""
    s = symbols
    values = arm.numeric_values(params) | {s.ld: 1.1 * params.geometry.ld}
    f = arm.points()["F"].xreplace(values)
    alpha, beta = 0.3, 0.2
    za, xc = (float(e.xreplace(values).subs({s.q[1]: alpha, s.q[2]: beta})) for e in arm.slider_positions())
    r = params.geometry.pantograph_ratio
    f_value = np.array([float(c.subs({s.q[1]: alpha, s.q[2]: beta})) for c in f])
    assert np.linalg.norm(f_value - [(1 + r) * xc, r * za]) > 0.05


# -- Lagrange, eq. 4 and eq. 5 ------------------------------------------------------------------

def test_lagrange_equations_are_eq_4(symbols):
    """Check d/dt dL/dqd - dL/dq == D qdd + h + G identically, and G's and h's structure."""
    assert sp.expand(arm.lagrange_equations() - arm.generalized_forces()) == sp.zeros(4, 1)
    gravity = arm.gravity_vector()
    assert gravity[0] == 0 and gravity[3] == 0
    h = arm.velocity_terms()
    assert sp.expand(h.subs({x: 0 for x in symbols.qd})) == sp.zeros(4, 1)


def test_mass_matrix_structure(symbols):
    """Check that D is symmetric, the waist couples with the gripper only (J_e), and the arm block."""
    s, matrix = symbols, arm.mass_matrix()
    assert sp.expand(matrix - matrix.T) == sp.zeros(4, 4)
    assert all(matrix[0, k] == 0 for k in (1, 2)) and all(matrix[3, k] == 0 for k in (1, 2))
    assert matrix[0, 3] == s.J_end and matrix[3, 3] == s.J_end
    assert not any(matrix[1, 1].has(x) for x in (s.q[0], s.q[2], s.q[3]))


def test_equation_5_entries(symbols):
    """Check that eq. 5's explicit entries are the entries of D, h and G."""
    s = symbols
    entries, matrix = arm.equation_5(), arm.mass_matrix()
    h, gravity = arm.velocity_terms(), arm.gravity_vector()
    waist_at_rest = {s.qd[0]: 0, s.qd[3]: 0}
    expected = {"D11": matrix[1, 1], "D12": matrix[1, 2], "D22": matrix[2, 2],
                "h1": h[1].subs(waist_at_rest), "h2": h[2].subs(waist_at_rest),
                "G1": gravity[1], "G2": gravity[2], "D00": matrix[0, 0], "D03": matrix[0, 3],
                "D33": matrix[3, 3], "h0": h[0]}
    assert set(entries) == set(expected)
    for name, entry in expected.items():
        assert sp.expand(entries[name] - entry) == 0, name
    # the arm's own Coriolis terms vanish: h1, h2 hold squares of the rates only
    assert sp.expand(entries["h1"]).coeff(s.qd[1] * s.qd[2]) == 0


def test_waist_inertia_and_coupling(params, symbols, compiled):
    """Check the waist's inertia against dynamics and the coupling terms against h."""
    s = symbols
    coupling, h = arm.waist_coupling(), arm.velocity_terms()
    assert sp.expand(h[0] - coupling["waist"]) == 0
    assert sp.expand(h[1] - h[1].subs(s.qd[0], 0) - coupling["alpha"]) == 0
    assert sp.expand(h[2] - h[2].subs(s.qd[0], 0) - coupling["beta"]) == 0
    rng = np.random.default_rng(204)
    q, _, _ = random_joint_states(params, rng, N_RANDOM)
    symbolic = evaluate(compiled["waist_inertia"], N_RANDOM, arm_coordinates(params, q).T)[:, 0]
    np.testing.assert_allclose(symbolic, dynamics.arm_vertical_inertia(params, q), rtol=1e-12)


def test_mass_matrix_positive_definite_and_equal_to_numeric(params, compiled):
    """Check D(q) SPD at sampled poses, and K^T D K against dynamics.mass_matrix."""
    rng = np.random.default_rng(205)
    q, _, _ = random_joint_states(params, rng, N_RANDOM)
    coordinates = arm_coordinates(params, q)
    matrix = evaluate(compiled["mass_matrix"], N_RANDOM, coordinates.T).reshape(N_RANDOM, 4, 4)
    np.testing.assert_allclose(matrix, np.swapaxes(matrix, 1, 2), rtol=1e-14, atol=1e-12)
    eigenvalues = np.linalg.eigvalsh(matrix)
    worst = int(np.argmin(eigenvalues[:, 0]))
    assert eigenvalues[worst, 0] > 0.1, f"D not positive definite at q = {coordinates[worst].tolist()}"
    jacobian = evaluate(compiled["jacobian"], N_RANDOM, q[:, 1], q[:, 2]).reshape(N_RANDOM, 2, 2)
    to_joints = np.zeros((N_RANDOM, 4, 4))
    to_joints[:, 0, 0] = to_joints[:, 3, 3] = 1.0
    to_joints[:, 1:3, 1:3] = jacobian
    in_joints = np.einsum("nki,nkl,nlj->nij", to_joints, matrix, to_joints)
    np.testing.assert_allclose(in_joints, dynamics.mass_matrix(params, q), rtol=1e-10, atol=1e-8)


def test_joint_forces_and_motor_torques_match_numeric(params, compiled):
    """Check the derived joint forces and motor torques against dynamics at random states."""
    rng = np.random.default_rng(206)
    q, qd, qdd = random_joint_states(params, rng, N_RANDOM)
    qd[:10] = 0.0  # at rest: the efficiency's branch at zero speed, and the gravity torque
    qdd[:5] = 0.0
    symbolic = evaluate(compiled["joint_forces"], N_RANDOM, q.T, qd.T, qdd.T)
    numeric = dynamics.joint_forces(params, q, qd, qdd)
    scale = np.abs(numeric).max(axis=0)
    for i in np.flatnonzero(np.any(np.abs(symbolic - numeric) > 1e-9 * scale, axis=1))[:1]:
        pytest.fail(f"joint forces differ at q={q[i].tolist()}, qd={qd[i].tolist()}, qdd={qdd[i].tolist()}")
    np.testing.assert_allclose(symbolic, numeric, rtol=1e-9, atol=1e-9 * scale.max())
    torques = evaluate(compiled["motor_torques"], N_RANDOM, q.T, qd.T, qdd.T)
    np.testing.assert_allclose(torques, dynamics.inverse_dynamics(params, q, qd, qdd), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(torques[:5], dynamics.gravity_torque(params, q[:5]), rtol=1e-9, atol=1e-12)


def test_gravity_and_velocity_terms_match_numeric(params, compiled):
    """Check G and h in arm coordinates, mapped to the joints, against dynamics."""
    rng = np.random.default_rng(207)
    q, qd, _ = random_joint_states(params, rng, N_RANDOM)
    coordinates = arm_coordinates(params, q)
    jacobian = evaluate(compiled["jacobian"], N_RANDOM, q[:, 1], q[:, 2]).reshape(N_RANDOM, 2, 2)
    gravity = evaluate(compiled["gravity"], N_RANDOM, coordinates.T)
    sliders = np.einsum("nji,nj->ni", jacobian, gravity[:, 1:3])
    np.testing.assert_allclose(sliders, dynamics.gravity_forces(params, q)[:, 1:3], rtol=1e-10, atol=1e-8)
    # at the waist h is exactly the joint-space velocity term (no slider mapping involved)
    rates = np.concatenate([qd[:, :1], np.einsum("nij,nj->ni", jacobian, qd[:, 1:3]), qd[:, 3:]], -1)
    h = evaluate(compiled["velocity_terms"], N_RANDOM, coordinates.T, rates.T)
    numeric = dynamics.joint_forces(params, q, qd, np.zeros_like(q))
    np.testing.assert_allclose(h[:, 0], numeric[:, 0], rtol=1e-10, atol=1e-9)


def test_unforced_frictionless_robot_conserves_energy(params, compiled):
    """Check that T + V stays constant (relative drift < 1e-9) over 3 s of free motion."""
    mass_matrix, velocity_terms = compiled["mass_matrix"], compiled["velocity_terms"]
    gravity, energy = compiled["gravity"], compiled["energy"]

    def rhs(_, y):
        q, qd = y[:4], y[4:]
        matrix = np.array(mass_matrix(q), dtype=float).reshape(4, 4)
        force = np.array(velocity_terms(q, qd), dtype=float) + np.array(gravity(q), dtype=float)
        return np.concatenate([qd, np.linalg.solve(matrix, -force)])

    start = np.array([0.0, 0.25, 0.15, 0.0, 0.8, 0.5, -0.4, 1.0])
    solution = solve_ivp(rhs, (0.0, 3.0), start, method="DOP853", rtol=1e-12, atol=1e-12, dense_output=True)
    assert solution.success
    states = solution.sol(np.linspace(0.0, 3.0, 601)).T
    kinetic, potential = np.array([energy(y[:4], y[4:]) for y in states], dtype=float).T
    total = kinetic + potential
    scale = kinetic.max() + np.ptp(potential)
    drift = np.abs(total - total[0]).max() / scale
    print(f"energy drift {drift:.2e} of {scale:.1f} J; arm swung alpha {np.ptp(states[:, 1]):.2f} rad")
    assert np.ptp(states[:, 1]) > 0.5  # the arm really moved under gravity
    assert drift < 1e-9
