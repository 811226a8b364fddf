"""The shape of ``tasks/`` (issue 28): subpackages a reader can see, the old import paths that saved agents
name still loading, and the catalogue readable without torch."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SUBPACKAGES = {"catalogue", "training", "evaluation", "sweeps", "policies", "learning"}
TOP_MODULES = {"cli", "errors", "paths", "yaml_io", "residual_policy", "set_policy"}


def test_tasks_is_grouped_into_its_subpackages() -> None:
    top = ROOT / "tasks"
    assert {p.name for p in top.iterdir() if (p / "__init__.py").exists()} == SUBPACKAGES
    assert {p.stem for p in top.glob("*.py")} - {"__init__"} == TOP_MODULES


def test_the_old_policy_paths_are_the_same_classes() -> None:
    """SB3 pickles a model's policy class by import path: agents saved before the move name the old ones."""
    import tasks.policies.residual_policy as residual
    import tasks.policies.set_policy as set_policy
    import tasks.residual_policy as old_residual
    import tasks.set_policy as old_set

    assert old_residual.ResidualSACPolicy is residual.ResidualSACPolicy
    assert old_residual.ResidualTD3Policy is residual.ResidualTD3Policy
    assert old_set.SetSACPolicy is set_policy.SetSACPolicy and old_set.SetTD3Policy is set_policy.SetTD3Policy


def test_reading_a_zoo_file_and_the_packages_do_not_load_torch() -> None:
    code = ("import sys; from tasks.catalogue.demo_spec import Demonstrations; "
            "import tasks.catalogue, tasks.training, tasks.evaluation, tasks.sweeps, tasks.policies; "
            "print(sorted(m for m in ('torch', 'stable_baselines3') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_an_old_run_folders_callback_path_is_read_as_todays() -> None:
    """Run folders saved before the grouping name ``tasks.callbacks.ActorWarmup`` in their config.yml."""
    from tasks.training.callbacks import ActorWarmup
    from tasks.training.envs import zoo_classes

    old = [{"tasks.callbacks.ActorWarmup": {"steps": 5}}]
    assert zoo_classes(old, "callback", ("tasks.training.callbacks.",)) == [(ActorWarmup, {"steps": 5})]
    with pytest.raises(ValueError, match="only classes from"):
        zoo_classes(["tasks.sweeps.sweep.launch"], "callback", ("tasks.training.callbacks.",))
