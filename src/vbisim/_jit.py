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
process loads the compiled kernels instead of compiling them again; :func:`njit` adds the
files of the helpers compiled into a kernel and this file's options to that stamp, so a
change to any of them recompiles it.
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
from numba.core.registry import CPUDispatcher as Dispatcher  # noqa: E402

if CACHE_HOW in ("user", "temp"):
    numba.config.CACHE_DIR = str(CACHE_DIR)

CACHE = CACHE_HOW != "none"

FASTMATH = {"reassoc", "contract", "nsz"}
"""Floating-point licences of the coupled kernel: reassociation (vectorised dot products) and
fused multiply-add; no assumptions about NaN or infinity, so a NaN still propagates."""

KERNEL = {"fastmath": FASTMATH, "error_model": "numpy", "nogil": True}
"""Options of the time-stepping kernels: ``FASTMATH``, numpy's error model (a division by
zero gives inf/NaN instead of a Python exception, so the loops carry no zero checks; about
10 % faster), and ``nogil``: a kernel runs without Python's global lock, so another thread
(the app's import of matplotlib while a single run's kernel runs, :func:`on_next_load`) can
work beside it."""


ENTRY_SUFFIX = "_kernel"
"""Naming rule of the compiled functions: those Python calls in a simulation (the entry
points: ``_coupled_kernel``, ``_lti_kernel``) end in ``_kernel``; their compiled helpers do
not. ``validate.cases.executors.load_cached_kernels`` loads the entry points only, each with
its helpers compiled inside it: a helper loaded on its own before a kernel is loaded would
make that kernel call the separately compiled copy, whose sums are ordered differently (the
results then depend on what the process loaded first, at 1e-13). Calling a helper from
Python (``vbisim.solve.contact.contact_rows``, for tests) before a kernel's first call has
the same effect, so no simulation does."""


def njit(*args, depends=(), **kwargs):
    """``numba.njit`` with the on-disk cache of this module (``cache=True`` when possible).

    Numba's cache checks only the source file of the function it compiles (a hash of its
    contents): a compiled helper it calls from another file, inlined or linked into its cache
    entry, and the compile options set here (:data:`KERNEL`) could change without it noticing,
    and a process would then load machine code of the old helper. So each cached function's
    stamp also covers this file and the files of ``depends`` (the helpers it calls from other
    modules, as functions or paths): a change to any of them recompiles it, once
    (``tests/solve/test_jit_cache.py``)."""
    kwargs.setdefault("cache", CACHE)
    made = numba.njit(*args, **kwargs)
    if not kwargs["cache"]:
        return made
    if isinstance(made, Dispatcher):
        return _stamped(made, depends)
    return lambda func: _stamped(made(func), depends)


def _source_file(thing) -> Path:
    if isinstance(thing, (str, os.PathLike)):
        return Path(thing)
    import inspect

    return Path(inspect.getfile(getattr(thing, "py_func", thing)))


def _stamped(dispatcher, depends):
    """``dispatcher`` with its cache's source stamp extended by the contents of this file and
    of ``depends`` (:func:`njit`)."""
    import hashlib

    cache_file = getattr(getattr(dispatcher, "_cache", None), "_cache_file", None)
    if cache_file is None or not hasattr(cache_file, "_source_stamp"):
        return dispatcher  # numba's internals moved: the test of this module says so
    digest = hashlib.sha256()
    for path in (Path(__file__), *(_source_file(d) for d in depends)):
        digest.update(path.read_bytes())
    cache_file._source_stamp = (cache_file._source_stamp, digest.hexdigest())
    _load_without_refresh(dispatcher._cache)
    return dispatcher


def _load_without_refresh(cache) -> None:
    """Make ``cache`` (a vbisim kernel's) load its machine code without numba's full context
    refresh.

    Before loading a cached entry, numba's ``Cache.load_overload`` refreshes the CPU target
    context: it imports and installs the lowering of every feature numba has (typed lists
    and dicts, random generators, string hashing, polynomials, ...), 0.25-0.4 s of every
    process that only loads cached kernels. Loading needs only numba's runtime (NRT, which
    the refresh starts first, as here): the machine code comes whole from the cache, and
    vbisim's kernels call no other feature's C symbols. A compilation still refreshes the
    context itself (numba's ``CompilerBase``), so a cache miss, or another function of the
    process, compiles as before. Where numba's internals differ from the ones this relies
    on, nothing changes (``tests/solve/test_jit_cache.py`` checks that this is installed)."""
    load = getattr(cache, "_load_overload", None)
    guard = getattr(cache, "_guard_against_spurious_io_errors", None)
    try:
        from numba.core.runtime import rtsys
    except ImportError:
        return
    if load is None or guard is None or not hasattr(rtsys, "initialize"):
        return

    def load_overload(sig, target_context):
        rtsys.initialize(target_context)
        with guard():
            loaded = load(sig, target_context)
            if loaded is not None:
                _loaded()
            return loaded
        return None  # the guard swallowed an I/O error: compiled instead, as numba does

    cache.load_overload = load_overload


_ON_NEXT_LOAD: list = []


def on_next_load(fn) -> None:
    """Call ``fn()`` once, in the loading thread, right after the next kernel's machine code
    is loaded from the cache: the moment before that kernel first runs (without the global
    lock, :data:`KERNEL`). Nothing is called when no kernel is loaded (one loaded before, or
    compiled instead): :func:`cancel_next_load` withdraws ``fn`` then. An exception of ``fn``
    is ignored (the simulation goes on)."""
    _ON_NEXT_LOAD.append(fn)


def cancel_next_load(fn) -> None:
    """Withdraw ``fn`` of :func:`on_next_load` if it has not been called."""
    if fn in _ON_NEXT_LOAD:
        _ON_NEXT_LOAD.remove(fn)


def _loaded() -> None:
    while _ON_NEXT_LOAD:
        fn = _ON_NEXT_LOAD.pop(0)
        try:
            fn()
        except Exception:  # noqa: BLE001, S110 - a helper's failure must not stop a simulation
            pass
