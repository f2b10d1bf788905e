"""The generated models through the module, checked by routes independent of the expressions they return:
energy (T = qd' H qd / 2), finite differences (G = dP/dq; c from Lagrange's equations), the static ZMP
(under the centre of mass), and inverse against forward dynamics."""
import numpy as np
import pytest

import bipedgen
from bipedgen import models

RNG = np.random.default_rng(12)
STEP = 1e-6  # central differences: error ~ STEP^2 * third derivative, rounding ~ 1e-16 / STEP


def state(model):
    q = RNG.uniform(-0.4, 0.4, model.dof)
    qd = RNG.uniform(-1.0, 1.0, model.dof)
    qdd = RNG.uniform(-2.0, 2.0, model.dof)
    return q, qd, qdd


def partial(f, q, i):
    e = np.zeros_like(q)
    e[i] = STEP
    return (f(q + e) - f(q - e)) / (2 * STEP)


# The model file's bodies and their masses (generator/models/paper_biped.yaml)
BODY_MASS = {"shank": "m1", "thigh": "m2", "hipmass": "m", "torso": "m3", "foot": "m0"}

ALL = [getattr(models, name) for name in models.names]


def test_every_generated_model_is_bound_with_its_facts():
    assert models.names == ["stance_torso", "swing", "full_ss", "floating"]
    assert models.floating.coordinate_names == ["base_x", "base_y", "base_pitch", "d1L", "th2L", "th3", "d1R", "th2R"]
    assert models.full_ss.coordinate_names == ["d1L", "th2L", "th3", "d1R", "th2R"]
    assert models.full_ss.constraint_names == ["soleR"]
    assert models.full_ss.has_zmp and not models.swing.has_zmp
    assert not hasattr(models.swing, "x_zmp")
    import bipedgen.models.full_ss as imported

    assert imported is models.full_ss


@pytest.mark.parametrize("model", ALL, ids=models.names)
def test_dynamics_against_energy_and_finite_differences(model):
    k = model.constants(None)
    q, qd, _ = state(model)
    H, c, G = model.dynamics(k, q, qd)
    assert H.shape == (model.dof, model.dof) and c.shape == G.shape == (model.dof,)
    np.testing.assert_allclose(H, H.T, rtol=0, atol=1e-14)
    assert np.all(np.linalg.eigvalsh(H) > 0)
    # T, generated from the centres of mass' velocities, is qd' H qd / 2 (H from Lagrange)
    assert model.T(k, q, qd) == pytest.approx(0.5 * qd @ H @ qd, rel=1e-12)
    # G = dP/dq
    dP = np.array([partial(lambda x: np.array(model.P(k, x)), q, i) for i in range(model.dof)])
    np.testing.assert_allclose(G, dP, rtol=1e-7, atol=1e-7 * np.abs(G).max())
    # Lagrange: c = dH/dt qd - dT/dq with T = qd' H(q) qd / 2
    H_dot = sum(partial(lambda x: model.H(k, x), q, i) * qd[i] for i in range(model.dof))
    dT = np.array([partial(lambda x: np.array(0.5 * qd @ model.H(k, x) @ qd), q, i) for i in range(model.dof)])
    np.testing.assert_allclose(c, H_dot @ qd - dT, rtol=1e-6, atol=1e-6 * np.abs(c).max())
    np.testing.assert_allclose(model.C(k, q, qd) @ qd, c, rtol=1e-12, atol=1e-12 * np.abs(c).max())


@pytest.mark.parametrize("model", ALL, ids=models.names)
def test_inverse_and_forward_dynamics_undo_each_other(model):
    k = model.constants(None)
    q, qd, qdd = state(model)
    tau = model.inverse_dynamics(k, q, qd, qdd)
    H, c, G = model.dynamics(k, q, qd)
    np.testing.assert_allclose(np.linalg.solve(H, tau - c - G), qdd, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(model.forward_dynamics(k, q, qd, tau), qdd, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("model", [models.stance_torso, models.full_ss], ids=["stance_torso", "full_ss"])
def test_the_static_zmp_lies_under_the_centre_of_mass(model):
    k = model.constants(None)
    q, _, _ = state(model)
    rest = np.zeros(model.dof)
    robot = bipedgen.load_parameters()
    masses = np.array([robot[BODY_MASS[name.rstrip("LR")]] for name in model.body_names])
    com_x = masses @ model.com_positions(k, q)[0] / masses.sum()
    assert model.x_zmp(k, q, rest, rest) == pytest.approx(com_x, abs=1e-12)
    assert model.zmp_vertical_force(k, q, rest, rest) == pytest.approx(masses.sum() * 9.81, rel=1e-12)


def test_params_may_be_a_dict_a_path_or_none_with_the_same_result(robot_file, robot_dict):
    q, qd, _ = state(models.full_ss)
    results = [models.full_ss.dynamics(p, q, qd) for p in (None, robot_file, str(robot_file), robot_dict)]
    for H, c, G in results[1:]:
        np.testing.assert_array_equal(H, results[0][0])
        np.testing.assert_array_equal(c, results[0][1])
        np.testing.assert_array_equal(G, results[0][2])


def test_gravity_is_linear_in_the_torso_mass(robot_dict):
    q = np.array([0.0, 0.1, 0.3, 0.0, -0.1])
    G = [models.full_ss.G(dict(robot_dict, m3=m3), q) for m3 in (6.0, 12.0, 18.0)]
    assert not np.allclose(G[0], G[1])
    np.testing.assert_allclose(G[2] - G[1], G[1] - G[0], rtol=1e-12, atol=1e-12)


def test_a_state_of_the_wrong_length_is_a_value_error():
    with pytest.raises(ValueError, match="qd: model full_ss has 5 coordinates"):
        models.full_ss.dynamics(None, np.zeros(5), np.zeros(4))


def test_the_command_line_eval_agrees(biped_exe, robot_file):
    import json
    import subprocess

    q, qd, qdd = [0.01, 0.1, 0.2, -0.02, -0.1], [0.1, -0.2, 0.3, 0.0, 0.1], [1.0, 0.5, -0.5, 0.2, 0.0]
    csv = lambda v: ",".join(repr(x) for x in v)  # noqa: E731
    out = subprocess.run(
        [biped_exe, "eval", "--model", "full_ss", "--params", str(robot_file), "--q", csv(q), "--qd", csv(qd), "--qdd", csv(qdd)],
        check=True, capture_output=True, text=True,
    ).stdout
    cli = json.loads(out)
    H, c, G = models.full_ss.dynamics(None, q, qd)
    np.testing.assert_array_equal(H, np.array(cli["H"]))
    np.testing.assert_array_equal(c, cli["c"])
    np.testing.assert_array_equal(G, cli["G"])
    assert models.full_ss.x_zmp(None, q, qd, qdd) == cli["x_zmp"]


@pytest.mark.parametrize("model", ALL, ids=models.names)
def test_dynamics_batch_equals_dynamics_row_by_row(model):
    # 37 states: packs and a scalar tail whatever the build's vector width
    q = RNG.uniform(-0.6, 0.6, (37, model.dof))
    qd = RNG.uniform(-2.0, 2.0, (37, model.dof))
    H, c, G = model.dynamics_batch(None, q, qd)
    assert H.shape == (37, model.dof, model.dof) and c.shape == G.shape == (37, model.dof)
    k = model.constants(None)
    for s in range(37):
        Hs, cs, Gs = model.dynamics(k, q[s], qd[s])
        np.testing.assert_allclose(H[s], Hs, rtol=0, atol=1e-13 * np.abs(Hs).max())
        np.testing.assert_allclose(c[s], cs, rtol=0, atol=1e-13 * np.abs(cs).max())
        np.testing.assert_allclose(G[s], Gs, rtol=0, atol=1e-13 * np.abs(Gs).max())


def test_dynamics_batch_names_a_bad_shape():
    with pytest.raises(ValueError, match=r"shape \(n, 2\)"):
        models.swing.dynamics_batch(None, np.zeros((4, 3)), np.zeros((4, 3)))
