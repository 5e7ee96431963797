"""A copy of a checkpoint whose stored training randomization is replaced (all of a preset, or some of its keys
on top of the checkpoint's own), so that `evaluate ... physics=training` and `eval_scenarios.py --physics
training` run the policy under other ranges (docs/benchmarks.md section 52). Not a test.

    .venv/bin/python benchmarks/with_randomization.py pretrained/teacher_rough_mirror/model_2028.pt \
        outputs/cross/mirror_under_robust teacher_robust                      # the whole preset
    .venv/bin/python benchmarks/with_randomization.py pretrained/teacher_rough_mirror/model_2028.pt \
        outputs/cross/mirror_plus_joints teacher_robust --keys joint_friction_loss_Nm joint_damping_Nms_rad \
        joint_armature_scale                                                  # its own ranges plus these
"""

import argparse
import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from locomotion.eval.robustness import randomization_preset
from locomotion.learn.io.checkpoints import atomic_save, read_checkpoint


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkpoint")
    p.add_argument("out_dir")
    p.add_argument("preset", help="conf/randomization/<preset>.yaml")
    p.add_argument("--keys", nargs="+", default=None, help="only these keys of the preset (default: all of it)")
    a = p.parse_args()
    preset = dataclasses.asdict(randomization_preset(a.preset, "preset"))
    ck = read_checkpoint(a.checkpoint)
    stored = ck["infos"]["config"]
    if a.keys is None:
        stored["randomization"] = preset
    else:
        unknown = sorted(set(a.keys) - set(preset))
        if unknown:
            sys.exit(f"error: --keys: unknown {', '.join(unknown)}; the preset's keys: {', '.join(preset)}")
        stored["randomization"] = {**stored["randomization"], **{k: preset[k] for k in a.keys}}
        stored["randomization"]["name"] = f"{stored['randomization']['name']}+{a.preset}:{','.join(a.keys)}"
    out = Path(a.out_dir) / Path(a.checkpoint).name
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_save(ck, out)
    print(f"wrote {out}: randomization {stored['randomization']['name']}")


if __name__ == "__main__":
    main()
