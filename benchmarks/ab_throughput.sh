#!/usr/bin/env bash
# env/raw throughput of an older commit and this tree, alternately, on the same machine in one run:
#   git worktree add /tmp/old <commit> && bash benchmarks/ab_throughput.sh /tmp/old
# (docs/benchmarks.md section 14 ran it against 8a1671b)
OLD=${1:?usage: ab_throughput.sh <old worktree>}
NEW=$(cd "$(dirname "$0")/.." && pwd)
PY=$NEW/.venv/bin/python
for round in 1 2; do
  for root in "$OLD" "$NEW"; do
    echo "== round $round $root flat"
    (cd "$root" && PYTHONPATH=$root MUJOCO_GL=egl $PY benchmarks/bench_env_throughput.py --num-envs 1024 --repeats 3)
    echo "== round $round $root rough teacher"
    (cd "$root" && PYTHONPATH=$root MUJOCO_GL=egl $PY benchmarks/bench_env_throughput.py --num-envs 1024 --repeats 3 \
      --terrain rough --task rough_teacher --randomization teacher)
  done
done
