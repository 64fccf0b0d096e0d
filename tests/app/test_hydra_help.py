"""``--help`` computes only what the help template shows (validate/hydra_help.py)."""

from __future__ import annotations

from types import SimpleNamespace

from omegaconf import OmegaConf

from validate.hydra_help import lazy_get_help


class _FakeHydra:
    def __init__(self):
        self.calls = []

    def format_args_help(self, parser):
        self.calls.append("flags")
        return "FLAGS"

    def format_config_groups(self, predicate):
        self.calls.append("groups")
        return "hydra-groups" if predicate("hydra/launcher") else "app-groups"


def _help(template: str):
    hydra = _FakeHydra()
    text = lazy_get_help(
        hydra, SimpleNamespace(template=template), OmegaConf.create({"a": 1}), None, False
    )
    return text, hydra.calls


def test_a_template_without_group_listings_computes_none():
    text, calls = _help("usage\n$FLAGS_HELP\n")
    assert text == "usage\nFLAGS\n"
    assert calls == ["flags"]


def test_a_template_with_every_placeholder_gets_hydras_text():
    text, calls = _help("$APP_CONFIG_GROUPS|$HYDRA_CONFIG_GROUPS|$FLAGS_HELP|$CONFIG")
    assert text == "app-groups|hydra-groups|FLAGS|a: 1\n"
    assert sorted(calls) == ["flags", "groups", "groups"]


def test_the_apps_help_is_hydras_own(tmp_path):
    """The app's --help text, rendered the lazy way, equals Hydra's own rendering."""
    import subprocess
    import sys

    script = (
        "import sys\n"
        "from validate import app, hydra_help\n"
        "if sys.argv[1] == 'lazy': hydra_help.install()\n"
        "sys.argv = ['validate', '--help']\n"
        "app.main()\n"
    )
    texts = [
        subprocess.run(
            [sys.executable, "-c", script, mode],
            capture_output=True,
            text=True,
            cwd=tmp_path,
            timeout=120,
        ).stdout
        for mode in ("hydra", "lazy")
    ]
    assert "Usage:" in texts[0]
    assert texts[1] == texts[0]
