"""Figures of voroswarm's results with matplotlib: cells over the density as a heat map,
trajectories, metric curves and sweep panels with mean ± std bands (as the thesis draws them),
and a hemisphere in 3-D. Every function draws into the ``ax`` given (or a new one) and returns it."""
import math

import numpy as np

import matplotlib.pyplot as plt

from . import UNLIMITED_RANGE, cells as _cells


def _axes(ax, **kw):
    if ax is None:
        _, ax = plt.subplots(**kw)
    return ax


def density_map(domain, density, ax=None, resolution=200, cmap="Greys"):
    """φ over the domain's bounding box as a heat map (darker: more), the domain's outline on top."""
    ax = _axes(ax)
    v = domain.vertices
    lo, hi = v.min(axis=0), v.max(axis=0)
    xs = np.linspace(lo[0], hi[0], resolution)
    ys = np.linspace(lo[1], hi[1], resolution)
    grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
    values = density(np.ascontiguousarray(grid)).reshape(resolution, resolution)
    ax.imshow(values, origin="lower", extent=(lo[0], hi[0], lo[1], hi[1]), cmap=cmap, alpha=0.6, aspect="equal")
    closed = np.vstack([v, v[:1]])
    ax.plot(closed[:, 0], closed[:, 1], color="black", linewidth=1)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return ax


def cells(positions, domain, density=None, range=UNLIMITED_RANGE, ax=None, centroids=None):
    """The team's cells V_i ∩ Q ∩ B(p_i, r) (arcs drawn as arcs) over the density's heat map, the
    agents as dots and, if given, their centroids as crosses."""
    ax = _axes(ax)
    if density is not None:
        density_map(domain, density, ax=ax)
    p = np.asarray(positions, dtype=float)
    for k, cell in enumerate(_cells(p, domain, range)):
        if cell.empty:
            continue
        o = cell.outline()
        o = np.vstack([o, o[:1]])
        ax.fill(o[:, 0], o[:, 1], color=f"C{k % 10}", alpha=0.25, linewidth=0)
        ax.plot(o[:, 0], o[:, 1], color=f"C{k % 10}", linewidth=0.8)
    ax.plot(p[:, 0], p[:, 1], "k.", markersize=4, label="agents")
    if centroids is not None:
        c = np.asarray(centroids)
        ax.plot(c[:, 0], c[:, 1], "kx", markersize=4, label="centroids")
    ax.set_aspect("equal")
    return ax


def trajectories(tracks, ax=None, domain=None):
    """Each drone's path (a list of (k, 2) arrays, as run() returns them), start ○ and end ●."""
    ax = _axes(ax)
    if domain is not None:
        v = domain.vertices
        closed = np.vstack([v, v[:1]])
        ax.plot(closed[:, 0], closed[:, 1], color="black", linewidth=1)
    for k, t in enumerate(tracks):
        if len(t) == 0:
            continue
        ax.plot(t[:, 0], t[:, 1], color=f"C{k % 10}", linewidth=0.8)
        ax.plot(t[0, 0], t[0, 1], "o", mfc="none", color=f"C{k % 10}", markersize=5)
        ax.plot(t[-1, 0], t[-1, 1], "o", color=f"C{k % 10}", markersize=5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return ax


def metric_curves(metrics, names=("H", "A", "E"), axes=None):
    """The metrics' columns (run()['metrics']) against time, one panel each."""
    if axes is None:
        _, axes = plt.subplots(len(names), 1, sharex=True, figsize=(7, 2.2 * len(names)))
    axes = np.atleast_1d(axes)
    labels = {"H": "H [φ·m⁴]", "A": "A", "E": "E", "cvt_error": "E_CVT [m]", "lag": "lag [m]", "alive": "drones"}
    for ax, name in zip(axes, names):
        ax.plot(metrics["t"], metrics[name])
        ax.set_ylabel(labels.get(name, name))
    axes[-1].set_xlabel("t [s]")
    return axes


def mean_band(t, runs, ax=None, label=None, color=None):
    """The mean of several runs' curves (rows of ``runs``, sampled at ``t``) with a ±1 std band
    (sample std), as the thesis' sweep figures draw them."""
    ax = _axes(ax)
    runs = np.asarray(runs, dtype=float)
    mean = runs.mean(axis=0)
    std = runs.std(axis=0, ddof=1) if runs.shape[0] > 1 else np.zeros_like(mean)
    line = ax.plot(t, mean, label=label, color=color)[0]
    ax.fill_between(t, mean - std, mean + std, color=line.get_color(), alpha=0.25, linewidth=0)
    return ax


def estimates(perception, axes=None):
    """With perception (``run()['perception']``): the target's true east and north coordinates
    against each drone's estimate over time, and each drone's horizontal error."""
    if axes is None:
        _, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    t, target, e = perception["t"], perception["target"], perception["estimates"]
    for axis, ax in enumerate(axes[:2]):
        for i in range(e.shape[1]):
            ax.plot(t, e[:, i, axis], color=f"C{i % 10}", linewidth=0.8)
        ax.plot(t, target[:, axis], color="black", linewidth=1.5, label="target")
        ax.set_ylabel("x [m]" if axis == 0 else "y [m]")
    error = np.hypot(e[:, :, 0] - target[:, None, 0], e[:, :, 1] - target[:, None, 1])
    for i in range(e.shape[1]):
        axes[2].plot(t, error[:, i], color=f"C{i % 10}", linewidth=0.8)
    axes[2].set_ylabel("error [m]")
    axes[2].set_xlabel("t [s]")
    return axes


def hemisphere(points, radius=1.0, ax=None, resolution=24):
    """Points on a hemisphere of the given radius [m] (rows (x, y, z) about its centre) over its
    wire frame, in 3-D."""
    if ax is None:
        ax = plt.figure().add_subplot(projection="3d")
    u = np.linspace(0, 2 * math.pi, resolution)
    w = np.linspace(0, math.pi / 2, resolution // 2)
    x = radius * np.outer(np.cos(u), np.cos(w))
    y = radius * np.outer(np.sin(u), np.cos(w))
    z = radius * np.outer(np.ones_like(u), np.sin(w))
    ax.plot_wireframe(x, y, z, color="grey", linewidth=0.3)
    p = np.asarray(points, dtype=float)
    ax.scatter(p[:, 0], p[:, 1], p[:, 2], color="C0", depthshade=False)
    ax.set_box_aspect((1, 1, 0.5))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    return ax


def hemisphere_tracks(tracks, center=(0.0, 0.0, 0.0), radius=1.0, ax=None, title=None):
    """Each drone's 3-D track (rows (x, y, z) [m], one array per drone) over the wire frame of
    the hemisphere of `radius` about `center`, its last point marked (thesis fig. 5.14)."""
    c = np.asarray(center, dtype=float)
    ends = np.array([np.asarray(t, dtype=float)[-1] - c for t in tracks if len(t)])
    ax = hemisphere(ends if len(ends) else np.zeros((0, 3)), radius=radius, ax=ax)
    reach = radius
    for i, track in enumerate(tracks):
        p = np.asarray(track, dtype=float) - c
        if len(p):
            ax.plot(p[:, 0], p[:, 1], p[:, 2], color=f"C{i % 10}", linewidth=0.8)
            reach = max(reach, np.abs(p).max())
    ax.set_xlim(-reach, reach), ax.set_ylim(-reach, reach), ax.set_zlim(0, reach)  # one scale on all three axes
    if title:
        ax.set_title(title, fontsize=9)
    return ax
