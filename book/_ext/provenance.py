# provenance.py - what built each page: version, commit, date, packages; the citation
"""Sphinx extension: provenance footer, cite page listings, labels.

* Footer of every page: optaccel's version, the commit (short hash, marked
  ``+dirty`` when tracked files differ from it, and the tag when the commit is
  a tagged release), the build date (UTC; ``SOURCE_DATE_EPOCH`` is honoured)
  and the versions of Python and the key packages.
* ``{provenance-environment}`` directive: that summary and every installed
  distribution with its version, as a table (the cite page).
* ``{companion-bibtex}`` directive: the companion's BibTeX entry, generated
  from ``CITATION.cff`` (title, version, year of ``date-released``, the
  repository URL), so the cite page never repeats them by hand.
* ``optaccel_author_year``: a pybtex formatting style whose bibliography
  labels read as the author-year citations in the text ("Zhao et al., n.d.").

It computes nothing of the book's results; it only describes the build.
"""

import datetime
import html
import importlib.metadata
import os
import platform
import re
import subprocess
from pathlib import Path

import yaml
from docutils import nodes
from docutils.parsers.rst import Directive
from pybtex.plugin import find_plugin, register_plugin
from pybtex.style.formatting.unsrt import Style as UnsrtStyle
from pybtex.style.labels import BaseLabelStyle

KEY_PACKAGES = ["numpy", "sympy", "control", "ruckig", "matplotlib", "jupyter-book"]


def _git(root, *args):
    try:
        done = subprocess.run(["git", *args], cwd=root, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return ""
    return done.stdout.strip() if done.returncode == 0 else ""


def build_provenance(root):
    """What this build is made of: version, commit, date, package versions.

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's root (the book's configuration directory).

    Returns
    -------
    dict
        ``version``, ``commit`` (short hash, ``+dirty`` if tracked files
        differ, ``"unknown"`` outside git), ``tag`` (or ``""``), ``date``
        (``YYYY-MM-DD HH:MM UTC``) and ``packages`` (name to version, Python
        first, then :data:`KEY_PACKAGES`).
    """
    import optaccel

    commit = _git(root, "rev-parse", "--short", "HEAD") or "unknown"
    if commit != "unknown" and _git(root, "status", "--porcelain", "--untracked-files=no"):
        commit += "+dirty"
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    when = (datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch
            else datetime.datetime.now(datetime.timezone.utc))
    packages = {"Python": platform.python_version()}
    packages.update({name: importlib.metadata.version(name) for name in KEY_PACKAGES})
    return {"version": optaccel.__version__, "commit": commit,
            "tag": _git(root, "describe", "--tags", "--exact-match", "HEAD"),
            "date": when.strftime("%Y-%m-%d %H:%M UTC"), "packages": packages}


def footer_html(provenance):
    """The footer line of every page, as HTML.

    Parameters
    ----------
    provenance : dict
        As returned by :func:`build_provenance`.

    Returns
    -------
    str
        One ``<p class="optaccel-provenance">`` element.
    """
    commit = provenance["commit"] + (f" ({provenance['tag']})" if provenance["tag"] else "")
    packages = ", ".join(f"{name} {version}" for name, version in provenance["packages"].items())
    text = (f"optaccel {provenance['version']} · commit {commit} · built {provenance['date']} · "
            f"{packages}")
    return f'<p class="optaccel-provenance">{html.escape(text)}</p>'


def read_citation(root):
    """The companion's citation metadata, from ``CITATION.cff``.

    Parameters
    ----------
    root : str or pathlib.Path
        The directory holding ``CITATION.cff``.

    Returns
    -------
    dict
        The parsed file.
    """
    return yaml.safe_load((Path(root) / "CITATION.cff").read_text(encoding="utf-8"))


def companion_bibtex(citation):
    """The companion's BibTeX entry, with url, version and year.

    Parameters
    ----------
    citation : dict
        ``CITATION.cff`` as returned by :func:`read_citation`.

    Returns
    -------
    str
        One ``@misc`` entry whose key is ``optaccel_<year>``.
    """
    year = str(citation["date-released"])[:4]
    authors = " and ".join(f"{{{author['name']}}}" if "name" in author
                           else f"{author['family-names']}, {author['given-names']}"
                           for author in citation["authors"])
    title = re.sub(r"'([^']*)'", r"``\1''", citation["title"])  # TeX quotes around the paper's title
    fields = [("author", f"{{{authors}}}"), ("title", f"{{{title}}}"), ("year", f"{{{year}}}"),
              ("version", f"{{{citation['version']}}}"), ("url", f"{{{citation['repository-code']}}}"),
              ("note", f"{{Software and Jupyter Book, version {citation['version']}}}")]
    body = ",\n".join(f"  {name:<7} = {value}" for name, value in fields)
    return f"@misc{{optaccel_{year},\n{body},\n}}"


class ProvenanceEnvironment(Directive):
    """The build's summary and every installed distribution, as a table."""

    has_content = False

    def run(self):
        env = self.state.document.settings.env
        provenance = env.app.config.optaccel_provenance
        summary = nodes.bullet_list()
        commit = provenance["commit"] + (f" (tag {provenance['tag']})" if provenance["tag"] else "")
        for label, value in [("optaccel", provenance["version"]), ("commit", commit),
                             ("built", provenance["date"]), ("platform", platform.platform())]:
            summary += nodes.list_item("", nodes.paragraph(text=f"{label}: {value}"))
        distributions = sorted({(d.metadata["Name"], d.version) for d in importlib.metadata.distributions()},
                               key=lambda item: item[0].lower())
        table = nodes.table(classes=["optaccel-environment"])
        group = nodes.tgroup(cols=2)
        table += group
        group += [nodes.colspec(colwidth=1), nodes.colspec(colwidth=1)]
        head, body = nodes.thead(), nodes.tbody()
        group += [head, body]
        for container, cells in [(head, ("package", "version"))] + [(body, row) for row in distributions]:
            row = nodes.row()
            for cell in cells:
                row += nodes.entry("", nodes.paragraph(text=cell))
            container += row
        return [summary, table]


class CompanionBibtex(Directive):
    """The companion's BibTeX entry, from ``CITATION.cff``."""

    has_content = False

    def run(self):
        env = self.state.document.settings.env
        citation = read_citation(env.app.confdir)
        env.note_dependency(str(Path(env.app.confdir) / "CITATION.cff"))
        text = companion_bibtex(citation)
        block = nodes.literal_block(text, text, language="bibtex")
        return [block]


class AuthorYearLabels(BaseLabelStyle):
    """Labels as the text cites them: "Zhao et al., n.d.".

    Two authors are joined by "and" ("Biagiotti and Melchiorri, 2008"),
    three or more shortened to the first and "et al."; duplicates get a, b.
    """

    def format_labels(self, sorted_entries):
        names = find_plugin("pybtex.style.names", "last")()
        seen = {}
        for entry in sorted_entries:
            people = [names.format(person, abbr=True).format().render_as("text")
                      for person in entry.persons.get("author", [])]
            if len(people) >= 3:
                who = f"{people[0]} et al."
            else:
                who = " and ".join(people) or entry.key
            label = f"{who}, {entry.fields.get('year', 'n.d.')}"
            seen[label] = seen.get(label, 0) + 1
            yield label if seen[label] == 1 else f"{label}{chr(ord('a') + seen[label] - 1)}"


class AuthorYearStyle(UnsrtStyle):
    """Unsorted-plain entries, sorted by author and year, author-year labels."""

    default_sorting_style = "author_year_title"
    default_label_style = "optaccel_author_year"


def _configure(app, config):
    provenance = build_provenance(app.confdir)
    config.optaccel_provenance = provenance
    config.html_theme_options["extra_footer"] = footer_html(provenance)


def register_styles():
    """Make ``optaccel_author_year`` known to pybtex (labels and formatting)."""
    register_plugin("pybtex.style.labels", "optaccel_author_year", AuthorYearLabels, force=True)
    register_plugin("pybtex.style.formatting", "optaccel_author_year", AuthorYearStyle, force=True)


def setup(app):
    register_styles()
    app.add_config_value("optaccel_provenance", {}, "")  # set per build, never a reason to re-read
    app.connect("config-inited", _configure, priority=900)
    app.add_directive("provenance-environment", ProvenanceEnvironment)
    app.add_directive("companion-bibtex", CompanionBibtex)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
