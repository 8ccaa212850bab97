"""Symmetrize building footprints and detect symmetry, from shapely and geopandas.

The same engine as the ``sym`` command line (Rust, ``symcore``): each polygon is made
mirror symmetric about the best axis by pairing its edges (a branch-and-bound over edge
pairings, Eq. 8 of the paper, with a tolerance weight ``lam``), or kept as it is when that
is not possible.

- :func:`symmetrize` — one geometry; raises :class:`InvalidGeometry` for bad input.
- :func:`symmetrize_many` — many geometries, in parallel with the GIL released; a bad
  geometry gets a status (``Result.ok`` is false), never an exception.
- :func:`symmetry.geopandas.symmetrize` — a GeoDataFrame in, geometry replaced and
  ``sym_*`` columns added.
- :func:`detect_exact`, :func:`detect_approx` — symmetry groups of shapes and point sets.

Statuses (``Result.status``, the ``sym_status`` column) are those of ``sym symmetrize``:
``optimal`` and ``feasible`` (symmetrized); ``time_limit``, ``node_limit``, ``no_solution``,
``invalid_output`` (the search gave no usable answer: the input is kept);
``invalid_geometry`` (non-finite coordinates, too few vertices, a self-intersecting
polygon), ``empty``, ``unsupported`` (a point or line), ``unreadable`` (input refused, kept).
"""

from __future__ import annotations

import json
from typing import Any, Iterable, Optional, Sequence, Union

import shapely
from shapely.geometry.base import BaseGeometry

from . import _symmetry
from ._symmetry import (
    BATCH_TIME_LIMIT_S,
    DEFAULT_LAMBDA,
    SINGLE_TIME_LIMIT_S,
    InvalidGeometry,
    OptionError,
)

__version__ = _symmetry.__version__
__all__ = [
    "Result",
    "symmetrize",
    "symmetrize_many",
    "detect_exact",
    "detect_approx",
    "InvalidGeometry",
    "OptionError",
    "DEFAULT_LAMBDA",
    "BATCH_TIME_LIMIT_S",
    "SINGLE_TIME_LIMIT_S",
    "SUCCESS",
]

#: The statuses of a symmetrized geometry.
SUCCESS = frozenset({"optimal", "feasible"})
#: Statuses that mean the input itself was refused (``symmetrize`` raises for these).
_REFUSED = frozenset({"invalid_geometry", "empty", "unsupported", "unreadable"})


class Result:
    """One geometry's answer.

    Attributes:
        geometry: the symmetrized shapely geometry, or the input itself when ``ok`` is false.
        status: what happened (see the module docs).
        ok: whether the geometry was symmetrized (``status`` is optimal or feasible).
        error: why not, when ``ok`` is false.
        axis_deg: the mirror axis, degrees counter-clockwise from the y axis (north).
        pairs: number of mirrored edge pairs; ``unpaired``: edges in no pair.
        max_move: largest vertex displacement (input units; metres for geographic input).
        valid: whether the output polygon is valid (no crossing edges).
        report: the full report, the JSON of one line of ``sym symmetrize --report`` (parsed
            on first access).
    """

    __slots__ = (
        "geometry",
        "status",
        "error",
        "axis_deg",
        "pairs",
        "unpaired",
        "max_move",
        "valid",
        "_report_json",
        "_report",
    )

    def __init__(self, geometry, row):
        (
            self.status,
            self.error,
            _wkb,
            self.axis_deg,
            self.pairs,
            self.unpaired,
            self.max_move,
            self.valid,
            self._report_json,
        ) = row
        self.geometry = geometry
        self._report = None

    @property
    def ok(self) -> bool:
        return self.status in SUCCESS

    @property
    def report(self) -> dict:
        if self._report is None:
            self._report = json.loads(self._report_json)
        return self._report

    def properties(self) -> dict:
        """The ``sym_*`` values, as ``sym symmetrize`` adds them to a feature."""
        ok = self.ok
        return {
            "sym_status": self.status,
            "sym_axis_deg": self.axis_deg if ok else None,
            "sym_pairs": self.pairs if ok else None,
            "sym_unpaired": self.unpaired if ok else None,
            "sym_max_move": self.max_move if ok else None,
            "sym_valid": self.valid,
            "sym_error": self.error,
        }

    def __repr__(self) -> str:
        if self.ok:
            return (
                f"Result(status={self.status!r}, axis_deg={self.axis_deg:.3f}, "
                f"pairs={self.pairs}, max_move={self.max_move:.4g})"
            )
        return f"Result(status={self.status!r}, error={self.error!r})"


def _as_shapely(geom) -> Optional[BaseGeometry]:
    """A shapely geometry from shapely or anything with ``__geo_interface__`` (None stays)."""
    if geom is None or isinstance(geom, BaseGeometry):
        return geom
    gi = getattr(geom, "__geo_interface__", None)
    if gi is None:
        if isinstance(geom, dict) and "type" in geom:
            gi = geom
        else:
            raise InvalidGeometry(
                f"{type(geom).__name__} is no geometry: give a shapely geometry or an "
                "object with __geo_interface__"
            )
    if isinstance(gi, dict) and gi.get("type") == "Feature":
        gi = gi.get("geometry")
        if gi is None:
            return None
    try:
        return shapely.geometry.shape(gi)
    except Exception as e:  # shapely raises several kinds for malformed mappings
        raise InvalidGeometry(f"unreadable __geo_interface__: {e}") from e


def _wkbs(geoms: Sequence[Optional[BaseGeometry]]) -> list:
    # Vectorised; keeps NaN and empty geometries as they are, so symcore judges them.
    return list(shapely.to_wkb(list(geoms), include_srid=False, flavor="iso"))


def _options(lam, max_move, axis, hv, time_limit, paper, group="D1") -> dict:
    if isinstance(axis, bool):
        raise OptionError(f"option `axis` = {axis!r}: must be \"sweep\", \"y\" or degrees")
    if not isinstance(group, str):
        raise OptionError(f"option `group` = {group!r}: must be \"D1\", \"Ck\", \"Dk\" or \"auto\"")
    return dict(lam=float(lam), max_move=None if max_move is None else float(max_move),
                axis=axis, hv=hv, time_limit=time_limit, paper=bool(paper), group=group)


def _run(shapes, opts, geographic, threads) -> list:
    rows = _symmetrize_rows(_wkbs(shapes), opts, geographic, threads)
    # Symmetrized ones back to shapely in one vectorised call; the others keep their input.
    done = [i for i, r in enumerate(rows) if r[2] is not None]
    out = list(shapes)
    if done:
        for i, g in zip(done, shapely.from_wkb([rows[i][2] for i in done])):
            out[i] = g
    return [Result(g, r) for g, r in zip(out, rows)]


def _symmetrize_rows(wkbs, opts, geographic, threads):
    return _symmetry.symmetrize_wkb(wkbs, geographic=bool(geographic), threads=threads, **opts)


def symmetrize(
    geom: Any,
    *,
    lam: float = DEFAULT_LAMBDA,
    max_move: Optional[float] = None,
    axis: Union[str, float] = "sweep",
    hv: Optional[float] = None,
    time_limit: Optional[float] = SINGLE_TIME_LIMIT_S,
    paper: bool = False,
    geographic: bool = False,
    group: str = "D1",
) -> Result:
    """Symmetrizes one polygon or multipolygon.

    Args:
        geom: a shapely Polygon/MultiPolygon, or anything with ``__geo_interface__``.
        lam: tolerance weight λ (squared length, in the normalised frame of radius 100):
            larger pairs more edges and moves vertices farther.
        max_move: no vertex moves farther than this (input units).
        axis: ``"sweep"`` (try axes every 10° and refine the best), ``"y"`` (the vertical
            axis through the enclosing circle's centre) or an angle in degrees.
        hv: keep edges within this many degrees of horizontal/vertical exactly so.
        time_limit: seconds for the whole search; the best answer so far is kept, with
            status ``time_limit`` if none was proven (``None``: no limit).
        paper: the paper's exact formulation (raw coordinates, f32 frame, its ranking).
        geographic: coordinates are longitude/latitude degrees: solved in a local metric
            frame, so ``max_move`` and ``Result.max_move`` are metres.
        group: the output's symmetry group: ``"D1"`` (one mirror), ``"Ck"`` (k-fold
            rotation), ``"Dk"`` (k mirrors) or ``"auto"``; the report then has ``group``,
            ``center``, ``axes`` and ``orbits``.

    Returns:
        A :class:`Result`; when the search gives no usable answer (``time_limit``,
        ``invalid_output``, ...) its ``geometry`` is the input and ``ok`` is false.

    Raises:
        InvalidGeometry: the input is no usable polygon (empty, a point or line, non-finite
            coordinates, crossing edges, unreadable).
        OptionError: an option is out of range (the message names it).
    """
    opts = _options(lam, max_move, axis, hv, time_limit, paper, group)
    shape = _as_shapely(geom)
    r = _run([shape], opts, geographic, None)[0]
    if r.status in _REFUSED:
        raise InvalidGeometry(f"{r.status}: {r.error}")
    return r


def symmetrize_many(
    geoms: Iterable[Any],
    *,
    threads: Optional[int] = None,
    lam: float = DEFAULT_LAMBDA,
    max_move: Optional[float] = None,
    axis: Union[str, float] = "sweep",
    hv: Optional[float] = None,
    time_limit: Optional[float] = BATCH_TIME_LIMIT_S,
    paper: bool = False,
    geographic: bool = False,
    group: str = "D1",
) -> list:
    """Symmetrizes many geometries, each on its own, in parallel with the GIL released.

    The results are in input order and identical on any thread count (each geometry's
    search runs on one thread), the same as :func:`symmetrize` on each and as
    ``sym symmetrize`` on a layer. A bad geometry (None, empty, a point, NaN coordinates,
    self-intersecting) gets its status and message; it never raises.

    Args:
        geoms: shapely geometries (or ``__geo_interface__`` objects, or None).
        threads: worker threads (default: all cores).
        time_limit: seconds per geometry (default 2).
        Other options as in :func:`symmetrize`.

    Returns:
        One :class:`Result` per geometry.

    Raises:
        OptionError: an option is out of range (before any work).
    """
    opts = _options(lam, max_move, axis, hv, time_limit, paper, group)
    shapes = []
    bad = {}
    for i, g in enumerate(geoms):
        try:
            shapes.append(_as_shapely(g))
        except InvalidGeometry as e:
            shapes.append(None)
            bad[i] = (g, str(e))
    results = _run(shapes, opts, geographic, threads)
    for i, (g, msg) in bad.items():
        r = results[i]
        r.geometry, r.status, r.error = g, "unreadable", msg
    return results


def _detect_args(obj):
    if isinstance(obj, BaseGeometry) or hasattr(obj, "__geo_interface__") or (
        isinstance(obj, dict) and "type" in obj
    ):
        shape = _as_shapely(obj)
        if shape is None:
            raise InvalidGeometry("no geometry (None)")
        return {"wkb": shapely.to_wkb(shape, flavor="iso")}
    return {"points": _points(obj)}


def _points(points) -> list:
    try:
        import numpy as np

        arr = np.asarray(points, dtype=float)
    except (TypeError, ValueError) as e:
        raise InvalidGeometry(f"points: {e}") from e
    if arr.ndim != 2 or arr.shape[1] not in (2, 3):
        raise InvalidGeometry(f"points: shape {arr.shape}, expected (n, 2) or (n, 3)")
    return arr.tolist()


def detect_exact(obj: Any, *, eps: float = 1e-3, axis: Optional[Sequence[float]] = None) -> dict:
    """Exact symmetry group of a shape or a point set.

    Args:
        obj: a shapely geometry / ``__geo_interface__`` object (its rings), or points, an
            array-like of shape (n, 2) or (n, 3).
        eps: length tolerance relative to the minimum enclosing circle's radius.
        axis: for 3D points, ``[px, py, pz, dx, dy, dz]``: test only this rotation axis
            (default: the whole point group, e.g. ``Oh`` for a cube).

    Returns:
        The JSON of ``sym detect --exact --json`` as a dict: ``group`` (``name`` such as
        ``"D4"``, ``order``), ``operations``, ``mirror_certificate``, ...

    Raises:
        InvalidGeometry: unreadable or invalid input. OptionError: bad options.
    """
    kw = _detect_args(obj)
    if axis is not None:
        kw["axis"] = [float(a) for a in axis]
    return json.loads(_symmetry.detect_exact(eps=float(eps), **kw))


def detect_approx(
    points: Any,
    labels: Optional[Sequence[Any]] = None,
    *,
    eps: Optional[float] = None,
    max_groupings: int = 32,
    time_limit: Optional[float] = None,
) -> dict:
    """Approximate symmetries of a point set, at every consistent tolerance.

    Args:
        points: array-like of shape (n, 2) or (n, 3).
        labels: one label per point; points with different labels are never mapped onto
            each other (atom types, feature classes).
        eps: a fixed tolerance (absolute length) instead of the automatic levels.
        max_groupings: analyse at most this many consistent groupings.
        time_limit: seconds for the whole analysis.

    Returns:
        The JSON of ``sym detect --approx --json`` as a dict: ``groupings``, each with its
        ``group`` and ``tolerance``, and ``default_grouping``.

    Raises:
        InvalidGeometry: points that are not finite rows of 2 or 3 numbers.
        OptionError: bad options.
    """
    pts = _points(points)
    if labels is not None:
        labels = list(labels)
        if len(labels) != len(pts):
            raise OptionError(
                f"option `labels`: {len(labels)} labels for {len(pts)} points"
            )
        labels = [str(x) for x in labels]
    return json.loads(
        _symmetry.detect_approx(
            pts, labels=labels, eps=eps, max_groupings=int(max_groupings),
            time_limit=time_limit,
        )
    )
