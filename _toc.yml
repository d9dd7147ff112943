# Table of contents of the optaccel book
format: jb-book
root: book/intro
parts:
  - caption: The algorithm
    numbered: true
    chapters:
      - file: notebooks/01_quickstart
      - file: notebooks/02_velocity_plane
  - caption: Reference
    chapters:
      - file: book/api
      - file: book/bibliography
