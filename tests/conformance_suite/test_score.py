"""Per-directory scores against a baseline."""

from __future__ import annotations

from pathlib import Path

from pywebgl.conformance.results import PageResult, read_results, write_results
from pywebgl.conformance.summary import format_table, group_of, score


def test_results_round_trip_through_jsonl(tmp_path: Path) -> None:
    results = [PageResult("conformance/a/x.html", True, 3, 1, False, 1.234, None),
               PageResult("conformance/b/y.html", False, 0, 0, True, 9.0, "timed out after 9 s")]
    write_results(tmp_path / "r.jsonl", results)
    first = (tmp_path / "r.jsonl").read_text().splitlines()[0]
    assert first == ('{"path": "conformance/a/x.html", "complete": true, "pass": 3, "fail": 1,'
                     ' "timeout": false, "seconds": 1.23, "error": null}')
    back = read_results(tmp_path / "r.jsonl")
    assert back["conformance/b/y.html"].timeout and back["conformance/b/y.html"].error
    assert back["conformance/a/x.html"].pass_ == 3


def test_share_of_the_baseline_caps_each_page_at_the_baselines_count() -> None:
    ours = [PageResult("conformance/glsl/functions/a.html", True, 10, 0),
            PageResult("conformance/glsl/b.html", True, 50, 0),  # more than Chromium: capped
            PageResult("conformance/more/c.html", False, 0, 1, True),
            PageResult("conformance/more/new.html", True, 4, 0)]  # not in the baseline
    baseline = {"conformance/glsl/functions/a.html": PageResult("a", True, 20, 0),
                "conformance/glsl/b.html": PageResult("b", True, 40, 0),
                "conformance/more/c.html": PageResult("c", True, 40, 0)}
    groups, total = score(ours, baseline)
    assert group_of("conformance/glsl/functions/a.html") == "conformance/glsl"
    assert groups["conformance/glsl"].of_baseline == (10 + 40) / 60
    assert groups["conformance/more"].of_baseline == 0.0
    assert groups["conformance/more"].timeouts == 1
    assert total.passed == 64 and total.baseline_passed == 100 and total.matched == 50
    table = format_table(groups, total)
    assert "conformance/glsl" in table and "83.3 %" in table and "50.0 %" in table


def test_depth_zero_scores_each_page_on_its_own_row() -> None:
    long_name = "conformance/extensions/a-page-name-longer-than-thirty-four-characters.html"
    ours = [PageResult(long_name, True, 5, 0), PageResult("conformance/extensions/b.html", True, 1, 0)]
    baseline = {long_name: PageResult(long_name, True, 10, 0)}
    groups, total = score(ours, baseline, depth=0)
    assert set(groups) == {long_name, "conformance/extensions/b.html"}
    table = format_table(groups, total, "page")
    assert table.splitlines()[0].startswith("page ")
    assert f"{long_name} " in table and "50.0 %" in table


def test_score_option_tables_an_earlier_run_without_running_pages(tmp_path: Path, capsys) -> None:
    from pywebgl.cli import main

    run = tmp_path / "run.jsonl"
    write_results(run, [PageResult("conformance/x/p.html", True, 2, 1),
                        PageResult("conformance/y/q.html", True, 4, 0)])
    base = tmp_path / "base.jsonl"
    write_results(base, [PageResult("conformance/x/p.html", True, 4, 0)])
    args = ["conformance", "--score", str(run), "--baseline", str(base)]
    assert main([*args, "--per-page", "--only", "conformance/x/"]) == 0
    out = capsys.readouterr().out
    assert "conformance/x/p.html" in out and "conformance/y/q.html" not in out and "50.0 %" in out
    (tmp_path / "bad.jsonl").write_text('{"x": 1}\n')
    assert main(["conformance", "--score", str(tmp_path / "bad.jsonl")]) == 2
    assert "is not a results file" in capsys.readouterr().err
