"""Naming checkpoints without paths: `latest`, a run dir, the end of a run's path; and the `runs` listing."""
import os

import pytest

from locomotion.apps.runs import main as runs_main
from locomotion.errors import ConfigError
from locomotion.learn.io.runs import expand_checkpoint_overrides, resolve_checkpoint


def _run(root, rel, iterations, mtime, teacher=None, task="velocity"):
    d = root / "outputs" / rel
    d.mkdir(parents=True)
    cfg = f"task:\n  name: {task}\nrobot:\n  name: go1\n" + (f"teacher: {teacher}\n" if teacher else "")
    (d / "config.yaml").write_text(cfg)
    (d / "metrics.csv").write_text("iteration,Metrics/lin_vel_error_m_s\n" +
                                   "".join(f"{i + 1},{0.5 - 0.1 * i}\n" for i in range(iterations)))
    for i in iterations_saved(iterations):
        (d / f"model_{i}.pt").write_bytes(b"x")
        os.utime(d / f"model_{i}.pt", (mtime + i, mtime + i))
    return d


def iterations_saved(n):
    return sorted({0, n // 2, n - 1})


@pytest.fixture
def runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return {
        "old": _run(tmp_path, "2026-12-01/10-00-00_velocity_go1", 3, 1_000),
        "teacher": _run(tmp_path, "teacher5/run", 12, 2_000, task="rough_teacher"),
        "student": _run(tmp_path, "2026-12-02/09-00-00_distill", 4, 3_000, teacher="outputs/teacher5/run/model_11.pt"),
    }


def test_latest_is_the_newest_run_of_the_kind_asked_for(runs):
    assert resolve_checkpoint("latest") == str(runs["student"] / "model_3.pt")
    assert resolve_checkpoint("latest", "teacher", kind="train") == str(runs["teacher"] / "model_11.pt")  # not a student
    assert resolve_checkpoint("latest", "resume", kind="student") == str(runs["student"] / "model_3.pt")


def test_a_run_dir_or_the_end_of_its_path_names_its_latest_checkpoint(runs):
    assert resolve_checkpoint(str(runs["old"])) == str(runs["old"] / "model_2.pt")  # model_10 > model_2 by number
    assert resolve_checkpoint("teacher5/run") == str(runs["teacher"] / "model_11.pt")
    assert resolve_checkpoint("10-00-00_velocity_go1") == str(runs["old"] / "model_2.pt")
    f = str(runs["old"] / "model_1.pt")
    assert resolve_checkpoint(f) == f  # a file stays itself


def test_unknown_or_ambiguous_names_fail_in_one_line_naming_the_key(runs, tmp_path):
    _run(tmp_path, "other/run", 2, 4_000)
    with pytest.raises(ConfigError, match=r"^checkpoint: 'run' names 2 runs \(.*\); give more of the path$"):
        resolve_checkpoint("run")
    with pytest.raises(ConfigError, match=r"^teacher: checkpoint not found: nosuch \(not a file, a run dir, `latest`"):
        resolve_checkpoint("nosuch", "teacher", kind="train")
    with pytest.raises(ConfigError, match=r"^checkpoint: .* is a directory without config.yaml"):
        resolve_checkpoint(str(tmp_path / "outputs"))


def test_the_command_lines_checkpoint_settings_are_expanded_before_hydra(runs):
    argv = ["teacher=latest", "resume=latest", "num_envs=8", "+init_from=x"]
    out = expand_checkpoint_overrides(argv, "distill")
    assert out == [f"teacher={runs['teacher'] / 'model_11.pt'}", f"resume={runs['student'] / 'model_3.pt'}",
                   "num_envs=8", "+init_from=x"]  # init_from is not distill's
    sweep = expand_checkpoint_overrides(["checkpoint=teacher5/run,latest"], "evaluate")
    assert sweep == [f"checkpoint={runs['teacher'] / 'model_11.pt'},{runs['student'] / 'model_3.pt'}"]
    assert expand_checkpoint_overrides(["resume=null"], "train") == ["resume=null"]


def test_runs_lists_every_run_oldest_first(runs, capsys):
    assert runs_main([]) == 0
    rows = [line.strip("|").split(" | ") for line in capsys.readouterr().out.splitlines()[2:]]
    assert [r[0].strip() for r in rows] == [str(runs[k]) for k in ("old", "teacher", "student")]
    assert [c.strip() for c in rows[1][1:]] == ["train", "rough_teacher", "go1", "12", "-0.600", "model_11.pt"]
    assert rows[2][2].strip() == "student of outputs/teacher5/run/model_11.pt"


def test_a_run_dir_with_override_syntax_in_its_name_is_quoted_for_hydra(runs, tmp_path):
    """A multirun job dir is named by its overrides (=, commas): `latest` must still compose."""
    odd = _run(tmp_path, "sweep/1_algo.ppo.gamma=0.98,seed=1", 2, 9_000)
    (out,) = expand_checkpoint_overrides(["checkpoint=latest"], "evaluate")
    assert out == f"checkpoint='{odd / 'model_1.pt'}'"
    from locomotion.schemas import compose
    assert compose("evaluate", [out]).checkpoint == str(odd / "model_1.pt")
    assert expand_checkpoint_overrides([f"checkpoint={odd}"], "evaluate") == [out]  # a path with a comma, unsplit


def test_a_students_resume_latest_is_a_run_of_its_own_app(runs, tmp_path):
    """distill resume=latest picked the newest adapt run (both were `student`), and failed in load_state_dict."""
    adapt = _run(tmp_path, "2026-12-03/09-00-00_adapt", 2, 4_000, teacher="outputs/teacher5/run/model_11.pt")
    (adapt / "config.yaml").write_text((adapt / "config.yaml").read_text() + "adaptation:\n  hidden_dims: [64]\n")
    assert expand_checkpoint_overrides(["resume=latest"], "distill") == [f"resume={runs['student'] / 'model_3.pt'}"]
    assert expand_checkpoint_overrides(["resume=latest"], "adapt") == [f"resume={adapt / 'model_1.pt'}"]
    with pytest.raises(ConfigError) as e:
        expand_checkpoint_overrides([f"resume={adapt / 'model_1.pt'}"], "distill")
    assert str(e.value) == f"resume: {adapt / 'model_1.pt'}: from an adapt run ({adapt}); resume= takes a distill run's checkpoint"
    with pytest.raises(ConfigError, match=r"resume= takes an adapt run's checkpoint"):
        expand_checkpoint_overrides([f"resume={runs['student']}"], "adapt")
    with pytest.raises(ConfigError, match=r"teacher= takes a train run's"):
        expand_checkpoint_overrides([f"teacher={runs['student']}"], "distill")


def test_latest_without_a_run_of_the_kind_says_what_was_found(runs):
    with pytest.raises(ConfigError, match=r"^resume: latest: no adapt run under outputs, multirun \(found: distill runs, train runs\)$"):
        expand_checkpoint_overrides(["resume=latest"], "adapt")
