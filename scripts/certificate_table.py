#!/usr/bin/env python3
"""The table of docs/certificate.md section 9.1: for the shipped robots (CICESE planar-xz, PUMA 560
position with --drives none, UR5 pose) and the targets c = 1 mm and 0.1 mm at z0 = 1 cm,

- the certified gamma: `robofmu certificate --c C` (K = 5 I, alpha = 2, kp = 8.8 / 10 / 10, the
  design start |x~(t0)| = z0, v~ = 0, xit = 0, a 2 cm tube);
- the smallest observed gamma: the least gamma (bisection to 2 %) whose simulated ultimate |x~|
  (the largest over the last period of a 12 s run of the continuous loop, same gains and start)
  is <= c;
- the paper's gamma: the least gamma of the paper's procedure (`robofmu tune`) over kp, the ki
  fraction and lambda{K}, with theta chosen for c <= C and sigma <= rho. The search runs on a port
  of the procedure (src/tuning/procedure.rs) over `robofmu bounds --json`: a grid, then
  Nelder-Mead, theta the largest with c <= C (c grows and gamma falls with theta); the best gains
  are then given to `robofmu tune --kp --ki-fraction --K --theta`, whose gamma is reported. The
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

import numpy as np
from scipy.optimize import minimize

from robofmu_scripts import ROBOFMU, ROBOTS_DIR
from robofmu_scripts.certificate_reference import (
    ALPHA, CASES, K, PERIOD, TUBE, Z0, Loop, Model, Region, trajectory_spec,
)

TARGETS = (1e-3, 1e-4)
RUN_TIME = 3 * PERIOD
# (z0, tube) the paper's procedure is tried at, in order: the certificate's z0 first.
PAPER_STARTS = {
    "cicese": [(Z0, 0.05), (Z0, 0.08)],
    "puma": [(Z0, 0.05), (1e-4, 0.05)],
    "ur5": [(Z0, 0.05), (1e-3, 0.05)],
}
ETA_PRIME_FACTOR = 1.01


def robofmu(*args):
    out = subprocess.run([str(ROBOFMU), *map(str, args)], capture_output=True, text=True)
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


def paper_design(B, z0, kp, ki_fraction, lk, theta):
    """gamma, sigma and c of the paper's procedure for these gains (src/tuning/procedure.rs), or None."""
    lmin, lmax = B["lambda_min_M"], B["lambda_max_M"]
    km, kc, kg, kj, kjp = lmax, B["kC"], B["kg"], B["kJ"], B["kJp"]
    xdv, xda = B["xd_dot_norm"], B["xd_ddot_norm"]
    f0, f1 = B["friction_coulomb"], B["friction_viscous"]
    ki = ki_fraction * 2 * kp * kp * lmin / (lmax**2 - lmin**2)
    alpha = ki / kp
    if lk <= kj * kj / (4 * kp):
        return None
    lower = [[alpha * kp + 0.5 * alpha**2 * lmin, 0.5 * alpha * lmin], [0.5 * alpha * lmin, 0.5 * lmin]]
    lambda1 = min(np.linalg.eigvalsh(lower)[0], 0.5)
    lambda2 = np.linalg.eigvalsh([[0.5, 0, 0], [0, alpha * kp + 0.5 * alpha**2 * lmax, 0.5 * alpha * lmax],
                                  [0, 0.5 * alpha * lmax, 0.5 * lmax]])[-1]
    lambda3 = np.linalg.eigvalsh([[lk, 0, -0.5 * kj], [0, alpha * ki, 0], [-0.5 * kj, 0, kp]])[0]
    rate = B["kdJp_factor"] * B["kJp2_kdJ"]
    kdjp_fixed = rate * kjp * xdv
    kdjp_slope = rate * (kjp * lk + 1)

    def s0_at(kd):
        return km * (kd * xdv + kjp * xda) + kc * kjp**2 * xdv**2 + kg + f0 + f1 * kjp * xdv

    def s1_at(kd):
        return (km * (lk * (kd + kjp * (kj + lk)) + alpha) + kc * kjp * (2 * kjp * lk + alpha + 1) * xdv
                + f1 * (kjp * lk + 1))

    s2 = kc * (kjp * lk * (kjp * lk + alpha + 1) + alpha)
    delta = np.sqrt(lambda2 / lambda1)

    def eta_of(eps, s):
        margin = lambda3 - eps * s[2]
        return (eps * s[1] + np.sqrt(eps**2 * s[1] ** 2 + 4 * eps * s[0] * margin)) / (2 * margin)

    forms = []
    # kdJp at the speed bound of |z| <= sigma, and kdJp growing with |z|.
    eps = theta * lambda3 / s2
    margin = lambda3 - eps * s2

    def s_at(b):
        kd = kdjp_fixed + kdjp_slope * b
        return [s0_at(kd), s1_at(kd), s2]

    if eta_of(eps, s_at(delta * z0)) <= z0:
        forms.append(s_at(delta * z0))
    else:
        leading = margin - eps * km * lk * kdjp_slope * delta
        if leading > 0:
            s0f, s1f, _ = s_at(0.0)
            linear = eps * (s1f + km * kdjp_slope * xdv * delta)
            eta = (linear + np.sqrt(linear**2 + 4 * leading * eps * s0f)) / (2 * leading)
            forms.append(s_at(delta * eta * (1 + 1e-9)))
    forms.append([s0_at(kdjp_fixed), s1_at(kdjp_fixed) + km * kdjp_slope * xdv, s2 + km * kdjp_slope * lk])
    designs = []
    for s in forms:
        eps = theta * lambda3 / s[2]
        eta = eta_of(eps, s)
        sigma = delta * max(z0, eta)
        designs.append(dict(gamma=(sigma**2 * s[2] + sigma * s[1] + s[0]) / eps, sigma=sigma,
                            c=delta * ETA_PRIME_FACTOR * eta))
    inside = [d for d in designs if d["sigma"] <= B["rho"]]
    return min(inside, key=lambda d: d["gamma"]) if inside else None


def paper_gains(B, z0, c_target):
    """(kp, ki fraction, lambda{K}, theta) with the least gamma and c <= c_target, or None."""
    km, kj = B["lambda_max_M"], B["kJ"]

    def unpack(z):
        kp = km * 10 ** z[0]
        return kp, 1 / (1 + np.exp(-z[1])), kj**2 / (4 * kp) * (1 + 10 ** z[2])

    def with_theta(z):
        kp, fraction, lk = unpack(z)
        if not 0 < fraction < 1:
            return None

        def good(log_theta):
            d = paper_design(B, z0, kp, fraction, lk, np.exp(log_theta))
            return d is not None and d["c"] <= c_target

        lo, hi = -60.0, np.log(0.999)
        if not good(lo):
            return None
        if good(hi):
            lo = hi
        for _ in range(80 if lo < hi else 0):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if good(mid) else (lo, mid)
        theta = np.exp(lo)
        return (kp, fraction, lk, theta), paper_design(B, z0, kp, fraction, lk, theta)

    def cost(z):
        found = with_theta(z)
        return 1e300 if found is None else np.log(found[1]["gamma"])

    grid = [np.array([a, b, c]) for a in np.linspace(-2, 4, 13) for b in (-2.2, -0.85, 0, 0.85, 2.2, 4.6, 6.9)
            for c in (-1, -0.5, 0, 0.5, 1)]
    best = min(grid, key=cost)
    if cost(best) >= 1e300:
        return None
    polished = minimize(cost, best, method="Nelder-Mead", options=dict(maxfev=600, xatol=1e-6, fatol=1e-8))
    return with_theta(polished.x if polished.fun <= cost(best) else best)[0]


def paper_gamma(case, c_target):
    """The paper's least gamma for c <= c_target as `robofmu tune` gives it, with its z0 and tube."""
    for z0, tube in PAPER_STARTS[case]:
        B = robofmu("bounds", *case_args(case, tube), "--json")
        gains = paper_gains(B, z0, c_target)
        if gains is None:
            continue
        kp, fraction, lk, theta = gains
        flags = [f"--{name}={float(value)!r}" for name, value in
                 (("z0", z0), ("kp", kp), ("ki-fraction", fraction), ("K", lk), ("theta", theta))]
        tuned = robofmu("tune", *case_args(case, tube), *flags, "--json")
        if tuned["c"] <= c_target * (1 + 1e-9) and tuned["sigma"] <= tuned["rho"]:
            return dict(gamma=tuned["gamma"], z0=z0, tube=tuned["rho"], kp=float(kp), ki_fraction=float(fraction),
                        K=float(lk), theta=float(theta), c=tuned["c"])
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
    for case in CASES:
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
