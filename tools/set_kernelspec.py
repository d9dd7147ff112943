# set_kernelspec.py - name the project's Jupyter kernel in notebooks' metadata
"""Set ``metadata.kernelspec`` of notebooks to the project's kernel.

``make kernelspec`` runs it on every notebook with the kernel that ``make``
registers in ``.venv`` (``make kernel``), so that JupyterLab, Jupyter Book
and ``jupyter-execute`` start the locked environment.  Only the kernelspec
changes: cells, outputs and the rest of the metadata are kept as they are.
"""

import argparse
import json
from pathlib import Path

__all__ = ["set_kernelspec", "main"]


def set_kernelspec(path, name, display_name):
    """Write the kernelspec into one notebook file; True if it changed.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.ipynb`` file, rewritten in place in nbformat's layout
        (one-space indent, non-ASCII kept, final newline).
    name : str
        The kernel's name, as registered with ``ipykernel install --name``.
    display_name : str
        The name a front end shows, e.g. ``"optaccel (.venv)"``.

    Returns
    -------
    bool
        Whether the file was rewritten.
    """
    if not name or not display_name:
        raise ValueError("name, display_name: both must be non-empty")
    path = Path(path)
    notebook = json.loads(path.read_text(encoding="utf-8"))
    wanted = {"display_name": display_name, "language": "python", "name": name}
    if notebook.get("metadata", {}).get("kernelspec") == wanted:
        return False
    notebook.setdefault("metadata", {})["kernelspec"] = wanted
    path.write_text(json.dumps(notebook, indent=1, ensure_ascii=False, sort_keys=True) + "\n", encoding="utf-8")
    return True


def main(argv=None):
    """Set the kernelspec of every notebook named on the command line.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (default ``sys.argv[1:]``).
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--name", required=True, help="kernel name, e.g. optaccel")
    parser.add_argument("--display-name", required=True, help='shown name, e.g. "optaccel (.venv)"')
    parser.add_argument("notebooks", nargs="+", type=Path)
    args = parser.parse_args(argv)
    for path in args.notebooks:
        if set_kernelspec(path, args.name, args.display_name):
            print(f"{path}: kernelspec set to {args.name}")


if __name__ == "__main__":
    main()
