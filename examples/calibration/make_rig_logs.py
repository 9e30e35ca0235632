#!/usr/bin/python3
"""Makes the "rig" logs of examples/calibration/ from a hidden truth away from the defaults.

Drives the plant of TRUTH (below: a longer actuator delay, a slower valve, more fork and sleeve
friction, a weaker detent, 0.2 mm of sensor backlash, a thicker oil) in open loop with
`dctsync simulate --open-loop`, then writes each trace as a rig would: renamed columns in rig
units (ms, mm, bar, rpm), seeded Gaussian sensor noise, the position quantised to the sensor's
0.01 mm after the noise, and a few missing samples. Five logs: two 1.2 s pressure sequences to
fit, one held out, and two coast-downs of the input shaft (20 and 80 degC) for the drag law.
Usage: make_rig_logs.py DCTSYNC [--out DIR] [--seed S]
"""

import argparse
import csv
import json
import os
import random
import subprocess
import tempfile

TRUTH = {
    "hydraulics": {"delay_s": 0.0080, "valve_time_constant_s": 0.0022},
    "fork": {"viscous_friction_N_s_per_m": 260.0, "coulomb_friction_N": 6.5},
    "sleeve": {"dynamic_friction_N_s_per_m": 130.0},
    "sensor": {"backlash_m": 2.0e-4, "resolution_m": 0.0},
    "shafts": {"drag": {"static_torque_N_m": 0.55, "viscous_coefficient_N_m_s": 1.1e-3,
                        "viscosity_100C_mm2_per_s": 6.0}},
}
TRUTH_DETENT_FACTOR = 0.8   # the detent table's forces times this
ROW_S = 1.0e-3              # one log row per ms; pressure requests change on rows only
POSITION_NOISE_M = 5.0e-6
POSITION_STEP_M = 1.0e-5
PRESSURE_NOISE_PA = 4.0e3
SPEED_NOISE_RAD_PER_S = 0.3


def pulses(spec, duration_s):
    """Returns a pressure profile of (start_s, length_s, p1_Pa, p2_Pa) pulses on the row grid."""
    t, p1, p2 = [0.0], [0.0], [0.0]
    for start, length, a, b in spec:
        t += [start, start + length]
        p1 += [a, 0.0]
        p2 += [b, 0.0]
    t.append(duration_s)
    p1.append(0.0)
    p2.append(0.0)
    return {"t_s": t, "p1_req_Pa": p1, "p2_req_Pa": p2}


# Pulses that move the sleeve inside the neutral detent (|x| < 3 mm, below the synchronization
# position), both ways, so delay, valve lag, frictions and the detent all show.
SEQUENCES = {
    "rig_sequence_a": pulses([(0.05, 0.020, 2.6e5, 0.0), (0.25, 0.020, 0.0, 3.4e5), (0.45, 0.030, 2.2e5, 0.4e5),
                              (0.65, 0.025, 0.3e5, 3.0e5), (0.85, 0.040, 1.9e5, 0.0), (1.02, 0.030, 0.0, 2.8e5)], 1.2),
    "rig_sequence_b": pulses([(0.04, 0.030, 0.0, 2.9e5), (0.22, 0.015, 3.0e5, 0.0), (0.40, 0.040, 0.5e5, 2.6e5),
                              (0.62, 0.020, 2.8e5, 0.2e5), (0.80, 0.035, 0.0, 2.4e5), (1.00, 0.025, 2.4e5, 0.0)], 1.2),
    "rig_holdout": pulses([(0.05, 0.025, 2.4e5, 0.0), (0.20, 0.030, 0.0, 3.1e5), (0.40, 0.020, 2.9e5, 0.3e5)], 0.6),
}
COAST_DOWNS = {"rig_coast_20C": 20.0, "rig_coast_80C": 80.0}


def simulate(dctsync, config, work, name):
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        json.dump(config, f)
    out = os.path.join(work, name)
    subprocess.run([dctsync, "simulate", "--open-loop", "--config", path, "--out", out], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "trace.csv")) as f:
        return list(csv.DictReader(f))


def truth_config(dctsync, work):
    dump = json.loads(subprocess.run([dctsync, "config", "--dump"], check=True, capture_output=True, text=True).stdout)
    plant = json.loads(json.dumps(TRUTH))
    plant["sleeve"]["detent"] = {"forces_N": [TRUTH_DETENT_FACTOR * f for f in dump["plant"]["sleeve"]["detent"]["forces_N"]]}
    return {"plant": plant, "simulation": {"trace_interval_s": ROW_S}}


def request_until(profile, t):
    """Returns the requests in force over the row interval ending at t (issued before t): the rig's
    log timing `until_row`, as trace.csv records it, decided on the profile so that rounding of the
    row times cannot move a request by a row."""
    p1 = p2 = 0.0
    for tk, a, b in zip(profile["t_s"], profile["p1_req_Pa"], profile["p2_req_Pa"]):
        if tk < t - 1e-9:
            p1, p2 = a, b
    return p1, p2


def write_open_loop(rows, profile, path, rng):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_ms", "p1_cmd_bar", "p2_cmd_bar", "p1_bar", "p2_bar", "fork_mm"])
        for k, r in enumerate(rows):
            y = float(r["measured_position_m"]) + rng.gauss(0.0, POSITION_NOISE_M)
            y = POSITION_STEP_M * round(y / POSITION_STEP_M)
            p1 = float(r["p1_Pa"]) + rng.gauss(0.0, PRESSURE_NOISE_PA)
            p2 = float(r["p2_Pa"]) + rng.gauss(0.0, PRESSURE_NOISE_PA)
            fork = "" if k % 97 == 50 else "%.5f" % (1e3 * y)  # a dropped sample now and then
            cmd1, cmd2 = request_until(profile, float(r["t_s"]))
            w.writerow(["%.3f" % (1e3 * float(r["t_s"])), "%.6g" % (cmd1 / 1e5), "%.6g" % (cmd2 / 1e5),
                        "%.6g" % (p1 / 1e5), "%.6g" % (p2 / 1e5), fork])


def write_coast_down(rows, path, temperature_C, rng):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t_s", "input_speed_rpm", "oil_temperature_C"])
        for r in rows:
            speed = float(r["input_speed_rad_per_s"]) + rng.gauss(0.0, SPEED_NOISE_RAD_PER_S)
            w.writerow([r["t_s"], "%.6f" % (speed * 60.0 / (2.0 * 3.141592653589793)), "%.1f" % temperature_C])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dctsync")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "logs"))
    parser.add_argument("--seed", type=int, default=20261224)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        base = truth_config(args.dctsync, work)
        for name, profile in SEQUENCES.items():
            config = json.loads(json.dumps(base))
            config["scenario"] = {"duration_s": profile["t_s"][-1], "pressure_profile": profile, "gear_requests": []}
            write_open_loop(simulate(args.dctsync, config, work, name), profile, os.path.join(args.out, name + ".csv"), rng)
        for name, temperature in COAST_DOWNS.items():
            config = json.loads(json.dumps(base))
            config["scenario"] = {"duration_s": 1.0, "oil_temperature_C": temperature, "gear_requests": [],
                                  "pressure_profile": {"t_s": [0.0], "p1_req_Pa": [0.0], "p2_req_Pa": [0.0]}}
            write_coast_down(simulate(args.dctsync, config, work, name), os.path.join(args.out, name + ".csv"),
                             temperature, rng)
    print("wrote", ", ".join(sorted(os.listdir(args.out))), "to", args.out)


if __name__ == "__main__":
    main()
