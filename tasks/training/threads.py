"""Threads per training process. Torch's default (one OpenMP thread per core in every process) makes two
concurrent runs on a small machine spin against each other (about 1 step/s each on 2 cores); one thread per
process is as fast for these small networks and lets runs share the machine."""

from __future__ import annotations

import os

#: the project's default: one torch / OpenMP thread per training process (``THREADS=`` / ``--threads``)
DEFAULT_THREADS = 1
ENV_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")


def check_threads(threads: int | None) -> int:
    """``threads`` (None: 0) when it is a thread count (an integer >= 0; 0: torch's default), else a
    :class:`~tasks.errors.UsageError` naming the valid values."""
    from tasks.errors import UsageError

    if threads is None:
        return 0
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 0:
        raise UsageError(f"threads (THREADS=, --threads) must be an integer >= 0, 0 for torch's default "
                         f"(got {threads!r})")
    return threads


def thread_env(threads: int) -> dict[str, str]:
    """Environment variables giving a child process ``threads`` threads (0: torch's default, nothing set); a
    :class:`~tasks.errors.UsageError` for a negative count."""
    return {} if check_threads(threads) == 0 else {name: str(threads) for name in ENV_VARS}


def set_threads(threads: int | None = DEFAULT_THREADS) -> None:
    """Use ``threads`` torch intra-op threads in this process (0 or None: leave torch's default; negative: a
    :class:`~tasks.errors.UsageError`). Sets the OpenMP variables too, which count only if torch is not yet
    imported (the CLI calls this first)."""
    if check_threads(threads) == 0:
        return
    for name, value in thread_env(threads).items():
        os.environ[name] = value
    import torch

    if torch.get_num_threads() != threads:
        torch.set_num_threads(threads)
