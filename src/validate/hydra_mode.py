"""One composition of the config per command instead of two.

Before it runs an app, Hydra 1.3 (``_run_hydra`` in hydra/_internal/utils.py) asks
``Hydra.get_mode`` whether the config sets ``hydra.mode``; that composes the whole config
once just to read the one key, and the run then composes it again: 0.2-0.3 s of every
``python -m validate``. Only three things can set the key: an override of ``hydra``
(``hydra.mode=MULTIRUN``, or a ``hydra/...`` group), a config file outside this package
(``--config-dir``, a search-path plugin), or one of our own config files, and none of
ours does (tests/app/test_hydra_mode.py composes every option of every group to check).
:func:`install` makes ``get_mode`` answer "not set" (``None``, after which Hydra takes the
mode from ``-m``/``--multirun`` as it does when the key is unset) without composing where
none of the three can apply, and ask Hydra's own otherwise.
"""

from __future__ import annotations

#: The search-path providers of this app's own config: Hydra's, ours (``main``) and the
#: structured configs of :mod:`validate.schema`.
OWN_PROVIDERS = frozenset({"hydra", "main", "schema"})

_original = None


def touches_hydra(override: str) -> bool:
    """True for an override of the ``hydra`` node or of one of Hydra's config groups."""
    key = override.split("=", 1)[0].lstrip("~+").strip()
    return key == "hydra" or key.startswith(("hydra.", "hydra/"))


def quick_get_mode(self, config_name, overrides):
    """``Hydra.get_mode``: ``None`` without composing where only this package's config,
    which never sets ``hydra.mode``, is in play; Hydra's own answer otherwise."""
    providers = {entry.provider for entry in self.config_loader.get_search_path().get_path()}
    if providers <= OWN_PROVIDERS and not any(touches_hydra(o) for o in overrides):
        return None
    return _original(self, config_name, overrides)


def install() -> bool:
    """Use :func:`quick_get_mode` in this process where Hydra's ``get_mode`` is the one it
    stands in for (Hydra 1.3, the same parameters); True if it was installed."""
    global _original
    from validate.hydra_help import replace_hydra_method

    if _original is None:  # once: a second install would take quick_get_mode for Hydra's
        params = ["self", "config_name", "overrides"]
        _original = replace_hydra_method("get_mode", params, quick_get_mode)
    return _original is not None
