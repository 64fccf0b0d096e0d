"""Optional engines of the test suite (a uniquely named module: importable from any test)."""

import pytest


def optional_import(module: str, reason: str):
    """Import an optional engine or skip the calling test module, saying why.

    ``pytest.importorskip`` catches ImportError only; OpenSeesPy raises RuntimeError when
    Debian's libblas3/liblapack3 are missing, which would otherwise stop test collection for
    the whole suite. Any ImportError, RuntimeError or OSError at import skips.
    """
    import importlib

    try:
        return importlib.import_module(module)
    except (ImportError, RuntimeError, OSError) as exc:
        first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        pytest.skip(f"{reason} ({type(exc).__name__}: {first})", allow_module_level=True)
