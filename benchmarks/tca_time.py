"""Benchmark: tooth contact analysis, 360 steps over one wheel pitch (target <= 2 s after import).

Times :func:`rollerworm.contact.tca.tca` on the seed sample with the README's errors
(centre distance +20 um, shaft angle +2 arcmin) and the nominal drive, the split sample with
the zero-backlash shift search, and the first-order sensitivity table. Prints the median of 5
runs of each and, as a same-run baseline of the machine's state, the time of 10^6 flank points
of eq. (22) (``benchmarks/flank_sampling.py`` measures that alone).

Run: python benchmarks/tca_time.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from flank_sampling import _time  # the same median timer (run from benchmarks/ as a script)

from rollerworm.contact.sensitivity import sensitivity
from rollerworm.contact.tca import tca
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

SAMPLES = Path(__file__).resolve().parent.parent / "samples"
TARGET_S = 2.0
ERRORS = {"centre_distance": 0.02, "shaft_angle": 2.0}


def main() -> None:
    sample = resolve(load_params(SAMPLES / "paper-a75-z20.toml"))
    split = resolve(load_params(SAMPLES / "split.toml"))
    env = sample.envelope
    uu, pp = np.meshgrid(
        np.linspace(sample.u_min, sample.u_max, 1000), np.linspace(-20.0, 20.0, 1000)
    )
    cases = [
        ("sample, 20 um + 2 arcmin, 360 steps", lambda: tca(sample, ERRORS, steps=360)),
        ("sample, nominal, 360 steps", lambda: tca(sample, None, steps=360)),
        (
            "split, 20 um, 360 steps, with shift search",
            lambda: tca(split, {"centre_distance": 0.02}, steps=360),
        ),
        ("sensitivity table of the sample, 360 steps", lambda: sensitivity(sample, steps=360)),
        ("baseline: 10^6 flank points", lambda: env.flank_points(uu, pp, "A")),
    ]
    for k, (name, fn) in enumerate(cases):
        med, runs = _time(fn, repeats=5)
        note = ""
        if k == 0:
            note = f"; target <= {TARGET_S:g} s: {'met' if med <= TARGET_S else 'MISSED'}"
        print(
            f"{name:45s} median {med:.3f} s over {len(runs)} runs "
            f"(min {min(runs):.3f}, max {max(runs):.3f}){note}"
        )


if __name__ == "__main__":
    main()
