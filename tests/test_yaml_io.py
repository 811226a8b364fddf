"""The project's YAML reader reads numbers as numbers (YAML 1.2), where PyYAML's YAML 1.1 rule reads ``1e-3`` as
a string (issue 27); on libyaml's parser it reads what the pure-Python one reads."""

from __future__ import annotations

import math
import subprocess
from pathlib import Path
from typing import Any

import pytest
import yaml

from tasks.yaml_io import Loader, PurePythonLoader, safe_load

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize(("text", "value"), [("1e-3", 1e-3), ("7e-4", 7e-4), ("-2E+5", -2e5), (".5", 0.5),
                                             ("1.", 1.0), ("1.0e-3", 1e-3), ("!!float 1e5", 1e5),
                                             ("-.inf", -math.inf)])
def test_floats_without_a_dot_are_floats(text: str, value: float) -> None:
    got = safe_load(text)
    assert isinstance(got, float) and got == value


def test_pyyaml_alone_reads_them_as_strings() -> None:
    """The reason this module exists: if PyYAML ever reads 1e-3 as a float, it can go."""
    assert yaml.safe_load("1e-3") == "1e-3"


@pytest.mark.parametrize(("text", "value"), [("3", 3), ("-3", -3), ("0x10", 16), ("abc", "abc"), ("1e3x", "1e3x"),
                                             ("yes", True), ("null", None)])
def test_everything_else_as_the_safe_loader(text: str, value: object) -> None:
    got = safe_load(text)
    assert got == value and type(got) is type(value)


def test_nested_and_nan() -> None:
    got = safe_load("{lr: 1e-3, range: {low: -1e-5, high: 1e-2}, x: .nan}")
    assert got["lr"] == 1e-3 and got["range"] == {"low": -1e-5, "high": 1e-2} and math.isnan(got["x"])


def test_unsafe_tags_are_refused() -> None:
    with pytest.raises(yaml.YAMLError):
        safe_load("!!python/object/apply:os.system ['true']")


def test_the_loader_is_libyamls_where_pyyaml_has_it() -> None:
    assert issubclass(Loader, yaml.CSafeLoader) == bool(yaml.__with_libyaml__)


def _same(a: Any, b: Any) -> bool:
    """Equal values of equal types all the way down (a NaN equals a NaN)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return list(a) == list(b) and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


def test_both_parsers_read_the_repositorys_yaml_alike() -> None:
    """Every zoo config, recipe and sweep (anchors, merge keys, ``!!float``), the learning matrix and every
    eighth of the committed records and agents' files: the same values of the same types from both loaders."""
    listed = subprocess.run(["git", "ls-files", "*.yml", "*.yaml"], cwd=ROOT, capture_output=True, text=True)
    files = sorted(listed.stdout.split()) if listed.returncode == 0 else []
    if not files:
        pytest.skip("not a git checkout")
    configs = [f for f in files if not f.startswith(("benchmarks/results/", "benchmarks/agents/"))]
    records = [f for f in files if f not in configs][::8]
    assert any(f.startswith("zoo_configs/") for f in configs) and records
    for name in configs + records:
        text = (ROOT / name).read_text()
        assert _same(yaml.load(text, Loader=Loader), yaml.load(text, Loader=PurePythonLoader)), name  # noqa: S506
