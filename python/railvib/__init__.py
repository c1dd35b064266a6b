# SPDX-License-Identifier: BSD-3-Clause
"""railvib: railway-induced ground vibration (Kouroussis, Verlinden & Conti 2013).

The library behind the ``railvib`` command, with numpy arrays in and out::

    import railvib
    study = railvib.Study.load("examples/thalys-mevergnies/C.toml")
    study.set("vehicle.speed_kmh", 250)
    run = railvib.simulate(study)            # run.ground_forces: (n_t, n_sleepers), N
    field = railvib.free_field(study, run)   # field.velocity_m_s: (n_receivers, n_t), m/s
    railvib.analysis.kb_f(field.velocity_m_s[0], run.time_s[1] - run.time_s[0]).kb_fmax

Errors are railvib.Error subclasses (InputError with file, line, column and
key; NumericalError; PluginError). See docs/python.md.
"""
from ._railvib import (  # noqa: F401
    Error,
    FreeFieldResult,
    InputError,
    NumericalError,
    Plugin,
    PluginError,
    Receptance,
    SimulationResult,
    Study,
    Vehicle,
    __version__,
    free_field,
    moving_load,
    plugins,
    read_series,
    receptance,
    run_study,
    simulate,
    vehicle,
)
from . import analysis  # noqa: F401

__all__ = [
    "__version__",
    "Error", "InputError", "NumericalError", "PluginError",
    "Study", "Plugin", "Receptance", "Vehicle", "SimulationResult", "FreeFieldResult",
    "plugins", "read_series", "receptance", "vehicle", "simulate", "free_field", "moving_load", "run_study", "analysis",
]
