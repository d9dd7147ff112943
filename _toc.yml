# Table of contents of the optaccel book
format: jb-book
root: book/intro
parts:
  - caption: Introduction
    chapters:
      - file: notebooks/01_quickstart
  - caption: "Part I: the model"
    numbered: true
    chapters:
      - file: notebooks/11_arm_model
      - file: notebooks/12_lagrange
  - caption: "Part II: the algorithm"
    numbered: true
    chapters:
      - file: notebooks/21_velocity_plane
      - file: notebooks/22_profile_derivation
      - file: notebooks/23_printed_vs_corrected
      - file: notebooks/24_optimality
  - caption: "Part III: the experiments"
    numbered: true
    chapters:
      - file: notebooks/31_control_scheme
      - file: notebooks/32_single_axis
      - file: notebooks/33_gate_move
      - file: notebooks/34_sensitivity
      - file: notebooks/35_axis_group
      - file: notebooks/36_protocol
  - caption: "Part IV: beyond the paper"
    numbered: true
    chapters:
      - file: notebooks/41_tradeoffs
      - file: notebooks/45_optimal_s
      - file: notebooks/42_min_time_and_ruckig
      - file: notebooks/43_speed
      - file: notebooks/44_torque_limit
  - caption: Reference
    chapters:
      - file: notebooks/report
      - file: notebooks/concordance
      - file: notebooks/errata
      - file: notebooks/assumptions
      - file: book/cite
      - file: book/api
      - file: book/develop
      - file: book/bibliography
