# pre-commit hooks of rollerworm, for users' repositories (docs/integrations.md):
#
#   repos:
#     - repo: https://github.com/OWNER/rollerworm
#       rev: v0.1.0
#       hooks:
#         - id: rollerworm-check
#           args: [--steps, "90"]
#
# rollerworm-check reads every rollerworm TOML file a commit changes (design, tolerance and
# search-space files, by their #:schema directive or their keys) with the project's loaders,
# which enforce the files' JSON Schemas, and runs `rollerworm check` on each design file,
# against the worm STEP beside it (drive.toml + drive.step) when there is one.
- id: rollerworm-check
  name: rollerworm check
  description: validate rollerworm design, tolerance and space files; interference and play check of each design
  entry: rollerworm-hook
  language: python
  files: \.toml$
  require_serial: true
