"""The Python module against the engine it wraps: the world's shape and axes,
a filter stepped over a log, the belief as a NumPy view, expected entropies by
each method, and localize() as the command line runs it."""
import json
import math
import os

import numpy as np
import pytest

import amloc

SOURCE = os.environ["AMLOC_SOURCE_DIR"]
WORK = os.environ["AMLOC_TEST_WORK"]
MAP = os.path.join(SOURCE, "maps", "intel", "intel.yaml")
LOG = os.path.join(SOURCE, "tests", "data", "intel_head.log.gz")


@pytest.fixture(scope="module")
def world():
    return amloc.World(MAP, sensor="laser", xy_res=0.4, angles=36, log=LOG)


def test_world_shape_and_axes(world):
    ntheta, ny, nx = world.shape
    assert ntheta == 36 and 90 <= nx <= 110 and 85 <= ny <= 100
    theta, y, x = world.axes("world")
    assert theta.shape == (36,) and y.shape == (ny,) and x.shape == (nx,)
    assert theta[1] == pytest.approx(2 * math.pi / 36)
    assert x[1] - x[0] == pytest.approx(0.4)
    gx = world.axes("grid")[2]
    assert x[0] - gx[0] == pytest.approx(world.map_to_world[0])
    assert world.free.shape == (ny, nx) and 0 < world.free.sum() < nx * ny


def test_filter_over_a_log_localizes(world):
    scans = amloc.read_log(LOG, sensor="laser")
    assert len(scans) == 60
    f = world.filter()
    uniform = f.belief
    assert uniform.shape == world.shape and uniform.dtype == np.float32
    assert not uniform.flags.writeable
    assert float(uniform.sum(dtype=np.float64)) == pytest.approx(1.0, abs=1e-5)
    assert f.entropy() == pytest.approx(math.log(36 * world.free.sum()), rel=1e-4)
    previous = None
    for scan in scans[:20]:
        if previous is not None:
            f.predict(previous.odom, scan.odom)
        counts = f.correct(world.readings(scan))
        assert counts["used"] > 0
        previous = scan
    assert f.entropy() < 2.0
    estimate = f.estimate()
    truth = scans[19].truth
    assert truth is not None
    x, y, _ = estimate["pose_world"]
    # The filter tracks the laser; the reference pose is the robot's, a few cm off.
    assert math.hypot(x - truth[0], y - truth[1]) < 0.8


def test_belief_round_trip_and_expected_entropy(world):
    f = world.filter()
    ntheta, ny, nx = world.shape
    blob = np.zeros(world.shape, np.float32)
    iy, ix = np.argwhere(world.free)[len(np.argwhere(world.free)) // 2]
    blob[:, iy, ix] = 1.0
    f.set_belief(blob)
    view = f.belief
    assert float(view[:, iy, ix].sum()) == pytest.approx(1.0, abs=1e-6)
    assert f.entropy() == pytest.approx(math.log(ntheta), rel=1e-5)
    exact = f.expected_entropy("exact")
    exhaustive = f.expected_entropy("exhaustive")
    assert exact.shape == (world.sensors,)
    assert np.max(np.abs(exact - exhaustive)) < 1e-3
    assert np.all(exact <= f.entropy() + 1e-9)
    assert f.expected_entropy("exact", sensors=[0, 5]).shape == (2,)
    # A uniform belief: six Gaussians cannot stand for it; the scheduler gives exact's.
    f.set_belief(np.ones(world.shape, np.float32))
    exact = f.expected_entropy("exact")
    assert np.max(np.abs(f.expected_entropy("gaussian") - exact)) < 1e-9
    assert np.max(np.abs(f.expected_entropy("gaussian", fallback=False) - exact)) > 0.05


def test_belief_edited_in_place_without_a_copy(world):
    f = world.filter()
    free = np.argwhere(world.free)
    iy, ix = free[len(free) // 3]
    before = f.belief
    with f.edit_belief() as b:
        assert b.flags.writeable and not b.flags.owndata
        assert np.shares_memory(b, before)  # the filter's own memory, no copy
        b[:] = 0
        b[:, iy, ix] = 3.0  # normalised on leaving the block
    assert not b.flags.writeable
    assert float(f.belief[:, iy, ix].sum()) == pytest.approx(1.0, abs=1e-6)
    assert f.entropy() == pytest.approx(math.log(world.shape[0]), rel=1e-5)
    x, y, _ = f.estimate()["pose_world"]
    _, ys, xs = world.axes("world")
    assert (x, y) == pytest.approx((xs[ix], ys[iy]), abs=1e-6)
    # The next update starts from the edited belief.
    f.predict((0.0, 0.0, 0.0), (0.4, 0.0, 0.0))
    assert 0 < f.entropy() < math.log(world.shape[0]) + 3


def test_a_bad_in_place_edit_is_refused_and_resets(world):
    f = world.filter()
    uniform_entropy = f.entropy()
    with pytest.raises(ValueError, match=r"belief.*theta 2, y \d+, x \d+.*reset to uniform"):
        with f.edit_belief() as b:
            b[:] = 0
            b[2, 10, 10] = np.nan
            with pytest.raises(ValueError, match="being edited"):
                f.entropy()  # no update reads a half-written belief
    assert f.entropy() == pytest.approx(uniform_entropy, rel=1e-6)
    with pytest.raises(ValueError, match="no mass"):
        with f.edit_belief() as b:
            b[:] = 0


def test_localize_writes_vector_figures(tmp_path):
    figures = tmp_path / "figures"
    amloc.localize(MAP, LOG, xy_res=0.4, angles=36, backend="cpu", max_steps=3,
                   figures=str(figures), figure_format="pdf")
    pdfs = sorted(p.name for p in figures.iterdir())
    assert pdfs == ["belief_00001.pdf", "belief_00002.pdf", "belief_00003.pdf"]
    assert (figures / pdfs[0]).read_bytes()[:5] == b"%PDF-"
    svgs = tmp_path / "svgs"
    amloc.localize(MAP, LOG, xy_res=0.4, angles=36, backend="cpu", max_steps=2,
                   figures=str(svgs), figure_format="svg")
    assert sorted(p.name for p in svgs.iterdir()) == ["belief_00001.svg", "belief_00002.svg"]
    assert b"<svg" in (svgs / "belief_00001.svg").read_bytes()
    with pytest.raises(ValueError, match="figure_format"):
        amloc.localize(MAP, LOG, figures=str(figures), figure_format="eps")


def test_errors_name_the_field(world):
    f = world.filter()
    with pytest.raises(ValueError, match="ranges"):
        f.correct([1.0, 2.0])
    with pytest.raises(ValueError, match="belief"):
        f.set_belief(np.zeros((2, 2, 2), np.float32))
    with pytest.raises(ValueError, match="method"):
        f.expected_entropy("guess")
    with pytest.raises(ValueError, match="no_such.yaml"):
        amloc.World(os.path.join(WORK, "no_such.yaml"))


def test_localize_returns_the_summary_it_writes(tmp_path):
    summary_path = tmp_path / "s.json"
    summary = amloc.localize(MAP, LOG, xy_res=0.4, angles=36, summary=str(summary_path),
                             backend="cpu")
    assert summary["steps"] == 60
    assert summary["sensor"]["kind"] == "laser"
    assert summary == json.loads(summary_path.read_text())
    assert summary["fraction_within_after_first"] > 0.9


def test_belief_out_npz_loads_with_numpy(tmp_path):
    npz = tmp_path / "b.npz"
    amloc.localize(MAP, LOG, xy_res=0.4, angles=36, belief_out=str(npz), backend="cpu",
                   max_steps=5)
    with np.load(npz) as z:
        belief, x, y, theta = z["belief"], z["x_m"], z["y_m"], z["theta_rad"]
        meta = json.loads(z["metadata.json"])
    assert belief.dtype == np.float32 and belief.shape == (36, len(y), len(x))
    assert float(belief.sum(dtype=np.float64)) == pytest.approx(1.0, abs=1e-4)
    assert theta.shape == (36,) and x[1] - x[0] == pytest.approx(0.4)
    assert meta["axes_frame"] == "world" and meta["extra"]["step"] == 5
    assert meta["extra"]["model"]["sensor"] == "laser"
    assert x[0] == pytest.approx(meta["origin_x_m"] + 0.2 + meta["map_to_world"]["x_m"])
    world = amloc.World(MAP, sensor="laser", xy_res=0.4, angles=36, log=LOG)
    assert np.allclose(x, world.axes("world")[2]) and np.allclose(y, world.axes("world")[1])
    # Compressed: far smaller than the raw float32 array.
    assert npz.stat().st_size < belief.nbytes / 2
