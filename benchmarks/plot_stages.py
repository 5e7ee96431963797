"""A training made of several runs, each started from the last one's checkpoint (`init_from`): return and mean
terrain level per type against cumulative wall-clock minutes, with the stage boundaries.

    .venv/bin/python benchmarks/plot_stages.py out.png RUN_DIR:LAST_ITERATION [RUN_DIR:LAST_ITERATION ...]

Each stage counts up to the iteration whose checkpoint the next stage started from (the last stage: all of it).
"""
import sys
from pathlib import Path

from locomotion.learn.io.plots import read_metrics


def main(argv):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out, stages = argv[0], argv[1:]
    fig, (ax_r, ax_l) = plt.subplots(1, 2, figsize=(12, 4))
    t0, colors = 0.0, {}
    for k, spec in enumerate(stages):
        run, _, last = spec.partition(":")
        m = read_metrics(run)
        n = len(m["iteration"]) if not last else sum(1 for it in m["iteration"] if it <= int(last) + 1)
        t = [t0 + v / 60 for v in m["wall_time_s"][:n]]
        ax_r.plot(t, m["mean_return"][:n], color="k", lw=1)
        for key in m:
            if key.startswith("Curriculum/level_"):
                name = key.split("level_", 1)[1]
                line, = ax_l.plot(t, m[key][:n], color=colors.get(name), lw=1.2,
                                  label=name if name not in colors else None)
                colors.setdefault(name, line.get_color())
        t0 = t[-1]
        for ax in (ax_r, ax_l):
            ax.axvline(t0, color="0.7", ls="--", lw=0.8)
        print(f"stage {k + 1}: {Path(run).name}, {n} iterations, ends at {t0:.1f} min")
    ax_r.set_title("mean return")
    ax_l.set_title("mean terrain level (0-9) per type")
    for ax in (ax_r, ax_l):
        ax.set_xlabel("cumulative wall-clock minutes")
        ax.grid(alpha=0.3)
    ax_l.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1:])
