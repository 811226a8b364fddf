"""Print a Markdown table and save it under ``benchmarks/results/``."""

from __future__ import annotations

from pathlib import Path


def save_table(rows: list[str], name: str) -> Path:
    """Print ``rows`` (already Markdown lines) and write them to ``benchmarks/results/<name>.md``."""
    table = "\n".join(rows)
    print("\n" + table)
    out = Path(__file__).parent / "results" / f"{name}.md"
    out.parent.mkdir(exist_ok=True)
    out.write_text(table + "\n")
    return out
