"""The native module (Rust, PyO3); use the functions of the symmetry package instead."""

from typing import Any, Optional, Sequence

__version__: str
DEFAULT_LAMBDA: float
BATCH_TIME_LIMIT_S: float
SINGLE_TIME_LIMIT_S: float

class OptionError(ValueError): ...
class InvalidGeometry(ValueError): ...

def symmetrize_wkb(
    wkbs: Sequence[Optional[bytes]],
    *,
    lam: float,
    axis: Any,
    hv: Optional[float],
    time_limit: Optional[float],
    paper: bool,
    geographic: bool,
    threads: Optional[int],
    group: str = ...,
) -> list[tuple[Any, ...]]: ...
def detect_exact(
    *,
    wkb: Optional[bytes] = ...,
    points: Optional[Sequence[Sequence[float]]] = ...,
    eps: float = ...,
    axis: Optional[Sequence[float]] = ...,
) -> str: ...
def detect_approx(
    points: Sequence[Sequence[float]],
    *,
    labels: Optional[Sequence[str]] = ...,
    eps: Optional[float] = ...,
    max_groupings: int = ...,
    time_limit: Optional[float] = ...,
) -> str: ...
