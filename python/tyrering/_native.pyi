"""Type stubs of the extension module `tyrering._native` (python/src/lib.rs). The public API
is `tyrering` (python/tyrering/__init__.py); these functions return the reports as the JSON
text of the CLI's `--json`."""

import os
from typing import Any, List, Optional, Sequence, Tuple, Union

__version__: str
DEFAULT_TOML: str

class TyreringError(Exception):
    """Base class of the errors of tyrering."""

class ConfigError(TyreringError):
    """The configuration is invalid (the CLI's exit code 2)."""

    field: Optional[str]
    """The key the error is about (`tyre.inflation_pressure`), when known."""

class InputError(TyreringError):
    """A request is invalid: variant, point spec, frequency grid (the CLI's exit code 2)."""

class SolveError(TyreringError):
    """The computation failed (the CLI's exit code 1)."""

class Config:
    """A tyre model description: the CLI's `--config FILE` plus its `--set` overrides."""

    @staticmethod
    def default() -> "Config":
        """The embedded default: the paper's 205/55R16 at 2.2e5 Pa."""
    @staticmethod
    def from_toml(source: Union[str, "os.PathLike[str]"]) -> "Config":
        """A TOML file (path) or TOML text; validated as `--config` is."""
    def set(self, key: str, value: Any) -> None:
        """One `--set key=value`: validated at once; on error unchanged, ConfigError raised."""
    def get(self, key: str) -> Any:
        """The value of a key (or a section as a dict); None when absent."""
    def copy(self) -> "Config": ...
    def to_toml(self) -> str:
        """The config as TOML, readable again by `Config.from_toml`."""
    @property
    def overrides(self) -> List[str]:
        """The `section.key=value` overrides applied so far, in order."""
    @property
    def source(self) -> str:
        """A path, `<string>`, `<embedded default>` or `<calibrated on VARIANT>`."""
    def plausibility_warnings(self) -> List[str]: ...
    def __eq__(self, other: object) -> bool: ...

_ShapesRaw = Tuple[
    bytes, bytes, List[str], bytes, Optional[bytes], List[str], List[float], List[float],
    List[float], Tuple[int, int, int],
]

def modes(
    cfg: Config,
    variant: str = "full",
    count: int = 80,
    damped: bool = True,
    calibrated: bool = False,
    solver: Optional[str] = None,
    shapes: bool = False,
    exact: str = "auto",
) -> Tuple[str, Optional[str], Optional[_ShapesRaw]]: ...
def frf(
    cfg: Config,
    drives: Sequence[str],
    responses: Sequence[str],
    variant: str = "full",
    kind: str = "mobility",
    fmin: Optional[float] = None,
    fmax: float = 300.0,
    df: float = 0.5,
    method: str = "subspace",
    modes: int = 80,
    compare_variants: bool = False,
    solver: Optional[str] = None,
    exact: str = "auto",
) -> str: ...
def calibrate(
    cfg: Config, variant: str = "full", solver: Optional[str] = None, exact: str = "auto"
) -> Tuple[str, Config]: ...
def ring(cfg: Config, n_max: int = 10, pretension: str = "membrane") -> str: ...
def params(cfg: Config, exact: bool = False) -> str: ...
def wheel(cfg: Config, count: int = 12) -> str: ...
def cavity(cfg: Config, count: int = 10) -> str: ...
def sweep(
    cfg: Config,
    vary: Sequence[str],
    samples: Optional[int] = None,
    seed: int = 1,
    damped: bool = False,
    variant: str = "full",
    count: int = 40,
    f_max: float = 300.0,
    min_mac: float = 0.5,
    frf: Sequence[str] = (),
    solver: Optional[str] = None,
) -> Tuple[str, List[str]]:
    """(the JSON of `sweep --out FILE.json`, the CSV's column names)."""
def sensitivity(
    cfg: Config,
    variant: str = "full",
    f_max: float = 300.0,
    params: Optional[Sequence[str]] = None,
    damped: bool = False,
    method: str = "auto",
    step: float = 1e-3,
    solver: Optional[str] = None,
) -> Tuple[str, List[Tuple[int, int]]]:
    """(report JSON, the 0-based (mode, parameter) pairs of the CSV's rows, in order)."""
