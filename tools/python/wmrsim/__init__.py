"""wmrsim: trajectory-tracking testbed for differential-drive robots.

    sc = wmrsim.load_scenario("scenarios/paper_circle.yaml", overrides={"duration": 5.0})
    res = wmrsim.run(sc)                  # the scenario's own controller
    res = wmrsim.run(sc, controller=law)  # law.update(reference, pose) -> (v, w)
    res.status, res.reason, res.metrics, res.log["x"]

or step by step:

    sim = wmrsim.Simulation(sc)
    while sim.advance():                  # to the next control tick
        sim.command(*law.update(sim.reference, sim.pose))
    res = sim.result()

Bad input raises wmrsim.InputError (a ValueError) with the CLI's message
"FILE:LINE:COL: key.path: what is wrong (got X)"; a law that raises ends the run with
wmrsim.ControllerError naming it, the step and the exception.
"""

import json as _json
import os as _os

from ._wmrsim import (  # noqa: F401
    ControllerError,
    InputError,
    Pose,
    Reference,
    Result,
    Scenario,
    Simulation,
    _load_scenario,
    _run,
)

__all__ = ["ControllerError", "InputError", "Pose", "Reference", "Result", "Scenario",
           "Simulation", "load_scenario", "run"]


def load_scenario(path, overrides=None, mode=None):
    """Loads and validates a scenario file.

    overrides: {"dotted.key.path": value}, applied before validation like a sweep's
    `set:` (values are numbers, strings, lists or dicts); mode: "kinematic" or
    "physics" to override the scenario's.
    """
    items = [(str(key), _json.dumps(value)) for key, value in (overrides or {}).items()]
    return _load_scenario(_os.fspath(path), items, mode)


def run(scenario, controller=None, out=None):
    """Runs a scenario; `controller` (an object with update(reference, pose) -> (v, w))
    replaces the scenario's law; `out` also writes log.csv and summary.json there."""
    return _run(scenario, controller, None if out is None else _os.fspath(out))
