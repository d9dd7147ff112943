# test_citation.py - citing and archiving: one version, one repository URL, provenance
"""The version, the repository and the build are stated once and agree everywhere.

``CITATION.cff`` is the source of the repository URL and, with
``optaccel.__version__`` and pyproject, of the version; the book's cite page
generates its BibTeX from it and every page's footer states what built it
(``book/_ext/provenance.py``).  The built-page checks need ``_build/html``:
outside CI they skip without it, in CI (``CI=true``) they fail.
"""

import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
import yaml
from pybtex.database import parse_file

import optaccel

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
IN_CI = os.environ.get("CI", "").lower() == "true"
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import provenance  # noqa: E402

CITATION = yaml.safe_load((ROOT / "CITATION.cff").read_text())
REPOSITORY = CITATION["repository-code"]
PAPER_TITLE_ZH = "最优加速度的机器人轨迹规划算法研究"


def tracked_text_files():
    listed = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True)
    for name in listed.stdout.splitlines():
        path = ROOT / name
        if path.suffix in {".png", ".svg", ".ico", ".pdf"} or name == "requirements.lock" or not path.is_file():
            continue
        try:
            yield name, path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue


def test_version_agrees_in_package_pyproject_and_citation():
    """Check optaccel.__version__, pyproject's version and CITATION.cff's version are one."""
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert optaccel.__version__ == pyproject == str(CITATION["version"]), (
        optaccel.__version__, pyproject, CITATION["version"])
    assert str(CITATION["date-released"])[:4].isdigit(), CITATION["date-released"]


def test_repository_url_is_stated_once_and_nowhere_differently():
    """Check every URL naming the project, in every tracked file, is CITATION.cff's repository."""
    assert re.fullmatch(r"https://github\.com/[\w.-]+/[\w.-]+", REPOSITORY), REPOSITORY
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert config["repository"]["url"] == REPOSITORY, config["repository"]
    urls = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["urls"]
    assert urls["Repository"] == REPOSITORY, urls
    owner_name = REPOSITORY.removeprefix("https://github.com/")
    others = []
    for name, text in tracked_text_files():
        for url in re.findall(r"https?://[^\s\"'<>()\[\]{}`]+", text):
            if "optaccel" in url.lower() and not url.startswith(REPOSITORY) and owner_name not in url:
                others.append((name, url))
    assert not others, f"URLs that name another repository than {REPOSITORY}: {others}"


def test_companion_bibtex_carries_url_version_and_year():
    """Check the generated BibTeX parses and carries CITATION.cff's url, version and year."""
    entry_text = provenance.companion_bibtex(CITATION)
    from pybtex.database import parse_string

    entries = parse_string(entry_text, "bibtex").entries
    assert list(entries) == [f"optaccel_{str(CITATION['date-released'])[:4]}"], entry_text
    fields = next(iter(entries.values())).fields
    assert fields["url"] == REPOSITORY and fields["version"] == optaccel.__version__, entry_text
    assert fields["year"] == str(CITATION["date-released"])[:4], entry_text
    assert "``Research on robot trajectory planning algorithm with optimal acceleration''" in fields["title"]


def test_paper_entry_carries_the_original_title():
    """Check the bibliography's paper entry gives the paper's Chinese title."""
    entry = parse_file(str(ROOT / "book" / "references.bib")).entries["zhao_optimal_acceleration"]
    assert PAPER_TITLE_ZH in re.sub(r"\s+", "", entry.fields["note"]), entry.fields["note"]


def test_bibliography_labels_read_as_author_year_citations():
    """Check the label style on the book's entries: one, two, three authors, no year."""
    bibliography = parse_file(str(ROOT / "book" / "references.bib"))
    provenance.register_styles()
    style = provenance.AuthorYearStyle()
    labels = {entry.key: entry.label for entry in style.format_entries(bibliography.entries.values())}
    assert labels["zhao_optimal_acceleration"] == "Zhao et al., n.d.", labels
    assert labels["biagiotti_melchiorri_2008"] == "Biagiotti and Melchiorri, 2008", labels
    assert labels["berscheid_kroeger_2021"] == "Berscheid and Kröger, 2021", labels
    assert labels["nbval"] == "The nbval developers, 2024", labels
    config = yaml.safe_load((ROOT / "_config.yml").read_text())["sphinx"]["config"]
    assert config["bibtex_reference_style"] == "author_year", config
    assert config["bibtex_default_style"] == "optaccel_author_year", config


def test_footer_states_version_commit_date_and_key_packages():
    """Check the provenance footer of this checkout names every key package's version."""
    facts = provenance.build_provenance(ROOT)
    footer = provenance.footer_html(facts)
    assert f"optaccel {optaccel.__version__}" in footer, footer
    assert re.search(r"commit [0-9a-f]{7,}", footer), footer
    assert re.search(r"built \d{4}-\d\d-\d\d \d\d:\d\d UTC", footer), footer
    import importlib.metadata

    for name in provenance.KEY_PACKAGES:
        assert f"{name} {importlib.metadata.version(name)}" in footer, (name, footer)
    assert f"Python {sys.version.split()[0]}" in footer, footer


def test_footer_date_honours_source_date_epoch(monkeypatch):
    """Check SOURCE_DATE_EPOCH fixes the build date (reproducible builds)."""
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1797033600")
    assert provenance.build_provenance(ROOT)["date"] == "2026-12-12 00:00 UTC"


def built_pages():
    if not (HTML / "index.html").is_file():
        if IN_CI:
            pytest.fail("the book must be built in CI before the tests (make book)")
        pytest.skip("the book is not built (run `make book` first)")
    skip = {"search.html", "genindex.html", "py-modindex.html"}
    return sorted(p for p in HTML.rglob("*.html") if p.name not in skip and "_static" not in p.parts
                  and "_sources" not in p.parts)


def test_every_built_page_has_the_provenance_footer():
    """Check every built page's footer names the version, a commit and the key packages."""
    for page in built_pages():
        text = page.read_text(encoding="utf-8")
        if 'http-equiv="Refresh"' in text and "<footer" not in text:
            continue  # index.html: the redirect to book/intro.html that sphinx-external-toc writes
        footer = re.search(r'<p class="optaccel-provenance">(.*?)</p>', text)
        assert footer, f"{page.name}: no provenance footer"
        assert f"optaccel {optaccel.__version__} · commit " in footer.group(1), (page.name, footer.group(1))
        assert all(f"{name} " in footer.group(1) for name in provenance.KEY_PACKAGES), (page.name, footer.group(1))


def test_built_cite_page_lists_the_environment_and_the_generated_bibtex():
    """Check the cite page: every key package in the listing, the BibTeX with url and version."""
    built_pages()
    text = (HTML / "book" / "cite.html").read_text(encoding="utf-8")
    assert "optaccel-environment" in text, "cite page: no environment table"
    for name in provenance.KEY_PACKAGES + ["optaccel", "pypdf", "jupyterlab"]:
        assert re.search(rf"<p>{re.escape(name)}</p>", text, re.I), f"cite page: {name} not listed"
    plain = re.sub(r"<[^>]+>", "", text)
    assert f"version = {{{optaccel.__version__}}}" in plain and f"url     = {{{REPOSITORY}}}" in plain, (
        "cite page: generated BibTeX without version or url")
    assert PAPER_TITLE_ZH in plain, "cite page: the paper's original title is missing"


def test_built_launch_and_source_links_use_the_repository():
    """Check the built pages' repository, Binder and Colab links derive from CITATION.cff's URL."""
    text = (built_pages() and (HTML / "notebooks" / "32_single_axis.html").read_text(encoding="utf-8"))
    owner_name = REPOSITORY.removeprefix("https://github.com/")
    links = re.findall(r'href="([^"]*(?:github\.com|mybinder\.org|colab\.research)[^"]*)"', text)
    assert any(link.startswith("https://mybinder.org/v2/gh/" + owner_name) for link in links), links
    assert any(f"colab.research.google.com/github/{owner_name}" in link for link in links), links
    assert all(owner_name in link for link in links if "executablebooks" not in link), links
