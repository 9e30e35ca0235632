#!/usr/bin/python3
"""Can any force profile engage a gear cleanly? An open-loop bound for the engagement study
(docs/studies/2026-12-17-clean-engagement-reach.md).

Runs the closed loop of SCENARIO once, keeps its pressure requests up to 12 ms before the first
gear's synchronization ends, and searches the requests of the following KNOTS × 2 ms (p1 and p2 per
knot, 0–20 bar) with a seeded random search ((1+1) mutation, step shrinking every 200 steps),
driving the plant alone (`dctsync simulate --open-loop`). A profile is scored on the first gear by
the worst of throw-back / 0.01 m/s, double bump · 3, |slip at lock| / 3 rad/s and end-stop speed /
0.45 m/s (the clean-engagement tolerances and the thesis' end-stop speed): below 1 is clean.
With several --draw-seeds (the plant's `seed`: the chamfer contact position and flank) the score is
the worst over them. The profile knows the release instant, which no controller does, so a score
above 1 says that no controller of this plant gets there on these draws.
Usage: clean_engagement_open_loop.py DCTSYNC [--scenario normal] [--draw-seeds 20090101]
                                     [--steps 800] [--rng-seed 1] [--out DIR]
"""

import argparse
import csv
import json
import os
import random
import subprocess
import tempfile

KNOT_S = 2e-3
KNOTS = 24
LEAD_S = 12e-3  # the profile takes over this long before the synchronization ends
MAX_PRESSURE_PA = 2.0e6


def run(dctsync, args):
    subprocess.run([dctsync, *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def replayed_requests(dctsync, scenario, work):
    """Returns (t_cut, [(t, p1, p2)]): the closed loop's requests up to LEAD_S before the first sync end."""
    run(dctsync, ["simulate", "--scenario", scenario, "--out", f"{work}/closed"])
    sync_end = json.load(open(f"{work}/closed/metrics.json"))["engagements"][0]["sync_end_s"]
    t_cut = sync_end - LEAD_S
    rows = csv.DictReader(open(f"{work}/closed/trace.csv"))
    return t_cut, [(float(r["t_s"]), float(r["p1_req_Pa"]), float(r["p2_req_Pa"])) for r in rows if float(r["t_s"]) < t_cut]


def profile_config(t_cut, replay, knots):
    t = [r[0] for r in replay] + [t_cut + k * KNOT_S for k in range(KNOTS + 1)]
    p1 = [r[1] for r in replay] + [knots[2 * k] for k in range(KNOTS)] + [0.0]
    p2 = [r[2] for r in replay] + [knots[2 * k + 1] for k in range(KNOTS)] + [0.0]
    return {"scenario": {"duration_s": t_cut + 0.1, "pressure_profile": {"t_s": t, "p1_req_Pa": p1, "p2_req_Pa": p2}}}


def score(dctsync, scenario, seeds, config, work):
    """Returns (worst score over the draw seeds, the first gear's metrics of the worst draw)."""
    path = f"{work}/profile.json"
    json.dump(config, open(path, "w"))
    worst, worst_gear = -1.0, None
    for seed in seeds:
        run(dctsync, ["simulate", "--open-loop", "--scenario", scenario, "--config", path, "--set", f"seed={seed}",
                      "--out", f"{work}/open"])
        g = json.load(open(f"{work}/open/metrics.json"))["engagements"][0]
        s = 1e6 if not g["engaged"] else max(g["max_throw_back_speed_m_per_s"] / 0.01,
                                             3.0 * (g["second_force_peak_ratio"] or 0.0),
                                             abs(g["slip_at_lock_rad_per_s"]) / 3.0,
                                             (g["sleeve_speed_at_end_stop_m_per_s"] or 0.0) / 0.45)
        if s > worst:
            worst, worst_gear = s, g
    return worst, worst_gear


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("dctsync")
    a.add_argument("--scenario", default="normal")
    a.add_argument("--draw-seeds", default="20090101", help="comma-separated plant seeds")
    a.add_argument("--steps", type=int, default=800)
    a.add_argument("--rng-seed", type=int, default=1)
    a.add_argument("--out", default=None, help="folder for best_profile.json (default: none)")
    o = a.parse_args()
    seeds = [int(s) for s in o.draw_seeds.split(",")]
    rng = random.Random(o.rng_seed)
    with tempfile.TemporaryDirectory() as work:
        t_cut, replay = replayed_requests(o.dctsync, o.scenario, work)
        knots = [replay[-1][1], replay[-1][2]] * KNOTS
        best, gear = score(o.dctsync, o.scenario, seeds, profile_config(t_cut, replay, knots), work)
        step = 3e5
        for i in range(o.steps):
            trial = [min(MAX_PRESSURE_PA, max(0.0, v + rng.gauss(0.0, step))) if rng.random() < 0.3 else v for v in knots]
            s, g = score(o.dctsync, o.scenario, seeds, profile_config(t_cut, replay, trial), work)
            if s < best:
                best, gear, knots = s, g, trial
            if i % 200 == 199:
                step *= 0.6
        if o.out:
            os.makedirs(o.out, exist_ok=True)
            json.dump(profile_config(t_cut, replay, knots), open(f"{o.out}/best_profile.json", "w"))
    keys = ("max_throw_back_speed_m_per_s", "second_force_peak_ratio", "slip_at_lock_rad_per_s",
            "sleeve_speed_at_end_stop_m_per_s", "chamfer_contacts")
    print(json.dumps({"scenario": o.scenario, "draw_seeds": seeds, "steps": o.steps, "rng_seed": o.rng_seed,
                      "worst_score": best, "clean": best <= 1.0, "worst_draw": {k: gear[k] for k in keys}}))


if __name__ == "__main__":
    main()
