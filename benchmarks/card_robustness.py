"""Put a shipped policy's `evaluate scenario=robustness` rows on its card (issue #62 item 6): card.json's
"evaluation" gets eval_robustness (each row's lin / yaw errors and falls, by row name) and "labels" says which
physics and which pushes each row is. Run the evaluation first:

    evaluate pretrained=a1_flat scenario=robustness output_json=pretrained/a1_flat/eval_robustness.json
    .venv/bin/python benchmarks/card_robustness.py a1_flat --machine "2-core AMD EPYC, 2026-12-25, mujoco 4.2.0"
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from locomotion.pretrained import PRETRAINED_DIR


def physics_label(result: dict) -> str:
    s = result["settings"] if "settings" in result else {}
    envs = result["rows"][0]["envs"]
    return (
        f"evaluate scenario=robustness, each row the velocity grid ({envs} robots over its commands, "
        f"{result['rows'][0]['episode_length_s']:g} s, observation noise off, flat ground): rows "
        + "; ".join(f"'{r['row']}'" for r in result["rows"])
        + ". 'randomized (<preset>)': that preset's ranges without pushes (x<k>: k times as wide about their "
        "centres); 'push <v> m/s': nominal physics, one push per robot at v m/s in a random horizontal direction at "
        "a random time, fall_rate counts every fall (push_fall_rate in the JSON: within 3 s of the push); "
        "'model variant (<preset>)': conf/randomization/<preset>.yaml"
        + (f"; settings: {json.dumps(s, sort_keys=True)}" if s else "")
    )


def add_to_card(name: str, machine: str) -> dict:
    d = PRETRAINED_DIR / name
    result = json.loads((d / "eval_robustness.json").read_text())
    card_path = d / "card.json"
    card = json.loads(card_path.read_text())
    keys = ("lin_vel_error_m_s", "yaw_rate_error_rad_s", "fall_rate")
    card["evaluation"]["eval_robustness"] = {r["row"]: {k: r[k] for k in keys} for r in result["rows"]}
    labels = card.setdefault("labels", {})
    labels.setdefault("physics", {})["eval_robustness"] = physics_label(result)
    labels["robustness_machine"] = machine
    tmp = card_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(card, indent=2) + "\n")
    tmp.replace(card_path)
    return card["evaluation"]["eval_robustness"]


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("names", nargs="+")
    ap.add_argument("--machine", required=True, help="CPU (lscpu model name), date and mujoco version")
    args = ap.parse_args()
    for n in args.names:
        if not (Path(PRETRAINED_DIR) / n / "eval_robustness.json").is_file():
            raise SystemExit(f"card_robustness.py: no pretrained/{n}/eval_robustness.json: run evaluate first")
    for n in args.names:
        rows = add_to_card(n, args.machine)
        print(
            f"| {n} | "
            + " | ".join(
                f"{k}: {v['lin_vel_error_m_s']:.3f} m/s, {100 * v['fall_rate']:.1f} %" for k, v in rows.items()
            )
            + " |"
        )


if __name__ == "__main__":
    main()
