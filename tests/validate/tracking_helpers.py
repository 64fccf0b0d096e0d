"""What the tracking tests share: scratch folders in memory, a store whose tables exist
(MLflow's migrations run once per test session, then the database file is copied), a run
directory with files and folders, the runs of an experiment as MLflow lists them, processes
that die by SIGKILL, and a small tmpfs for a disk that fills up."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import textwrap
from collections.abc import Iterator
from pathlib import Path

import pytest

from disks import small_tmpfs  # noqa: F401 - shared with the app tests
from validate import tracking

TEMPLATE_EXPERIMENT = "template"


#: Where scratch stores go when it exists: a tmpfs, on which SQLite's commits (MLflow's
#: migrations make about fifty) do not each wait for the disk.
MEMORY = Path("/dev/shm")


@contextlib.contextmanager
def memory_folder(fallback: Path) -> Iterator[Path]:
    """A scratch folder on :data:`MEMORY` for the block (removed after it), else ``fallback``."""
    try:
        usable = MEMORY.is_dir() and shutil.disk_usage(MEMORY).free > 256 * 2**20
        folder = Path(tempfile.mkdtemp(prefix="vbisim-test-", dir=MEMORY)) if usable else None
    except OSError:
        folder = None
    if folder is None:
        yield fallback
        return
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def memory_tmp_fixture():
    """The fixture ``memory_tmp``, :func:`memory_folder` for one test; a test module assigns
    it (``memory_tmp = memory_tmp_fixture()``), pytest taking fixtures from the module."""

    @pytest.fixture(name="memory_tmp")
    def fixture(tmp_path) -> Iterator[Path]:
        with memory_folder(tmp_path) as folder:
            yield folder

    return fixture


def migrated_db(tmp_path_factory) -> Path:
    """A SQLite database with MLflow's tables and one experiment, made by
    :func:`tracking.open_experiment` once per test session and shared by every module."""
    db = tmp_path_factory.getbasetemp() / "tracking-template" / "mlflow.db"
    if not db.is_file():
        db.parent.mkdir(exist_ok=True)
        with memory_folder(db.parent) as root:
            store = tracking.resolve_store(None, root)
            tracking.open_experiment(store, TEMPLATE_EXPERIMENT)
            shutil.copyfile(store.sqlite_path, db.with_suffix(".tmp"))
        os.replace(db.with_suffix(".tmp"), db)
    return db


def copied_store(db: Path, root: Path) -> tracking.Store:
    """The embedded store of ``root``, its database a copy of ``db`` (:func:`migrated_db`)."""
    (root / "mlruns").mkdir(parents=True, exist_ok=True)
    shutil.copyfile(db, root / "mlruns" / "mlflow.db")
    return tracking.resolve_store(None, root)


def run_dir(tmp_path: Path, name: str = "run") -> Path:
    """A run directory: files at its root, a folder with a sub-folder, a file in a folder."""
    folder = tmp_path / name
    (folder / "plots" / "deep").mkdir(parents=True)
    (folder / "summary.json").write_text('{"rms_kN.FL": 1.25}')
    (folder / "psd.npz").write_bytes(bytes(range(256)) * 40)
    (folder / "plots" / "a.png").write_bytes(b"\x89PNG\r\n")
    (folder / "plots" / "deep" / "b.csv").write_text("x,y\n1,2\n")
    (folder / "extra").mkdir()
    (folder / "extra" / "note.txt").write_text("n")
    return folder


def artifacts(client, run_id: str, path: str | None = None) -> list[tuple[str, bool, int]]:
    """``(path, is_dir, size)`` of every artifact of the run, folders walked."""
    out = []
    for f in client.list_artifacts(run_id, path):
        out.append((f.path, f.is_dir, f.file_size))
        if f.is_dir:
            out.extend(artifacts(client, run_id, f.path))
    return out


def runs_of(client, experiment: str) -> tuple[list, list]:
    """The active parent runs and child runs of ``experiment`` (none if it does not exist)."""
    found = client.get_experiment_by_name(experiment)
    if found is None:
        return [], []
    runs = client.search_runs([found.experiment_id], max_results=1000)
    parents = [r for r in runs if tracking.PARENT_TAG not in r.data.tags]
    children = [r for r in runs if tracking.PARENT_TAG in r.data.tags]
    return parents, children


def dead_pid() -> str:
    """The id of a process of this host that has just been SIGKILLed and reaped."""
    proc = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    proc.kill()
    proc.wait(timeout=30)
    return str(proc.pid)


#: Run by :func:`killed_at`: the script's text is appended; it prints ``KILL ME`` where it
#: wants to die, then waits for the signal.
_PRELUDE = textwrap.dedent(
    """
    import sys, time, warnings
    warnings.filterwarnings("ignore", category=DeprecationWarning)

    def kill_me(*lines):
        for line in lines:
            print(line, flush=True)
        print("KILL ME", flush=True)
        time.sleep(120)
        raise SystemExit("not killed")
    """
)


def killed_at(script: Path, text: str, *args: str) -> list[str]:
    """Run ``text`` (saved as ``script``, with ``kill_me(*lines)`` defined) until it calls
    ``kill_me``, SIGKILL it there; the lines it printed before."""
    script.write_text(_PRELUDE + textwrap.dedent(text))
    proc = subprocess.Popen(
        [sys.executable, str(script), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    lines: list[str] = []
    try:
        for line in proc.stdout:
            if line.strip() == "KILL ME":
                proc.send_signal(signal.SIGKILL)
                break
            lines.append(line.strip())
        else:
            pytest.fail(f"the script ended before kill_me: {proc.communicate()[1][-3000:]}")
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    return lines


def fill_disk(folder: Path) -> None:
    """Write a file into ``folder`` until its file system has no space left."""
    block = b"\0" * 65536
    with contextlib.suppress(OSError), open(folder / "filler", "wb") as handle:
        while True:
            handle.write(block)
            handle.flush()
    with contextlib.suppress(OSError), open(folder / "filler2", "wb") as handle:
        while True:  # the last partial block
            handle.write(b"\0" * 512)
            handle.flush()
