
import pytest

from terrains import TerrainConfig, TerrainGrid


def bad(match, **kw):
    with pytest.raises(ValueError, match=match) as e:
        TerrainGrid(TerrainConfig(**kw))
    msg = str(e.value)
    assert "\n" not in msg
    return msg


def test_negative_step_height():
    bad(r"params\.pyramid_stairs\.step_height_min_m", params={"pyramid_stairs": {"step_height_min_m": -0.1}})


def test_min_above_max():
    bad(r"params\.pyramid_stairs\.step_height_min_m.*<= max",
        params={"pyramid_stairs": {"step_height_min_m": 0.3, "step_height_max_m": 0.1}})


@pytest.mark.parametrize("v", [0.0, -0.1])
def test_bad_resolution(v):
    bad("horizontal_scale_m", horizontal_scale_m=v)


@pytest.mark.parametrize("dr", [[-0.1, 1.0], [0.0, 1.5], [0.8, 0.2]])
def test_difficulty_outside_unit(dr):
    bad("difficulty_range", difficulty_range=dr)


def test_unknown_type_lists_known():
    msg = bad(r"proportions\.lava", proportions={"lava": 1.0})
    for k in ("flat", "fractal", "pyramid_stairs", "discrete_blocks", "pyramid_slope"):
        assert k in msg


def test_unknown_type_in_params():
    bad(r"params\.lava", params={"lava": {}})


def test_unknown_param():
    bad(r"params\.fractal\.amplitude\b", params={"fractal": {"amplitude": 0.1}})


def test_unknown_preset():
    bad(r"params\.fractal\.preset", params={"fractal": {"preset": "nope"}})


@pytest.mark.parametrize("p", [-1.0, float("nan"), "0.5"])
def test_proportions_non_negative_numbers(p):
    bad(r"proportions\.flat", proportions={"flat": p, "fractal": 1.0})


def test_empty_or_all_zero_proportions():
    bad("proportions", proportions={})
    bad("proportions", proportions={"flat": 0.0, "fractal": 0})


def test_kind():
    bad("kind", kind="mesh")


def test_grid_too_large_refused_before_allocating():
    import tracemalloc
    tracemalloc.start()
    msg = bad("num_rows/num_cols", num_rows=200, num_cols=400, horizontal_scale_m=0.05)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 50e6  # the grid's arrays would be tens of GB: refused from the estimate, nothing allocated
    assert "GB" in msg


def test_misaligned_tile():
    bad("tile_size_m", tile_size_m=8.05)


def test_tile_difficulty_checked():
    from terrains import TERRAIN_TYPES, resolve_params
    import numpy as np

    p = resolve_params("fractal", {}, TerrainConfig())
    with pytest.raises(ValueError, match="difficulty"):
        TERRAIN_TYPES["fractal"].fn(1.5, np.random.default_rng(0), p)


def test_from_dict_unknown_key():
    with pytest.raises(ValueError, match="bogus"):
        TerrainConfig.from_dict({"bogus": 1})


def test_bad_seed():
    bad("seed", seed=-3)
