"""A new SQLite store, and a case's experiment in it, created with the standard library alone.

MLflow's first creation of the embedded store costs its import and its migrations (some
4-6 s of CPU here, run in a short-lived process beside the app:
:func:`validate.tracking_lite.prepare_in_background`), and the case waits for it before it
starts its workers. This module writes the same database directly, for the MLflow release it
was recorded from:

* the database is :data:`TEMPLATE`, sqlite3's dump of the database MLflow's migrations leave
  (its tables, indexes and triggers, the schema revision, the ``default`` workspace and the
  ``Default`` experiment), executed into a scratch file beside the store's place and renamed
  into place, under the store's lock, as :func:`validate.tracking_store.ensure_store` does;
  the ``Default`` experiment then gets this store's artifact folder and the time;
* the experiment gets the rows MLflow's ``create_experiment`` writes (``experiments`` and its
  ``mlflow.experimentKind`` tag), with the artifact folder
  :func:`validate.tracking_store.prepare` gives it.

It is used only when the installed MLflow is the release the template records, and the
database then holds a schema revision :mod:`validate.tracking_lite` knows; anything else (an
older database to migrate, a deleted or untagged experiment to restore or tag, another MLflow
release, ``VBISIM_TRACKING_LITE=0``) is left to MLflow as before. What MLflow reads from a store
made here is what it reads from one it made itself: ``tests/validate/test_tracking_create.py``
compares the two row by row, and fails when a new MLflow release writes another template
(``python -m validate.tracking_create --write`` records it again).
"""

from __future__ import annotations

import contextlib
import re
import sqlite3
import sys
import tempfile
from pathlib import Path

from validate.tracking_lite import SCHEMA_REVISIONS, _now_ms, experiment_kind, schema_revisions
from validate.tracking_store import (
    EXPERIMENT_KIND,
    EXPERIMENT_KIND_TAG,
    _experiment_artifact_location,
    exclusive_lock,
    resolve_store,
    scratch_database,
    sqlite_pragmas,
)

#: sqlite3's dump of a database MLflow has just created (``--write`` records it).
TEMPLATE = Path(__file__).with_name("mlflow_store.sql")
#: The artifact root the template was recorded with (its ``Default`` experiment's folder).
ROOT_PLACEHOLDER = "/vbisim-template-artifact-root"
_HEADER = re.compile(r"^-- (mlflow-version|schema-revision): (\S+)$", re.MULTILINE)
#: The longest experiment name written here (MLflow's column is VARCHAR(256)).
MAX_NAME_LENGTH = 256


def template_facts(text: str) -> dict[str, str]:
    """``{"mlflow-version": ..., "schema-revision": ...}`` of a template's header."""
    return dict(_HEADER.findall(text))


def installed_mlflow() -> str | None:
    """The installed MLflow's version, read from its package metadata (no import)."""
    from importlib import metadata

    try:
        return metadata.version("mlflow")
    except metadata.PackageNotFoundError:
        return None


def create(tracking_uri: str | None, experiment: str, root: Path | None = None) -> str | None:
    """Create the store's database if it does not exist and ``experiment`` if it is not in
    it (module doc). None when the store now holds the experiment; else why MLflow has to
    make it (nothing was changed then)."""
    store = resolve_store(tracking_uri, root)
    db = store.sqlite_path
    if db is None or store.artifact_root is None:
        return "not a SQLite store with a local artifact root"
    if not experiment or len(experiment) > MAX_NAME_LENGTH or not experiment.isprintable():
        return f"experiment name {experiment[:40]!r} is not one written here"
    try:
        text = TEMPLATE.read_text(encoding="utf-8")
    except OSError as exc:
        return f"no template ({exc})"
    facts = template_facts(text)
    installed = installed_mlflow()
    recorded = facts.get("mlflow-version")
    if installed is None or installed != recorded:
        return f"MLflow {installed} is installed, the template is MLflow {recorded}'s"
    if facts.get("schema-revision") not in SCHEMA_REVISIONS:
        return f"the template's schema revision {facts.get('schema-revision')} is not known"
    db.parent.mkdir(parents=True, exist_ok=True)
    with exclusive_lock(store.lock_path):
        store.artifact_root.mkdir(parents=True, exist_ok=True)
        if not db.exists() or db.stat().st_size == 0:
            _create_database(db, text, store.artifact_root)
        conn = sqlite3.connect(f"file:{db}?mode=rw", uri=True, isolation_level=None)
        try:
            sqlite_pragmas(conn)
            return _ensure_experiment(conn, experiment, store)
        finally:
            conn.close()


def _create_database(db: Path, text: str, artifact_root: Path) -> None:
    """The template executed into a scratch file renamed to ``db`` once whole
    (:func:`validate.tracking_store.scratch_database`; the caller holds the store's lock)."""
    with scratch_database(db) as scratch:
        conn = sqlite3.connect(scratch, isolation_level=None)
        try:
            conn.executescript(text)
            now = _now_ms()
            conn.execute(
                "UPDATE experiments SET artifact_location = ?, creation_time = ?, "
                "last_update_time = ? WHERE experiment_id = 0",
                (str(artifact_root / "0"), now, now),
            )
        finally:
            conn.close()


def _ensure_experiment(conn: sqlite3.Connection, experiment: str, store) -> str | None:
    try:
        revisions = schema_revisions(conn)
    except sqlite3.DatabaseError as exc:
        return f"no schema revision to read ({exc})"
    if not revisions or not revisions <= SCHEMA_REVISIONS:
        return f"schema revision {sorted(revisions)} is to be migrated by MLflow"
    conn.execute("BEGIN IMMEDIATE")
    try:
        rows = conn.execute(
            "SELECT experiment_id, lifecycle_stage FROM experiments WHERE name = ?",
            (experiment,),
        ).fetchall()
        if not rows:
            now = _now_ms()
            cursor = conn.execute(
                "INSERT INTO experiments (name, artifact_location, lifecycle_stage, "
                "creation_time, last_update_time) VALUES (?, ?, 'active', ?, ?)",
                (experiment, _experiment_artifact_location(store, experiment), now, now),
            )
            conn.execute(
                "INSERT INTO experiment_tags (key, value, experiment_id) VALUES (?, ?, ?)",
                (EXPERIMENT_KIND_TAG, EXPERIMENT_KIND, cursor.lastrowid),
            )
            conn.execute("COMMIT")
            return None
        conn.execute("ROLLBACK")
    except BaseException:
        with contextlib.suppress(sqlite3.Error):
            conn.execute("ROLLBACK")
        raise
    (experiment_id, stage), *_ = rows
    if stage != "active":
        return f"experiment {experiment!r} is {stage}: MLflow restores it"
    if experiment_kind(conn, experiment_id) != EXPERIMENT_KIND:
        return f"experiment {experiment!r} lacks the tag {EXPERIMENT_KIND_TAG}: MLflow tags it"
    return None


def record_template(path: Path = TEMPLATE) -> str:
    """Record :data:`TEMPLATE` from the installed MLflow: a database created by its
    ``SqlAlchemyStore`` (every migration) with :data:`ROOT_PLACEHOLDER` as the artifact
    root, dumped by sqlite3, with the MLflow version and schema revision as its header.
    Returns the text (written to ``path`` unless it is None)."""
    from validate.tracking_store import _mlflow

    mlflow = _mlflow()
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore

    with tempfile.TemporaryDirectory() as tmp:
        db = Path(tmp) / "mlflow.db"
        made = SqlAlchemyStore(f"sqlite:///{db.as_posix()}", ROOT_PLACEHOLDER)
        made.engine.dispose()
        SqlAlchemyStore._engine_map.pop(f"sqlite:///{db.as_posix()}", None)
        conn = sqlite3.connect(db)
        try:
            conn.execute(
                "UPDATE experiments SET creation_time = 0, last_update_time = 0 "
                "WHERE experiment_id = 0"
            )
            (revision,) = schema_revisions(conn)
            body = "\n".join(conn.iterdump())
        finally:
            conn.close()
    text = (
        "-- The database MLflow's migrations create, dumped by sqlite3 "
        "(python -m validate.tracking_create --write).\n"
        f"-- mlflow-version: {mlflow.__version__}\n-- schema-revision: {revision}\n{body}\n"
    )
    if path is not None:
        path.write_text(text, encoding="utf-8")
    return text


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if args != ["--write"]:
        print("usage: python -m validate.tracking_create --write", file=sys.stderr)
        return 2
    facts = template_facts(record_template())
    print(f"{TEMPLATE}: MLflow {facts['mlflow-version']}, revision {facts['schema-revision']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
