"""The project's YAML reader reads numbers as numbers (YAML 1.2), where PyYAML's YAML 1.1 rule reads ``1e-3`` as
a string (issue 27)."""

from __future__ import annotations

import math

import pytest
import yaml

from tasks.yaml_io import safe_load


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
