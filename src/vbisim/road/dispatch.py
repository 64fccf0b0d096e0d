"""One entry point from a parameter mapping (a road config) to a :class:`RoadProfile`.

``params["type"]`` selects the source; the other keys (SI, names carry their units) are:

========== ===================================================================================
type       keys (``= default``)
========== ===================================================================================
all        ``name``, ``dx_m`` = 0.05 (sample spacing [m]; for ``file``: resample to it if given)
smooth     (none)
sine       ``amplitude_m``, ``wavelength_m``, ``phase_right_rad`` = 0, ``phase_left_rad`` = 0
ramp       ``height_m``, ``start_m``, ``end_m``, ``sides`` = both
step       ``height_m``, ``position_m``, ``rise_m`` = dx_m, ``sides`` = both
bump       ``height_m``, ``length_m``, ``start_m``, ``sides`` = both
iso8608    ``gd_n0_m3`` or ``iso_class``, ``seed`` = 0, ``waviness`` = 2, ``n_min`` = 0.011,
           ``n_max`` = 2.83 [cycle/m], ``coherence`` = isotropic, ``track_width_m`` = 2.0,
           ``period_m`` = 4096
file       ``path``, ``format`` (csv/erd, default by extension), ``offset_m`` = 0 (added to the
           file's x), ``left_channel``, ``right_channel`` (ERD)
========== ===================================================================================

Keys whose value is ``None`` count as absent; ``description``, ``notes`` and ``source`` are
ignored; any other key is an error naming it (most likely a typo), including Hydra's
instantiation keys (``_target_``, ``_args_`` ...): a road is data, never a recipe for code.

Every profile, whatever its source, is refused if an elevation is not finite or exceeds
:data:`MAX_ELEVATION_M` in magnitude: such a road is a unit or format mistake (mm read as m,
an absolute level instead of a profile), and would otherwise give infinite wheel loads.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from vbisim.road import shapes
from vbisim.road.profile import RoadProfile, grid_size
from vbisim.road.profile_io import ProfileFileError, read_profile
from vbisim.road.reading import MAX_ELEVATION_M
from vbisim.road.roughness import DEFAULT_DX_M, iso8608

COMMON_KEYS = ("type", "name", "dx_m")
IGNORED_KEYS = ("description", "notes", "source")

_REQUIRED = {
    "smooth": (),
    "sine": ("amplitude_m", "wavelength_m"),
    "ramp": ("height_m", "start_m", "end_m"),
    "step": ("height_m", "position_m"),
    "bump": ("height_m", "length_m", "start_m"),
    "iso8608": (),
    "file": ("path",),
}
_OPTIONAL = {
    "smooth": (),
    "sine": ("phase_right_rad", "phase_left_rad"),
    "ramp": ("sides",),
    "step": ("rise_m", "sides"),
    "bump": ("sides",),
    "iso8608": (
        "gd_n0_m3",
        "iso_class",
        "seed",
        "waviness",
        "n_min",
        "n_max",
        "coherence",
        "track_width_m",
        "period_m",
    ),
    "file": ("format", "offset_m", "left_channel", "right_channel"),
}
ROAD_TYPES = tuple(_REQUIRED)
_NUMERIC = {
    "amplitude_m",
    "wavelength_m",
    "phase_right_rad",
    "phase_left_rad",
    "height_m",
    "start_m",
    "end_m",
    "position_m",
    "rise_m",
    "length_m",
    "gd_n0_m3",
    "waviness",
    "n_min",
    "n_max",
    "track_width_m",
    "period_m",
    "offset_m",
}


def road_keys(kind: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """``(required, optional)`` keys of road type ``kind`` (the module table; the common keys
    ``type``, ``name``, ``dx_m`` and the ignored descriptive keys are in neither)."""
    if kind not in _REQUIRED:
        raise ValueError(f"road type must be one of {ROAD_TYPES}, got {kind!r}")
    return tuple(_REQUIRED[kind]), tuple(_OPTIONAL[kind])


def _arguments(kind: str, params: Mapping) -> dict:
    given = {k: v for k, v in params.items() if v is not None and k not in IGNORED_KEYS}
    allowed = set(COMMON_KEYS) | set(_REQUIRED[kind]) | set(_OPTIONAL[kind])
    unknown = sorted(set(given) - allowed)
    if unknown:
        raise ValueError(
            f"road type {kind!r} does not take {unknown}; it takes {sorted(allowed - {'type'})}"
        )
    missing = [k for k in _REQUIRED[kind] if k not in given]
    if missing:
        raise ValueError(f"road type {kind!r} needs {missing}")
    args = {k: v for k, v in given.items() if k not in COMMON_KEYS}
    for k in _NUMERIC & set(args):
        args[k] = float(args[k])
    return args


def make_profile(params: Mapping, x_start: float, x_end: float) -> RoadProfile:
    """Road profile covering [x_start, x_end] [m] described by ``params`` (module table).

    For ``type: file`` the file is shifted by ``offset_m`` (and linearly resampled to
    ``dx_m`` if that is given), after checking that it covers [x_start, x_end]; a file that
    does not raises :class:`ProfileFileError`. Only the part of the file [x_start, x_end]
    needs is kept (``window`` of :func:`vbisim.road.read_csv`): its elevation and slope there
    are those of the whole file (resampled on the whole file's grid), every line of the file
    is checked, and memory follows that part, not the file.
    """
    kind = str(params.get("type", "")).strip().lower()
    if kind not in _REQUIRED:
        raise ValueError(f"road type must be one of {ROAD_TYPES}, got {params.get('type')!r}")
    args = _arguments(kind, params)
    name = params.get("name")
    dx_given = params.get("dx_m")
    dx = DEFAULT_DX_M if dx_given is None else float(dx_given)

    if kind == "file":
        profile = _from_file(args, x_start, x_end, name, None if dx_given is None else dx)
        return check_elevations(profile)
    if kind == "iso8608":
        if "seed" in args:
            args["seed"] = int(args["seed"])
        return check_elevations(iso8608(x_start, x_end, dx=dx, name=name, **args))
    generator = getattr(shapes, kind)
    return check_elevations(generator(x_start, x_end, dx=dx, name=name, **args))


def check_elevations(profile: RoadProfile, limit_m: float = MAX_ELEVATION_M) -> RoadProfile:
    """Return ``profile`` if every elevation is finite and ``|r| <= limit_m`` [m], else raise
    ``ValueError`` naming the first offending sample (a file's own lines are checked, with
    line numbers, when it is read: :mod:`vbisim.road.profile_io`)."""
    for side in ("left", "right"):
        r = getattr(profile, side)
        bad = np.flatnonzero(~(np.abs(r) <= limit_m))
        if bad.size:
            i = int(bad[0])
            raise ValueError(
                f"road elevation {float(r[i]):.6g} m on the {side} track at x = "
                f"{float(profile.x[i]):.6g} m is outside +-{limit_m:g} m"
            )
    return profile


def _from_file(
    args: dict, x_start: float, x_end: float, name: str | None, dx: float | None
) -> RoadProfile:
    path = Path(str(args.pop("path"))).expanduser()
    offset = args.pop("offset_m", 0.0)
    fmt = args.pop("format", None)
    options = {k: args[k] for k in ("left_channel", "right_channel") if k in args}
    if name is not None:
        options["name"] = name
    # in the file's x; a resampled grid needs samples a few of its steps beyond the ends
    margin = 0.0 if dx is None else 4.0 * dx
    options["window"] = (x_start - offset - margin, x_end - offset + margin)
    profile = read_profile(path, format=fmt, **options)
    first, last = (x + offset for x in profile.meta["file_x_m"])
    if offset:
        profile = profile.shifted(offset)
        profile.meta["offset_m"] = offset
    try:
        profile.require(x_start, x_end, what="the run")
    except ValueError as err:
        raise ProfileFileError(
            path,
            f"covers x = {first:.3f} .. {last:.3f} m (after offset_m = "
            f"{offset:g} m) but the run needs {x_start:.3f} .. {x_end:.3f} m",
        ) from err
    return profile if dx is None else _resampled(profile, dx, x_start, x_end)


def _resampled(profile: RoadProfile, dx: float, x_start: float, x_end: float) -> RoadProfile:
    """The part over [x_start, x_end] [m] of the whole file resampled to ``dx``
    (:meth:`RoadProfile.resampled` of the whole file, whose first and last x and steps
    ``profile.meta`` records), from the window of it that ``profile`` holds."""
    meta = profile.meta
    n_file = int(meta["file_rows"])
    offset = float(meta.get("offset_m", 0.0))
    x_min, x_max = (x + offset for x in meta["file_x_m"])
    n, step = grid_size(x_min, x_max, dx)
    mean = (x_max - x_min) / (n_file - 1)
    uniform = max(abs(s - mean) for s in meta["file_step_m"]) <= 1e-6 * mean
    if n == n_file and uniform:
        return profile  # the file is on that grid already (as RoadProfile.resampled)
    i0 = max(0, int(np.floor((x_start - x_min) / step)) - 2)
    i1 = min(n - 1, int(np.ceil((x_end - x_min) / step)) + 2)
    x = np.arange(i0, i1 + 1, dtype=float) * step + x_min  # as numpy.linspace computes it
    if i1 == n - 1:
        x[-1] = x_max
    left, right = (np.interp(x, profile.x, profile.track(s)) for s in ("left", "right"))
    return RoadProfile(x, left, right, profile.name, {**meta, "resampled_dx_m": step})
