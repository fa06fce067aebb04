"""Type stub of the uavsim module (src/python; docs/python.md). Copied beside the module into
build/python by the build; tests/python/test_stub.py checks it names what the module has."""

import os
from typing import Any, Mapping, Sequence, SupportsFloat, SupportsIndex

import numpy as np
import numpy.typing as npt

__version__: str

_Path = str | bytes | os.PathLike[str] | os.PathLike[bytes]

class ScenarioError(ValueError):
    """A scenario with problems; each one line 'SOURCE: JSON.PATH: what is wrong'."""

    problems: list[str]

class Scenario:
    """A loaded and validated scenario (docs/scenario-format.md); read-only."""

    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> Scenario:
        """Raises TypeError, ScenarioError (with JSON paths), KeyboardInterrupt."""
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def start_km(self) -> tuple[float, float]: ...
    @property
    def k(self) -> float: ...
    @property
    def method(self) -> str: ...
    @property
    def geo_origin_deg(self) -> tuple[float, float] | None: ...
    @property
    def is_team(self) -> bool: ...
    @property
    def uavs(self) -> list[dict[str, Any]]:
        """[{'id', 'start_km', 'speed_km_s', 'max_turn_deg_per_km', 'hit_radius_km', ...}, ...]"""
    @property
    def radars(self) -> list[dict[str, Any]]:
        """[{'id', 'position_km', 'kill_radius_km', 'gain_km4'}, ...]"""
    @property
    def sams(self) -> list[dict[str, Any]]:
        """[{'id', 'position_km', 'relative_height_km', 'gain', 'range_km'}, ...]"""
    @property
    def targets(self) -> list[dict[str, Any]]:
        """[{'id', 'position_km', 'moves'}, ...]"""

def load_scenario(path: _Path) -> Scenario:
    """Raises TypeError, ScenarioError, KeyboardInterrupt."""

def plan(
    scenario: Scenario,
    target: SupportsIndex | str = 1,
    method: str | None = None,
    k: SupportsFloat | None = None,
) -> dict[str, Any]:
    """Raises TypeError, ValueError, KeyboardInterrupt."""

def methods() -> list[dict[str, str]]:
    """[{'name', 'description', 'settings_key'}, ...] in registry order."""

class World:
    """A lone UAV's mission, or a team's when the scenario is one (is_team). A member of the
    other kind (uav, replans; uavs, allocations, separation) raises AttributeError. One call at
    a time: another thread's call raises RuntimeError 'World is busy in another thread'."""

    def __init__(self, scenario: Scenario) -> None: ...
    def step(self) -> None: ...
    def run(self) -> str:
        """Raises KeyboardInterrupt on Ctrl-C, the steps done kept."""
    def request_weight(self, k: SupportsFloat) -> None:
        """Raises TypeError, ValueError (k NaN or outside [0, 1]), NotImplementedError (a team)."""
    @property
    def is_team(self) -> bool: ...
    @property
    def time(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def done(self) -> bool: ...
    @property
    def outcome(self) -> str: ...
    @property
    def uav(self) -> dict[str, Any]: ...
    @property
    def targets(self) -> list[dict[str, Any]]: ...
    @property
    def replans(self) -> list[dict[str, Any]]: ...
    @property
    def uavs(self) -> list[dict[str, Any]]:
        """A team's: [{'id', 'status', 'status_reason', 'position_km', 'heading_deg',
        'speed_km_s', 'route', 'distance_flown_km'}, ...]"""
    @property
    def allocations(self) -> list[dict[str, Any]]:
        """A team's: allocations.json's list."""
    @property
    def separation(self) -> dict[str, Any]:
        """A team's: {'min_km', 'at_s', 'uavs', 'wanted_km', 'conflicts'}."""
    def summary(self) -> dict[str, Any]: ...
    def track(self, uav: str | None = None) -> np.ndarray:
        """Structured: time_s, x_km, y_km, heading_deg (f8), target (str), plan_id (i4). A
        team's World needs uav, a UAV's id. Raises TypeError, ValueError."""
    def render(
        self,
        width: SupportsIndex = 1024,
        height: SupportsIndex = 1024,
        hud: bool = True,
        hide: Sequence[str] | str = (),
    ) -> npt.NDArray[np.uint8]:
        """Raises TypeError, ValueError, KeyboardInterrupt."""

def export(
    run_or_world: World | _Path,
    format: str,
    path: _Path,
    *,
    altitude_m: SupportsFloat = 100.0,
    tolerance_m: SupportsFloat = 50.0,
    track: str = "flown",
) -> str:
    """Raises TypeError, ValueError, ScenarioError, OSError, RuntimeError."""

def import_threats(
    path: _Path, origin: tuple[SupportsFloat, SupportsFloat] | Sequence[SupportsFloat] | Scenario
) -> dict[str, list[dict[str, Any]]]:
    """Raises TypeError, ValueError, ScenarioError, KeyboardInterrupt."""
