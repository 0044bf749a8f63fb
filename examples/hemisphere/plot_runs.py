"""3-D tracks of hemisphere runs (thesis fig. 5.14-5.16), one panel per run folder, over the
hemisphere phase (or --from/--until), with each drone's last position marked.

    voroswarm run examples/hemisphere/uniform.yaml --out uniform
    PYTHONPATH=build/release/python /usr/bin/python3 examples/hemisphere/plot_runs.py uniform --out uniform.png
"""
import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import voroswarm as vs  # noqa: E402
from voroswarm import plot  # noqa: E402


def tracks(run, t0, t1):
    rows = np.genfromtxt(run / "trajectories.csv", delimiter=",", names=True)
    rows = rows[(rows["t"] >= t0) & (rows["t"] < t1)]
    return [np.column_stack([rows["x"], rows["y"], rows["z"]])[rows["id"] == i] for i in np.unique(rows["id"])]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", type=pathlib.Path, help="run folders of `voroswarm run`")
    ap.add_argument("--out", required=True, type=pathlib.Path, help="figure file (.png, .svg, .pdf)")
    ap.add_argument("--from", dest="t0", type=float, help="first time shown [s]; default: the phase's start")
    ap.add_argument("--until", dest="t1", type=float, help="last time shown [s]; default: the phase's end")
    ap.add_argument("--columns", type=int, default=3)
    args = ap.parse_args()
    cols = min(args.columns, len(args.runs))
    rows = math.ceil(len(args.runs) / cols)
    fig = plt.figure(figsize=(4 * cols, 3.6 * rows))
    for k, run in enumerate(args.runs):
        s = vs.load_scenario(str(run / "scenario.yaml"))
        h = s.hemisphere
        if h is None:
            raise SystemExit(f"{run}: the scenario has no hemisphere phase")
        t0 = h["start"] if args.t0 is None else args.t0
        t1 = min(h["end"], s.duration) if args.t1 is None else args.t1
        radius = min([h["radius"]] + [r for t, r in h["radius_changes"] if t < t1])
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        plot.hemisphere_tracks(tracks(run, t0, t1), h["center"], radius, ax=ax, title=f"{s.name}, seed {s.seed}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=80)


if __name__ == "__main__":
    main()
