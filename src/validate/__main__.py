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
    from validate import interrupts

    interrupts.install()  # SIGINT/SIGTERM: runs end KILLED, exit 130 (validate/interrupts.py)
    from validate import app
    from validate.errors import Refused, one_line

    try:
        from validate.schema import check_command_line

        check_command_line(sys.argv[1:])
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


if __name__ == "__main__":
    main()
