"""The README is a manual whose tables come from the catalogues: every generated block is what
``python -m tasks.cli readme --write`` gives now, its prose stays short, and every link into docs/ resolves.
The tables follow the catalogues (a new recipe or default shows up), and the ``tasks`` / ``recipes`` /
``readme`` commands print them, name stale blocks (exit status 1) and report bad input in one line."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import tasks.catalogue.recipes
from tasks import cli
from tasks.catalogue import tables
from tasks.catalogue.recipes import DEFAULT_RECIPES, RECIPES, Recipe
from tasks.catalogue.tasks import TASKS
from tasks.errors import UsageError

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
#: the issue's "at most about 1,500 words of prose", with a little room
MAX_PROSE_WORDS = 1600
#: the docs pages the README must link (issue 28 item 8)
DOC_PAGES = ("training.md", "sweeps.md", "learning-benchmark.md", "viewer.md", "model.md")


def test_the_generated_tables_in_the_readme_are_fresh() -> None:
    stale = tables.stale_blocks(README.read_text())
    assert stale == [], f"stale README block(s) {stale}: run python -m tasks.cli readme --write"


def test_the_readme_prose_is_short() -> None:
    words = tables.prose_words(README.read_text())
    assert words <= MAX_PROSE_WORDS, f"README has {words} words of prose (at most {MAX_PROSE_WORDS})"


def test_prose_words_leave_out_tables_code_and_comments() -> None:
    text = "one two\n\n```sh\nthree four five\n```\n| six | seven |\n<!-- eight\nnine -->\nten\n"
    assert tables.prose_words(text) == 3


def _links(path: Path) -> list[str]:
    """Relative link targets of a markdown file (no URLs, no pure anchors), anchors cut off."""
    targets = re.findall(r"\]\(([^)\s]+)\)", path.read_text())
    return [t.split("#", 1)[0] for t in targets if not re.match(r"[a-z]+:", t) and not t.startswith("#")]


@pytest.mark.parametrize("page", [README, *sorted((ROOT / "docs").glob("*.md"))], ids=lambda p: p.name)
def test_every_link_resolves(page: Path) -> None:
    missing = [t for t in _links(page) if not (page.parent / t).exists()]
    assert missing == [], f"{page.name} links to missing {missing}"


def test_the_readme_links_every_docs_page() -> None:
    linked = {Path(t).name for t in _links(README)}
    assert set(DOC_PAGES) <= linked, f"README does not link {sorted(set(DOC_PAGES) - linked)}"


def test_a_stale_table_is_found_and_regenerated() -> None:
    text = README.read_text()
    stale = text.replace("| `position` |", "| `position-old` |", 1)
    assert stale != text
    assert tables.stale_blocks(stale) == ["tasks"]
    assert tables.render_readme(stale) == text
    with pytest.raises(UsageError, match="tables:recipes"):
        tables.render_readme(re.sub(r"<!-- /?tables:recipes -->\n?", "", text))


def test_the_tables_follow_the_catalogues(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A recipe added to the catalogue, with an entry for one task and algorithm, and made that task's default,
    shows in both tables with its budget."""
    (tmp_path / "demo").mkdir()
    (tmp_path / "demo" / "sac.yml").write_text("MagManTask/position-v0:\n  n_timesteps: !!float 1.234e3\n")
    monkeypatch.setattr(tasks.catalogue.recipes, "RECIPE_DIR", tmp_path)
    monkeypatch.setitem(RECIPES, "demo", Recipe("demo", "a recipe of this test"))
    monkeypatch.setitem(DEFAULT_RECIPES, "position", "demo")
    row = tables.task_row("position")
    assert row[2] == "demo" and row[3].startswith("1,234"), row
    recipes = {line.split(" | ")[0]: line for line in tables.recipes_table().splitlines()}
    # SAC only, no agent, no record
    assert recipes["| `demo`"].endswith("| `position` | `position` | - | - |"), recipes["| `demo`"]
    assert len(tables.tasks_table().splitlines()) == len(TASKS) + 2


def test_shipped_scores_teachers_and_wall_times(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from tasks.catalogue import recipes

    monkeypatch.setitem(recipes.DEFAULT_RECIPES, "position", "scratch")  # the table shows the default's agent
    agents, runs = tmp_path / "agents", tmp_path / "runs"
    (agents / "position" / "scratch" / "sac").mkdir(parents=True)
    (agents / "position" / "scratch" / "sac" / "score.yml").write_text(
        "setting: position\nsteps: 2000\nepisodes: 20\nfirst_seed: 1000\nparams: {}\nsuccess_rate: 0.95\n"
        "final_loss_median: 1.5e-3\nnormalised_score: null\n")
    references = tmp_path / "references.yml"
    references.write_text("position|position|{}|20|1000:\n  policy: pid\n  success_rate: 1.0\n"
                          "  final_loss_median: 0.0023\n  normalised_score: null\n"
                          "position|position|{}|10|1000:\n  policy: other\n  success_rate: 0.0\n")
    for seed, wall in ((0, 600), (1, 1200)):
        (runs / "position" / "sac").mkdir(parents=True, exist_ok=True)
        (runs / "position" / "sac" / f"seed_{seed}.yml").write_text(
            f"total: 2000\nwall_s: {wall}\ndemo_steps: {3000 * (seed == 0)}\n")
    rows = tables.agent_rows(agents, references, runs)
    assert rows == [["`position/scratch/sac`", "2,000 + 3,000 labelled (DAgger)", "95% success, median error 1.50 mm",
                     "pid: 100% success, median error 2.30 mm"]]
    wall = tables.recorded_wall("position", "sac", runs_dir=runs)
    assert wall is not None and wall.text(2000) == "15 min" and wall.text(4000) == "15 min at 2,000 steps"
    assert tables.recorded_wall("position", "sac", "residual", runs) is None
    assert tables.task_row("position", agents_dir=agents, runs_dir=runs)[5] == "SAC 95%, 1.50 mm"
    # an algorithm whose own default is another recipe shows that recipe's agent, named
    (agents / "position" / "her-fast" / "ddpg").mkdir(parents=True)
    (agents / "position" / "her-fast" / "ddpg" / "score.yml").write_text(
        "setting: position\nsteps: 2000\nepisodes: 20\nfirst_seed: 1000\nparams: {}\nsuccess_rate: 0.5\n"
        "final_loss_median: 9e-3\nnormalised_score: null\n")
    monkeypatch.setitem(recipes.DEFAULT_RECIPE_EXCEPTIONS, ("position", "sac"), "her-fast")
    assert tables.shipped_text("position", "scratch", agents) == "SAC 95%, 1.50 mm"
    assert tables.shipped_text("position", "scratch", agents, defaults=True) == "-"  # SAC's own is her-fast
    monkeypatch.setitem(recipes.DEFAULT_RECIPE_EXCEPTIONS, ("position", "ddpg"), "her-fast")
    assert tables.shipped_text("position", "scratch", agents, defaults=True) == "DDPG 50%, 9.00 mm (her-fast)"


def test_markdown_safe_keeps_code_spans() -> None:
    safe = tables.markdown_safe("zoo_configs/<algo>.yml or `<algo>.yml`")
    assert safe == "zoo_configs/&lt;algo&gt;.yml or `<algo>.yml`"


def test_the_commands(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    cli.main(["tasks"])
    out = capsys.readouterr().out
    assert all(f"| `{name}` |" in out for name in TASKS)
    cli.main(["recipes"])
    assert all(f"| `{name}` |" in line for name, line in zip(RECIPES, capsys.readouterr().out.splitlines()[2:],
                                                             strict=True))
    readme = tmp_path / "README.md"
    readme.write_text(README.read_text().replace("| `position` |", "| `gone` |", 1))
    with pytest.raises(SystemExit) as exc:
        cli.main(["readme", "--path", str(readme)])
    assert exc.value.code == 1 and "tasks" in capsys.readouterr().err
    cli.main(["readme", "--path", str(readme), "--write"])
    assert readme.read_text() == README.read_text()
    readme.write_text("no markers\n")
    with pytest.raises(SystemExit) as exc:
        cli.main(["readme", "--path", str(readme)])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and len(err.strip().splitlines()) == 1 and "tables:main" in err
