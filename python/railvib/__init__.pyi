# SPDX-License-Identifier: BSD-3-Clause
# Typed stubs of the railvib package (the compiled part is railvib._railvib).
from ._railvib import (
    Error as Error,
    FreeFieldResult as FreeFieldResult,
    InputError as InputError,
    NumericalError as NumericalError,
    Plugin as Plugin,
    PluginError as PluginError,
    Receptance as Receptance,
    SimulationResult as SimulationResult,
    Study as Study,
    Vehicle as Vehicle,
    __version__ as __version__,
    free_field as free_field,
    moving_load as moving_load,
    plugins as plugins,
    read_series as read_series,
    receptance as receptance,
    run_study as run_study,
    simulate as simulate,
    vehicle as vehicle,
)
from . import analysis as analysis

__all__: list[str]
