"""Losses of `distill` runs against wall-clock minutes: behavior (action MSE), privileged reconstruction,
heights RMSE (m), and the student's episode length.

    .venv/bin/python benchmarks/plot_distill.py out.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]
"""
import sys

from locomotion.learn.plots import read_metrics

PANELS = [("behavior", "action loss (MSE to the teacher)"), ("privileged", "privileged reconstruction (MSE)"),
          ("heights_rmse_m", "heights reconstruction RMSE (m)"), ("mean_episode_length", "episode length")]


def main(argv) -> int:
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(__doc__)
        return 2
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(PANELS), figsize=(4.2 * len(PANELS), 3.4))
    for spec in argv[1:]:
        label, run = spec.split("=", 1)
        m = read_metrics(run)
        t = [v / 60 for v in m["wall_time_s"]]
        for ax, (key, title) in zip(axes, PANELS):
            if key in m:
                ax.plot(t, m[key], label=label)
            ax.set_title(title)
            ax.set_xlabel("wall-clock minutes")
            ax.grid(alpha=0.3)
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(argv[0], dpi=110)
    print(argv[0])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
