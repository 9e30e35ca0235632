"""A tune with a progress bar: the controller tuned over the normal scenario, the best objective
shown as it improves; Ctrl-C stops it at once with nothing written.

    python3 tune_progress.py [--max-evals N] [--out DIR]
"""

import argparse
import sys

import dctsync


def progress_bar(info, width=30):
    done = min(1.0, info["evaluations"] / max(1, info["max_evaluations"]))
    bar = "#" * round(width * done) + "-" * (width - round(width * done))
    best = info["best_objective"]
    text = (f"\r[{bar}] {info['evaluations']}/{info['max_evaluations']} evaluations, "
            f"best {best:.4g}, {info['elapsed_s']:.0f} s" if best == best and abs(best) != float("inf")
            else f"\r[{bar}] {info['evaluations']}/{info['max_evaluations']} evaluations")
    sys.stderr.write(text[:79])
    sys.stderr.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-evals", type=int, default=200)
    parser.add_argument("--out", default=None, help="also write tune.json and the gain tables here")
    args = parser.parse_args()
    small = {"tune.scenarios": ["normal"], "tune.monte_carlo_draws": 1, "tune.screening_draws": 4,
             "tune.validation_draws": 3, "tune.ensemble": 1}
    try:
        result = dctsync.tune(set=small, max_evals=args.max_evals, seed=1, progress=progress_bar, out=args.out)
    except KeyboardInterrupt:
        sys.stderr.write("\ninterrupted: nothing written\n")
        return 130
    sys.stderr.write("\n")
    print(f"{result['solver']}: {result['evaluations']} evaluations, objective "
          f"{result['baseline']['objective']:.4g} (baseline) -> {result['tuned']['objective']:.4g} (tuned)")
    for name, value in result["tuned"]["parameters"].items():
        print(f"  {name} = {value:.6g}")
    if result.exit_status != 0:  # an unusable point or a regressed validation case: say why
        print("\n".join(line for line in result.messages if "NOT usable" in line or "FAILED" in line))
    return 0


if __name__ == "__main__":
    sys.exit(main())
