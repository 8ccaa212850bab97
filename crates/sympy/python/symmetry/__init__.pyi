"""Type stubs of the symmetry package (see the module docstring of symmetry/__init__.py)."""

from typing import Any, Iterable, Optional, Sequence, Union

from shapely.geometry.base import BaseGeometry

__version__: str
DEFAULT_LAMBDA: float
BATCH_TIME_LIMIT_S: float
SINGLE_TIME_LIMIT_S: float
SUCCESS: frozenset[str]

class OptionError(ValueError):
    """An option value that is not allowed (the message names the keyword)."""

class InvalidGeometry(ValueError):
    """A geometry that cannot be used (unreadable, empty, no polygon, non-finite, crossing)."""

class Result:
    geometry: Optional[BaseGeometry]
    status: str
    error: Optional[str]
    axis_deg: Optional[float]
    pairs: Optional[int]
    unpaired: Optional[int]
    max_move: Optional[float]
    valid: Optional[bool]
    @property
    def ok(self) -> bool: ...
    @property
    def report(self) -> dict[str, Any]: ...
    def properties(self) -> dict[str, Any]: ...

def symmetrize(
    geom: Any,
    *,
    lam: float = ...,
    max_move: Optional[float] = ...,
    axis: Union[str, float] = ...,
    hv: Optional[float] = ...,
    time_limit: Optional[float] = ...,
    paper: bool = ...,
    geographic: bool = ...,
    group: str = ...,
) -> Result: ...
def symmetrize_many(
    geoms: Iterable[Any],
    *,
    threads: Optional[int] = ...,
    lam: float = ...,
    max_move: Optional[float] = ...,
    axis: Union[str, float] = ...,
    hv: Optional[float] = ...,
    time_limit: Optional[float] = ...,
    paper: bool = ...,
    geographic: bool = ...,
    group: str = ...,
) -> list[Result]: ...
def detect_exact(
    obj: Any, *, eps: float = ..., axis: Optional[Sequence[float]] = ...
) -> dict[str, Any]: ...
def detect_approx(
    points: Any,
    labels: Optional[Sequence[Any]] = ...,
    *,
    eps: Optional[float] = ...,
    max_groupings: int = ...,
    time_limit: Optional[float] = ...,
) -> dict[str, Any]: ...
