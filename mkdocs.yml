# The docs site: `mkdocs serve` (live) or `mkdocs build --strict` (into build/site; tests/test_docs.py runs it).
# Needs the docs extra: pip install -r requirements.lock (or 'cando-sim[docs]').
site_name: cando-sim
site_description: A physics-grounded benchmark for embodied planning, built on the Can-Do dataset
site_dir: build/site
docs_dir: docs
# The hooks are Python run at build time, not pages.
exclude_docs: |
  hooks/
strict: true
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

theme:
  name: material
  # System fonts: the site builds and reads offline (no Google Fonts).
  font: false
  features:
    - navigation.sections
    - navigation.top
    - navigation.footer
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo
      accent: amber

hooks:
  - docs/hooks/cli_reference.py

markdown_extensions:
  - admonition
  - attr_list
  - def_list
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: google
            docstring_options:
              warn_unknown_params: false
              warn_missing_types: false
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            heading_level: 2
            members_order: source
            merge_init_into_class: true
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Concepts:
      - The scene model: concepts/scene-model.md
      - Symbolic semantics: concepts/symbolic.md
      - The physical judge: concepts/judge.md
      - The robot: concepts/robot.md
  - How-to guides:
      - Evaluate your model: howto/evaluate.md
      - Local OpenAI-compatible servers: howto/local-server.md
      - Add a planner: howto/add-planner.md
      - Add scenes: howto/add-scenes.md
      - Reproduce the paper: howto/reproduce-paper.md
      - Run on a Ray cluster: howto/ray.md
      - Use the Gymnasium env: howto/gym-env.md
      - Closed-loop planning: howto/closed-loop.md
  - Reference:
      - Command line: reference/cli.md
      - Python API: reference/python.md
      - Results store and report: reference/results.md
      - Physics runs and rendering: reference/physics-runs.md
      - The Can-Do release: reference/release.md
      - Development: reference/development.md
  - Changelog: changelog.md
