"""Losses of `distill` runs against wall-clock minutes: behavior (action MSE), privileged reconstruction,
heights RMSE (m), and the student's episode length.

    .venv/bin/python benchmarks/plot_distill.py out.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]
"""
import sys

from locomotion.learn.io.plots import plot_runs

PANELS = [("behavior", "action loss (MSE to the teacher)"), ("privileged", "privileged reconstruction (MSE)"),
          ("heights_rmse_m", "heights reconstruction RMSE (m)"), ("mean_episode_length", "episode length")]


def main(argv) -> int:
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(__doc__)
        return 2
    labels, runs = zip(*(a.split("=", 1) for a in argv[1:]))
    print(plot_runs(runs, argv[0], labels=list(labels), panels=PANELS, log_y=("behavior",)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
