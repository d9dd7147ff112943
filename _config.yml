# Jupyter Book 1.x configuration of the optaccel companion
title: "optaccel — minimum-acceleration T profiles, reproduced"
author: "the optaccel developers"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "README.md", ".pytest_cache/*", "**.ipynb_checkpoints",
                   "binder/*", "benchmarks/*", "tests/*", "tools/*"]

execute:
  # every build runs every notebook: `make book` fills a fresh cache (two notebooks at a time)
  # and the build takes the outputs from it; no cache is taken from the repository
  execute_notebooks: cache
  cache: _build/.jupyter_cache
  timeout: 300
  allow_errors: false

parse:
  myst_enable_extensions: [amsmath, dollarmath, colon_fence, deflist, substitution]

bibtex_bibfiles:
  - book/references.bib

repository:
  # Jupyter Book needs the URL here; the one source is CITATION.cff's repository-code, and
  # tests/test_reader.py fails if this (or any other file) names another repository.
  url: https://github.com/optaccel/optaccel
  branch: main

html:
  favicon: book/_static/favicon.png
  use_download_button: true
  use_repository_button: true

launch_buttons:
  binderhub_url: "https://mybinder.org"
  colab_url: "https://colab.research.google.com"
  notebook_interface: jupyterlab

sphinx:
  local_extensions:
    offline_mathjax: book/_ext
    api_aliases: book/_ext
    page_fixes: book/_ext
    provenance: book/_ext   # footer of every page, cite page's listings, bibliography labels
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
  config:
    html_static_path: [book/_static]
    html_css_files: [optaccel.css]
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    bibtex_reference_style: author_year
    bibtex_default_style: optaccel_author_year   # list labels as cited: "Zhao et al., n.d."
    numfig: true
    math_numfig: true
    autodoc_member_order: bysource
    autodoc_typehints: none
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    napoleon_preprocess_types: false
    napoleon_use_param: false   # numpydoc types ("ndarray, shape (..., 4)") stay text
    napoleon_use_rtype: false
    nitpick_ignore_regex:
      # numpydoc type words that name no Python object
      - ["py:class", "(optional|array_like|ndarray|callable|sequence|mapping|default.*)"]
      # numpydoc type phrases in Attributes sections: "ndarray, shape (n, 4)", "dict of str to X"
      - ["py:class", "(shape|[0-9]+|[a-zA-Z]|[a-z] - 1|[a-z]+ \\+ 1|str to.*|\\(str, int\\)|set of str)"]
      # third-party classes: no intersphinx inventories offline
      - ["py:.*", "(matplotlib|numpy|scipy|sympy|control|ruckig)\\..*"]
    nb_mime_priority_overrides: [["html", "image/svg+xml", 5]]
