"""The docstring examples of the public API run as tests (default test command and CI).

Each module listed must hold examples, and every example must give the output it shows.
"""

import doctest
import importlib

import pytest

MODULES = (
    "vbisim.signals",
    "vbisim.units",
    "validate.keys",
    "validate.config_tools",
    "validate.text",
)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS, report=True, verbose=False)
    assert result.attempted > 0, f"{name} has no docstring examples"
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples of {name} failed"
