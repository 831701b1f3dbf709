#!/usr/bin/env bash
# The report's screenshots in the documentation (docs/images/report-*.png): the browser test
# tests/test_report_browser.py run with its screenshots kept, then the ones the pages show
# copied into docs/images. Needs Debian's chromium (as .ci/run installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
shots="$(mktemp -d)"
ROLLERWORM_SCREENSHOTS="$shots" .venv/bin/python -m pytest -n 0 -m proof -q tests/test_report_browser.py
for name in view section check tca load stiffness; do
  cp "$shots/report-$name.png" "docs/images/report-$name.png"
done
echo "copied into docs/images: report-{view,section,check,tca,load,stiffness}.png (all in $shots)"
