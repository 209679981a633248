#!/usr/bin/env python3
"""The table of docs/certificate.md section 9.1: for the shipped robots (CICESE planar-xz, PUMA 560
position with --drives none, UR5 pose) and the targets c = 1 mm and 0.1 mm at z0 = 1 cm,

- the certified gamma: `robofmu certificate --c C` (K = 5 I, alpha = 2, kp = 8.8 / 10 / 10, the
  design start |x~(t0)| = z0, v~ = 0, xit = 0, a 2 cm tube);
- the smallest observed gamma: the least gamma (bisection to 2 %) whose simulated ultimate |x~|
  (the largest over the last period of a 12 s run of the continuous loop, same gains and start)
  is <= c;
- the paper's gamma: the least gamma of the paper's procedure over kp, the ki fraction,
  lambda{K} and theta with c <= C and sigma <= rho, as `robofmu tune --search --c C` finds it. The
  paper's sigma >= sqrt(lambda2 / lambda1) z0 rules out z0 = 1 cm in a 5 cm tube (8 cm for the
  CICESE arm) on the PUMA 560 and the UR5; there the largest z0 its tube admits is used (1e-4 m,
  1e-3 m) and named.

    cargo build --release
    .venv/bin/python scripts/certificate_table.py [--json-out FILE]

Takes several minutes (the bisections on simulations). Prints a markdown table.
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

try:
    import numpy as np

    from robofmu_scripts import ROBOFMU, ROBOTS_DIR
    from robofmu_scripts.certificate_reference import (
        ALPHA, CASES, K, PERIOD, TUBE, Z0, Loop, Model, Region, trajectory_spec,
    )
except ImportError as missing:
    sys.exit(f"{missing}: install the oracle scripts' packages with `scripts/setup python requirements-oracles.txt` "
             "and run this with .venv/bin/python")

TARGETS = (1e-3, 1e-4)
RUN_TIME = 3 * PERIOD
# (z0, tube) the paper's procedure is tried at, in order: the certificate's z0 first.
PAPER_STARTS = {
    "cicese": [(Z0, 0.05), (Z0, 0.08)],
    "puma": [(Z0, 0.05), (1e-4, 0.05)],
    "ur5": [(Z0, 0.05), (1e-3, 0.05)],
}


def robofmu(*args, check=True):
    """The JSON a robofmu command prints; None for a failed one when not `check`ed."""
    out = subprocess.run([str(ROBOFMU), *map(str, args)], capture_output=True, text=True)
    if out.returncode != 0 and not check:
        return None
    if not out.stdout:
        raise RuntimeError(f"robofmu {' '.join(map(str, args))}: {out.stderr}")
    return json.loads(out.stdout)


def case_args(case, tube):
    spec = CASES[case]
    q0 = ",".join(repr(float(v)) for v in spec["q0"])
    return ["--robot", ROBOTS_DIR / f"{spec['robot']}.urdf", "--task", spec["task"],
            f"--trajectory={trajectory_spec(case)}", f"--tube={tube!r}", f"--q0={q0}", *spec["extra"]]


def certified_gamma(case, c):
    result = robofmu("certificate", *case_args(case, TUBE), f"--K={K!r}", f"--alpha={ALPHA!r}",
                     f"--kp={CASES[case]['kp']!r}", f"--z0={Z0!r}", f"--c={c!r}", "--json")
    return result["target"]["gamma"]


def paper_gamma(case, c_target):
    """The paper's least gamma for c <= c_target as `robofmu tune --search --c` gives it, with its z0
    and tube."""
    for z0, tube in PAPER_STARTS[case]:
        tuned = robofmu("tune", *case_args(case, tube), f"--z0={z0!r}", "--search", f"--c={c_target!r}",
                        "--json", check=False)
        if tuned is None:
            continue
        return dict(gamma=tuned["gamma"], z0=z0, tube=tuned["rho"], kp=tuned["kp"],
                    ki_fraction=tuned["ki_fraction"], K=tuned["lambda_K"], theta=tuned["theta"], c=tuned["c"])
    return None


def observed_ultimate(case, model, region, gamma):
    loop = Loop(model, CASES[case]["kp"] + gamma, ALPHA)
    t, rows = loop.run(loop.start(region), RUN_TIME)
    return rows[t >= RUN_TIME - PERIOD, 0].max()


def smallest_observed_gamma(case, c_target, guess):
    """The least gamma (to 2 %) whose ultimate |x~| is <= c_target (it falls like 1/gamma)."""
    model = Model(case, [])
    region = Region(model, CASES[case]["q0"], 0.0)
    cache = {}

    def reaches(gamma):
        if gamma not in cache:
            cache[gamma] = observed_ultimate(case, model, region, gamma) <= c_target
        return cache[gamma]

    lo, hi = guess / 2, guess * 2
    while not reaches(hi):
        lo, hi = hi, hi * 2
    while reaches(lo):
        lo, hi = lo / 2, lo
    while hi / lo > 1.02:
        mid = np.sqrt(lo * hi)
        lo, hi = (lo, mid) if reaches(mid) else (mid, hi)
    return hi


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json-out", type=Path, help="also write the rows to this JSON file")
    args = parser.parse_args(argv)
    rows = []
    # The table of section 9.1 is of the rigid cases, as the paper's procedure has them.
    for case in (c for c in CASES if CASES[c]["extra"] in ((), ("--drives", "none"))):
        for c in TARGETS:
            certified = certified_gamma(case, c)
            observed = smallest_observed_gamma(case, c, guess=certified / 3)
            paper = paper_gamma(case, c)
            rows.append(dict(case=case, c=c, certified=certified, observed=observed, paper=paper))
            print(f"{case} c = {c:g}: certified {certified:.4g}, observed {observed:.4g}, paper "
                  f"{paper['gamma'] if paper else None}", file=sys.stderr, flush=True)
    print(f"Certificate: K = {K:g} I, alpha = {ALPHA:g}, z0 = {Z0:g} m, tube {TUBE:g} m; kp = 8.8 (CICESE), 10.\n")
    print("| robot (task) | c | certified gamma | smallest observed gamma | certified / observed "
          "| paper's gamma (its z0, tube) | paper's / certified |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        p = r["paper"]
        paper = f"{p['gamma']:.3g} ({p['z0']:g} m, {p['tube']:g} m)" if p else "no consistent design"
        ratio = f"{p['gamma'] / r['certified']:.2g}" if p else "-"
        print(f"| {CASES[r['case']]['name']} | {r['c'] * 1e3:g} mm | {r['certified']:.4g} | {r['observed']:.4g} "
              f"| {r['certified'] / r['observed']:.2f} | {paper} | {ratio} |")
    if args.json_out:
        args.json_out.write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
