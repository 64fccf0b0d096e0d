"""The one key cleaner: MLflow parameter, metric and tag keys.

Every key the app writes (flattened config keys, summary metrics, ``score.*`` keys of catalogue
items) goes through :func:`mlflow_key`, so a key MLflow accepts is left unchanged and one it
refuses is mapped to the same clean key everywhere (docs/architecture.md, file contract).
"""

from __future__ import annotations

import re

#: Longest key MLflow stores.
MAX_KEY_LENGTH = 250

_KEY_BAD_CHARS = re.compile(r"[^A-Za-z0-9_.\- /]")


def mlflow_key(key: object) -> str:
    """``key`` as a key MLflow accepts.

    Characters outside ``[A-Za-z0-9_.- /]`` become ``_``; empty, ``.`` and ``..`` path segments
    are dropped; the result is cut to :data:`MAX_KEY_LENGTH` characters and is never empty.

    >>> mlflow_key("score.T4.7dof.front hop (Hz)")
    'score.T4.7dof.front hop _Hz_'
    >>> mlflow_key("a//b/../c")
    'a/b/c'
    """
    clean = _KEY_BAD_CHARS.sub("_", str(key))
    parts = [p for p in clean.split("/") if p not in ("", ".", "..")]
    clean = "/".join(parts).strip()
    return (clean or "_")[:MAX_KEY_LENGTH]
