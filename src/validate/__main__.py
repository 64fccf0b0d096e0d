"""``python -m validate``: run the Hydra app and turn failures into one-line errors.

Exit codes: 0 success, 1 an acceptance gate failed, 2 bad input, 3 internal error, 130
interrupted (SIGINT or SIGTERM; the invocation's runs end KILLED).
``HYDRA_FULL_ERROR=1`` shows the full traceback instead.
"""

import os
import sys
import warnings


def main() -> None:
    warnings.filterwarnings("ignore", category=DeprecationWarning, module="sqlalchemy")
    user_wants_traceback = os.environ.get("HYDRA_FULL_ERROR", "") == "1"
    # Let Hydra re-raise instead of printing a multi-line report; we print one line below.
    os.environ["HYDRA_FULL_ERROR"] = "1"
    # pyarrow's own allocator (mimalloc) keeps the pages it has used, some 10-20 MB in every
    # process that wrote a long run's Parquet file; the system allocator gives them back, at
    # no measured cost in speed (docs/performance.md, Memory). Read when pyarrow loads, in
    # this process and every worker it starts; a value the user set is kept.
    os.environ.setdefault("ARROW_DEFAULT_MEMORY_POOL", "system")
    from validate import interrupts

    interrupts.install()  # SIGINT/SIGTERM: runs end KILLED, exit 130 (validate/interrupts.py)
    from validate import app, hydra_mode
    from validate.errors import Refused, one_line

    hydra_mode.install()  # the config composed once, not twice (validate/hydra_mode.py)

    try:
        from validate.schema import check_command_line

        check_command_line(sys.argv[1:])
        if "--help" in sys.argv[1:] or "-h" in sys.argv[1:]:
            from validate import hydra_help

            hydra_help.install()  # only what the help template shows is computed
        app.main()
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
    except (Exception, Refused) as exc:  # noqa: BLE001 - the command line's last resort
        if user_wants_traceback:
            raise
        code, line = one_line(exc)
        print(line, file=sys.stderr)
        sys.exit(code)


def exit_now(code=0) -> None:
    """End the process with ``code`` as ``sys.exit`` would, without the interpreter's
    teardown.

    What a normal exit does for others still happens, in the same order: the non-daemon
    threads are joined (and the hooks that thread and process pools register there run), then
    the ``atexit`` functions (logging's flush and close, the ends of MLflow's runs and of our
    worker processes, coverage ...), then the standard streams are flushed; an error there is
    printed as the interpreter prints it ("Exception ignored ..."), and a failed flush of
    standard output gives status 120, as it does. What is skipped is the teardown of some
    2,000 imported modules and the objects they hold, numba's compiled code among them: 0.35 s
    after the imports alone and 0.8-1.2 s after a long simulation with plots, spent after the
    last line is printed. With it go the ``__del__`` methods of objects still alive and the
    closing of files still open: vbisim keeps neither at exit (its files are written
    whole and closed, its temporary files removed), and every ``atexit`` function runs."""
    import atexit
    import threading
    import traceback

    if code is None:
        code = 0
    elif not isinstance(code, int):  # sys.exit("message"): printed, status 1
        print(code, file=sys.stderr)
        code = 1
    shutdown = getattr(threading, "_shutdown", None)  # what the interpreter's own exit calls
    if shutdown is not None:
        try:
            shutdown()
        except BaseException:  # noqa: BLE001 - e.g. a second Ctrl-C while a thread is joined
            print("Exception ignored in threading shutdown:", file=sys.stderr)
            traceback.print_exc()
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BaseException:  # noqa: BLE001 - a closed pipe must not stop the exit
            if stream is sys.stdout and code == 0:
                code = 120  # the interpreter's status for a failed flush at exit
    os._exit(code & 0xFF)


if __name__ == "__main__":
    try:
        main()
    except SystemExit as done:
        exit_now(done.code)
    exit_now(0)
