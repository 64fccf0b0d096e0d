"""What the tests of the SQL child writers share: a run directory with files and folders, a
child run's content shaped like a case's, and a run's artifacts as MLflow lists them."""

from __future__ import annotations

from pathlib import Path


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


def child(folder: Path, name: str) -> dict:
    """A child's keyword arguments: nested params (127 once flattened, one value cut by
    ``flatten``, more than one ``log_batch``), metrics with a NaN, artifacts of ``folder``."""
    return dict(
        run_name=name,
        params={
            "speed_kmh": 75.68,
            "road": {"seed": 2, "class": "B"},
            "speeds": [64.96, 75.68],
            "long": "v" * 7000,  # cut by flatten, as for the API
            "none": None,
            "flag": True,
            "girder": {f"p{i:03d}": 0.5 * i for i in range(120)},  # more than one log_batch
        },
        metrics={"rms_kN": {"FL": 1.25, "FR": 2}, "dif.G1": 1.1, "bad": float("nan")},
        artifacts=[
            folder / "summary.json",
            folder / "psd.npz",
            folder / "plots",  # a directory inside the base: kept at its relative place
            folder / "extra" / "note.txt",  # a file in a sub-folder: artifact path "extra"
        ],
        tags={"case": "parametric", "suite": "parametric", "gate": True, "dt_s": 0.002},
        base_dir=folder,
    )


def artifacts(client, run_id: str, path: str | None = None) -> list:
    """``(path, is_dir, size)`` of every artifact of the run, folders walked."""
    out = []
    for f in client.list_artifacts(run_id, path):
        out.append((f.path, f.is_dir, f.file_size))
        if f.is_dir:
            out.extend(artifacts(client, run_id, f.path))
    return out


def killed_inside(script: Path, text: str, tracking_uri: str, tmp_path: Path) -> str:
    """Run the writer ``text`` (saved as ``script``; it prints a line ending in its parent's
    id, then ``INSIDE`` once inside its transaction) and SIGKILL it there; the parent's id."""
    import subprocess
    import sys

    script.write_text(text)
    proc = subprocess.Popen(
        [sys.executable, str(script), tracking_uri, str(tmp_path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        parent = proc.stdout.readline().split()[-1]
        assert proc.stdout.readline().strip() == "INSIDE", proc.stderr.read()[-2000:]
        proc.kill()  # SIGKILL
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    return parent


def assert_intact(db: Path, tables) -> None:
    """SQLite's integrity check passes and no row of ``tables`` belongs to a missing run."""
    import sqlite3

    with sqlite3.connect(db) as con:
        assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        for table in tables:
            orphans = con.execute(
                f"SELECT count(*) FROM {table} WHERE run_uuid NOT IN (SELECT run_uuid FROM runs)"
            ).fetchone()[0]
            assert orphans == 0, table
