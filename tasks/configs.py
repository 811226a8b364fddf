"""Hyperparameters in the RL Baselines3 Zoo format: YAML keyed by env id, read with a safe loader, with
zoo-style strings such as ``policy_kwargs: "dict(net_arch=[256, 256])"`` read by a restricted parser (only
``dict(...)`` calls, literals, lists and a few named activation functions), never ``eval``."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path
from typing import Any

import yaml

CONFIG_DIR = Path(__file__).resolve().parent.parent / "zoo_configs"
ALGOS = ("sac", "ddpg")
#: keys the zoo handles itself rather than passing to the algorithm
ZOO_KEYS = {"n_timesteps", "policy", "policy_kwargs", "env_wrapper", "normalize", "noise_type", "noise_std",
            "n_envs", "frame_stack", "callback", "vec_env_wrapper", "replay_buffer_class", "replay_buffer_kwargs"}
ACTIVATIONS = {"nn.ReLU", "nn.Tanh", "nn.ELU", "nn.LeakyReLU", "nn.SiLU", "nn.GELU"}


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


def algo_class(algo: str) -> type:
    """The SB3 class of ``algo`` (``ValueError`` listing the valid ones)."""
    if algo not in ALGOS:
        raise ValueError(f"unknown algorithm {algo!r}; valid: {', '.join(ALGOS)}")
    import stable_baselines3

    return getattr(stable_baselines3, algo.upper())


def load_hyperparams(algo: str, env_id: str, path: Path | None = None) -> dict[str, Any]:
    """The zoo entry for ``env_id`` in ``zoo_configs/<algo>.yml``, validated against the algorithm."""
    cls = algo_class(algo)
    path = path or CONFIG_DIR / f"{algo}.yml"
    with open(path) as fh:
        data = yaml.safe_load(fh)
    if env_id not in data:
        raise ValueError(f"{path} has no entry for {env_id!r}; it has {sorted(data)}")
    params = dict(data[env_id])
    allowed = set(inspect.signature(cls.__init__).parameters) - {"self", "env"} | ZOO_KEYS
    unknown = sorted(set(params) - allowed)
    if unknown:
        raise ValueError(f"unknown hyperparameter(s) {unknown} for {algo} in {path}; valid: {sorted(allowed)}")
    if isinstance(params.get("policy_kwargs"), str):
        params["policy_kwargs"] = parse_python_literal(params["policy_kwargs"])
    return params


def resolve_policy_kwargs(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Turn activation names into torch classes for SB3."""
    out = dict(kwargs)
    if isinstance(out.get("activation_fn"), str):
        from torch import nn

        out["activation_fn"] = getattr(nn, out["activation_fn"].split(".")[-1])
    return out
