"""``python -m validate``: run the Hydra app and turn failures into one-line errors.

Exit codes: 0 success, 1 an acceptance gate failed, 2 bad input, 3 internal error (a defect,
or a tracking store that failed), 130 interrupted (SIGINT, SIGTERM or SIGHUP; the
invocation's runs end KILLED). ``HYDRA_FULL_ERROR=1`` adds the full traceback before the
line; the exit code is the same.
"""

import os
import sys
import traceback
import warnings


def main(argv: list[str] | None = None) -> int:
    """Run the app on ``argv`` (default: the command line); the exit code."""
    warnings.filterwarnings("ignore", category=DeprecationWarning, module="sqlalchemy")
    argv = sys.argv[1:] if argv is None else argv
    wants_traceback = os.environ.get("HYDRA_FULL_ERROR", "") == "1"
    # Hydra re-raises instead of printing its own multi-line report; one line is printed here
    os.environ["HYDRA_FULL_ERROR"] = "1"
    # pyarrow's own allocator keeps the pages a long run's Parquet files used; the system
    # allocator gives them back (+case=verify's process tree 895 -> 829 MB PSS). Read when
    # pyarrow loads, here and in every worker; a value the user set is kept.
    os.environ.setdefault("ARROW_DEFAULT_MEMORY_POOL", "system")
    from validate import interrupts

    interrupts.install()  # SIGINT/SIGTERM/SIGHUP: runs end KILLED, exit 130
    from validate import app
    from validate.errors import Refused, one_line
    from validate.schema import check_command_line

    try:
        check_command_line(argv)
        sys.argv[1:] = argv
        app.main()
    except SystemExit as done:
        if isinstance(done.code, str):
            print(done.code, file=sys.stderr)
        return done.code if isinstance(done.code, int) else (0 if done.code is None else 1)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except (Exception, Refused) as exc:  # noqa: BLE001 - the command line's last resort
        code, line = one_line(exc)
        if wants_traceback:
            traceback.print_exception(exc.error if isinstance(exc, Refused) else exc)
        print(line, file=sys.stderr)
        return code
    return 0


if __name__ == "__main__":
    sys.exit(main())
