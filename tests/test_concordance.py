# test_concordance.py - the concordance of the paper's numbers with the book's anchors
"""Tests of :mod:`optaccel.concordance`: anchors that exist, statuses that are computed."""

import json
import shutil
from pathlib import Path

import pytest

from optaccel import concordance as cc
from optaccel.derivation.errata import Erratum
from optaccel.report import STATUSES as REPORT_STATUSES
from optaccel.tables import html_table

ROOT = Path(__file__).resolve().parents[1]


def agreeing_records(**verdicts):
    """Errata records 1-15 that agree, except the verdicts given as ``eq<N>="..."``."""
    return tuple(Erratum(str(n), verdicts.get(f"eq{n}", "agrees"), "", "", "note. More.")
                 for n in range(1, 16))


@pytest.fixture(scope="module")
def entries():
    return cc.concordance(records=agreeing_records(eq13="differs", eq5="missing"))


def test_every_item_of_the_paper_in_order(entries):
    """Check figures 1-12, equations 1-15, Table 1 and the report's seven claims, in order."""
    items = [e.item for e in entries if e.kind != "claim"]
    expected = ([f"Fig. {n}" for n in range(1, 13)] + [f"Eq. {n}" for n in range(1, 16)]
                + ["Table 1"])
    assert items == expected, items
    assert [e.kind for e in entries].count("claim") == len(cc.CLAIM_ANCHORS) == 7


def test_every_anchor_exists_in_the_book(entries):
    """Check each link names a notebook of the toc and a target or figure name of that page."""
    book = cc.read_book(ROOT)
    toc = (ROOT / "_toc.yml").read_text()
    for e in entries:
        assert f"notebooks/{e.document}\n" in toc, (e.item, e.document)
        assert e.target == "" or e.target in book.targets[e.document], (e.item, e.document, e.target)
        assert e.href.startswith(f"{e.document}.html"), (e.item, e.href)
        assert e.status in cc.STATUSES, (e.item, e.status)
        assert e.why and "\n" not in e.why, (e.item, e.why)


def test_book_numbers_of_the_paper_figures(entries):
    """Check the book's numbers the issue names: paper Fig. 10 is Fig. 9.2, Fig. 4 is Fig. 3.3."""
    place = {e.item: e.place for e in entries}
    assert place["Fig. 10"] == "Fig. 9.2", place
    assert place["Fig. 4"] == "Fig. 3.3", place
    assert place["Fig. 1"] == "Fig. 1.1", place
    assert place["Eq. 13"] == "ch. 4", place


def test_equation_status_follows_the_errata_verdict(entries):
    """Check agrees -> reproduced, differs -> corrected, missing -> reconstructed."""
    status = {e.item: e.status for e in entries}
    assert status["Eq. 13"] == "corrected" and status["Eq. 5"] == "reconstructed", status
    assert all(status[f"Eq. {n}"] == "reproduced" for n in range(1, 16) if n not in (5, 13)), status
    other = cc.concordance(records=agreeing_records(eq2="differs"))
    assert {e.item: e.status for e in other}["Eq. 2"] == "corrected"


def test_the_real_errata_verdicts():
    """Check, with the errata's own verdicts, that only eq. 13 is corrected and eq. 5 reconstructed."""
    status = {e.item: e.status for e in cc.concordance() if e.kind == "equation"}
    assert [k for k, s in status.items() if s != "reproduced"] == ["Eq. 5", "Eq. 13"], status
    assert status["Eq. 13"] == "corrected" and status["Eq. 5"] == "reconstructed", status


def copy_book(tmp_path):
    """A copy of the book's toc and notebooks to edit."""
    shutil.copy(ROOT / "_toc.yml", tmp_path / "_toc.yml")
    shutil.copytree(ROOT / "notebooks", tmp_path / "notebooks")
    return tmp_path


def test_a_figure_no_chapter_shows_is_not_reproducible(tmp_path):
    """Check a figure whose named cell is gone is 'not reproducible', and the others keep theirs."""
    root = copy_book(tmp_path)
    path = root / "notebooks" / "21_velocity_plane.ipynb"
    nb = json.loads(path.read_text())
    for cell in nb["cells"]:
        if cell.get("metadata", {}).get("mystnb", {}).get("figure", {}).get("name") == "fig-paper-3":
            del cell["metadata"]["mystnb"]
    path.write_text(json.dumps(nb))
    status = {e.item: (e.status, e.target) for e in cc.concordance(root, records=agreeing_records())}
    assert status["Fig. 3"] == ("not reproducible", ""), status["Fig. 3"]
    assert status["Fig. 2"] == ("reproduced", "fig-paper-2"), status["Fig. 2"]


def test_claim_statuses_are_read_from_the_report(tmp_path):
    """Check the stored report lines give the statuses, longest status first, and a count mismatch fails."""
    root = copy_book(tmp_path)
    path = root / "notebooks" / "report.ipynb"
    stored = cc.report_statuses(root)
    assert len(stored) == 7 and all(status in REPORT_STATUSES for status, _ in stored), stored
    lines = [f"{status:28s} claim {k}\n" for k, status in enumerate(REPORT_STATUSES)]
    nb = {"cells": [{"cell_type": "code", "source": [], "outputs": [
        {"output_type": "stream", "name": "stdout", "text": lines}]}]}
    path.write_text(json.dumps(nb))
    assert cc.report_statuses(root) == tuple((s, f"claim {k}") for k, s in enumerate(REPORT_STATUSES))
    nb["cells"][0]["outputs"][0]["text"] = lines[:3]
    path.write_text(json.dumps(nb))
    with pytest.raises(ValueError, match="root"):
        cc.concordance(root, records=agreeing_records())


def test_html_table_renders_link_columns():
    """Check a link column renders an escaped anchor and other columns stay escaped text."""
    out = html_table(["a", "b"], [("x<y", ("Fig. 9.2", "33_gate_move.html#fig-paper-10"))], links=(1,))
    assert '<td><a href="33_gate_move.html#fig-paper-10">Fig. 9.2</a></td>' in out, out
    assert "<td>x&lt;y</td>" in out, out
