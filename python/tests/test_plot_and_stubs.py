"""voroswarm.plot draws what it is given; the type stubs name every public function and class."""
import ast
import pathlib

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402

import voroswarm as vs  # noqa: E402
from voroswarm import plot  # noqa: E402


def test_cells_over_the_density():
    d = vs.Domain.square(40)
    phi = vs.Density(uniform=0.1, gaussians=[vs.Gaussian((10, 30), 6.0)])
    p = np.random.default_rng(2).uniform(0, 40, (9, 2))
    ax = plot.cells(p, d, phi, range=12, centroids=vs.cell_moments(p, d, phi, range=12).centroid)
    assert len(ax.images) == 1
    assert len(ax.patches) == 9


def test_mean_band_is_the_mean_and_sample_std():
    t = np.linspace(0, 1, 5)
    runs = np.array([[0, 1, 2, 3, 4], [2, 3, 4, 5, 6], [1, 2, 3, 4, 5]], dtype=float)
    ax = plot.mean_band(t, runs, label="x")
    np.testing.assert_allclose(ax.lines[0].get_ydata(), [1, 2, 3, 4, 5])
    band = ax.collections[0].get_paths()[0].vertices
    assert band[:, 1].max() == np.float64(6.0)  # 5 + sample std 1


def test_trajectories_metrics_and_hemisphere():
    r = vs.run(vs.parse_scenario("duration: 3\ndomain: {square: 30}\nteam: {count: 4, spawn: {center: [15, 15], radius: 5}}\n"))
    assert len(plot.trajectories(r["tracks"]).lines) == 3 * 4
    assert len(plot.metric_curves(r["metrics"], names=("H", "cvt_error"))) == 2
    ax = plot.hemisphere(np.array([[0, 0, 1.0], [1.0, 0, 0]]))
    assert ax.name == "3d"
    track = np.array([[5.0, 0, 1], [5.0, 0, 4], [3.0, 0, 6]])
    ax = plot.hemisphere_tracks([track, track + [0, 1, 0]], center=(1, 0, 1), radius=5.0)
    assert len(ax.lines) == 2
    np.testing.assert_allclose(ax.lines[0].get_data_3d()[2], [0, 3, 5])  # about the centre
    lo, hi = ax.get_xlim()
    assert lo < -4.9 and hi > 4.9  # the whole sphere in view


def test_stubs_cover_the_extension():
    stub = pathlib.Path(vs.__file__).with_name("_voroswarm.pyi")
    names = {n.name for n in ast.parse(stub.read_text()).body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    names |= {t.id for n in ast.parse(stub.read_text()).body if isinstance(n, ast.AnnAssign) for t in [n.target]}
    public = {n for n in dir(vs._voroswarm) if not n.startswith("_")}
    assert public <= names, public - names
