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
