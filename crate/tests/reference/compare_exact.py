#!/usr/bin/env python3
"""Compare exact_mpmath.json with the Newmark engine's CLI and with scipy.json.

Usage: python3 crate/tests/reference/compare_exact.py [target/release/vibromotor] [--dt 0.0005 ...]
Prints, per engine setting, the worst relative differences of mean_v2, a_n, a_v and eta over all
cases (penalty cases with dt above the engine's stable step 2/(lam(1+1/mu)+h1+h2/mu) are listed
apart: the fixed-step scheme chatters there), and cases where the engine reports converged =
false apart, each rerun with --periods 400 (plain periods, no Newton jumps).  Needs only the standard library.
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
KEYS = ("mean_v2", "a_n", "a_v", "eta")


def engine(binary, model, params, omegas, dt=None, periods=None):
    cmd = [binary, "characteristics", "--format", "json", "--model", model,
           "--omega", ",".join(repr(o) for o in omegas)]
    for k in ("mu", "h1", "h2", "n1", "a", "f2", "lambda"):
        cmd += ["--" + k, repr(params[k])]
    if dt is not None:
        cmd += ["--dt", repr(dt)]
    if periods is not None:
        cmd += ["--periods", str(periods)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        return None, out.stderr.strip()
    return json.loads(out.stdout), None


def stable_step(p):
    return 2.0 / (p["lambda"] * (1 + 1 / p["mu"]) + p["h1"] + p["h2"] / p["mu"])


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def main():
    args = sys.argv[1:]
    binary = args[0] if args and not args[0].startswith("--") else "target/release/vibromotor"
    dts = [None]
    if "--dt" in args:
        dts += [float(x) for x in args[args.index("--dt") + 1].split(",")]
    exact = json.load(open(os.path.join(HERE, "exact_mpmath.json")))["cases"]
    groups = {}
    for c in exact:
        if "eta" not in c:
            continue
        key = (c["set"], c["model"], json.dumps(c["params"], sort_keys=True))
        groups.setdefault(key, []).append(c)
    for dt in dts:
        worst = {k: (0.0, None) for k in KEYS}
        worst_chatter = {k: (0.0, None) for k in KEYS}
        per_case = []
        failures = []
        unconverged = []
        for (set_name, model, pj), cases in groups.items():
            params = json.loads(pj)
            res, err = engine(binary, model, params, [c["omega"] for c in cases], dt)
            if res is None:
                failures.append((set_name, model, err))
                continue
            chatter = model == "penalty" and dt is not None and dt > stable_step(params)
            for c, r in zip(cases, res):
                assert abs(r["omega"] - c["omega"]) <= 1e-15 * c["omega"]
                d = {k: rel(r[k], c[k]) for k in KEYS}
                if not r["converged"]:
                    # the engine's steady-state search gave up: try its plain periods instead
                    plain, err = engine(binary, model, params, [c["omega"]], dt, periods=400)
                    dp = None if plain is None else max(rel(plain[0][k], c[k]) for k in KEYS)
                    unconverged.append((set_name, model, c["omega"], max(d.values()),
                                        r["periods"], r["change"], dp, err))
                    continue
                per_case.append((max(d.values()), set_name, model, c["omega"], d,
                                 r.get("converged"), c["switches_per_period"]))
                tgt = worst_chatter if chatter else worst
                for k in KEYS:
                    if d[k] > tgt[k][0]:
                        tgt[k] = (d[k], (set_name, model, c["omega"], r[k], c[k]))
        print("=== engine dt = %s ===" % ("default" if dt is None else dt))
        for k in KEYS:
            print("  worst %-8s %.3e  %s" % (k, worst[k][0], worst[k][1]))
        if any(v[1] for v in worst_chatter.values()):
            print("  (penalty cases with dt above the stable step, excluded above:)")
            for k in KEYS:
                print("    worst %-8s %.3e  %s" % (k, worst_chatter[k][0], worst_chatter[k][1]))
        per_case.sort(reverse=True)
        print("  ten worst cases (max over the four):")
        for m, s, mo, om, d, conv, sw in per_case[:10]:
            print("    %.3e  %-28s %-7s omega=%-20r sw=%d converged=%s" % (m, s, mo, om, sw, conv))
        for f in failures:
            print("  engine failed:", f)
        for u in unconverged:
            print("  engine NOT converged (excluded above): %s %s omega=%r: max rel diff %.3e "
                  "after %d periods (change %.2e); with --periods 400 instead: %s"
                  % (u[0], u[1], u[2], u[3], u[4], u[5],
                     ("%.3e" % u[6]) if u[6] is not None else u[7]))
    # scipy.json (paper parameters)
    sc = json.load(open(os.path.join(HERE, "scipy.json")))
    print("=== scipy.json (DOP853) ===")
    for model in ("penalty", "clutch"):
        for r in sc[model]:
            c = [x for x in exact if x["set"] == "paper" and x["model"] == model
                 and x["omega"] == r["omega"]][0]
            d = {k: rel(r[k], c[k]) for k in KEYS}
            print("  %-7s omega=%-4g " % (model, r["omega"]) +
                  " ".join("%s %.2e" % (k, d[k]) for k in KEYS))


if __name__ == "__main__":
    main()
