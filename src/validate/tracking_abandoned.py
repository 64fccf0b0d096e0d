"""Runs left RUNNING by a process that died (SIGKILL, power loss): found and ended KILLED.

Every run the app opens carries the tags ``host``, ``pid`` and (on Linux) ``pid_start`` of
the process that opened it, so a later invocation can tell a run of a dead process from one
still in progress.
"""

from __future__ import annotations

import os
from pathlib import Path

#: Tags naming the process that opened a run, so that a later invocation can tell a run left
#: RUNNING by a process that died (SIGKILL, power loss) from one still in progress.
HOST_TAG, PID_TAG, PID_START_TAG = "host", "pid", "pid_start"

#: The tag, and its value, of a run ended KILLED here.
KILLED_BY_TAG, ABANDONED = "killed_by", "abandoned: its process no longer exists"

_REAPED: set[tuple[str, int]] = set()


def close_abandoned_runs(client, tracking_uri: str, announce: bool = True) -> int:
    """Mark KILLED every RUNNING run that a process of this host opened and that process
    no longer exists (tags :data:`HOST_TAG`, :data:`PID_TAG`, :data:`PID_START_TAG`);
    return how many. Runs of other hosts, and runs without these tags, are left alone.
    Prints one line to stderr when it closes any. Done once per process and store.
    """
    key = (tracking_uri, os.getpid())
    if key in _REAPED:
        return 0
    _REAPED.add(key)
    from mlflow.entities import ViewType

    host = socket_hostname()
    experiments = [e.experiment_id for e in client.search_experiments()]
    closed: dict[str, int] = {}
    for chunk in _chunks(experiments, 100):
        token = None
        while True:
            page = client.search_runs(
                chunk,
                filter_string=f"attributes.status = 'RUNNING' and tags.{HOST_TAG} = '{host}'",
                run_view_type=ViewType.ALL,
                max_results=1000,
                page_token=token,
            )
            for run in page:
                tags = run.data.tags
                if process_alive(tags.get(PID_TAG), tags.get(PID_START_TAG)):
                    continue
                # Read again now that its process is known dead: it may have ended the run
                # between the search and the check, and can write nothing more after it.
                if client.get_run(run.info.run_id).info.status != "RUNNING":
                    continue
                client.set_terminated(run.info.run_id, "KILLED")
                client.set_tag(run.info.run_id, KILLED_BY_TAG, ABANDONED)
                closed[tags.get(PID_TAG, "?")] = closed.get(tags.get(PID_TAG, "?"), 0) + 1
            token = page.token
            if not token:
                break
    return report_closed(closed, host, announce)


def report_closed(closed: dict[str, int], host: str, announce: bool = True) -> int:
    """Print the one line about runs ended KILLED (``closed``: count by pid), if any and
    ``announce``; return how many."""
    if closed and announce:
        import sys

        n = sum(closed.values())
        pids = ", ".join(sorted(closed))
        print(
            f"note: marked {n} run(s) KILLED that were left RUNNING by process(es) {pids} "
            f"on {host}, which no longer exist",
            file=sys.stderr,
            flush=True,
        )
    return sum(closed.values())


def _chunks(items: list, size: int):
    for start in range(0, len(items), size):
        yield items[start : start + size]


def socket_hostname() -> str:
    import socket

    return socket.gethostname()


def _process_start(pid: int) -> str | None:
    """Start time of process ``pid`` in clock ticks since boot (Linux), else None."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    # the command name (field 2) may hold spaces and parentheses: split after its last ")"
    fields = stat.rsplit(")", 1)[-1].split()
    return fields[19] if len(fields) > 19 else None


def process_tags() -> dict[str, str]:
    """``host``, ``pid`` and (on Linux) ``pid_start`` of this process, as run tags."""
    tags = {HOST_TAG: socket_hostname(), PID_TAG: str(os.getpid())}
    start = _process_start(os.getpid())
    if start is not None:
        tags[PID_START_TAG] = start
    return tags


def process_alive(pid: str | None, start: str | None = None) -> bool:
    """Whether process ``pid`` of this host still runs (and, if ``start`` is given and
    known here, is the same process, not a later one that reused the id). Unknown -> True."""
    try:
        number = int(str(pid))
    except (TypeError, ValueError):
        return True  # no usable pid tag: leave the run alone
    if number <= 0:
        return True
    try:
        os.kill(number, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # exists, owned by someone else
    if start:
        now = _process_start(number)
        if now is not None and now != str(start):
            return False
    return True
