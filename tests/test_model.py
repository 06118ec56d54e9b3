import numpy as np
import pinocchio as pin
import pytest
from conftest import random_states

from rr4rr_pin import Robot, ShapeError, torques

TOL = 1e-9  # N m, see test_closed_form


def test_affine_map_was_verified_for_the_parallelogram(robot):
    c, g = robot.affine_map
    assert np.abs(c).max() < 1e-14
    assert np.allclose(g, [[0, 0, -1, 0], [0, 0, 1, 0]], atol=1e-14)


def test_auto_and_general_newton_paths_agree(robot):
    q, qd, qdd = random_states(robot.params, 30, seed=31)
    auto = robot.inverse_dynamics(q, qd, qdd)
    newton = robot.inverse_dynamics(q, qd, qdd, method="newton")
    assert np.abs(auto - newton).max() < 1e-11
    for a, b in zip(robot.tree_state(q, qd, qdd), robot.tree_state(q, qd, qdd, method="newton")):
        assert np.abs(a - b).max() < 1e-12


def test_single_sample_shape(robot):
    q, qd, qdd = random_states(robot.params, 2, seed=32)
    assert robot.inverse_dynamics(q[0], qd[0], qdd[0]).shape == (4,)
    assert (
        np.abs(robot.inverse_dynamics(q[0], qd[0], qdd[0]) - robot.inverse_dynamics(q, qd, qdd)[0]).max()
        < 1e-13
    )


def kkt_forward(robot, q_tree, v_tree, tau_tree):
    """Hand-built KKT solve of the constrained forward dynamics (independent of Pinocchio's solver)."""
    model, data = robot.model, robot.data
    m = pin.crba(model, data, q_tree)
    m = np.triu(m) + np.triu(m, 1).T
    b = pin.nle(model, data, q_tree, v_tree)
    jc = robot.closure.jacobian(q_tree)
    gamma = robot.closure.drift(q_tree, v_tree)
    u, sv, _ = np.linalg.svd(jc)
    rows = u[:, sv > 1e-10 * sv[0]].T  # independent constraint directions (drops the zero row)
    jr, gr = rows @ jc, rows @ gamma
    nc = jr.shape[0]
    kkt = np.block([[m, jr.T], [jr, np.zeros((nc, nc))]])
    sol = np.linalg.solve(kkt, np.concatenate([tau_tree - b, -gr]))
    return sol[: model.nv]


def test_inverse_then_forward_through_a_kkt_solve(robot):
    """Torques from the projection, applied at the actuated joints, reproduce the motion."""
    q, qd, qdd = random_states(robot.params, 20, seed=33)
    tau = robot.inverse_dynamics(q, qd, qdd)
    tq, tv, ta = robot.tree_state(q, qd, qdd)
    for i in range(len(q)):
        tau_tree = np.zeros(robot.model.nv)
        tau_tree[robot.actuated_v] = tau[i]
        assert np.abs(kkt_forward(robot, tq[i], tv[i], tau_tree) - ta[i]).max() < 1e-9


def test_inverse_then_pinocchio_constraint_dynamics(robot):
    q, qd, qdd = random_states(robot.params, 20, seed=34)
    tau = robot.inverse_dynamics(q, qd, qdd)
    tq, tv, ta = robot.tree_state(q, qd, qdd)
    model, data = robot.model, robot.model.createData()
    datas = robot.closure.create_datas()
    pin.initConstraintDynamics(model, data, robot.closure.constraint_models, datas)
    settings = pin.ProximalSettings(1e-14, 1e-10, 50)
    for i in range(len(q)):
        tau_tree = np.zeros(model.nv)
        tau_tree[robot.actuated_v] = tau[i]
        acc = pin.constraintDynamics(
            model, data, tq[i], tv[i], tau_tree, robot.closure.constraint_models, datas, settings
        )
        assert np.abs(acc - ta[i]).max() < 1e-9  # the proximal iterations converge to round-off (~1e-11)


def ee_force(robot, q_tree, force_world):
    """fext array putting a world force at E (the origin of the J4 joint frame)."""
    pin.forwardKinematics(robot.model, robot.data, q_tree)
    fext = np.zeros((robot.model.njoints, 6))
    j4 = robot.model.getJointId("J4")
    fext[j4, :3] = robot.data.oMi[j4].rotation.T @ force_world
    return fext


def test_external_force_at_the_end_effector_equals_a_heavier_payload(robot):
    """A downward force dm g at E is, statically, a payload heavier by dm."""
    dm = 0.7
    heavier = Robot(robot.params.with_payload(robot.params.m_p + dm))
    q = random_states(robot.params, 10, seed=35)[0]
    zero = np.zeros_like(q)
    tq = robot.tree_state(q)[0]
    fext = np.stack([ee_force(robot, qi, [0, 0, -dm * robot.params.g]) for qi in tq])
    assert (
        np.abs(
            robot.inverse_dynamics(q, zero, zero, fext=fext) - heavier.inverse_dynamics(q, zero, zero)
        ).max()
        < 1e-12
    )


def test_force_list_and_array_forms_agree(robot):
    q, qd, qdd = random_states(robot.params, 3, seed=36)
    rng = np.random.default_rng(0)
    arr = rng.normal(size=(robot.model.njoints, 6))
    forces = [pin.Force(f) for f in arr]
    a = robot.inverse_dynamics(q, qd, qdd, fext=forces)
    b = robot.inverse_dynamics(q, qd, qdd, fext=np.repeat(arr[None], 3, axis=0))
    assert np.abs(a - b).max() < 1e-13
    assert np.abs(a - torques(robot.params, q, qd, qdd)).max() > 1e-3  # the forces do act


def test_one_force_array_applies_to_every_sample(robot):
    q, qd, qdd = random_states(robot.params, 3, seed=39)
    arr = np.random.default_rng(1).normal(size=(robot.model.njoints, 6))
    once = robot.inverse_dynamics(q, qd, qdd, fext=arr)
    each = robot.inverse_dynamics(q, qd, qdd, fext=np.repeat(arr[None], 3, axis=0))
    assert np.abs(once - each).max() < 1e-13


def test_bad_external_forces(robot):
    q = np.zeros(4)
    with pytest.raises(ShapeError, match=r"fext must have shape \(7, 6\) or \(1, 7, 6\), got \(1, 6, 6\)"):
        robot.inverse_dynamics(q, q, q, fext=np.zeros((1, 6, 6)))
    with pytest.raises(ShapeError, match=r"fext must hold one pin.Force per joint \(7\), got 2"):
        robot.inverse_dynamics(q, q, q, fext=[pin.Force.Zero()] * 2)
    with pytest.raises(ShapeError, match=r"theta_d must have the shape of theta \(1, 4\), got \(2, 4\)"):
        robot.inverse_dynamics(q, np.zeros((2, 4)), q)


def test_unspecified_horizontal_inertias_do_not_change_actuator_torques():
    """The paper gives only vertical moments of L1, L2, L5, L6; the others are free."""
    a, b = Robot(), Robot()
    for name in ("J1", "J2", "P35", "J4"):
        j = b.model.getJointId(name)
        old = b.model.inertias[j]
        inertia = old.inertia.copy()
        inertia[0, 0] *= 7.0
        inertia[1, 1] *= 3.0
        inertia[0, 1] = inertia[1, 0] = 0.1 * inertia[2, 2]
        b.model.inertias[j] = pin.Inertia(old.mass, old.lever, inertia)
    q, qd, qdd = random_states(a.params, 200, seed=37)
    assert np.abs(a.inverse_dynamics(q, qd, qdd) - b.inverse_dynamics(q, qd, qdd)).max() < 1e-12


def test_actuated_coordinates_round_trip(robot):
    q = random_states(robot.params, 5, seed=38)[0]
    assert np.array_equal(robot.actuated_coordinates(robot.tree_state(q)[0]), q)
