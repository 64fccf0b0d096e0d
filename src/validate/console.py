"""What a single run shows its user: staged progress while it works, a summary when it ends.

Progress: :class:`Progress` writes one line when a stage starts ("building models ...",
"simulating 10371 steps ...") and, while a stage lasts, one line every ``every_s`` seconds
with the time spent so far, so a long run (a bridge's first eigen-analysis, the first run's
kernel compilation) says what it is doing within a second or two of starting. The simulation
itself is one call into a compiled kernel that cannot report from inside; the stage line
gives its size (steps, modes) instead of a bar. The lines go through the ``validate`` logger,
so they reach the console (stdout: standard error is kept for warnings and the one-line
error of bad input) and the run's ``app.log`` alike (``conf/hydra/job_logging/vbisim.yaml``).

Summary: :func:`summary_lines` (wheel loads, DIF per girder, lift-off) and
:func:`tracking_lines` (the MLflow run id, the ``mlflow ui`` command that opens the store and
the experiment's runs page). No MLflow import here, and no reading of its store: the caller
passes the experiment id the tracking layer already knows. Every command printed for a user
to paste has its arguments shell-quoted (``shlex.quote``): a store path with a space or a
``;`` pastes as one argument.
"""

from __future__ import annotations

import contextlib
import logging
import math
import shlex
import threading
import time
from collections.abc import Iterator, Mapping

log = logging.getLogger("validate")

#: Host and port of the ``mlflow ui`` command the summary prints.
UI_HOST, UI_PORT = "127.0.0.1", 5000


class ConsoleFormatter(logging.Formatter):
    """Plain messages; warnings and errors prefixed ``warning:`` / ``error:``."""

    def format(self, record: logging.LogRecord) -> str:
        text = super().format(record)
        if record.levelno >= logging.ERROR:
            return f"error: {text}"
        if record.levelno >= logging.WARNING:
            return f"warning: {text}"
        return text


class BelowWarning(logging.Filter):
    """Pass records below WARNING (the stdout handler; warnings go to stderr)."""

    def filter(self, record: logging.LogRecord) -> bool:
        return record.levelno < logging.WARNING


class Progress:
    """Stage lines and periodic "still working" lines of a single run.

    Parameters
    ----------
    every_s : float
        Seconds between two lines while one stage lasts [s].
    logger : logging.Logger, optional
        Where the lines go (default the ``validate`` logger).
    enabled : bool
        False: no lines at all (a multirun's jobs, whose sweep prints a line per job).
    """

    def __init__(
        self, every_s: float = 5.0, logger: logging.Logger | None = None, enabled: bool = True
    ):
        self.every_s = float(every_s)
        self.log = logger or log
        self.enabled = bool(enabled)
        self.t0 = time.perf_counter()

    def elapsed(self) -> float:
        """Seconds since this object was made [s]."""
        return time.perf_counter() - self.t0

    def note(self, text: str) -> None:
        """One line, now."""
        if self.enabled:
            self.log.info("%s", text)

    @contextlib.contextmanager
    def stage(self, text: str) -> Iterator[None]:
        """``with progress.stage("simulating ..."):`` one line now, then one every
        :attr:`every_s` seconds until the block ends."""
        if not self.enabled:
            yield
            return
        self.log.info("%s ...", text)
        done = threading.Event()
        started = time.perf_counter()
        short = text.split(" (", 1)[0]

        def tick() -> None:
            while not done.wait(self.every_s):
                self.log.info("  ... %s: %.0f s so far", short, time.perf_counter() - started)

        ticker = threading.Thread(target=tick, name="vbisim-progress", daemon=True)
        ticker.start()
        try:
            yield
        finally:
            done.set()
            ticker.join()


def _number(value, fmt: str, missing: str = "-") -> str:
    try:
        number = float(value)
    except (TypeError, ValueError):
        return missing
    return format(number, fmt) if math.isfinite(number) else missing


def describe(cfg: Mapping) -> str:
    """What the run is: vehicle, road (and seed), bridge or rigid surface, speed."""
    road = cfg.get("road") or {}
    seed = f" (seed {road['seed']})" if road.get("seed") is not None else ""
    bridge = cfg.get("bridge") or {}
    where = (
        "a rigid surface"
        if bridge.get("model") == "rigid"
        else f"bridge {bridge.get('name') or bridge.get('model')}"
    )
    vehicle = (cfg.get("vehicle") or {}).get("name") or (cfg.get("vehicle") or {}).get("model")
    return (
        f"{vehicle} on road {road.get('name') or road.get('type')}{seed}, {where}, "
        f"{float(cfg.get('speed_kmh', math.nan)):g} km/h"
    )


def summary_lines(cfg: Mapping, summary: Mapping, wheel_ids, girder_ids) -> list[str]:
    """The end-of-run summary: a wheel table, DIF per girder, lift-off.

    A run whose wheel loads do not vary (a smooth road on a rigid surface) says so and what
    to change, instead of printing zero RMS values and undefined dominant frequencies.
    """
    lines = ["wheel  static kN   rms kN  max kN  min kN  dominant Hz"]
    for wid in wheel_ids:
        lines.append(
            f"{wid:<5} {_number(summary.get(f'static_kN.{wid}'), '9.2f'):>9} "
            f"{_number(summary.get(f'rms_kN.{wid}'), '8.3f'):>8} "
            f"{_number(summary.get(f'max_kN.{wid}'), '7.2f'):>7} "
            f"{_number(summary.get(f'min_kN.{wid}'), '7.2f'):>7} "
            f"{_number(summary.get(f'domfreq_hz.{wid}'), '12.2f'):>12}"
        )
    rms = [summary.get(f"rms_kN.{w}") for w in wheel_ids]
    if all(_number(v, "g", "0") in ("0", "-0") for v in rms):
        bridge = (cfg.get("bridge") or {}).get("model")
        lines.append(
            "no dynamic wheel load: the wheel loads stay static"
            + (
                " (a smooth road on a rigid surface); for a dynamic response choose a rough "
                "road (road=scr, road=iso8608 road.iso_class=B) or a bridge "
                "(bridge=pc_18m, bridge=umeda_steel_40m)"
                if bridge == "rigid"
                else ""
            )
        )
    if girder_ids:
        difs = "  ".join(f"{g} {_number(summary.get(f'dif.{g}'), '.3f')}" for g in girder_ids)
        lines.append(f"DIF per girder: {difs}")
        if summary.get("dif_external.max") is not None:
            lines.append(
                f"DIF max external {_number(summary.get('dif_external.max'), '.3f')}, "
                f"internal {_number(summary.get('dif_internal.max'), '.3f')}"
            )
    else:
        lines.append("DIF: none (no bridge: the vehicle runs on a rigid surface)")
    liftoff = summary.get("liftoff")
    if liftoff is not None:
        lines.append(
            "lift-off: YES, a wheel load reached zero (the linear contact is not valid there)"
            if float(liftoff) > 0
            else "lift-off: none (every wheel load stayed positive)"
        )
    return lines


def runs_page(experiment: str | None, base: str = f"http://{UI_HOST}:{UI_PORT}") -> str:
    """The MLflow UI's runs page of an experiment (``<base>/#/experiments/<id>/runs``)."""
    return f"{base}/#/experiments/{experiment if experiment is not None else '<id>'}/runs"


def tracking_lines(
    tracking_uri: str, experiment: str, run_id: str | None, experiment_id: str | None = None
) -> list[str]:
    """Where the run went in MLflow and how to open it: run id, ``mlflow ui`` command, link
    (the run's own link only with ``experiment_id``)."""
    if not run_id:
        return []
    return [f"MLflow run {run_id} (experiment {experiment!r})"] + experiment_lines(
        tracking_uri, experiment, experiment_id, run_id
    )


def ui_command(tracking_uri: str) -> str:
    """The ``mlflow ui`` command that serves the store ``tracking_uri``, shell-quoted."""
    words = ["mlflow", "ui", "--backend-store-uri", tracking_uri]
    return shlex.join(words + ["--host", UI_HOST, "--port", str(UI_PORT)])


def experiment_lines(
    tracking_uri: str,
    experiment: str,
    experiment_id: str | None = None,
    run_id: str | None = None,
) -> list[str]:
    """How to open an experiment's runs (and one run) in the MLflow UI: the ``mlflow ui``
    command for a store that is not a server, the runs page (``<id>`` in it when
    ``experiment_id`` is not known) and, with both ids, the run's page."""
    lines = []
    if tracking_uri.startswith(("http://", "https://")):
        base = tracking_uri.rstrip("/")
    else:
        base = f"http://{UI_HOST}:{UI_PORT}"
        lines.append(f"  open it: {ui_command(tracking_uri)}")
    page = runs_page(experiment_id, base)
    lines.append(f"  runs page: {page}" + ("" if run_id else f" (experiment {experiment!r})"))
    if experiment_id is not None and run_id:
        lines.append(f"  this run: {page}/{run_id}")
    lines.append('  (if MLflow opens its GenAI view, pick "Model training")')
    return lines


class _Echo:
    """A text stream that writes to ``console`` and also to a log handler's file."""

    def __init__(self, console, handler: logging.StreamHandler):
        self._console, self._handler = console, handler

    def write(self, text: str) -> int:
        written = self._console.write(text)
        with self._handler.lock:
            stream = self._handler.stream
            if stream is not None and not stream.closed:
                stream.write(text)
                stream.flush()
        return written

    def __getattr__(self, name: str):  # flush, isatty, fileno, encoding ...
        return getattr(self._console, name)


def _file_handler() -> logging.FileHandler | None:
    for handler in logging.getLogger().handlers:
        if isinstance(handler, logging.FileHandler):
            return handler
    return None


@contextlib.contextmanager
def echo_to_log() -> Iterator[None]:
    """Within the block, what is printed to stdout and stderr also goes to the job's log file
    (Hydra's ``app.log``), so a case's progress lines and scorecard are there like a single
    run's log lines. An exception leaving the block is written there as the one line the
    command line shows (:func:`validate.errors.one_line`), unless it is a clean exit."""
    import sys

    handler = _file_handler()
    if handler is None:
        yield
        return
    saved = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = _Echo(saved[0], handler), _Echo(saved[1], handler)
    try:
        yield
    except BaseException as exc:
        if not (isinstance(exc, SystemExit) and exc.code in (0, None)):
            _log_error(handler, exc)
        raise
    finally:
        sys.stdout, sys.stderr = saved


def _log_error(handler: logging.FileHandler, exc: BaseException) -> None:
    from validate.errors import one_line

    if isinstance(exc, SystemExit):
        return  # a gate failed (exit 1): the scorecard above says which
    if isinstance(exc, KeyboardInterrupt):
        line = "interrupted"
    else:
        line = one_line(exc)[1]
    with handler.lock:
        if handler.stream is not None and not handler.stream.closed:
            handler.stream.write(line + "\n")
            handler.stream.flush()
