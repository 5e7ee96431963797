"""Seed 001's rows (docs/benchmarks.md "seed 001"): each row's training seeds side by side, the
`evaluate scenario=episodes` measures as the mean of the seeds with each seed's value, and the mean episode
return against env-steps (Fig 5's axes) for every seed of every row.

    .venv/bin/python benchmarks/seed001_table.py out.png ROOT LABEL=ROW:ITERATION[:sto] [LABEL=...]

ROOT/ROW_s<seed> are the train runs of a row (outputs/s001/chain.sh), each with
eval_episodes_<ITERATION>.json beside model_<ITERATION>.pt (outputs/s001/evals.sh); with `:sto`,
eval_episodes_sto_<ITERATION>.json (evaluate ... stochastic=true: actions sampled as in training).
"""
import json
import sys
from pathlib import Path

from locomotion.learn.io.plots import read_metrics

COLUMNS = [  # (key in the JSON, header, format, scale)
    ("fall_rate", "falls %", "{:.0f}", 100.0),
    ("episode_s", "episode (s)", "{:.1f}", 1.0),
    ("forward_speed_m_s", "v_x (m/s)", "{:.2f}", 1.0),
    ("speed_error_m_s", "abs(v_x - v_target) (m/s)", "{:.3f}", 1.0),
    ("mean_pitch_deg", "mean pitch (deg, + down)", "{:.1f}", 1.0),
    ("max_pitch_deg", "peak pitch (deg)", "{:.1f}", 1.0),
    ("drift_per_m", "drift per m", "{:.2f}", 1.0),
    ("action_rate", "action rate", "{:.3f}", 1.0),
    ("mean_abs_torque_Nm", "abs torque (N m)", "{:.2f}", 1.0),
]


def seeds_of(root: Path, row: str) -> list[Path]:
    runs = [p for p in root.glob(f"{row}_s[0-9]*") if p.is_dir()]
    return sorted(runs, key=lambda p: int(p.name.rsplit("_s", 1)[1]))


def training_return(run: Path, iteration: int) -> float:
    m = read_metrics(run)
    r = [v for it, v in zip(m["iteration"], m["mean_return"], strict=True) if it <= iteration + 1 and v == v][-10:]
    return sum(r) / len(r) if r else float("nan")


def cell(values: list[float], fmt: str) -> str:
    finite = [v for v in values if v == v]
    mean = fmt.format(sum(finite) / len(finite)) if finite else "-"
    return f"{mean} ({' / '.join(fmt.format(v) if v == v else '-' for v in values)})"


def eval_name(iteration: int, stochastic: bool) -> str:
    return f"eval_episodes_{'sto_' if stochastic else ''}{iteration}.json"


def table_row(label: str, runs: list[Path], iteration: int, *, stochastic: bool) -> str:
    evs = [json.loads((r / eval_name(iteration, stochastic)).read_text()) for r in runs]
    steps = int(read_metrics(runs[0])["env_steps"][iteration])
    cells = [label, str(len(runs)), f"{steps / 1e6:.2f}M", cell([training_return(r, iteration) for r in runs], "{:.2f}")]
    cells += [cell([e[k] * scale for e in evs], fmt) for k, _, fmt, scale in COLUMNS]
    contact = [sum(e["contact_fraction"][i] for e in evs) / len(evs) for i in range(len(evs[0]["contact_fraction"]))]
    cells.append(" ".join(f"{c:.2f}" for c in contact))
    return "| " + " | ".join(cells) + " |"


def plot(out: Path, groups: list[tuple[str, list[Path]]]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for i, (label, runs, _) in enumerate(groups):
        for j, run in enumerate(runs):
            m = read_metrics(run)
            ax.plot([s / 1e6 for s in m["env_steps"]], m["mean_return"], color=f"C{i}", alpha=0.9 if j == 0 else 0.55,
                    label=label if j == 0 else None)
    ax.set_xlabel("env-steps (millions)")
    ax.set_ylabel("mean episode return")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv) -> int:
    if len(argv) < 3 or any("=" not in a or ":" not in a for a in argv[2:]):
        print(__doc__)
        return 2
    out, root = Path(argv[0]), Path(argv[1])
    groups, lines = [], []
    header = ["row", "seeds", "env-steps", "training return"] + [h for _, h, _, _ in COLUMNS] + ["contact FR FL RR RL"]
    for arg in argv[2:]:
        label, spec = arg.split("=", 1)
        row, iteration, *sto = spec.split(":")
        name = eval_name(int(iteration), sto == ["sto"])
        runs = seeds_of(root, row)
        missing = [r for r in runs if not (r / name).is_file()]
        if not runs or missing:
            print(f"error: {label}: no runs {root}/{row}_s* or no {name} in {missing}", file=sys.stderr)
            return 2
        lines.append(table_row(label, runs, int(iteration), stochastic=sto == ["sto"]))
        if row not in [g[2] for g in groups]:
            groups.append((label, runs, row))
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    print("\n".join(lines))
    plot(out, groups)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
