"""Compiled kernels (numba) of the coil model and of the rigid engine's sub-step (issue 30).

The same arithmetic as the pure-numpy path (:mod:`magman_env.physics.coil_model`, ``RigidEngine._advance``)
written as loops over balls and coils that numba compiles: at 20 balls x 64 coils numpy's per-call overhead,
not the arithmetic, is the cost, and a compiled loop pays neither it nor an allocation. Every kernel writes
into arrays its caller owns, so a sub-step allocates nothing.

Which path runs: the environment variable ``MAGMAN_KERNELS`` (``numba``, the default, or ``numpy``), read at
import, or :func:`use` / :func:`backend` at run time. Engines and actuations choose when they are built; the
functions of ``coil_model`` at each call. Without numba installed the numpy path runs.

numba is imported, and the kernels (:mod:`magman_env.physics.compiled`) compiled or loaded from numba's
cache (``cache=True``, ``__pycache__``), on first use, so ``import magman_env`` does not pay for it.
"""

from __future__ import annotations

import importlib.util
import os
from collections.abc import Iterator
from contextlib import contextmanager
from types import ModuleType

BACKENDS = ("numba", "numpy")


def _requested() -> str:
    name = os.environ.get("MAGMAN_KERNELS", "numba").strip().lower() or "numba"
    if name not in BACKENDS:
        raise ValueError(f"MAGMAN_KERNELS must be one of {BACKENDS}, got {name!r}")
    return name


BACKEND = _requested()
_NUMBA = importlib.util.find_spec("numba") is not None


def use(name: str) -> None:
    """Select the path (``numba`` or ``numpy``) for engines and actuations built from now on."""
    global BACKEND
    if name not in BACKENDS:
        raise ValueError(f"kernels must be one of {BACKENDS}, got {name!r}")
    BACKEND = name


@contextmanager
def backend(name: str) -> Iterator[None]:
    """``with backend("numpy"): ...`` builds and runs with that path, then restores the previous one."""
    saved = BACKEND
    use(name)
    try:
        yield
    finally:
        use(saved)


def compiled() -> bool:
    """True when the compiled path is selected and numba is installed."""
    return BACKEND == "numba" and _NUMBA


def kernels() -> ModuleType:
    """The compiled kernels' module (:mod:`magman_env.physics.compiled`), imported on first use: numba
    compiles each kernel at its first call, or loads it from its on-disk cache (``cache=True``)."""
    from magman_env.physics import compiled

    return compiled
