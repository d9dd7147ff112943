# concordance.py - the paper's figures, equations, table and claims mapped to the book
"""The concordance: every numbered item of the paper, where the book shows it, and its status.

:func:`concordance` returns one :class:`Entry` per figure (1-12), equation
(1-15), table (Table 1) and claim of the paper: the book's page and anchor
that show it, and a status (:data:`STATUSES`) with one line why.  The
statuses are computed, never set by hand:

* a figure is what its kind makes it (:data:`FIGURES`) only if
  :mod:`optaccel.figures` has its function and a notebook shows the named
  figure ``fig-paper-N``; otherwise it is "not reproducible";
* an equation's status follows the verdict of
  :func:`optaccel.derivation.errata.errata` (agrees -> reproduced, differs
  -> corrected, missing -> reconstructed);
* a claim's status is the one the reproduction report computed, read from
  the report notebook's stored output (running :func:`optaccel.report.claims`
  again would take the page half a minute; nbval keeps that output equal to
  a fresh run);
* Table 1 is reproduced when every axis of the parameter file takes its
  motor ratings from Table 1.

The book's anchors and numbers are read from the sources: ``_toc.yml`` for
the chapter numbers, the notebooks' figure metadata (``mystnb.figure.name``)
and MyST targets (``(label)=``) for the anchors.  This module reads the
repository's book sources, so it works from a source checkout only; it
renders nothing (:func:`optaccel.tables.html_table` does).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["STATUSES", "FIGURES", "EQUATION_ANCHORS", "CLAIM_ANCHORS", "Entry", "BookSources",
           "concordance", "read_book", "report_statuses"]

#: The values of :attr:`Entry.status`, and what each means.
STATUSES = {
    "reproduced": "the book computes the paper's result and it agrees",
    "corrected": "the book derives it, and the printed form is wrong; the book shows the correct one",
    "reconstructed": "the paper does not give what is needed; the book rebuilds it from stated assumptions",
    "partly": "the reproduction report's check holds in part",
    "not reproduced": "the reproduction report's check fails",
    "not reproducible": "the book cannot show it",
}

#: Each paper figure (its page, its status when the book draws it, and why).
FIGURES = {
    1: ("11_arm_model", "reconstructed", "The paper gives no dimensions: drawn from the link names "
        "with assumed link lengths."),
    **{n: ("21_velocity_plane", "reproduced", "Every point and curve is computed by the planner "
           "(the paper's figure is schematic; the move is illustrative).") for n in range(2, 7)},
    7: ("31_control_scheme", "reconstructed", "Redrawn as a block diagram from the text's description."),
    8: ("32_single_axis", "reconstructed", "Measured on the authors' robot; simulated here on an "
        "assumed model, which compares the peaks, not the curves."),
    9: ("33_gate_move", "reconstructed", "The via points are the paper's; the path is simulated on "
         "the assumed model."),
    **{n: ("33_gate_move", "reconstructed", "Measured on the authors' robot; simulated here on an "
           "assumed model, which compares the peaks, not the curves.") for n in (10, 11, 12)},
}

#: Each paper equation (the page and the MyST target that show it; "" for the page).
EQUATION_ANCHORS = {
    1: ("12_lagrange", "eq-paper-1"),
    2: ("11_arm_model", "sec-paper-eqs-2-3"),
    3: ("11_arm_model", "sec-paper-eqs-2-3"),
    4: ("12_lagrange", "eq-paper-4"),
    5: ("12_lagrange", ""),
    6: ("21_velocity_plane", "eq-paper-6"),
    **{n: ("22_profile_derivation", "sec-paper-eqs-7-13") for n in range(7, 14)},
    14: ("22_profile_derivation", "sec-paper-eqs-14-15"),
    15: ("22_profile_derivation", "sec-paper-eqs-14-15"),
}

#: The pages of the report's claims, in the order of :func:`optaccel.report.claims`.
CLAIM_ANCHORS = (
    ("24_optimality", ""),
    ("23_printed_vs_corrected", ""),
    ("11_arm_model", "sec-paper-eqs-2-3"),
    ("12_lagrange", ""),
    ("32_single_axis", "fig-paper-8"),
    ("33_gate_move", ""),
    ("34_sensitivity", ""),
)

_VERDICT_STATUS = {"agrees": "reproduced", "differs": "corrected", "missing": "reconstructed"}
_TARGET = re.compile(r"^\(([A-Za-z0-9_.:-]+)\)=\s*$", re.MULTILINE)
_TITLE = re.compile(r"^# (.+)$", re.MULTILINE)


@dataclass(frozen=True)
class Entry:
    """One numbered item of the paper and where the book shows it.

    Attributes
    ----------
    item : str
        The paper's name for it: ``"Fig. 3"``, ``"Eq. 13"``, ``"Table 1"``
        or the claim's text.
    kind : str
        ``"figure"``, ``"equation"``, ``"table"`` or ``"claim"``.
    document : str
        The notebook that shows it, without suffix (``"21_velocity_plane"``).
    target : str
        The anchor in that page (a figure name or a MyST target), or ``""``.
    place : str
        Where it is in the book, as the reader sees it (``"Fig. 3.3"``,
        ``"ch. 4"``, a page title).
    status : str
        One of :data:`STATUSES`.
    why : str
        One line: why the status is what it is.
    """

    item: str
    kind: str
    document: str
    target: str
    place: str
    status: str
    why: str

    @property
    def href(self):
        """The link to the anchor, relative to a page of the notebooks folder."""
        return f"{self.document}.html" + (f"#{self.target}" if self.target else "")


@dataclass(frozen=True)
class BookSources:
    """What the book's sources say about its pages.

    Attributes
    ----------
    chapters : dict of str to int
        Notebook name to chapter number, for the numbered chapters.
    titles : dict of str to str
        Notebook name to the page title (its first ``#`` heading).
    figures : dict of str to (str, int)
        Figure name to ``(notebook, index)``: the index counts the
        captioned figures of the notebook from 1, as Sphinx numbers them.
    targets : dict of str to set of str
        Notebook name to its MyST targets and figure names.
    """

    chapters: dict
    titles: dict
    figures: dict
    targets: dict

    def place(self, document, figure=None):
        """Where a page (or one of its figures) is, as the reader sees it.

        Parameters
        ----------
        document : str
            Notebook name.
        figure : str, optional
            A figure name of that notebook.

        Returns
        -------
        str
            ``"Fig. C.I"`` for a figure of a numbered chapter, ``"ch. C"``
            for a numbered chapter, else the page title.
        """
        chapter = self.chapters.get(document)
        if figure is not None and chapter is not None:
            return f"Fig. {chapter}.{self.figures[figure][1]}"
        return f"ch. {chapter}" if chapter is not None else self.titles.get(document, document)


def read_book(root=None):
    """Read the chapter numbers, titles, figures and targets of the book.

    Parameters
    ----------
    root : str or Path, optional
        The repository's root (holding ``_toc.yml`` and ``notebooks/``);
        default the checkout this module is in.

    Returns
    -------
    BookSources
    """
    import yaml  # the book's environment only (jupyter-book requires it)

    root = _root(root)
    toc = yaml.safe_load((root / "_toc.yml").read_text())
    chapters, number = {}, 0
    for part in toc["parts"]:
        for chapter in part["chapters"]:
            if part.get("numbered"):
                number += 1
                chapters[Path(chapter["file"]).name] = number
    titles, figures, targets = {}, {}, {}
    for path in sorted((root / "notebooks").glob("*.ipynb")):
        name, captioned = path.stem, 0
        targets[name] = set()
        for cell in json.loads(path.read_text())["cells"]:
            text = "".join(cell["source"])
            if cell["cell_type"] == "markdown":
                targets[name].update(_TARGET.findall(text))
                title = _TITLE.search(text)
                if title and name not in titles:
                    titles[name] = title.group(1).strip()
            figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
            if figure.get("caption"):
                captioned += 1
            if figure.get("name"):
                figures[figure["name"]] = (name, captioned)
                targets[name].add(figure["name"])
    return BookSources(chapters, titles, figures, targets)


def report_statuses(root=None):
    """The claims' statuses stored by the reproduction report's notebook.

    Parameters
    ----------
    root : str or Path, optional
        The repository's root; default the checkout this module is in.

    Returns
    -------
    tuple of (str, str)
        ``(status, claim)`` per claim, in the report's order; read from the
        lines ``"<status> <claim>"`` that ``notebooks/report.ipynb`` prints.
    """
    from optaccel.report import STATUSES as REPORT_STATUSES

    cells = json.loads((_root(root) / "notebooks" / "report.ipynb").read_text())["cells"]
    # longest first: "reproduced (derivation)" before a shorter status it starts with
    known = sorted(REPORT_STATUSES, key=len, reverse=True)
    found = []
    for cell in cells:
        for output in cell.get("outputs", []):
            for line in "".join(output.get("text", "")).splitlines():
                status = next((s for s in known if line.startswith(s + " ")), None)
                if status is not None:
                    found.append((status, line[len(status):].strip()))
    return tuple(found)


def concordance(root=None, *, records=None):
    """Every figure, equation, table and claim of the paper, in the book.

    Parameters
    ----------
    root : str or Path, optional
        The repository's root; default the checkout this module is in.
    records : sequence of Erratum, optional
        The equations' verdicts; default
        :func:`optaccel.derivation.errata.errata` (a few seconds).

    Returns
    -------
    tuple of Entry
        Figures 1-12, equations 1-15, Table 1, then the claims, in the
        paper's order.
    """
    from optaccel import figures
    from optaccel.report import STATUSES as REPORT_STATUSES

    root = _root(root)
    book = read_book(root)
    if records is None:
        from optaccel.derivation.errata import errata

        records = errata()
    entries = []
    for number, (document, status, why) in FIGURES.items():
        name = f"fig-paper-{number}"
        drawn = callable(getattr(figures, f"fig{number}", None))
        shown = book.figures.get(name, (None,))[0]
        if not drawn or shown is None:
            status = "not reproducible"
            why = (f"optaccel.figures has no fig{number}." if not drawn
                   else f"No notebook shows the figure {name}.")
        else:
            document = shown
        place = book.place(document, name if shown else None)
        entries.append(Entry(f"Fig. {number}", "figure", document, name if shown else "", place,
                             status, why))
    verdicts = {int(record.equation): record for record in records}
    for number, (document, target) in EQUATION_ANCHORS.items():
        record = verdicts.get(number)
        status = _VERDICT_STATUS[record.verdict] if record is not None else "not reproducible"
        why = _equation_why(record)
        entries.append(Entry(f"Eq. {number}", "equation", document, target, book.place(document),
                             status, why))
    entries.append(_table_1(book))
    stored = report_statuses(root)
    if len(stored) != len(CLAIM_ANCHORS):
        raise ValueError(f"root: the report stores {len(stored)} claims, the concordance maps "
                         f"{len(CLAIM_ANCHORS)}")
    for (status, claim), (document, target) in zip(stored, CLAIM_ANCHORS, strict=True):
        general = "reproduced" if status.startswith("reproduced") else status
        entries.append(Entry(claim, "claim", document, target, book.place(document), general,
                             f"The reproduction report: {status}, {REPORT_STATUSES[status]}."))
    return tuple(entries)


def _table_1(book):
    from optaccel.parameters import AXES, load_parameters

    params = load_parameters()
    sources = {params.source(f"axes.{name}.rated_torque") for name in AXES}
    transcribed = sources == {"Table 1 of the paper"}
    return Entry("Table 1", "table", "31_control_scheme", "", book.place("31_control_scheme"),
                 "reproduced" if transcribed else "reconstructed",
                 "The four motors' ratings, as printed, are the model's parameters."
                 if transcribed else f"The ratings come from {sorted(sources)}, not only Table 1.")


def _equation_why(record):
    """One line on an equation's verdict (the errata page gives the argument)."""
    if record is None:
        return "The errata have no derivation of it."
    if record.verdict == "agrees":
        return "SymPy derives the printed form (up to a rearrangement or a non-zero factor)."
    if record.verdict == "missing":
        return "Absent from the text; the book derives a reconstruction (see the errata)."
    return (f"The printed form is not the derived one ({_first_sentence(record.note)}); "
            "the book shows the derived one and the errata the argument.")


def _first_sentence(text):
    """The text up to its first full stop that ends a sentence, without that stop."""
    match = re.search(r"(?<!eq)(?<!eqs)(?<!e\.g)(?<!Fig)\.(\s+[A-Z]|\s*$)", text)
    return text[:match.start()] if match else text


def _root(root):
    return Path(root) if root is not None else Path(__file__).resolve().parents[2]
