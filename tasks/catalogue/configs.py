"""Hyperparameters in the RL Baselines3 Zoo format: YAML keyed by env id, read with a safe loader, with
zoo-style strings such as ``policy_kwargs: "dict(net_arch=[256, 256])"`` read by a restricted parser (only
``dict(...)`` calls, literals, lists and a few named activation functions), never ``eval``."""

from __future__ import annotations

import ast
import inspect
import math
import re
from pathlib import Path
from typing import Any

import yaml

from tasks.paths import CONFIG_DIR
from tasks.yaml_io import safe_load

#: the algorithms: SB3's SAC and DDPG, sb3-contrib's TQC and CrossQ (issue 31)
ALGOS = ("sac", "ddpg", "tqc", "crossq")
#: their names in tables, labels and messages
ALGO_NAMES = {"sac": "SAC", "ddpg": "DDPG", "tqc": "TQC", "crossq": "CrossQ"}
#: the algorithms the project's own policies (SetPolicy, ResidualPolicy) are registered for
CUSTOM_POLICY_ALGOS = ("sac", "ddpg")
#: the project's policies, by name, and the algorithms each is built for
CUSTOM_POLICIES = {"SetPolicy": CUSTOM_POLICY_ALGOS, "ResidualPolicy": ("sac", "ddpg", "tqc", "crossq")}
#: the sb3-contrib algorithms, by name
CONTRIB = {"tqc": "TQC", "crossq": "CrossQ"}
#: keys the zoo handles itself rather than passing to the algorithm
ZOO_KEYS = {"n_timesteps", "policy", "policy_kwargs", "env_wrapper", "normalize", "noise_type", "noise_std",
            "n_envs", "frame_stack", "callback", "vec_env_wrapper", "replay_buffer_class", "replay_buffer_kwargs",
            "trained_agent", "actor_warmup", "demonstrations"}
ACTIVATIONS = {"nn.ReLU", "nn.Tanh", "nn.ELU", "nn.LeakyReLU", "nn.SiLU", "nn.GELU"}
#: numeric hyperparameters: (an integer?, lowest, highest, lowest allowed) - the values SB3 accepts
NUMBERS: dict[str, tuple[bool, float, float, bool]] = {
    "learning_rate": (False, 0.0, math.inf, False),
    "batch_size": (True, 1, math.inf, True),
    "buffer_size": (True, 1, math.inf, True),
    "learning_starts": (True, 0, math.inf, True),
    "tau": (False, 0.0, 1.0, False),
    "gamma": (False, 0.0, 1.0, True),
    "train_freq": (True, 1, math.inf, True),
    "gradient_steps": (True, -1, math.inf, True),  # -1: as many gradient steps as env steps
    "target_update_interval": (True, 1, math.inf, True),
    "n_timesteps": (True, 1, math.inf, True),
    "actor_warmup": (True, 0, math.inf, True),
    "noise_std": (False, 0.0, math.inf, True),
    "n_envs": (True, 1, math.inf, True),
    "n_steps": (True, 1, math.inf, True),  # n-step returns
    "top_quantiles_to_drop_per_net": (True, 0, math.inf, True),  # TQC (below n_quantiles: validate_hyperparams)
    "policy_delay": (True, 1, math.inf, True),  # CrossQ: critic steps per actor step
}
#: numeric ``policy_kwargs`` keys, as :data:`NUMBERS`
POLICY_NUMBERS: dict[str, tuple[bool, float, float, bool]] = {
    "n_quantiles": (True, 1, math.inf, True),  # TQC
    "n_critics": (True, 1, math.inf, True),
    "batch_norm_momentum": (False, 0.0, 1.0, False),  # CrossQ's batch renorm
    "batch_norm_eps": (False, 0.0, math.inf, False),
    "renorm_warmup_steps": (True, 0, math.inf, True),
}


def parse_python_literal(text: str) -> Any:
    """A zoo string like ``dict(net_arch=[256, 256], activation_fn=nn.ReLU)``: dict calls, literals, lists,
    tuples and the names in ``ACTIVATIONS`` only (returned as their dotted name)."""

    def conv(node: ast.AST) -> Any:
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "dict" and not node.args:
            return {kw.arg: conv(kw.value) for kw in node.keywords if kw.arg is not None}
        if isinstance(node, ast.Dict):
            return {conv(k): conv(v) for k, v in zip(node.keys, node.values, strict=True) if k is not None}
        if isinstance(node, ast.List | ast.Tuple):
            return [conv(e) for e in node.elts]
        if isinstance(node, ast.Constant):
            return node.value
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) and isinstance(node.operand, ast.Constant):
            return -node.operand.value
        if isinstance(node, ast.Attribute) and ast.unparse(node) in ACTIVATIONS:
            return ast.unparse(node)
        raise ValueError(f"not allowed in a config string: {ast.unparse(node)!r}")

    return conv(ast.parse(text, mode="eval").body)


def algo_name(algo: str) -> str:
    """``algo`` as tables and messages write it: "SAC", "DDPG", "TQC", "CrossQ"."""
    return ALGO_NAMES.get(algo, algo.upper())


def algo_class(algo: str) -> type:
    """The SB3 (SAC, DDPG) or sb3-contrib (TQC, CrossQ) class of ``algo`` (``ValueError`` listing the valid
    ones)."""
    if algo not in ALGOS:
        raise ValueError(f"unknown algorithm {algo!r}; valid: {', '.join(ALGOS)}")
    import tasks.policies.residual_policy  # noqa: F401  (adds "ResidualPolicy" to SAC's and TD3's policy_aliases)
    import tasks.policies.set_policy  # noqa: F401  (adds "SetPolicy" likewise)

    if algo in CONTRIB:
        import sb3_contrib

        return getattr(sb3_contrib, CONTRIB[algo])
    import stable_baselines3

    return getattr(stable_baselines3, algo.upper())


def check_policy(algo: str, policy: Any, where: str = "hyperparameters") -> None:
    """``ValueError`` (one line) unless ``policy`` is one of ``algo``'s policy names (or a class)."""
    if not isinstance(policy, str):
        return
    cls = algo_class(algo)
    if policy in cls.policy_aliases:
        return
    if policy in CUSTOM_POLICIES:
        raise ValueError(f"policy {policy!r} in {where} is built for {', '.join(CUSTOM_POLICIES[policy])} only, not "
                         f"{algo}; valid for {algo}: {', '.join(sorted(cls.policy_aliases))}")
    raise ValueError(f"unknown policy {policy!r} for {algo} in {where}; valid: {', '.join(sorted(cls.policy_aliases))}")


def allowed_hyperparams(algo: str) -> set[str]:
    """Every key a zoo entry for ``algo`` may hold: the algorithm's arguments and the zoo's own keys."""
    cls = algo_class(algo)
    return set(inspect.signature(cls.__init__).parameters) - {"self", "env"} | ZOO_KEYS


def policy_kwargs_allowed(algo: str, policy: str = "MlpPolicy") -> set[str]:
    """The keyword arguments ``policy_kwargs`` may carry for ``algo``'s ``policy``."""
    cls = algo_class(algo)
    policy_cls = cls.policy_aliases.get(policy) if isinstance(policy, str) else policy
    if policy_cls is None:
        raise ValueError(f"unknown policy {policy!r} for {algo}; valid: {', '.join(sorted(cls.policy_aliases))}")
    skip = {"self", "observation_space", "action_space", "lr_schedule"}
    return set(inspect.signature(policy_cls.__init__).parameters) - skip


def validate_hyperparams(algo: str, params: dict[str, Any], where: str = "hyperparameters") -> dict[str, Any]:
    """Check ``params`` (a zoo entry, possibly with overrides) against ``algo``: known names, a known policy,
    known ``policy_kwargs`` keys and activations; returns it with ``policy_kwargs`` parsed. Every error is one
    ``ValueError`` line naming the bad key and the valid ones."""
    allowed = allowed_hyperparams(algo)
    unknown = sorted(set(params) - allowed)
    if unknown:
        raise ValueError(f"unknown hyperparameter(s) {unknown} for {algo} in {where}; valid: {sorted(allowed)}")
    params = dict(params)
    if "policy" in params:
        check_policy(algo, params["policy"], where)
    if algo == "crossq" and params.get("demonstrations"):
        # DAgger regresses the actor outside SB3's train/eval switching; CrossQ's actor batch-renormalises
        raise ValueError(f"demonstrations in {where} are for sac, ddpg and tqc (CrossQ's batch-renormalised "
                         "actor is not regressed by DAgger)")
    demos = params.get("demonstrations")
    if isinstance(demos, str):
        demos = params["demonstrations"] = parse_python_literal(demos)
    if demos is not None:
        from tasks.catalogue.demo_spec import Demonstrations
        from tasks.errors import UsageError

        try:
            Demonstrations.parse(demos)
        except UsageError as exc:
            raise ValueError(f"{exc} (in {where})") from None
    kwargs = params.get("policy_kwargs")
    if isinstance(kwargs, str):
        kwargs = params["policy_kwargs"] = parse_python_literal(kwargs)
    if kwargs is not None:
        if not isinstance(kwargs, dict):
            raise ValueError(f"policy_kwargs in {where} must be a dict, got {kwargs!r}")
        valid = policy_kwargs_allowed(algo, params.get("policy", "MlpPolicy"))
        bad = sorted(set(kwargs) - valid)
        if bad:
            raise ValueError(f"unknown policy_kwargs key(s) {bad} for {algo} in {where}; valid: {sorted(valid)}")
        act = kwargs.get("activation_fn")
        if act is not None and isinstance(act, str) and act not in ACTIVATIONS and f"nn.{act}" not in ACTIVATIONS:
            raise ValueError(f"policy_kwargs activation_fn {act!r} in {where}; valid: {sorted(ACTIVATIONS)}")
        arch = kwargs.get("net_arch")
        if arch is not None and not (isinstance(arch, list | dict) and all(
                isinstance(v, int) and v > 0 for v in (arch if isinstance(arch, list) else
                                                       [x for vs in arch.values() for x in vs]))):
            raise ValueError(f"policy_kwargs net_arch in {where} must be a list of positive layer sizes, "
                             f"got {arch!r}")
        for key, value in kwargs.items():
            if key in POLICY_NUMBERS and not number_ok(key, value):
                raise ValueError(f"policy_kwargs {key} in {where} must be {number_rule_text(key)}, got {value!r}")
    if algo == "tqc":  # SB3 keeps n_critics x (n_quantiles - drop) target quantiles: at least one
        n_quantiles = int((kwargs or {}).get("n_quantiles", 25))
        drop = params.get("top_quantiles_to_drop_per_net", 2)
        if _is_number(drop) and drop >= n_quantiles:
            raise ValueError(f"top_quantiles_to_drop_per_net in {where} must be below n_quantiles "
                             f"({n_quantiles}), got {drop!r}")
    for key, value in params.items():
        check_value(key, value, where)
    return params


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def number_rule_text(name: str) -> str:
    """The values a numeric hyperparameter takes, in words: "an integer >= 1", "a number in (0, 1]"."""
    integer, low, high, low_in = {**NUMBERS, **POLICY_NUMBERS}[name]
    if high == math.inf:
        return f"{'an integer' if integer else 'a number'} {'>=' if low_in else '>'} {low:g}"
    return f"a number in {'[' if low_in else '('}{low:g}, {high:g}]"


def number_ok(name: str, value: Any) -> bool:
    """Whether ``value`` is a valid value of the numeric hyperparameter ``name`` (see :data:`NUMBERS`)."""
    integer, low, high, low_in = {**NUMBERS, **POLICY_NUMBERS}[name]
    return _is_number(value) and (not integer or int(value) == value) and (
        value >= low if low_in else value > low) and value <= high


def check_value(name: str, value: Any, where: str = "hyperparameters") -> None:
    """``ValueError`` (one line naming ``name``, ``where`` and the valid values) unless ``value`` has the type
    and range SB3 needs for ``name``: the bounds of :data:`NUMBERS`, ``train_freq`` an integer >= 1 or
    ``[n, "step" | "episode"]``, ``ent_coef`` a number > 0 or ``"auto"`` / ``"auto_<initial>"``,
    ``target_entropy`` a number or ``"auto"``. Other names are not checked here."""
    if name == "train_freq" and isinstance(value, list | tuple):
        ok = len(value) == 2 and number_ok(name, value[0]) and value[1] in ("step", "episode")
        if not ok:
            raise ValueError(f"train_freq in {where} must be an integer >= 1 or [n, 'step' | 'episode'], "
                             f"got {value!r}")
    elif name in NUMBERS:
        if not number_ok(name, value):
            raise ValueError(f"{name} in {where} must be {number_rule_text(name)}, got {value!r}")
    elif name == "ent_coef":
        auto = isinstance(value, str) and re.fullmatch(r"auto(_[0-9.eE+-]+)?", value) is not None
        if not auto and not (_is_number(value) and value > 0):
            raise ValueError(f"ent_coef in {where} must be a number > 0, 'auto' or 'auto_<initial value>', "
                             f"got {value!r}")
    elif name == "target_entropy" and value != "auto" and not _is_number(value):
        raise ValueError(f"target_entropy in {where} must be a number or 'auto', got {value!r}")


def read_yaml(path: str | Path, missing: str, error: type[Exception] = ValueError) -> Any:
    """The safe-loaded contents of a YAML file (:mod:`tasks.yaml_io`: ``1e-3`` is a number); ``error(missing)``
    when it does not exist, ``error`` naming the file and the parser's message (one line) when it is not YAML."""
    try:
        with open(path) as fh:
            return safe_load(fh)
    except FileNotFoundError:
        raise error(missing) from None
    except yaml.YAMLError as exc:
        raise error(f"{path} is not valid YAML: {' '.join(str(exc).split())}") from None


def read_zoo_file(path: Path) -> dict[str, Any]:
    """A zoo YAML file (safe loader; anchors and ``<<`` merges as rl_zoo3 reads them)."""
    data = read_yaml(path, f"no hyperparameter file {path}")
    if not isinstance(data, dict):
        raise ValueError(f"{path}: a zoo file is a mapping of env ids to hyperparameters")
    return data


def load_hyperparams(algo: str, env_id: str | tuple[str, ...], path: Path | None = None) -> dict[str, Any]:
    """The zoo entry for ``env_id`` in ``zoo_configs/<algo>.yml``, validated against the algorithm. A tuple
    of ids is tried in order (a task's own id, then its base env's)."""
    algo_class(algo)
    path = Path(path) if path is not None else CONFIG_DIR / f"{algo}.yml"
    data = read_zoo_file(path)
    keys = (env_id,) if isinstance(env_id, str) else tuple(env_id)
    key = next((k for k in keys if k in data), None)
    if key is None:
        raise ValueError(f"{path} has no entry for {keys[0]!r}; it has {sorted(data)}")
    return validate_hyperparams(algo, dict(data[key]), f"{path} [{key}]")


def task_hyperparams(algo: str, task: str, path: Path | None = None) -> dict[str, Any]:
    """The hyperparameters of catalogue ``task``: its own entry (``MagManTask/<task>-v0``), else its base
    env's."""
    from tasks.catalogue.tasks import get_task

    spec = get_task(task)
    if path is None and not has_task_entry(algo, task):
        raise ValueError(no_entry_text(algo, task))
    return load_hyperparams(algo, (spec.gym_id, spec.env_id), path)


def no_entry_text(algo: str, task: str) -> str:
    """The one line for a task :func:`has_task_entry` says ``algo`` does not train."""
    from tasks.catalogue.tasks import get_task

    return (f"{CONFIG_DIR.name}/{algo}.yml has no entry for task {task!r} ({get_task(task).gym_id}): its "
            f"{CONFIG_DIR.name}/sac.yml entry is a set-policy, DAgger or fine-tuning one, which are for "
            f"{', '.join(CUSTOM_POLICY_ALGOS)}; train it with one of those, or give a conf file")


def has_task_entry(algo: str, task: str) -> bool:
    """Whether ``zoo_configs/<algo>.yml`` trains catalogue ``task``: it has the task's own entry, or
    ``zoo_configs/sac.yml`` has none either (the base env's entry is the task's). A task with its own SAC entry
    but none for ``algo`` (TQC and CrossQ have no set-policy, DAgger or fine-tuning entries) is not trained
    from its base env's MLP entry in its place."""
    from tasks.catalogue.tasks import get_task

    gym_id = get_task(task).gym_id
    return gym_id in read_zoo_file(CONFIG_DIR / f"{algo}.yml") or gym_id not in read_zoo_file(CONFIG_DIR / "sac.yml")


def resolve_policy_kwargs(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Turn activation names into torch classes for SB3."""
    out = dict(kwargs)
    if isinstance(out.get("activation_fn"), str):
        from torch import nn

        out["activation_fn"] = getattr(nn, out["activation_fn"].split(".")[-1])
    return out
