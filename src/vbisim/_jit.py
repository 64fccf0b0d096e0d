"""Numba compiled once per installation: a stable, writable on-disk cache for the kernels.

Every kernel is decorated with :func:`njit`, which is ``numba.njit(cache=True)``. Numba stores
the machine code next to the source (``__pycache__``) when that directory is writable; in a
read-only install (a wheel in a system site-packages, a container image) it would look for a
user-wide cache and, failing that, refuse to cache. This module chooses the location *before*
the first kernel is decorated, in this order:

1. ``NUMBA_CACHE_DIR`` if the user set it (numba's own setting, respected as given);
2. the package's own ``__pycache__`` directories, if writable (numba's default);
3. ``numba/`` in vbisim's user cache directory (``$VBISIM_CACHE_DIR``, else
   ``$XDG_CACHE_HOME/vbisim``, default ``~/.cache/vbisim``), created if needed;
4. ``<tmp>/vbisim-numba-<uid>``.

For 3 and 4 it sets ``NUMBA_CACHE_DIR`` (and ``numba.config.CACHE_DIR``, in case numba was
imported first), which applies to this process and its children. Numba keys each cache entry
on a hash of the source file's contents, the function's bytecode and the CPU, so a second
process loads the compiled kernels instead of compiling them again, and an edit of the
kernel's file compiles it again. Numba looks at that one file
only: the compiled helpers a kernel calls live in the kernel's own file
(:mod:`vbisim.solve.coupled_kernel`), so an edit of a helper is an edit of the kernel's file.
If no location is writable, kernels are compiled in memory in every process (slower start,
same results).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _writable(directory: Path) -> bool:
    try:
        directory.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=directory, prefix=".vbisim-probe-", delete=True)
        probe.close()
        return True
    except OSError:
        return False


def user_cache_dir() -> Path:
    """The user-level kernel cache: ``numba/`` in vbisim's cache directory, which is
    ``$VBISIM_CACHE_DIR`` (also where bridge modes are cached, :mod:`vbisim.bridge.cache`) or
    ``$XDG_CACHE_HOME/vbisim`` (default ``~/.cache/vbisim``)."""
    explicit = os.environ.get("VBISIM_CACHE_DIR")
    if explicit:
        return Path(explicit) / "numba"
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "vbisim" / "numba"


def choose_cache_dir(package_dir: Path = _PACKAGE) -> tuple[str, Path | None]:
    """``(how, directory)``: where numba caches vbisim's kernels (module docstring).

    ``how`` is ``"user-set"``, ``"in-tree"``, ``"user"``, ``"temp"`` or ``"none"``;
    ``directory`` is ``None`` for ``in-tree`` (numba's ``__pycache__`` next to each source)
    and for ``none``.
    """
    if os.environ.get("NUMBA_CACHE_DIR"):
        return "user-set", Path(os.environ["NUMBA_CACHE_DIR"])
    if _writable(package_dir / "solve" / "__pycache__"):  # where the kernels live
        return "in-tree", None
    user = user_cache_dir()
    if _writable(user):
        return "user", user
    uid = os.getuid() if hasattr(os, "getuid") else 0
    temp = Path(tempfile.gettempdir()) / f"vbisim-numba-{uid}"
    if _writable(temp):
        return "temp", temp
    return "none", None


CACHE_HOW, CACHE_DIR = choose_cache_dir()
if CACHE_HOW in ("user", "temp"):
    os.environ["NUMBA_CACHE_DIR"] = str(CACHE_DIR)

import numba  # noqa: E402  (after NUMBA_CACHE_DIR is set)

if CACHE_HOW in ("user", "temp"):
    numba.config.CACHE_DIR = str(CACHE_DIR)

CACHE = CACHE_HOW != "none"

FASTMATH = {"reassoc", "contract", "nsz"}
"""Floating-point licences of the coupled kernel: reassociation (vectorised dot products) and
fused multiply-add; no assumptions about NaN or infinity, so a NaN still propagates."""

KERNEL = {"fastmath": FASTMATH, "error_model": "numpy", "nogil": True}
"""Options of the time-stepping kernels: ``FASTMATH``, numpy's error model (a division by
zero gives inf/NaN instead of a Python exception, so the loops carry no zero checks; about
10 % faster), and ``nogil``: a kernel runs without Python's global lock, so other threads of
the process (a tracking thread, a user's) work beside it. Numba's cache does not see these
options (it hashes the kernel's own file only): a change to them must come with an edit of
the kernel files (``vbisim/solve/coupled_kernel.py``, ``vbisim/solve/newmark.py``; a comment
will do), or the old machine code is loaded."""


def njit(*args, **kwargs):
    """``numba.njit`` with the on-disk cache of this module (``cache=True`` when a location
    is writable, module docstring); arguments as ``numba.njit``'s."""
    kwargs.setdefault("cache", CACHE)
    return numba.njit(*args, **kwargs)
