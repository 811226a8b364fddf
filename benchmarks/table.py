"""Print a Markdown table and save it under ``benchmarks/results/``."""

from __future__ import annotations

from pathlib import Path


def save_table(rows: list[str], name: str, save: bool = True) -> Path:
    """Print ``rows`` (already Markdown lines) and, with ``save`` (a script's ``--no-save`` turns it off), write
    them to ``benchmarks/results/<name>.md``; returns that path."""
    table = "\n".join(rows)
    print("\n" + table)
    out = Path(__file__).parent / "results" / f"{name}.md"
    if not save:
        return out
    out.parent.mkdir(exist_ok=True)
    out.write_text(table + "\n")
    return out
