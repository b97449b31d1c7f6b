"""icub_forcesim: the MuJoCo iCub's sensor streams, ground truth and EOG estimates from Python.

    import icub_forcesim as ifs
    session = ifs.Session(ifs.load_scenario("scenarios/default.yaml", {"duration": 1.0}))
    session.step(500)                        # 500 ticks of 1 ms, in C++
    tau_hat = session.estimates()["joint_torques"]
    tau = session.truth()["joint_torques"]

Every array is float64 (or a numpy structured array), C-contiguous and a copy: a frame read
stays as it was when the session steps on. `Session.describe()` gives the unit, frame and
convention of each array; python/README.md the rest.
"""
from ._core import (Estimator, InputError, Scenario, Session, SimulationError, default_scenario, load_scenario,
                    scenario_from_text, scenario_schema)
from .runs import read_run

InputError.__doc__ = ("A bad scenario, robot configuration, URDF or sensors.yaml: the message names the file, the "
                      "field and what was expected (a ValueError).")
SimulationError.__doc__ = "The simulation diverged, or the simulator refused a push (a RuntimeError)."

__all__ = ["Estimator", "InputError", "Scenario", "Session", "SimulationError", "default_scenario", "load_scenario",
           "read_run", "scenario_from_text", "scenario_schema"]
