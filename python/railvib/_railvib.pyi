# SPDX-License-Identifier: BSD-3-Clause
# Typed stubs of railvib._railvib (python/src/*.cpp). Units are SI, in the names.
import os
import pathlib
from typing import Any, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import analysis as analysis

_Path = Union[str, os.PathLike[str]]
_F64 = npt.NDArray[np.float64]
_C128 = npt.NDArray[np.complex128]

class Error(Exception):
    """Base of every railvib error."""
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    key: Optional[str]
    reason: Optional[str]

class InputError(Error, ValueError):
    """Bad input: a study key (file, line, column, key) or an argument given in code (file None)."""

class NumericalError(Error, ArithmeticError):
    """A computation failed on valid input."""

class PluginError(Error, ImportError):
    """A plugin could not be found or loaded, or broke its contract."""

class Study:
    """A study file (format 1), read and checked at once."""
    @staticmethod
    def load(path: _Path, overrides: Sequence[str] = ...) -> Study: ...
    @staticmethod
    def parse(text: str, name: str = "<string>", overrides: Sequence[str] = ...) -> Study: ...
    def set(self, key: str, value: Any) -> None: ...
    def to_toml(self) -> str: ...
    @property
    def path(self) -> pathlib.Path: ...
    @property
    def title(self) -> str: ...
    @property
    def overrides(self) -> list[str]: ...
    @property
    def sleepers(self) -> int: ...
    @property
    def receivers_m(self) -> list[float]: ...

class Plugin:
    kind: str
    name: str
    version: str
    summary: str
    path: pathlib.Path

def plugins(study: Optional[Study] = None) -> list[Plugin]: ...

class Receptance:
    frequency_hz: _F64  # (n_f,), Hz
    direct: _C128       # (n_f,), m/N
    cross: _C128        # (n_f,), m/N

def receptance(study: Study, threads: int = 0) -> Receptance: ...

class Vehicle:
    name: str
    model: str
    dofs: int
    total_mass_kg: float
    wheelset_x_m: _F64        # (n_w,), m
    static_load_n: _F64       # (n_w,), N
    mode_frequency_hz: _F64   # (n_modes,), Hz
    mode_damping_ratio: _F64  # (n_modes,)

def vehicle(study: Study) -> Vehicle: ...

class SimulationResult:
    @property
    def time_s(self) -> _F64: ...          # (n_t,), s
    @property
    def ground_forces(self) -> _F64: ...   # (n_t, n_sleepers), N, positive downward
    @property
    def contact_forces(self) -> _F64: ...  # (n_t, n_wheelsets), N
    @property
    def wheel_x_m(self) -> _F64: ...       # (n_t, n_wheelsets), m
    @property
    def steps(self) -> int: ...
    @property
    def static_newton_iterations(self) -> int: ...
    @property
    def speed_m_s(self) -> float: ...
    @property
    def dt_s(self) -> float: ...

def simulate(study: Study) -> SimulationResult: ...

class FreeFieldResult:
    time_s: _F64        # (n_t,), s
    receivers_m: _F64   # (n_receivers,), m
    velocity_m_s: _F64  # (n_receivers, n_t), m/s, upward
    n_fft: int
    coarse_frequencies: int
    coarse_df_hz: float

__version__: str

def free_field(study: Study, result: SimulationResult | _Path, f_max_hz: float = 250.0, impulse_s: float = 2.0,
               threads: int = 0, cache: bool = False, cache_dir: _Path | None = None) -> FreeFieldResult: ...

def read_series(file: _Path) -> dict[str, _F64]: ...

def moving_load(study: Study, speeds_kmh: Sequence[float] | None = None, threads: int = 0) -> dict[str, Any]: ...

def run_study(path: _Path, out_dir: _Path, seeds: int = 0, overrides: Sequence[str] = ..., threads: int = 0,
              plots: bool = True, cache: bool = True) -> dict[str, Any]: ...
