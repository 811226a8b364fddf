"""The learning benchmark's figure of one task: each (recipe, algorithm)'s curves as a band over its seeds (the
mean line, min - max band, on a common step grid; :func:`tasks.evaluation.report.band`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any


def task_figure(task: str, curves: dict[tuple[str, str], list[Any]], labels: dict[tuple[str, str], str],
                path: Path, window: int) -> bool:
    """Draw ``path``: one band per (recipe, algo) of ``curves`` ((steps, value) arrays per seed). Returns False
    (and draws nothing) when no curve has a point."""
    from tasks.catalogue.configs import algo_name
    from tasks.evaluation.report import band

    drawn = [(key, band(data), len(data)) for key, data in sorted(curves.items())]
    drawn = [(key, b, n) for key, b, n in drawn if len(b[0])]
    if not drawn:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    for (recipe, algo), (x, mean, low, high), n in drawn:
        text = f"{recipe}, {labels.get((recipe, algo), algo_name(algo))}, {n} seed{'s' if n > 1 else ''}"
        (line,) = ax.plot(x, mean, label=text)
        ax.fill_between(x, low, high, color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_xlabel("environment steps")
    ax.set_ylabel(f"episode reward (running mean of {window};\nresidual: periodic evaluation's mean)", fontsize=8)
    ax.set_title(task, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100, metadata={"Software": None})
    plt.close(fig)
    return True
