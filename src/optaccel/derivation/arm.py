# arm.py - Fig. 1 reconstructed and the palletizer's Lagrange equations, derived with SymPy
"""The arm of Fig. 1 and the robot's equations of motion, derived (SymPy).

Reconstruction of Fig. 1.  The paper names the links ``CE = lb``, ``BC =
lc``, ``AD = la + lb``, ``DF = lc + ld`` and says ``AB = la``; A rides on
the vertical slider, C on the horizontal one.  So A, B, D lie on one link
(the big arm ABD), D, E, F on another (the forearm DEF), and BCED is the
parallel four-bar: ``BD = CE = lb``, ``BC = DE = lc``.

Which configuration eqs. 2 and 3 imply.  Both are built from unsigned
angles of two triangles: the right triangle AOC (``tan ACO = za / xc``)
and the triangle ABC (sides ``AC``, ``lc``, ``la``).  They therefore fix the
figure up to a mirror image and state that:

* the assembly mode: the elbow B lies on the same side of the line AC as
  O, so that the ray CB is the ray CA turned towards CO and past it,
  ``angle ACB = angle ACO + angle OCB`` (in the other mode the two angles
  would add up to ``-beta``);
* ``beta = angle OCB`` is the inclination of BC -- and of the parallel
  forearm DF -- to the horizontal slider's axis, positive when B lies on
  the other side of that axis from A;
* ``angle ADF = angle ABC`` (DF is parallel to BC, DA to BA), and ``alpha =
  beta + angle ABC - pi/2`` is the big arm's inclination to the vertical.

We take the mirror image of a working palletizer: the slider pins at the
foot of the arm, A below O (so za, the paper's ``(0, za)``, counts
downwards, ``A = (0, -za)``), the big arm rising from A through B to D,
the forearm reaching forward from D and dipping by ``beta``.  Arm frame:
x radial, z up, O on the waist axis (see :mod:`optaccel.kinematics`).

What is derived here (every function is cached; nothing runs at import):

* :func:`points` -- O ... F from ``alpha, beta``; :func:`slider_positions`
  the sliders from the closure of the chain at C; :func:`arm_angles` eqs.
  2-3 derived from the geometry, :func:`arm_angles_printed` as printed;
* :func:`end_point` -- F in terms of the pins A, B, C; the pantograph
  condition ``la ld = lb lc`` (:func:`pantograph_condition`) under which
  B drops out and ``F = C + (lb/la)(C - A)`` (:func:`pantograph_end_point`);
* :func:`kinetic_energy`, :func:`potential_energy` of the bodies of
  :mod:`optaccel.dynamics` turning with the waist; Lagrange's equations
  (eq. 1) as eq. 4, ``Q = D(q) qdd + h(q, qd) + G(q)`` in ``q = (theta,
  alpha, beta, psi)`` (:func:`mass_matrix`, :func:`velocity_terms`,
  :func:`gravity_vector`, :func:`generalized_forces`), eq. 5 as explicit
  entries (:func:`equation_5`), the arm's inertia about the waist axis
  and the coupling terms (:func:`waist_inertia`, :func:`waist_coupling`);
* :func:`arm_angle_jacobian` -- the Jacobian of eqs. 2-3; the slider
  forces by virtual work and the joint forces in the joint coordinates
  ``(theta, za, xc, psi)`` (:func:`joint_forces`); the motor torques
  through screws, reducers and efficiencies (:func:`motor_torques`).

:func:`numeric_values` maps a :class:`optaccel.parameters.RobotParameters`
onto the symbols, for lambdifying; the tests compare the results with
:mod:`optaccel.kinematics` and :mod:`optaccel.dynamics`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

__all__ = [
    "ArmSymbols",
    "arm_symbols",
    "points",
    "slider_positions",
    "arm_angles",
    "arm_angles_printed",
    "end_point",
    "pantograph_condition",
    "pantograph_end_point",
    "kinetic_energy",
    "potential_energy",
    "mass_matrix",
    "velocity_terms",
    "gravity_vector",
    "generalized_forces",
    "lagrange_equations",
    "equation_5",
    "waist_inertia",
    "waist_coupling",
    "arm_angle_jacobian",
    "joint_forces",
    "motor_torques",
    "numeric_values",
]


@dataclass(frozen=True)
class ArmSymbols:
    """The symbols of the derivation.

    Attributes
    ----------
    q, qd, qdd : tuple of sympy.Symbol
        ``(theta, alpha, beta, psi)`` -- waist, big arm, forearm, gripper
        (relative to the arm plane) -- and their first and second
        derivatives (``*_d``, ``*_dd``).
    joints, joints_d, joints_dd : tuple of sympy.Symbol
        ``(theta, za, xc, psi)`` -- the driven joints -- and derivatives.
    la, lb, lc, ld, g : sympy.Symbol
        Link lengths of Fig. 1 and gravity.
    mass, com, inertia, axial : tuple of sympy.Symbol
        Per link (big arm ABD, BC, CE, forearm DEF): mass ``m1..m4``,
        centre of mass distance ``s1..s4``, inertia normal to the link
        ``J1..J4``, about its axis ``Jx1..Jx4``.
    m_vertical, m_horizontal, m_end : sympy.Symbol
        Carriages at A and C; wrist, gripper and payload at F.
    J_end, J_turntable : sympy.Symbol
        Gripper and payload about F's vertical axis; turntable about the
        waist axis.
    ratio, efficiency, rotor, transmission, viscous, coulomb : tuple of sympy.Symbol
        Per axis (waist, vertical, horizontal, gripper): motor angle per
        joint unit ``N_i``, efficiency, rotor and transmission inertia at
        the motor, viscous and Coulomb friction at the motor.
    """

    q: tuple
    qd: tuple
    qdd: tuple
    joints: tuple
    joints_d: tuple
    joints_dd: tuple
    la: sp.Symbol
    lb: sp.Symbol
    lc: sp.Symbol
    ld: sp.Symbol
    g: sp.Symbol
    mass: tuple
    com: tuple
    inertia: tuple
    axial: tuple
    m_vertical: sp.Symbol
    m_horizontal: sp.Symbol
    m_end: sp.Symbol
    J_end: sp.Symbol
    J_turntable: sp.Symbol
    ratio: tuple
    efficiency: tuple
    rotor: tuple
    transmission: tuple
    viscous: tuple
    coulomb: tuple


def _positive(names):
    return sp.symbols(names, positive=True)


@lru_cache(maxsize=None)
def arm_symbols():
    """The :class:`ArmSymbols` (real coordinates, positive parameters)."""
    q = sp.symbols("theta alpha beta psi", real=True)
    joints = (q[0],) + sp.symbols("z_a x_c", positive=True) + (q[3],)
    axes = ("w", "v", "h", "g")
    return ArmSymbols(
        q=q, qd=sp.symbols("theta_d alpha_d beta_d psi_d", real=True),
        qdd=sp.symbols("theta_dd alpha_dd beta_dd psi_dd", real=True),
        joints=joints, joints_d=sp.symbols("theta_d z_a_d x_c_d psi_d", real=True),
        joints_dd=sp.symbols("theta_dd z_a_dd x_c_dd psi_dd", real=True),
        la=sp.Symbol("l_a", positive=True), lb=sp.Symbol("l_b", positive=True),
        lc=sp.Symbol("l_c", positive=True), ld=sp.Symbol("l_d", positive=True),
        g=sp.Symbol("g", positive=True),
        mass=_positive("m1:5"), com=_positive("s1:5"), inertia=_positive("J1:5"),
        axial=_positive("Jx1:5"),
        m_vertical=sp.Symbol("m_v", positive=True), m_horizontal=sp.Symbol("m_h", positive=True),
        m_end=sp.Symbol("m_e", positive=True), J_end=sp.Symbol("J_e", positive=True),
        J_turntable=sp.Symbol("J_0", positive=True),
        ratio=_positive(" ".join(f"N_{a}" for a in axes)),
        efficiency=_positive(" ".join(f"eta_{a}" for a in axes)),
        rotor=_positive(" ".join(f"Jm_{a}" for a in axes)),
        transmission=_positive(" ".join(f"Jt_{a}" for a in axes)),
        viscous=_positive(" ".join(f"b_{a}" for a in axes)),
        coulomb=_positive(" ".join(f"tauc_{a}" for a in axes)),
    )


def _directions():
    s = arm_symbols()
    alpha, beta = s.q[1], s.q[2]
    # A -> D tilted by alpha from the vertical; B -> C (and D -> F) dipping by beta
    return sp.Matrix([sp.sin(alpha), sp.cos(alpha)]), sp.Matrix([sp.cos(beta), -sp.sin(beta)])


@lru_cache(maxsize=None)
def points():
    """Points of Fig. 1 in the arm frame as functions of ``alpha, beta``.

    Returns
    -------
    dict of str to sympy.Matrix
        ``(x, z)`` of O, A, B, C, D, E, F.  The chain is built link by link
        from A = ``(0, -za)``: ``B = A + la u``, ``C = B + lc v``, ``D = A +
        (la + lb) u``, ``E = C + lb u``, ``F = D + (lc + ld) v`` with ``u,
        v`` the directions of ABD and BC; ``za`` is eliminated by the closure
        ``C_z = 0`` (:func:`slider_positions`).  ``E = D + lc v`` holds
        identically: BCED is a parallelogram.
    """
    s = arm_symbols()
    u, v = _directions()
    za = s.la * sp.cos(s.q[1]) - s.lc * sp.sin(s.q[2])
    a = sp.Matrix([0, -za])
    b = a + s.la * u
    c = b + s.lc * v
    d = a + (s.la + s.lb) * u
    return {"O": sp.zeros(2, 1), "A": a, "B": b, "C": c, "D": d, "E": c + s.lb * u,
            "F": d + (s.lc + s.ld) * v}


@lru_cache(maxsize=None)
def slider_positions():
    """Sliders of the arm angles: ``(za, xc)`` in ``alpha, beta``.

    A SymPy Matrix.

    The horizontal slider's pin C lies on the axis ``z = 0``, and A on the
    vertical axis at depth ``za``: closing the chain A -> B -> C gives
    ``za = la cos(alpha) - lc sin(beta)``, ``xc = la sin(alpha) + lc cos(beta)``.
    """
    s = arm_symbols()
    u, v = _directions()
    # A + la u + lc v = (xc, 0) with A = (0, -za)
    chain = s.la * u + s.lc * v
    return sp.Matrix([chain[1], chain[0]])


@lru_cache(maxsize=None)
def arm_angles():
    """Eqs. 2 and 3 from the geometry: ``(beta, alpha)`` in ``za, xc``.

    Derivation: in the right triangle AOC, ``angle ACO = atan(za / xc)``;
    in the triangle ABC the law of cosines gives ``angle ACB`` (opposite
    ``la``) and ``angle ABC`` (opposite ``AC``).  The ray CB is the ray CA
    turned by ``angle ACB`` past CO, so its dip below the slider axis is
    ``beta = angle ACB - angle ACO``.  The ray BA is the ray BC turned by
    ``angle ABC``; BC points at ``-beta`` from the x axis and BA at
    ``-(pi/2 + alpha)``, so ``alpha = beta + angle ABC - pi/2``; and
    ``angle ADF = angle ABC`` because D lies on BA and DF is parallel to
    BC.

    Returns
    -------
    tuple of sympy.Expr
        ``(beta, alpha)``.
    """
    s = arm_symbols()
    za, xc = s.joints[1], s.joints[2]
    pts = {"A": sp.Matrix([0, -za]), "C": sp.Matrix([xc, 0]), "O": sp.zeros(2, 1)}
    ac_squared = (pts["A"] - pts["C"]).dot(pts["A"] - pts["C"])
    angle_aco = sp.atan(pts["A"][1] / (pts["O"][0] - pts["C"][0]))  # rise of CA over its run
    angle_acb = sp.acos((ac_squared + s.lc ** 2 - s.la ** 2) / (2 * s.lc * sp.sqrt(ac_squared)))
    angle_abc = sp.acos((s.la ** 2 + s.lc ** 2 - ac_squared) / (2 * s.la * s.lc))
    beta = angle_acb - angle_aco
    return beta, beta + angle_abc - sp.pi / 2


@lru_cache(maxsize=None)
def arm_angles_printed():
    """Eqs. 2 and 3 as printed (PAPER.md): ``(beta, alpha)`` in ``za, xc``."""
    s = arm_symbols()
    za, xc = s.joints[1], s.joints[2]
    beta = (sp.acos((za ** 2 + xc ** 2 + s.lc ** 2 - s.la ** 2)
                    / (2 * s.lc * sp.sqrt(za ** 2 + xc ** 2))) - sp.atan(za / xc))
    angle_adf = sp.acos((s.la ** 2 + s.lc ** 2 - za ** 2 - xc ** 2) / (2 * s.la * s.lc))
    alpha = sp.pi / 2 - (sp.pi - beta - angle_adf)
    return beta, alpha


@lru_cache(maxsize=None)
def end_point():
    """F in terms of the pins A, B, C (any link lengths).

    From ``u = (B - A)/la`` and ``v = (C - B)/lc``: ``F = A + (la + lb)/la
    (B - A) + (lc + ld)/lc (C - B)``.

    Returns
    -------
    expression : sympy.Matrix
        F with the pins as symbols ``A_x, A_z, B_x, B_z, C_x, C_z``.
    pin_symbols : dict of str to sympy.Matrix
        The pins' symbols.
    b_coefficient : sympy.Expr
        The weight of B in F, ``lb/la - ld/lc``.
    """
    s = arm_symbols()
    pins = {name: sp.Matrix(sp.symbols(f"{name}_x {name}_z", real=True)) for name in "ABC"}
    a, b, c = pins["A"], pins["B"], pins["C"]
    f = a + (s.la + s.lb) / s.la * (b - a) + (s.lc + s.ld) / s.lc * (c - b)
    coefficient = sp.simplify(sp.diff(f[0], b[0]))
    return f, pins, coefficient


@lru_cache(maxsize=None)
def pantograph_condition():
    """``la ld = lb lc``: the condition under which B drops out of F (an Eq)."""
    s = arm_symbols()
    _, _, coefficient = end_point()
    (solution,) = sp.solve(coefficient, s.ld)
    return sp.Eq(s.la * s.ld, sp.expand(s.la * solution), evaluate=False)


@lru_cache(maxsize=None)
def pantograph_end_point():
    """End point F of the sliders under the pantograph condition.

    ``((1 + lb/la) xc, (lb/la) za)``.

    With ``ld = lb lc / la``, ``F = C + (lb/la)(C - A)``: F moves as the
    pins' motion scaled by ``1 + lb/la`` horizontally and ``lb/la``
    vertically (with A counted downwards), and A, C, F stay collinear.
    """
    s = arm_symbols()
    f, pins, _ = end_point()
    za, xc = s.joints[1], s.joints[2]
    at_pins = {pins["A"][0]: 0, pins["A"][1]: -za, pins["C"][0]: xc, pins["C"][1]: 0}
    (ld,) = sp.solve(pantograph_condition(), s.ld)
    f = f.subs(s.ld, ld).subs(at_pins)
    return sp.simplify(f)


def _bodies():
    """(mass, position in the arm frame) of each point body, and the links' data."""
    s = arm_symbols()
    u, v = _directions()
    pts = points()
    point_masses = [(s.m_vertical, pts["A"]), (s.m_horizontal, pts["C"]), (s.m_end, pts["F"])]
    starts = (pts["A"], pts["B"], pts["C"], pts["D"])
    directions = (u, v, u, v)
    angles = (s.q[1], s.q[2], s.q[1], s.q[2])
    links = []
    for k in range(4):
        links.append((s.mass[k], starts[k] + s.com[k] * directions[k], directions[k], angles[k],
                      s.inertia[k], s.axial[k]))
    return point_masses, links


@lru_cache(maxsize=None)
def kinetic_energy():
    """Kinetic energy ``T(q, qd)`` of the robot turning with the waist.

    Point bodies at radius ``x`` and height ``z`` of the arm plane move with
    ``x_d^2 + x^2 theta_d^2 + z_d^2``; a link turns in the plane at the rate
    of its angle (``alpha_d`` or ``beta_d``, inertia ``J``) and about the
    vertical at ``theta_d`` with the inertia ``Jx cos^2(gamma) + J
    sin^2(gamma)`` of its tilt ``gamma`` from the vertical (no products of
    inertia: the links are symmetric about the arm plane, so the two
    rotations do not couple); gripper and payload turn at ``theta_d + psi_d``.
    """
    s = arm_symbols()
    theta_d, psi_d = s.qd[0], s.qd[3]
    qd = sp.Matrix(s.qd)
    point_masses, links = _bodies()
    total = s.J_turntable * theta_d ** 2 + s.J_end * (theta_d + psi_d) ** 2
    for mass, position in point_masses + [(link[0], link[1]) for link in links]:
        rate = position.jacobian(sp.Matrix(s.q)) * qd
        total += mass * (rate[0] ** 2 + position[0] ** 2 * theta_d ** 2 + rate[1] ** 2)
    for _, _, direction, angle, inertia, axial in links:
        cos_tilt = direction[1]  # the link direction's vertical component
        angle_rate = s.qd[s.q.index(angle)]
        about_vertical = axial * cos_tilt ** 2 + inertia * (1 - cos_tilt ** 2)
        total += inertia * angle_rate ** 2 + about_vertical * theta_d ** 2
    return sp.expand(total / 2)


@lru_cache(maxsize=None)
def potential_energy():
    """Potential energy ``V(q) = g * sum(m z)`` (z up in the arm frame)."""
    s = arm_symbols()
    point_masses, links = _bodies()
    return s.g * sum(mass * position[1] for mass, position in point_masses + [(link[0], link[1]) for link in links])


@lru_cache(maxsize=None)
def mass_matrix():
    """``D(q)`` of eq. 4, the Hessian of T in ``qd``.

    A symmetric 4 x 4 Matrix.
    """
    s = arm_symbols()
    return sp.hessian(kinetic_energy(), s.qd).applyfunc(sp.expand)


@lru_cache(maxsize=None)
def velocity_terms():
    """``h(q, qd)`` of eq. 4: centrifugal and Coriolis terms, a 4 x 1 Matrix.

    ``h = d/dt(dT/dqd) - dT/dq - D qdd``: the Jacobian of the momenta
    ``D qd`` in ``q``, times ``qd``, minus ``dT/dq``.
    """
    s = arm_symbols()
    q, qd = sp.Matrix(s.q), sp.Matrix(s.qd)
    momenta = mass_matrix() * qd
    h = momenta.jacobian(q) * qd - sp.Matrix([sp.diff(kinetic_energy(), x) for x in s.q])
    return h.applyfunc(lambda entry: sp.expand(entry))


@lru_cache(maxsize=None)
def gravity_vector():
    """``G(q) = dV/dq`` of eq. 4, a 4 x 1 Matrix."""
    s = arm_symbols()
    return sp.Matrix([sp.diff(potential_energy(), x) for x in s.q])


@lru_cache(maxsize=None)
def generalized_forces():
    """``Q = D(q) qdd + h(q, qd) + G(q)``, eq. 4.

    In ``q = (theta, alpha, beta, psi)``.
    """
    s = arm_symbols()
    return mass_matrix() * sp.Matrix(s.qdd) + velocity_terms() + gravity_vector()


@lru_cache(maxsize=None)
def lagrange_equations():
    """Eq. 1 applied literally: ``d/dt(dL/dqd) - dL/dq`` with ``L = T - V``.

    The time derivative is taken by the chain rule through ``q`` and
    ``qd``; the result equals :func:`generalized_forces` identically
    (tests expand the difference to zero).
    """
    s = arm_symbols()
    lagrangian = kinetic_energy() - potential_energy()
    rows = []
    for i in range(4):
        momentum = sp.diff(lagrangian, s.qd[i])
        rate = sum(sp.diff(momentum, s.q[j]) * s.qd[j] + sp.diff(momentum, s.qd[j]) * s.qdd[j]
                   for j in range(4))
        rows.append(rate - sp.diff(lagrangian, s.q[i]))
    return sp.Matrix(rows)


@lru_cache(maxsize=None)
def equation_5():
    """Eq. 5 reconstructed: the explicit entries of ``D``, ``h`` and ``G``.

    Returns
    -------
    dict of str to sympy.Expr
        ``"D11", "D12", "D22", "h1", "h2", "G1", "G2"`` for the arm's
        plane (index 1 = alpha, 2 = beta, waist at rest), and the waist's
        ``"D00"``, ``"D03"``, ``"D33"``, ``"h0"``; each collected on the
        products of rates and of sines and cosines, whose coefficients are
        the lumped mass and inertia constants.  Every other entry of ``D``
        is zero.
    """
    s = arm_symbols()
    matrix, h, gravity = mass_matrix(), velocity_terms(), gravity_vector()
    at_rest_waist = {s.qd[0]: 0, s.qd[3]: 0}
    variables = [sp.sin(s.q[1]), sp.cos(s.q[1]), sp.sin(s.q[2]), sp.cos(s.q[2])] + list(s.qd)

    def tidy(entry):
        poly = sp.Poly(sp.expand(entry), *variables)
        return sp.Add(*(sp.factor_terms(coefficient) * sp.Mul(*(v ** e for v, e in zip(variables, powers, strict=True)))
                        for powers, coefficient in poly.terms()))

    entries = {"D11": matrix[1, 1], "D12": matrix[1, 2], "D22": matrix[2, 2],
               "h1": h[1].subs(at_rest_waist), "h2": h[2].subs(at_rest_waist),
               "G1": gravity[1], "G2": gravity[2],
               "D00": matrix[0, 0], "D03": matrix[0, 3], "D33": matrix[3, 3], "h0": h[0]}
    return {name: tidy(entry) for name, entry in entries.items()}


@lru_cache(maxsize=None)
def waist_inertia():
    """Inertia of the turning parts about the waist axis, ``D00 - J_e``.

    In ``alpha, beta``.

    Turntable, carriages, links (their centres' radius and their tilt) and
    the masses at F; without the gripper and payload's inertia about F's
    own axis, which the gripper joint turns too (``D03 = D33 = J_e``).
    """
    s = arm_symbols()
    return sp.expand(mass_matrix()[0, 0] - s.J_end)


@lru_cache(maxsize=None)
def waist_coupling():
    """The coupling of the waist with the arm.

    Zero in ``D``, present in ``h``.

    Returns
    -------
    dict of str to sympy.Expr
        ``"waist"``: the waist's Coriolis torque ``(dI/dalpha alpha_d +
        dI/dbeta beta_d) theta_d``; ``"alpha"``, ``"beta"``: the centrifugal
        generalized forces ``-1/2 dI/dq theta_d^2`` on the arm, with ``I`` =
        :func:`waist_inertia`.
    """
    s = arm_symbols()
    inertia = waist_inertia()
    theta_d = s.qd[0]
    return {"waist": sp.expand((sp.diff(inertia, s.q[1]) * s.qd[1]
                                + sp.diff(inertia, s.q[2]) * s.qd[2]) * theta_d),
            "alpha": sp.expand(-sp.diff(inertia, s.q[1]) * theta_d ** 2 / 2),
            "beta": sp.expand(-sp.diff(inertia, s.q[2]) * theta_d ** 2 / 2)}


@lru_cache(maxsize=None)
def arm_angle_jacobian():
    """Jacobian of eqs. 2-3, ``d(alpha, beta)/d(za, xc)``.

    A 2 x 2 Matrix in ``za, xc``.
    """
    s = arm_symbols()
    beta, alpha = arm_angles()
    return sp.Matrix([alpha, beta]).jacobian(sp.Matrix([s.joints[1], s.joints[2]]))


@lru_cache(maxsize=None)
def joint_forces():
    """Generalized forces in the joint coordinates ``(theta, za, xc, psi)``.

    The arm's angles, rates and accelerations become functions of the
    sliders through eqs. 2-3 (``alpha_d = K sd``, ``alpha_dd = K sdd +
    dK/dt sd`` with K = :func:`arm_angle_jacobian`); by virtual work the
    slider forces are ``K^T (Q_alpha, Q_beta)``; the waist and gripper
    torques are the ``theta`` and ``psi`` rows of eq. 4.

    Returns
    -------
    sympy.Matrix
        4 x 1 in ``joints, joints_d, joints_dd`` and the parameters:
        torque [N m], force [N], force [N], torque [N m].
    """
    s = arm_symbols()
    sliders = sp.Matrix([s.joints[1], s.joints[2]])
    sliders_d = sp.Matrix([s.joints_d[1], s.joints_d[2]])
    sliders_dd = sp.Matrix([s.joints_dd[1], s.joints_dd[2]])
    beta, alpha = arm_angles()
    jacobian = arm_angle_jacobian()
    rates = jacobian * sliders_d
    jacobian_rate = sum((jacobian.diff(sliders[j]) * sliders_d[j] for j in range(2)), sp.zeros(2, 2))
    accelerations = jacobian * sliders_dd + jacobian_rate * sliders_d
    substitution = {s.q[1]: alpha, s.q[2]: beta, s.qd[1]: rates[0], s.qd[2]: rates[1],
                    s.qdd[1]: accelerations[0], s.qdd[2]: accelerations[1]}
    forces = generalized_forces().xreplace(substitution)
    slider_forces = jacobian.T * sp.Matrix([forces[1], forces[2]])
    return sp.Matrix([forces[0], slider_forces[0], slider_forces[1], forces[3]])


@lru_cache(maxsize=None)
def motor_torques():
    """Motor torques of the four axes through their transmissions.

    ``tau_i = (Jm_i + Jt_i) N_i qdd_i + b_i N_i qd_i + tauc_i sign(qd_i) +
    Q_i / N_i * e_i`` with ``Q`` = :func:`joint_forces` and ``e_i = 1/eta_i``
    while ``Q_i qd_i >= 0`` (the motor drives), else ``eta_i``; ``N_i`` is
    the reducer ratio for the waist and gripper, ``2 pi n / lead`` for the
    ball-screw sliders (:attr:`optaccel.parameters.Transmission.ratio`).

    Returns
    -------
    sympy.Matrix
        4 x 1 [N m].
    """
    s = arm_symbols()
    forces = joint_forces()
    rows = []
    for i in range(4):
        n, eta = s.ratio[i], s.efficiency[i]
        qd, qdd = s.joints_d[i], s.joints_dd[i]
        factor = sp.Piecewise((1 / eta, forces[i] * qd >= 0), (eta, True))
        rows.append((s.rotor[i] + s.transmission[i]) * n * qdd + s.viscous[i] * n * qd
                    + s.coulomb[i] * sp.sign(qd) + forces[i] / n * factor)
    return sp.Matrix(rows)


def numeric_values(params):
    """Values of the parameter symbols for a parameter set.

    Parameters
    ----------
    params : optaccel.parameters.RobotParameters

    Returns
    -------
    dict of sympy.Symbol to float
        Every symbol of :class:`ArmSymbols` except the coordinates.
    """
    s = arm_symbols()
    g, b = params.geometry, params.bodies
    links = (b.big_arm, b.link_bc, b.link_ce, b.forearm)
    values = {s.la: g.la, s.lb: g.lb, s.lc: g.lc, s.ld: g.ld, s.g: params.gravity_m_s2,
              s.m_vertical: b.vertical_carriage_mass_kg, s.m_horizontal: b.horizontal_carriage_mass_kg,
              s.m_end: b.end_mass_kg, s.J_end: b.end_inertia_kgm2,
              s.J_turntable: b.turntable_inertia_kgm2}
    for k, link in enumerate(links):
        values.update({s.mass[k]: link.mass_kg, s.com[k]: link.com_distance_m,
                       s.inertia[k]: link.inertia_kgm2, s.axial[k]: link.axial_inertia_kgm2})
    for i, axis in enumerate(params.axes):
        values.update({s.ratio[i]: axis.transmission.ratio, s.efficiency[i]: axis.transmission.efficiency,
                       s.rotor[i]: axis.motor.rotor_inertia_kgm2,
                       s.transmission[i]: axis.transmission.inertia_kgm2,
                       s.viscous[i]: axis.friction.viscous_nm_s_per_rad,
                       s.coulomb[i]: axis.friction.coulomb_nm})
    return values
