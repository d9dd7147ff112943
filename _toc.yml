# Table of contents of the optaccel book
format: jb-book
root: book/intro
parts:
  - caption: Introduction
    chapters:
      - file: notebooks/01_quickstart
  - caption: "Part II: the algorithm"
    numbered: true
    chapters:
      - file: notebooks/21_velocity_plane
      - file: notebooks/24_optimality
  - caption: "Part IV: beyond the paper"
    numbered: true
    chapters:
      - file: notebooks/42_min_time_and_ruckig
      - file: notebooks/43_speed
  - caption: Reference
    chapters:
      - file: book/cite
      - file: book/api
      - file: book/bibliography
