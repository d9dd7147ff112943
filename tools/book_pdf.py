# book_pdf.py - the built book as one PDF: Chromium prints each page, pypdf merges them
"""Print the built HTML book into one PDF, in table-of-contents order.

Serves ``_build/html`` on a loopback port (as ``tests/test_browser.py``
does), prints every page of ``_toc.yml`` with headless Chromium (MathJax
given virtual time to typeset), and merges the pages with pypdf, with one
bookmark per chapter under its part.  It does not build the book: ``make
pdf`` builds it first only when ``_build/html`` is missing.
"""

import argparse
import functools
import html
import http.server
import re
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import yaml
from pypdf import PdfReader, PdfWriter

__all__ = ["toc_pages", "print_page", "build_pdf", "main"]

# the machine notes: without these flags Chromium stalls on a closed network
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage", "--run-all-compositor-stages-before-draw",
         "--virtual-time-budget=20000", "--no-pdf-header-footer"]


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):
        pass


def toc_pages(toc_path):
    """The book's pages in reading order, each with its part's caption.

    Parameters
    ----------
    toc_path : str or pathlib.Path
        The Jupyter Book ``_toc.yml`` (format ``jb-book``, with parts).

    Returns
    -------
    list of tuple of str
        ``(document, part caption)``; the root document has caption ``""``.
    """
    toc = yaml.safe_load(Path(toc_path).read_text(encoding="utf-8"))
    pages = [(toc["root"], "")]
    for part in toc.get("parts", []):
        pages += [(chapter["file"], part.get("caption", "")) for chapter in part["chapters"]]
    return pages


def page_title(html_path):
    """A page's title as the browser shows it, without the book's name.

    Parameters
    ----------
    html_path : pathlib.Path
        A built page.

    Returns
    -------
    str
        The ``<title>`` text before the theme's " — " separator.
    """
    match = re.search(r"<title>(.*?)</title>", html_path.read_text(encoding="utf-8"), re.S)
    title = html.unescape(match.group(1)) if match else html_path.stem
    return re.split(r"\s+[—|-]\s+", title.strip())[0].strip()


def print_page(chromium, url, output, profile):
    """Print one URL to a PDF file with headless Chromium.

    Parameters
    ----------
    chromium : str
        The Chromium executable.
    url : str
        The page to print.
    output : pathlib.Path
        The PDF to write.
    profile : pathlib.Path
        A throw-away user-data directory for Chromium.
    """
    command = [chromium, *FLAGS, f"--user-data-dir={profile}", f"--print-to-pdf={output}", url]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    if done.returncode != 0 or not output.is_file() or output.stat().st_size == 0:
        raise RuntimeError(f"chromium could not print {url}: {done.stderr[-1000:]}")


def build_pdf(html_dir, toc_path, output, chromium=None):
    """Print every toc page of the built book and merge them into one PDF.

    Parameters
    ----------
    html_dir : str or pathlib.Path
        The built book (``_build/html``).
    toc_path : str or pathlib.Path
        Its ``_toc.yml``, which gives the order and the parts.
    output : str or pathlib.Path
        The PDF to write; its directory is created.
    chromium : str, optional
        The Chromium executable (default: ``chromium`` on ``PATH``).

    Returns
    -------
    list of tuple
        ``(title, first page index, page count)`` of each chapter.
    """
    html_dir, output = Path(html_dir), Path(output)
    chromium = chromium or shutil.which("chromium")
    if not chromium:
        raise RuntimeError("chromium: not found on PATH (Debian: apt-get install chromium)")
    pages = toc_pages(toc_path)
    missing = [name for name, _ in pages if not (html_dir / f"{name}.html").is_file()]
    if missing:
        raise ValueError(f"html_dir: {html_dir} lacks {missing} (run `make book` first)")
    handler = functools.partial(_QuietHandler, directory=str(html_dir))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}/"
    writer, chapters, parts = PdfWriter(), [], {}
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for number, (name, caption) in enumerate(pages):
                single = Path(tmp) / f"{number:03d}.pdf"
                print_page(chromium, base + f"{name}.html", single, Path(tmp) / "profile")
                first = len(writer.pages)
                reader = PdfReader(single)
                writer.append(reader, import_outline=False)
                title = page_title(html_dir / f"{name}.html")
                if caption and caption not in parts:
                    parts[caption] = writer.add_outline_item(caption, first)
                writer.add_outline_item(title, first, parent=parts.get(caption))
                chapters.append((title, first, len(reader.pages)))
                print(f"{first + 1:4d}  {title}", file=sys.stderr)
    finally:
        httpd.shutdown()
    root = (html_dir / f"{pages[0][0]}.html").read_text(encoding="utf-8")
    built = re.search(r'<p class="optaccel-provenance">(.*?)</p>', root)  # the page footer (print hides it)
    writer.add_metadata({"/Title": page_title(html_dir / f"{pages[0][0]}.html"),
                         "/Subject": html.unescape(built.group(1)) if built else "optaccel book"})
    writer.page_mode = "/UseOutlines"
    output.parent.mkdir(parents=True, exist_ok=True)
    with open(output, "wb") as stream:
        writer.write(stream)
    return chapters


def main(argv=None):
    """Print the built book into one PDF.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (default ``sys.argv[1:]``).
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("html_dir", type=Path, help="the built book, e.g. _build/html")
    parser.add_argument("output", type=Path, help="the PDF to write, e.g. _build/pdf/optaccel.pdf")
    parser.add_argument("--toc", type=Path, default=Path("_toc.yml"), help="the book's _toc.yml")
    args = parser.parse_args(argv)
    chapters = build_pdf(args.html_dir, args.toc, args.output)
    pages = chapters[-1][1] + chapters[-1][2]
    print(f"{args.output}: {pages} pages, {len(chapters)} chapters")


if __name__ == "__main__":
    main()
