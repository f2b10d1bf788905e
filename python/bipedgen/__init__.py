"""bipedgen: the generated dynamics of the paper's 5-DOF planar rolling-foot biped, from Python.

    import bipedgen
    H, c, G = bipedgen.models.full_ss.dynamics(None, q, qd)   # None: the bundled robot
    walk = bipedgen.plan_gait()                               # dict of NumPy columns (gait.csv's)
    summary = bipedgen.simulate(steps=2)                      # the MuJoCo replay
    step, result = bipedgen.optimize()                        # the optimized step (IPOPT), its summary
    replay = bipedgen.simulate(plan=step, steps=2)            # that step replayed in MuJoCo
    trajectory, gait = bipedgen.passive(slope=3.0)            # the compass gait's passive walk
    table = bipedgen.verify()                                 # the paper check, a list of dicts

Parameters and gaits are read by the C++ runtime's own readers: a path, a dict of the file's keys, or
None for the bundled files; bad input raises ValueError naming the file (or dict), the key and the problem.
"""
import sys as _sys

from ._bipedgen import *  # noqa: F401,F403  (the compiled module: every public name)
from ._bipedgen import models

# `import bipedgen.models.full_ss` as well as attribute access
_sys.modules[__name__ + ".models"] = models
for _name in models.names:
    _sys.modules[f"{__name__}.models.{_name}"] = getattr(models, _name)
