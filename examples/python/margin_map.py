"""A margin map over two plant factors: the transport loop's phase margin as the true actuator delay
and fork friction move away from the controller's model (examples/sweeps/margin_map.json).

    python3 margin_map.py [OUT.png] [--count N]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")  # headless: writes a file, opens no window
import matplotlib.pyplot as plt
import numpy as np

import dctsync

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", default="margin_map.png")
    parser.add_argument("--count", type=int, default=None, help="grid points per axis (default: the example's)")
    args = parser.parse_args()
    config = os.path.join(HERE, "..", "sweeps", "margin_map.json")
    counts = {f"sweep.axes[{i}].count": args.count for i in (0, 1)} if args.count else {}
    x_path, y_path = (axis["path"] for axis in dctsync.config.dump(config, counts)["sweep"]["axes"])
    results = dctsync.sweep(config, counts)["results"]
    state = "before_sync"
    x, y, pm = results[x_path], results[y_path], results[f"{state}.phase_margin_deg"]
    xs, ys = np.unique(x), np.unique(y)
    grid = np.full((len(ys), len(xs)), np.nan)
    grid[np.searchsorted(ys, y), np.searchsorted(xs, x)] = pm
    figure, axes = plt.subplots(figsize=(6, 4.5))
    image = axes.pcolormesh(xs, ys, grid, shading="nearest", cmap="viridis")
    contour = axes.contour(xs, ys, grid, levels=[0.0, 10.0, 30.0], colors="white", linewidths=1)
    axes.clabel(contour, fmt="%g°")
    figure.colorbar(image, ax=axes, label=f"{state} phase margin (deg)")
    axes.set_xlabel(f"{x_path.rsplit('.', 1)[-1]} factor")
    axes.set_ylabel(f"{y_path.rsplit('.', 1)[-1]} factor")
    axes.set_title("Transport loop phase margin over the true plant")
    figure.tight_layout()
    figure.savefig(args.out, dpi=120)
    print(f"margin_map: {len(pm)} cases, phase margin {np.nanmin(pm):.1f} to {np.nanmax(pm):.1f} deg; wrote {args.out}")


if __name__ == "__main__":
    main()
