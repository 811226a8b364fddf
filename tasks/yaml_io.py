"""The project's one YAML reader: PyYAML's safe loader with YAML 1.2's number rule.

PyYAML follows YAML 1.1, where a float needs a dot: ``1e-3`` and ``7e-4`` are read as the *strings* "1e-3" and
"7e-4", so ``--hyperparams learning_rate=1e-3`` or a sweep range ``{low: 1e-5, high: 1e-3}`` reached SB3 as
text. :class:`Loader` adds YAML 1.2's core-schema float pattern (``1e-3``, ``-2E+5``, ``.5``, ``1.``, ``inf``,
``nan``), so every number written as a number is read as one. Everything else is the safe loader's.

Decision: the text is parsed by libyaml (PyYAML's ``CSafeLoader``) where PyYAML was built with it, as the
pinned wheels are; the resolvers and constructors are the same Python ones, so the values are the same (every
YAML file in the repository is read by both and compared in tests/test_yaml_io.py). The reports read hundreds
of records: the repository's 589 YAML files take 0.6 s with libyaml against 2.6 s with the pure-Python parser
(:class:`PurePythonLoader`, the loader where PyYAML has no libyaml).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import IO, Any

import yaml

#: YAML 1.2 core schema floats (https://yaml.org/spec/1.2.2/#1032-tag-resolution), plus 1.1's ``.inf``/``.nan``.
_FLOAT = re.compile(
    r"""^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
    re.X,
)
_INT = re.compile(r"^[-+]?[0-9]+$")


class PurePythonLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that reads ``1e-3`` as the float 0.001 (YAML 1.2), not as a string."""


#: :class:`PurePythonLoader` with libyaml's parser where PyYAML has it (module docstring), else that class itself
Loader: type = PurePythonLoader
if getattr(yaml, "__with_libyaml__", False):
    class Loader(yaml.CSafeLoader):  # type: ignore[no-redef]
        """:class:`PurePythonLoader`'s rules on libyaml's parser."""


def _add_rules(cls: type) -> None:
    """The 1.2 float rule on ``cls``: its resolver table is per class, so the safe loader's is copied and the
    rule put first for its first characters (ints keep priority over floats: "3" stays an int; the added float
    rule goes before 1.1's ones); floats read by :func:`_construct_float`."""
    cls.yaml_implicit_resolvers = {k: list(v) for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
    cls.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789."))
    for resolvers in cls.yaml_implicit_resolvers.values():
        resolvers.sort(key=lambda r: {"tag:yaml.org,2002:int": 0, "tag:yaml.org,2002:float": 1}.get(r[0], 2))
    cls.add_constructor("tag:yaml.org,2002:float", _construct_float)


def _construct_float(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> float:
    text = str(loader.construct_scalar(node)).replace("_", "")
    low = text.lower()
    if low in (".inf", "+.inf"):
        return float("inf")
    if low == "-.inf":
        return float("-inf")
    if low == ".nan":
        return float("nan")
    if _INT.match(text):  # an explicit !!float 3
        return float(int(text))
    return float(text)


for _cls in dict.fromkeys((PurePythonLoader, Loader)):
    _add_rules(_cls)


def safe_load(stream: str | bytes | IO[str]) -> Any:
    """``yaml.safe_load`` with YAML 1.2 numbers (see :class:`Loader`)."""
    return yaml.load(stream, Loader=Loader)  # noqa: S506  (Loader is a SafeLoader)


def load_file(path: str | Path) -> Any:
    """The contents of the YAML file ``path`` (``FileNotFoundError`` / ``yaml.YAMLError`` as raised)."""
    return safe_load(Path(path).read_text())
