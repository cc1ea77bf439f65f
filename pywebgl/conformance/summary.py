"""Scores: per-directory totals of a run, compared with a baseline (Chromium's) page by page."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from pywebgl.conformance.results import PageResult


def group_of(path: str, depth: int = 2) -> str:
    """The directory a page is summarised under: `conformance/glsl/functions/x.html` →
    `conformance/glsl` at depth 2; depth 0 keeps the page itself (a row per page)."""
    if depth <= 0:
        return path
    parts = path.split("/")[:-1]
    return "/".join(parts[:depth]) or "."


@dataclass
class Score:
    pages: int = 0
    complete: int = 0
    timeouts: int = 0
    passed: int = 0
    failed: int = 0
    baseline_pages: int = 0
    baseline_passed: int = 0  # Chromium's passes on the pages it has
    matched: int = 0  # our passes on those pages, each page capped at Chromium's count
    seconds: float = 0.0
    errors: list[str] = field(default_factory=list)

    def add(self, result: PageResult, baseline: PageResult | None) -> None:
        self.pages += 1
        self.complete += result.complete
        self.timeouts += result.timeout
        self.passed += result.pass_
        self.failed += result.fail
        self.seconds += result.seconds
        if baseline is not None:
            self.baseline_pages += 1
            self.baseline_passed += baseline.pass_
            self.matched += min(result.pass_, baseline.pass_)

    @property
    def of_baseline(self) -> float | None:
        """Our share of the baseline's passes (per page, at most the baseline's count)."""
        if not self.baseline_passed:
            return None
        return self.matched / self.baseline_passed


def score(results: Iterable[PageResult], baseline: dict[str, PageResult] | None = None,
          depth: int = 2) -> tuple[dict[str, Score], Score]:
    """Per-directory scores and the total."""
    groups: dict[str, Score] = {}
    total = Score()
    for result in results:
        base = baseline.get(result.path) if baseline else None
        groups.setdefault(group_of(result.path, depth), Score()).add(result, base)
        total.add(result, base)
    return groups, total


def format_table(groups: dict[str, Score], total: Score, label: str = "directory") -> str:
    """A plain-text table: one row per group (directory, or page), then the total."""
    width = max([34, *(len(name) for name in groups)])
    header = (f"{label:<{width}} {'pages':>5} {'complete':>8} {'timeout':>7} {'passed':>8}"
              f" {'failed':>7} {'chromium':>8} {'% of chromium':>13}")
    rows = [header, "-" * len(header)]

    def row(name: str, s: Score) -> str:
        share = "-" if s.of_baseline is None else f"{100 * s.of_baseline:.1f} %"
        chromium = str(s.baseline_passed) if s.baseline_pages else "-"
        return (f"{name:<{width}} {s.pages:>5} {s.complete:>8} {s.timeouts:>7} {s.passed:>8}"
                f" {s.failed:>7} {chromium:>8} {share:>13}")

    rows.extend(row(name, groups[name]) for name in sorted(groups))
    rows.append("-" * len(header))
    rows.append(row("total", total))
    return "\n".join(rows)
