# The documentation site: `.venv/bin/pip install -e '.[docs]'`, then
#   .venv/bin/mkdocs serve                       # http://127.0.0.1:8000
#   .venv/bin/mkdocs build --strict -d site      # every warning is an error
# Command outputs on the pages are docs/examples/<id>.txt, written by scripts/docs_examples.py
# and compared by tests/test_docs_examples.py. The API reference reads the package from the
# clone (paths: [.]): rollerworm/ with its layer links rollerworm/geometry -> ../geometry ...
site_name: rollerworm
site_description: Design, analysis and CAD solids of the backlash-free end-face roller enveloping worm drive
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Commands:
      - info: commands/info.md
      - build: commands/build.md
      - check: commands/check.md
      - analyze: commands/analyze.md
      - sweep: commands/sweep.md
      - tca: commands/tca.md
      - load: commands/load.md
      - machine: commands/machine.md
      - explore: commands/explore.md
      - tolerance: commands/tolerance.md
      - stiffness: commands/stiffness.md
      - probe-plan: commands/probe-plan.md
      - inspect: commands/inspect.md
      - report: commands/report.md
  - In your tools: integrations.md
  - The model: model.md
  - Design rules: design-rules.md
  - Paper comparison: paper-comparison.md
  - Benchmarks: benchmarks.md
  - Layout: layout.md
  - API reference: api.md
exclude_docs: |
  ci-example.yml
  examples/
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: [.]
      check_paths: true
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: google
            docstring_options:
              # the code's docstrings name types in the signatures, not in Args:
              warn_missing_types: false
              warn_unknown_params: false
            show_source: false
            show_root_heading: true
            heading_level: 3
            merge_init_into_class: true
            show_signature_annotations: true
            separate_signature: true
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
