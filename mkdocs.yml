# The documentation site: `make docs` builds it (strict: a broken link, reference or
# anchor fails), `make test` too; tutorials' code runs while it builds (tools/mkdocs_hooks.py).
site_name: animat
site_description: A laboratory for bio-inspired robot navigation
repo_name: animat
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo
      toggle: { icon: material/weather-night, name: Dark mode }
    - scheme: slate
      primary: indigo
      toggle: { icon: material/weather-sunny, name: Light mode }

hooks:
  - tools/mkdocs_hooks.py

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
  - pymdownx.tabbed:
      alternate_style: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_signature_annotations: true
            separate_signature: true
            signature_crossrefs: true
            members_order: source
            merge_init_into_class: true
            show_if_no_docstring: true
            filters: ["!^_"]
            heading_level: 2

nav:
  - Home: index.md
  - Tutorials:
      - Getting started: tutorials/getting-started.md
      - Arenas: tutorials/arenas.md
      - Your own brain: tutorials/own-brain.md
      - Experiments and their configuration: tutorials/configuration.md
      - Sweeps, locally and on a Ray cluster: tutorials/sweeps.md
      - Coming from RatInABox: tutorials/ratinabox.md
      - Cell populations and rate maps: tutorials/cells.md
      - "Reinforcement learning: the Gymnasium env": tutorials/gym.md
  - "Head to head: animat compare": comparison.md
  - Papers:
      - papers/index.md
      - "000: transition cells": papers/paper000.md
      - "001: PerAc and the cognitive map": papers/paper001.md
      - "002: a map learned by watching a person": papers/paper002.md
      - "003: HMAX and the hippocampus": papers/paper003.md
  - Reference:
      - The arena file: reference/arena-format.md
      - The command line: reference/cli.md
      - "API: animat": reference/api/animat.md
      - "API: the native module": reference/api/native.md
      - "API: brains": reference/api/brains.md
      - "API: animat.arenas": reference/api/arenas.md
      - "API: animat.plots": reference/api/plots.md
      - "API: animat.recording": reference/api/recording.md
      - "API: animat.config": reference/api/config.md
      - "API: animat.sweep": reference/api/sweep.md
      - "API: animat.experiments": reference/api/experiments.md
      - "API: animat.cells": reference/api/cells.md
      - "API: animat.gym": reference/api/gym.md
      - "API: animat.compare": reference/api/compare.md
  - Project:
      - Reproduction notes: reproduction.md
      - Performance: performance.md
