# GitHub composite action: rollerworm's interference and play check on the design files of the
# repository that uses it (docs/integrations.md):
#
#   - uses: actions/checkout@v4
#   - uses: OWNER/rollerworm@v0.1.0
#     with:
#       designs: drives/*.toml
#       steps: 90
#
# It installs rollerworm at the action's own ref, checks every design (against the worm STEP
# beside it, drive.toml + drive.step, or the `worm` input, when given), writes each design's
# report (report.html: the 3D view, the design, the check of the worm it builds, the tca under
# the errors) and check results into one folder, uploads it as an artifact, and fails the job
# when a check finds interference or more play than allowed.
name: rollerworm check
description: Interference and play check of end-face roller enveloping worm drives (rollerworm)
branding:
  icon: settings
  color: gray-dark
inputs:
  designs:
    description: Design files (TOML), space-separated; globs are expanded by bash
    required: true
  worm:
    description: Worm STEP to check every design against (default the STEP beside each design, else the worm built from it)
    required: false
    default: ""
  errors:
    description: Assembly errors NAME=VALUE, space-separated (e.g. "centre_distance=0.01 roller_radius=-0.002")
    required: false
    default: ""
  steps:
    description: Worm angle steps over one wheel pitch
    required: false
    default: "90"
  max-backlash-arcsec:
    description: Largest play allowed, arcsec (default the check's own limit)
    required: false
    default: ""
  python-version:
    description: Python to run rollerworm with
    required: false
    default: "3.11"
outputs:
  report:
    description: Folder holding the reports
    value: ${{ steps.check.outputs.report }}
runs:
  using: composite
  steps:
    - uses: actions/setup-python@v5
      with:
        python-version: ${{ inputs.python-version }}
    - name: Install rollerworm at the action's ref
      shell: bash
      run: python -m pip install "${{ github.action_path }}"
    - name: Check the designs
      id: check
      shell: bash
      env:
        DESIGNS: ${{ inputs.designs }}
        WORM: ${{ inputs.worm }}
        ERRORS: ${{ inputs.errors }}
        STEPS: ${{ inputs.steps }}
        MAX_BACKLASH: ${{ inputs.max-backlash-arcsec }}
      run: |
        report="$RUNNER_TEMP/rollerworm-report"
        mkdir -p "$report"
        echo "report=$report" >> "$GITHUB_OUTPUT"
        failed=0
        for design in $DESIGNS; do
          name="$(basename "${design%.*}")"
          args=(--steps "$STEPS" --json)
          for e in $ERRORS; do args+=(--error "$e"); done
          [ -n "$MAX_BACKLASH" ] && args+=(--max-backlash-arcsec "$MAX_BACKLASH")
          worm="$WORM"
          [ -z "$worm" ] && [ -f "${design%.*}.step" ] && worm="${design%.*}.step"
          [ -n "$worm" ] && args+=(--worm "$worm")
          report_args=()
          for e in $ERRORS; do report_args+=(--error "$e"); done
          rollerworm report "$design" --out "$report/$name" "${report_args[@]}" --quiet || failed=1
          if rollerworm check "$design" "${args[@]}" > "$report/$name/check.json" 2> "$report/$name/check.txt"; then
            echo "$design: check passed"
          else
            echo "::error file=$design::rollerworm check failed: $(tail -n 1 "$report/$name/check.txt")"
            cat "$report/$name/check.txt"
            failed=1
          fi
        done
        echo "failed=$failed" >> "$GITHUB_OUTPUT"
    - uses: actions/upload-artifact@v4
      if: always()
      with:
        name: rollerworm-report
        path: ${{ steps.check.outputs.report }}
    - name: Fail on interference or play
      if: steps.check.outputs.failed == '1'
      shell: bash
      run: exit 1
