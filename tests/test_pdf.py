# test_pdf.py - `make pdf`: the whole book as one PDF, in toc order, with bookmarks
"""Check the PDF that ``make pdf`` prints from the built book.

The printing needs Chromium and a built book; CI runs ``make book`` and
``make pdf`` before the tests.  Outside CI, without the PDF, the checks of
the PDF skip and say why; in CI (``CI=true``) they fail.
"""

import os
import re
import sys
from pathlib import Path

import pytest
from pypdf import PdfReader

import optaccel

ROOT = Path(__file__).resolve().parents[1]
PDF = ROOT / "_build" / "pdf" / "optaccel.pdf"
HTML = ROOT / "_build" / "html"
IN_CI = os.environ.get("CI", "").lower() == "true"
sys.path.insert(0, str(ROOT / "tools"))
import book_pdf  # noqa: E402

PAGES = book_pdf.toc_pages(ROOT / "_toc.yml")


def test_toc_pages_follow_the_toc_in_order():
    """Check the printing order: the root first, then every chapter of every part, once."""
    names = [name for name, _ in PAGES]
    assert names[0] == "book/intro" and len(names) == len(set(names)), names
    assert "notebooks/32_single_axis" in names and names[-1] == "book/bibliography", names
    assert {caption for _, caption in PAGES[1:]} >= {"Part I: the model", "Reference"}, PAGES


def test_page_title_drops_the_book_name(tmp_path):
    """Check the bookmark title of a page is its own title, not the site's."""
    page = tmp_path / "page.html"
    page.write_text("<html><head><title>4. Deriving eqs. 7&#8211;15 &#8212; optaccel book</title></head></html>")
    assert book_pdf.page_title(page) == "4. Deriving eqs. 7–15"


@pytest.fixture(scope="module")
def pdf():
    if not PDF.is_file():
        reason = "the PDF is not printed (run `make book` and `make pdf` first)"
        if IN_CI:
            pytest.fail(f"make pdf must run in CI: {reason}")
        pytest.skip(reason)
    return PdfReader(PDF)


def flat_outline(items, depth=0):
    for item in items:
        if isinstance(item, list):
            yield from flat_outline(item, depth + 1)
        else:
            yield depth, item.title


def test_pdf_has_every_page_and_a_bookmark_per_chapter(pdf):
    """Check page count >= toc pages, and one bookmark per toc page under its part."""
    assert len(pdf.pages) >= len(PAGES), (len(pdf.pages), len(PAGES))
    outline = list(flat_outline(pdf.outline))
    titles = [title for depth, title in outline]
    for name, caption in PAGES:
        expected = book_pdf.page_title(HTML / f"{name}.html") if HTML.is_dir() else None
        if expected:
            assert expected in titles, (name, expected, titles)
        if caption:
            assert (0, caption) in outline, (caption, outline)


def chapter_text(pdf, name):
    """The text of one chapter's pages, found by its bookmark."""
    title = book_pdf.page_title(HTML / f"{name}.html")
    starts = sorted({pdf.get_destination_page_number(item) for item in flat_items(pdf.outline)} | {len(pdf.pages)})
    first = next(pdf.get_destination_page_number(item) for item in flat_items(pdf.outline) if item.title == title)
    last = next(start for start in starts if start > first)
    return re.sub(r"\s+", " ", " ".join(pdf.pages[i].extract_text() or "" for i in range(first, last)))


def flat_items(items):
    for item in items:
        if isinstance(item, list):
            yield from flat_items(item)
        else:
            yield item


def image_count(page):
    objects = (page.get("/Resources") or {}).get("/XObject") or {}
    return sum(1 for value in objects.values() if value.get_object().get("/Subtype") == "/Image")


def test_pdf_text_has_the_chapter_titles_figures_and_tables(pdf):
    """Check chapters' text (cite page, Table 1, a figure caption) and every figure image."""
    assert "How to cite" in chapter_text(pdf, "book/cite") and "optaccel_2026" in chapter_text(pdf, "book/cite")
    cite_without_spaces = chapter_text(pdf, "book/cite").replace(" ", "")  # a line may break inside the title
    assert "最优加速度的机器人轨迹规划算法研究" in cite_without_spaces, "CJK title lost (font?)"
    assert "Table 1" in chapter_text(pdf, "notebooks/31_control_scheme")
    assert "Fig." in chapter_text(pdf, "notebooks/32_single_axis")
    assert "Zhao et al., n.d." in chapter_text(pdf, "book/bibliography")
    images = sum(image_count(page) for page in pdf.pages)
    figures = sum(len(re.findall(r'<img [^>]*src="[^"]*_images/', (HTML / f"{name}.html").read_text()))
                  for name, _ in PAGES)
    assert images >= figures > 0, f"{images} images in the PDF, {figures} figure images in the built pages"
    assert f"optaccel {optaccel.__version__} · commit " in pdf.metadata.subject, pdf.metadata
