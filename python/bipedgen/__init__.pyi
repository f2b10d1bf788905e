# Type stubs of bipedgen (the compiled _bipedgen): names and types for editors and type checkers.
# python/tests/test_stubs.py checks that every name here exists in the module and vice versa.
import os
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import models as models

class InputError(ValueError): ...

class Parameters:
    """The robot's parameters by the paper's symbols (SI units), checked by the runtime's reader."""

    @property
    def file(self) -> str: ...
    @property
    def values(self) -> dict[str, float]: ...
    def __getitem__(self, name: str) -> float: ...

class StepSolution:
    """The optimizer's variables and multipliers at a solved step (a step's 'solution'): optimize(start=...)."""

ParamsLike = Union[None, str, os.PathLike[str], Mapping[str, float], Parameters]
GaitLike = Union[None, str, os.PathLike[str], Mapping[str, Any]]
ProblemLike = Union[None, str, os.PathLike[str], Mapping[str, Any]]
CompassParamsLike = Union[None, str, os.PathLike[str], Mapping[str, float]]
GuessLike = Union[None, str, os.PathLike[str], Mapping[str, Any]]
Columns = dict[str, npt.NDArray[Any]]
PlanLike = Union[str, os.PathLike[str], Mapping[str, Any]]

parameter_names: list[str]
parameter_kinds: list[str]
bundled_robot: str
bundled_gait: str
bundled_problem: str
has_mujoco: bool

def load_parameters(source: ParamsLike = None) -> Parameters: ...
def plan_gait(params: ParamsLike = None, gait: GaitLike = None) -> Columns: ...
def gait_summary(params: ParamsLike = None, gait: GaitLike = None) -> dict[str, Any]: ...
def optimize(
    problem: ProblemLike = None,
    robot: str = "paper_biped",
    params: ParamsLike = None,
    gait: GaitLike = None,
    from_scripted: bool = False,
    start: Union[None, Mapping[str, Any], StepSolution] = None,
) -> tuple[dict[str, Any], dict[str, Any]]: ...
def passive(slope: float, params: CompassParamsLike = None, guess: GuessLike = None) -> tuple[Columns, dict[str, Any]]: ...
def simulate(
    params: ParamsLike = None,
    gait: GaitLike = None,
    steps: int = 10,
    controller: str = "mujoco",
    true_params: ParamsLike = None,
    push: Optional[Sequence[float]] = None,
    bandwidth: Optional[float] = None,
    timestep: Optional[float] = None,
    out: Optional[str] = None,
    video: Optional[str] = None,
    plan: Optional[PlanLike] = None,
    split: Optional[str] = None,
) -> dict[str, Any]: ...
def verify(model: Optional[str] = None, printed: Optional[str] = None) -> list[dict[str, Any]]: ...
