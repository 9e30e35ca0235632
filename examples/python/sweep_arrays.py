"""A sweep loaded into arrays: sync time and end-stop speed against oil temperature and slip
(examples/sweeps/temperature_slip.json), the columns of results.csv as NumPy arrays.

    python3 sweep_arrays.py [--values N]
"""

import argparse
import json
import os

import numpy as np

import dctsync

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--values", type=int, default=None, help="keep the first N values of each axis")
    args = parser.parse_args()
    with open(os.path.join(HERE, "..", "sweeps", "temperature_slip.json"), encoding="utf-8") as f:
        config = json.load(f)
    if args.values:
        for axis in config["sweep"]["axes"]:
            axis["values"] = axis["values"][: args.values]
    summary = dctsync.sweep(config)
    r = summary["results"]
    temperature, slip = r["scenario.oil_temperature_C"], r["scenario.slip_at_sync_start_rad_per_s"]
    sync_time_ms = 1e3 * r["positive.sync_time_s"]
    print(f"{summary['cases']} cases, {summary['failed']} failed; columns: {len(r)}")
    print(f"{'oil (degC)':>10} {'slip (rad/s)':>12} {'sync time (ms)':>15} {'end-stop speed (m/s)':>21}")
    for k in np.lexsort((slip, temperature)):
        print(f"{temperature[k]:10g} {slip[k]:12g} {sync_time_ms[k]:15.2f} {r['positive.sleeve_speed_at_end_stop_m_per_s'][k]:21.4f}")
    worst = np.nanargmax(sync_time_ms)
    print(f"longest sync: {sync_time_ms[worst]:.2f} ms at {temperature[worst]:g} degC, slip {slip[worst]:g} rad/s")


if __name__ == "__main__":
    main()
