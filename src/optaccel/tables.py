# tables.py - small HTML tables for the book's generated pages
"""HTML tables for the pages the book generates from code.

The errata, the assumptions, Table 1 and the reproduction report are built
from library data; :func:`html_table` renders such rows as one HTML table
(which the book displays, and which nbval compares as text).  This module
formats only; it computes nothing.
"""

from __future__ import annotations

import html

__all__ = ["html_table", "html_cards"]


def html_table(header, rows, *, caption=None, formats=None, math=(), links=()):
    """Rows as an HTML ``<table>``.

    Parameters
    ----------
    header : sequence of str
        Column titles.
    rows : iterable of sequence
        One sequence per row, as long as ``header``; cells are escaped.
    caption : str, optional
        Table caption.
    formats : sequence of str or None, optional
        Per column, a format spec for numbers (e.g. ``".3f"``), or None.
    math : sequence of int, optional
        Columns whose cells are LaTeX, typeset by the book's MathJax.
    links : sequence of int, optional
        Columns whose cells are ``(text, href)`` pairs, rendered as links.

    Returns
    -------
    str
    """
    header = list(header)
    formats = list(formats) if formats is not None else [None] * len(header)
    if len(formats) != len(header):
        raise ValueError(f"formats has {len(formats)} entries for {len(header)} columns")
    out = ['<table class="table optaccel-table">']
    if caption:
        out.append(f"<caption>{html.escape(caption)}</caption>")
    out.append("<thead><tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
               + "</tr></thead><tbody>")
    for row in rows:
        row = list(row)
        if len(row) != len(header):
            raise ValueError(f"row {row!r} has {len(row)} cells for {len(header)} columns")
        cells = []
        for column, (value, spec) in enumerate(zip(row, formats, strict=True)):
            if column in links:
                text, href = value
                cells.append(f'<td><a href="{html.escape(href)}">{html.escape(text)}</a></td>')
                continue
            text = format(value, spec) if spec and isinstance(value, (int, float)) else str(value)
            if column in math and text:
                cells.append(f'<td><span class="math notranslate nohighlight">'
                             f"\\({html.escape(text)}\\)</span></td>")
            else:
                cells.append(f"<td>{html.escape(text)}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def html_cards(cards):
    """Titled blocks of labelled fields, for content too wide for a table.

    Parameters
    ----------
    cards : iterable of tuple
        ``(title, fields)`` or ``(title, fields, kind)``; each field is
        ``(label, text, is_math)``, and a math field is typeset as display
        math, scrolling sideways when it is wider than the page.  A
        ``kind`` (a word such as an erratum's verdict) adds the CSS class
        ``optaccel-card-<kind>``, which the book's stylesheet colours.

    Returns
    -------
    str
    """
    out = []
    for card in cards:
        title, fields, *kind = card
        classes = "optaccel-card" + "".join(f" optaccel-card-{html.escape(k)}" for k in kind)
        out.append(f'<div class="{classes}"><p><strong>{html.escape(title)}</strong></p>')
        for label, text, is_math in fields:
            if not text:
                out.append(f"<p><em>{html.escape(label)}:</em> &mdash;</p>")
            elif is_math:
                # a div.math, not a span: the theme lets a display formula's container scroll
                out.append(f'<p><em>{html.escape(label)}:</em></p><div class="optaccel-scroll">'
                           f'<div class="math notranslate nohighlight">\\[{html.escape(text)}\\]'
                           "</div></div>")
            else:
                out.append(f"<p><em>{html.escape(label)}:</em> {html.escape(text)}</p>")
        out.append("</div>")
    return "\n".join(out)
