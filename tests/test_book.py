# test_book.py - the book's structure: toc, page names, paper figures, stored outputs
"""The book's contract: what its pages and notebooks must contain.

These checks read the sources (``_toc.yml``, ``_config.yml``, the notebooks);
the built pages are checked in a browser by ``test_browser.py``.
"""

import json
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
TOC = yaml.safe_load((ROOT / "_toc.yml").read_text())
CONFIG = yaml.safe_load((ROOT / "_config.yml").read_text())


def toc_files():
    files = [TOC["root"]]
    for part in TOC["parts"]:
        files += [chapter["file"] for chapter in part["chapters"]]
    return files


def source(name):
    for suffix in (".ipynb", ".md"):
        path = ROOT / (name + suffix)
        if path.exists():
            return path
    raise FileNotFoundError(name)


def notebooks():
    return sorted((ROOT / "notebooks").glob("*.ipynb"))


def test_every_toc_entry_exists_and_every_notebook_is_in_the_toc():
    """Check the toc against the files: nothing missing, no notebook left out."""
    listed = {source(name).resolve() for name in toc_files()}
    assert set(p.resolve() for p in notebooks()) <= listed


def test_numbered_parts_and_required_pages():
    """Check numbered parts I-IV and the report, errata, assumptions and cite pages."""
    captions = [part["caption"] for part in TOC["parts"]]
    for numeral in ("Part I:", "Part II:", "Part III:", "Part IV:"):
        part = next(p for p in TOC["parts"] if p["caption"].startswith(numeral))
        assert part.get("numbered") is True, part
    names = " ".join(toc_files())
    for word in ("report", "errata", "assumptions", "cite"):
        assert word in names, (word, captions)


def test_config_executes_and_serves_math_offline():
    """Check every notebook runs at each build, the offline MathJax extension, bibliography, launch buttons."""
    # the cache is made fresh by `make book` (removed, then filled by running every notebook), so
    # "cache" mode executes every notebook at every build, one per core
    assert CONFIG["execute"]["execute_notebooks"] == "cache"
    assert CONFIG["execute"]["cache"] == "_build/.jupyter_cache"
    book = (ROOT / "Makefile").read_text().split("\nbook:")[1].split("\n\n")[0]
    assert "rm -rf" in book and "$(CACHE)" in book and "tools/execute_notebooks.py --cache $(CACHE)" in book, book
    # every notebook but 43_speed runs before the build, the long ones first
    assert "grep -v 43_speed" in book and "$(LONG_NOTEBOOKS:%=notebooks/%.ipynb)" in book, book
    assert "offline_mathjax" in CONFIG["sphinx"]["local_extensions"]
    assert CONFIG["bibtex_bibfiles"] and CONFIG["only_build_toc_files"] is True
    assert CONFIG["launch_buttons"]["binderhub_url"] and CONFIG["launch_buttons"]["colab_url"]
    assert (ROOT / "binder" / "requirements.txt").exists()


@pytest.mark.parametrize("path", notebooks(), ids=lambda p: p.name)
def test_notebook_is_stored_with_outputs(path):
    """Check every code cell was run and stored with its outputs, without errors."""
    nb = json.loads(path.read_text())
    code = [cell for cell in nb["cells"] if cell["cell_type"] == "code"]
    assert code, path
    for cell in code:
        assert cell.get("execution_count") is not None, (path.name, cell["source"][:80])
        assert not any(o.get("output_type") == "error" for o in cell.get("outputs", [])), path.name
    assert any(cell.get("outputs") for cell in code), path.name


def test_each_paper_figure_is_a_named_figure():
    """Check that figures 1-12 each appear once as a named figure fig-paper-N."""
    names = []
    for path in notebooks():
        for cell in json.loads(path.read_text())["cells"]:
            figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
            if "name" in figure:
                names.append(figure["name"])
    paper = sorted((n for n in names if re.fullmatch(r"fig-paper-\d+", n)), key=lambda n: int(n[10:]))
    assert paper == [f"fig-paper-{n}" for n in range(1, 13)], paper


@pytest.mark.parametrize("path", notebooks(), ids=lambda p: p.name)
def test_notebook_has_no_run_metadata(path):
    """Check no cell stores run timestamps (``metadata.execution``): `make notebooks` strips them."""
    cells = json.loads(path.read_text())["cells"]
    stamped = [i for i, cell in enumerate(cells) if "execution" in cell.get("metadata", {})]
    assert not stamped, f"{path.name}: cells {stamped} carry metadata.execution; run nbstripout --keep-output"


#: What a cell whose output nbval ignores stores instead of a measurement of one machine.
PLACEHOLDER = "(placeholder stored in the notebook file: "


@pytest.mark.parametrize("path", notebooks(), ids=lambda p: p.name)
def test_ignored_output_is_a_placeholder(path):
    """Check a cell marked NBVAL_IGNORE_OUTPUT (timings) stores a placeholder, not a stale number."""
    for cell in json.loads(path.read_text())["cells"]:
        if cell["cell_type"] != "code" or not "".join(cell["source"]).startswith("# NBVAL_IGNORE_OUTPUT"):
            continue
        texts = ["".join(o.get("text", "")) for o in cell.get("outputs", [])]
        assert len(texts) == 1 and texts[0].startswith(PLACEHOLDER), (path.name, texts)

def test_provenance_extension_serves_the_footer_and_the_cite_page():
    """Check provenance is registered and the cite page generates its BibTeX and listing."""
    assert CONFIG["sphinx"]["local_extensions"].get("provenance") == "book/_ext", CONFIG["sphinx"]
    assert (ROOT / "book" / "_ext" / "provenance.py").is_file()
    cite = (ROOT / "book" / "cite.md").read_text()
    for directive in ("{companion-bibtex}", "{provenance-environment}"):
        assert f"```{directive}" in cite, directive
    assert "@misc" not in cite, "book/cite.md: a hand-written BibTeX entry (generate it from CITATION.cff)"
    assert "make pdf" in cite and "tagged release" in cite, "book/cite.md: PDF or release citation missing"


def figure_captions():
    """Return {figure name: caption} of every named figure of the notebooks."""
    captions = {}
    for path in notebooks():
        for cell in json.loads(path.read_text())["cells"]:
            figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
            if "name" in figure:
                captions[figure["name"]] = figure.get("caption", "")
    return captions


@pytest.mark.parametrize("number", range(1, 13))
def test_paper_figure_caption_starts_with_its_paper_number(number):
    """Check the caption of fig-paper-N starts with "Paper Fig. N" (searchable by the paper's number)."""
    caption = figure_captions()[f"fig-paper-{number}"]
    assert re.match(rf"Paper Fig\. {number}\b(?!\.\d)", caption), f"fig-paper-{number}: {caption[:80]!r}"


def notebook_math_text(path):
    """Return the markdown sources and the stored LaTeX outputs of a notebook (what is displayed)."""
    parts = []
    for cell in json.loads(path.read_text())["cells"]:
        if cell["cell_type"] == "markdown":
            parts.append("".join(cell["source"]))
        for output in cell.get("outputs", []):
            parts.append("".join(output.get("data", {}).get("text/latex", "")))
    return "\n".join(parts)


#: The paper's displayed equations, by the chapter that shows them (eq. 5 is missing from the
#: paper; the errata page sets each printed form against its derivation).
TAGGED_EQUATIONS = {"11_arm_model": (2, 3), "12_lagrange": (1, 4), "21_velocity_plane": (6,),
                    "22_profile_derivation": tuple(range(7, 16))}


@pytest.mark.parametrize("name", sorted(TAGGED_EQUATIONS))
def test_paper_equations_carry_the_paper_number(name):
    """Check each paper equation of a chapter is displayed with ``\\tag{N}``, once."""
    text = notebook_math_text(ROOT / "notebooks" / f"{name}.ipynb")
    for number in TAGGED_EQUATIONS[name]:
        count = len(re.findall(rf"\\tag\{{{number}\}}", text))
        assert count == 1, f"{name}: \\tag{{{number}}} appears {count} times"
    # no equation of the paper keeps a book number (a Sphinx :label: numbers it "(2.1)")
    assert ":label: eq-" not in text, name


def colab_cell_source():
    """Return the source of the first cell of every notebook, built from ``CITATION.cff``.

    In Colab (``google.colab`` imported) and only when ``optaccel`` is not
    importable it installs the release ``v<version>`` from the repository, with
    the lock's versions as constraints (its hashes are CPython 3.11's, Colab
    runs another Python); anywhere else it does nothing and prints nothing.
    """
    citation = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    repository, release = citation["repository-code"], f"v{citation['version']}"
    lock = repository.replace("https://github.com/", "https://raw.githubusercontent.com/")
    return f'''# Colab only: install this release of optaccel when it is not importable (a no-op elsewhere).
import importlib.util
import sys

if "google.colab" in sys.modules and importlib.util.find_spec("optaccel") is None:
    import pathlib
    import subprocess
    import urllib.request

    lock = "{lock}/{release}/requirements.lock"
    with urllib.request.urlopen(lock) as response:
        pins = [line.split()[0] for line in response.read().decode().splitlines() if "==" in line]
    pathlib.Path("/tmp/optaccel-constraints.txt").write_text("\\n".join(pins) + "\\n")
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "-c", "/tmp/optaccel-constraints.txt",
                    "optaccel @ git+{repository}@{release}"], check=True)'''


@pytest.mark.parametrize("path", notebooks(), ids=lambda p: p.name)
def test_first_cell_installs_the_release_in_colab_only(path):
    """Check every notebook opens with the hidden Colab cell, which stores no output."""
    first = json.loads(path.read_text())["cells"][0]
    assert first["cell_type"] == "code", f"{path.name}: the first cell is {first['cell_type']}"
    assert "remove-cell" in first.get("metadata", {}).get("tags", []), f"{path.name}: not tagged remove-cell"
    assert "".join(first["source"]) == colab_cell_source(), f"{path.name}: the Colab cell differs"
    assert first.get("outputs") == [], f"{path.name}: the Colab cell stores output {first.get('outputs')}"
