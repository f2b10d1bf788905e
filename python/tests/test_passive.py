"""passive against `biped passive --slope`: the same summary and samples, guesses from a dict or a file,
the CLI's messages, the GIL released while solving."""
import csv
import json
import subprocess

import numpy as np
import pytest

import bipedgen
from gil_probe import longest_pause


@pytest.fixture(scope="module")
def cli_walk(biped_exe, tmp_path_factory):
    out = tmp_path_factory.mktemp("passive") / "walk3"
    subprocess.run([biped_exe, "passive", "--slope", "3", "--out", str(out)], check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def walk():
    return bipedgen.passive(slope=3)


def test_the_gait_is_that_of_biped_passive(walk, cli_walk):
    trajectory, summary = walk
    assert summary == json.loads((cli_walk / "summary.json").read_text())
    with open(cli_walk / "gait.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(trajectory) == list(rows[0])
    for name, column in trajectory.items():
        np.testing.assert_array_equal(column, [float(r[name]) for r in rows], err_msg=name)  # 17 digits: the same doubles
    assert summary["stable"] and max(summary["eigenvalue_moduli"]) < 1
    assert trajectory["t"][-1] == pytest.approx(summary["step_period"], abs=1e-12)


def test_a_guess_from_a_dict_or_a_summary_file(walk, cli_walk):
    _, summary = walk
    _, from_file = bipedgen.passive(slope=3, guess=cli_walk / "summary.json")
    _, from_dict = bipedgen.passive(slope=3, guess=summary["fixed_point"])
    for other in (from_file, from_dict):
        assert other["fixed_point"] == pytest.approx(summary["fixed_point"], abs=1e-9)
        assert other["newton_iterations"] <= 2  # started at the answer


def test_bad_input_raises_the_cli_message(biped_exe, tmp_path):
    cli = subprocess.run([biped_exe, "passive", "--slope", "50", "--out", str(tmp_path)], capture_output=True, text=True)
    assert cli.returncode == 2
    with pytest.raises(bipedgen.InputError) as raised:
        bipedgen.passive(slope=50)
    assert str(raised.value) in cli.stderr and "[0, 45)" in str(raised.value)
    with pytest.raises(bipedgen.InputError, match="parameters dict"):
        bipedgen.passive(slope=3, params={"m": 5.0})
    with pytest.raises(bipedgen.InputError, match="guess dict"):
        bipedgen.passive(slope=3, guess={"nonsense": 1.0})


def test_solving_releases_the_gil():
    # one gait takes tens of milliseconds; at 0.01 deg Newton needs 10 iterations from the default
    # guess, about 70 ms: long enough against the ticks' millisecond
    duration, pause = longest_pause(lambda: bipedgen.passive(slope=0.01))
    assert duration > 0.03
    assert pause < 0.3 * duration  # with the GIL held: the whole call
