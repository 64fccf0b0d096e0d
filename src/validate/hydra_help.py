"""``--help`` without the config-group listings the help template does not show.

Hydra 1.3 renders the app's help (``hydra.help.template``, ours in
``conf/hydra/help/vbisim.yaml``) by substituting ``$FLAGS_HELP``, ``$HYDRA_CONFIG_GROUPS``,
``$APP_CONFIG_GROUPS`` and ``$CONFIG``, and computes all four first, whether the template
uses them or not. The two group listings load every option of every config group (a deep
copy of the config repository each): about a third of ``python -m validate --help``. Our
template lists the groups itself, so :func:`install` makes Hydra compute only what the
template names; a template that names them gets them as before, the same text.
"""

from __future__ import annotations

import string


def lazy_get_help(self, help_cfg, cfg, args_parser, resolve: bool) -> str:
    """``Hydra.get_help`` (hydra/_internal/hydra.py, 1.3), computing only the
    placeholders ``help_cfg.template`` contains."""
    from omegaconf import OmegaConf

    template = string.Template(help_cfg.template)
    used = set(template.get_identifiers())

    def is_hydra_group(x: str) -> bool:
        return x.startswith("hydra/") or x == "hydra"

    values = {
        "FLAGS_HELP": lambda: self.format_args_help(args_parser),
        "HYDRA_CONFIG_GROUPS": lambda: self.format_config_groups(is_hydra_group),
        "APP_CONFIG_GROUPS": lambda: self.format_config_groups(lambda x: not is_hydra_group(x)),
        "CONFIG": lambda: OmegaConf.to_yaml(cfg, resolve=resolve),
    }
    return template.substitute({key: make() for key, make in values.items() if key in used})


def replace_hydra_method(name: str, params: list[str], replacement):
    """Put ``replacement`` in place of ``Hydra.<name>`` (hydra/_internal/hydra.py) where that
    is the method it was written against: Hydra 1.3, parameters ``params``. Returns the method
    it replaced, or None (nothing changed)."""
    import inspect

    import hydra
    from hydra._internal.hydra import Hydra

    if not hydra.__version__.startswith("1.3."):
        return None
    original = getattr(Hydra, name, None)
    try:
        found = list(inspect.signature(original).parameters)
    except (TypeError, ValueError):
        return None
    if found != params:
        return None
    setattr(Hydra, name, replacement)
    return original


def install() -> bool:
    """Use :func:`lazy_get_help` for this process's ``--help``, where Hydra's ``get_help``
    is the one it reproduces (Hydra 1.3, the same parameters); True if it was installed."""
    params = ["self", "help_cfg", "cfg", "args_parser", "resolve"]
    return replace_hydra_method("get_help", params, lazy_get_help) is not None
