"""optimize, then simulate(plan=step), in one process against `biped optimize` + `biped simulate --plan`
on the bundled problem: the same cost to 1e-9, the same step, the same replay summary; nothing written,
the CLI's messages, the GIL released while solving."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest
import yaml

import bipedgen
from gil_probe import longest_pause

PROBLEM = bipedgen.bundled_problem


@pytest.fixture(scope="module")
def optimized(tmp_path_factory):
    here = os.getcwd()
    empty = tmp_path_factory.mktemp("cwd")
    os.chdir(empty)  # IPOPT writes no log: nothing appears in the working directory either
    try:
        step, summary = bipedgen.optimize()
    finally:
        os.chdir(here)
    assert list(empty.iterdir()) == []
    return step, summary


@pytest.fixture(scope="module")
def cli_step(biped_exe, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "brisk"
    subprocess.run([biped_exe, "optimize", "--out", str(out)], check=True, capture_output=True)
    return out


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_the_summary_is_that_of_biped_optimize(optimized, cli_step):
    _, summary = optimized
    cli = json.loads((cli_step / "summary.json").read_text())
    assert list(summary) == list(cli)
    assert abs(summary["cost"] - cli["cost"]) <= 1e-9 * abs(cli["cost"])
    for key, value in cli.items():
        if key == "solve_time_s":  # the clock's
            assert summary[key] > 0
        elif isinstance(value, dict):
            assert summary[key] == pytest.approx(value, rel=1e-9, abs=1e-12), key
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            assert summary[key] == pytest.approx(value, rel=1e-9, abs=1e-12), key
        else:
            assert summary[key] == value, key
    assert summary["iterations"] == cli["iterations"]


def test_the_step_is_gait_csv(optimized, cli_step):
    step, _ = optimized
    rows = read_csv(cli_step / "gait.csv")
    header = list(rows[0])
    assert list(step)[: len(header)] == header
    assert list(step)[len(header):] == ["rear_fx", "rear_fy", "rear_moment", "solution"]
    assert isinstance(step["solution"], bipedgen.StepSolution)
    assert len(step["time"]) == len(rows) == json.loads((cli_step / "summary.json").read_text())["nodes"] + 1
    for name in header:
        if name == "phase":
            assert list(step[name]) == [r[name] for r in rows]
        else:
            np.testing.assert_allclose(step[name], [float(r[name]) for r in rows], rtol=1e-9, atol=1e-9, err_msg=name)
    assert not (cli_step / "double_support.csv").exists()  # the bundled problem: single support only
    assert all(np.all(step[name] == 0) for name in ("rear_fx", "rear_fy", "rear_moment"))


def test_the_forces_in_double_support_are_double_support_csv(biped_exe, tmp_path):
    problem = PROBLEM.replace("optimize.yaml", "optimize_scripted_point.yaml")  # 20 % double support
    step, _ = bipedgen.optimize(problem=problem)
    subprocess.run([biped_exe, "optimize", "--problem", problem, "--out", str(tmp_path)], check=True, capture_output=True)
    forces = read_csv(tmp_path / "double_support.csv")
    assert 0 < len(forces) < len(step["time"])
    for name in ("rear_fx", "rear_fy", "rear_moment"):
        np.testing.assert_allclose(step[name][: len(forces)], [float(r[name]) for r in forces], rtol=1e-9, atol=1e-9, err_msg=name)
        assert np.all(step[name][len(forces):] == 0)  # the rear sole off the ground
    assert step["rear_fy"][0] > 0  # it carries part of the weight at touch-down


@pytest.mark.skipif(not bipedgen.has_mujoco, reason="built without MuJoCo")
def test_the_replay_of_the_step_is_that_of_biped_simulate_plan(optimized, cli_step, biped_exe, tmp_path):
    step, _ = optimized
    replay = bipedgen.simulate(plan=step, steps=2)
    subprocess.run([biped_exe, "simulate", "--plan", str(cli_step), "--steps", "2", "--out", str(tmp_path / "cli")],
                   check=True, capture_output=True)
    cli = json.loads((tmp_path / "cli" / "simulation_summary.json").read_text())
    assert replay == cli
    assert bipedgen.simulate(plan=cli_step, steps=2) == cli  # the directory, as --plan DIR
    assert not replay["planned_torso"]["fell"]


@pytest.mark.skipif(not bipedgen.has_mujoco, reason="built without MuJoCo")
def test_a_plan_missing_a_column_or_failing_the_limits_raises(optimized):
    step, _ = optimized
    with pytest.raises(bipedgen.InputError, match="plan dict: no column 'swing_y'"):
        bipedgen.simulate(plan={k: v for k, v in step.items() if k != "swing_y"}, steps=1)
    backwards = dict(step, swing_x=-step["swing_x"])
    with pytest.raises(bipedgen.InputError, match="plan dict.*swing_x.*behind the stance sole"):
        bipedgen.simulate(plan=backwards, steps=1)
    with pytest.raises(bipedgen.InputError, match="split: 'both'"):
        bipedgen.simulate(plan=step, steps=1, split="both")


def test_bad_problems_raise_the_cli_message(biped_exe, tmp_path):
    bad = dict(yaml.safe_load(open(PROBLEM)), speed=-0.7)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(bad))
    cli = subprocess.run([biped_exe, "optimize", "--problem", str(path), "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert cli.returncode == 2
    with pytest.raises(bipedgen.InputError) as raised:
        bipedgen.optimize(problem=path)
    assert str(raised.value) in cli.stderr
    with pytest.raises(bipedgen.InputError, match="problem dict.*speed"):
        bipedgen.optimize(problem=bad)
    with pytest.raises(bipedgen.InputError, match="robot 'compass_gait': biped optimize solves the step of paper_biped"):
        bipedgen.optimize(robot="compass_gait")


def test_a_problem_dict_solves_as_its_file(optimized):
    _, summary = optimized
    _, again = bipedgen.optimize(problem=yaml.safe_load(open(PROBLEM)))
    assert again["cost"] == pytest.approx(summary["cost"], rel=1e-9)


def test_a_warm_start_from_a_neighbour_reaches_the_same_step_in_fewer_iterations(optimized):
    step, summary = optimized
    problem = yaml.safe_load(open(PROBLEM))
    _, cold = bipedgen.optimize(problem=dict(problem, speed=0.75))
    _, warm = bipedgen.optimize(problem=dict(problem, speed=0.75), start=step)
    assert warm["cost"] == pytest.approx(cold["cost"], rel=1e-6)
    assert warm["iterations"] < cold["iterations"]
    _, again = bipedgen.optimize(problem=dict(problem, speed=0.75), start=step["solution"])
    assert again["cost"] == warm["cost"]
    with pytest.raises(bipedgen.InputError, match="start: a step of 40 nodes, step length 0.4.* cannot warm-start"):
        bipedgen.optimize(problem=dict(problem, step_length=0.3), start=step)
    with pytest.raises(TypeError, match="start: expected a step of bipedgen.optimize"):
        bipedgen.optimize(start=summary)


def test_optimizing_releases_the_gil():
    duration, pause = longest_pause(lambda: bipedgen.optimize())  # about a second of IPOPT
    assert duration > 0.1
    assert pause < 0.2 * duration  # with the GIL held: the whole call
