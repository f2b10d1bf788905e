"""Shared fixtures: the bundled files and the CLIs the module is compared against (paths from ctest's environment)."""
import os
import pathlib

import pytest

import bipedgen


@pytest.fixture(scope="session")
def robot_file():
    return pathlib.Path(bipedgen.bundled_robot)


@pytest.fixture(scope="session")
def gait_file():
    return pathlib.Path(bipedgen.bundled_gait)


@pytest.fixture(scope="session")
def robot_dict(robot_file):
    return dict(bipedgen.load_parameters(robot_file).values)


def executable(variable):
    path = os.environ.get(variable)
    if not path:
        pytest.skip(f"{variable} is not set (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def biped_exe():
    return executable("BIPEDGEN_BIPED")


@pytest.fixture(scope="session")
def generator_exe():
    return executable("BIPEDGEN_GENERATOR")
