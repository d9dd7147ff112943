# Table of contents of the optaccel book
format: jb-book
root: book/intro
parts:
  - caption: The algorithm
    numbered: true
    chapters:
      - file: notebooks/planner
