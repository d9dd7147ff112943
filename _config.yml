# Jupyter Book 1.x configuration of the optaccel companion
title: "optaccel — minimum-acceleration T profiles, reproduced"
author: "the optaccel developers"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "README.md", ".pytest_cache/*", "**.ipynb_checkpoints"]

execute:
  execute_notebooks: force
  timeout: 300
  allow_errors: false

html:
  use_download_button: true

sphinx:
  config:
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
