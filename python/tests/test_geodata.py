"""A field brought as GeoJSON: the run's geo.geojson, written by `voroswarm run`, read back with the
json module and mapped into the plane through LocalFrame."""
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import voroswarm as vs

SOURCE = pathlib.Path(os.environ.get("VOROSWARM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
FIELD = SOURCE / "examples/geodata/field_from_geojson.yaml"


def test_a_field_round_trip_within_a_millimetre():
    ring = json.loads((FIELD.parent / "al_mirfa_field.geojson").read_text())["features"][0]["geometry"]["coordinates"][0]
    lat_lon = np.array([[lat, lon] for lon, lat in ring])
    frame = vs.LocalFrame(*lat_lon[:-1].mean(axis=0))
    back = frame.to_globe(frame.to_plane(lat_lon))
    metres_per_degree = 6.371e6 * np.pi / 180
    error_m = np.hypot((back[:, 0] - lat_lon[:, 0]) * metres_per_degree,
                       (back[:, 1] - lat_lon[:, 1]) * metres_per_degree * np.cos(np.radians(lat_lon[:, 0])))
    assert error_m.max() < 1e-3
    s = vs.load_scenario(str(FIELD))
    assert s.geo_reference == pytest.approx(tuple(lat_lon[:-1].mean(axis=0)), abs=1e-12)
    np.testing.assert_allclose(np.sort(frame.to_plane(lat_lon[:-1]), axis=0), np.sort(s.domain.vertices, axis=0), atol=1e-9)


@pytest.mark.skipif("VOROSWARM_BIN" not in os.environ, reason="needs the voroswarm binary (run through ctest)")
def test_the_runs_geojson_reads_back_onto_its_positions(tmp_path):
    subprocess.run([os.environ["VOROSWARM_BIN"], "run", str(FIELD), "--out", str(tmp_path), "--set", "duration=10", "-q"], check=True)
    collection = json.loads((tmp_path / "geo.geojson").read_text())
    frame = vs.LocalFrame(collection["reference"]["latitude"], collection["reference"]["longitude"])
    with open(tmp_path / "final_positions.csv") as f:
        final = {int(r["id"]): (float(r["x"]), float(r["y"])) for r in csv.DictReader(f)}
    kinds = {}
    for feature in collection["features"]:
        kind = feature["properties"]["kind"]
        kinds[kind] = kinds.get(kind, 0) + 1
        coordinates = np.array(feature["geometry"]["coordinates"], dtype=float)
        if kind == "drone":
            xy = frame.to_plane(coordinates[None, ::-1])[0]
            assert np.hypot(*(xy - final[feature["properties"]["id"]])) < 1e-3  # 1e-9 degrees of rounding
        if kind == "trajectory":
            end = frame.to_plane(coordinates[-1:, ::-1])[0]
            assert np.hypot(*(end - final[feature["properties"]["id"]])) < 0.05  # the last log sample
        if kind == "cell":
            ring = frame.to_plane(np.ascontiguousarray(coordinates[0][:, ::-1]))
            assert np.all(np.isfinite(ring)) and len(ring) >= 4
    assert kinds == {"domain": 1, "trajectory": 8, "drone": 8, "cell": 8}


@pytest.mark.skipif("VOROSWARM_BIN" not in os.environ, reason="needs the voroswarm binary (run through ctest)")
def test_view_writes_the_page_the_command_line_writes(tmp_path):
    run_dir = tmp_path / "run"
    subprocess.run([os.environ["VOROSWARM_BIN"], "run", "--out", str(run_dir), "--set", "duration=5", "-q"], check=True)
    subprocess.run([os.environ["VOROSWARM_BIN"], "view", str(run_dir), "--out", str(tmp_path / "cli.html"), "-q"], check=True)
    assert vs.view(str(run_dir), str(tmp_path / "python.html")) == str(tmp_path / "python.html")
    assert (tmp_path / "python.html").read_bytes() == (tmp_path / "cli.html").read_bytes()
    assert vs.view(str(run_dir)) == str(run_dir / "run.html")
    with pytest.raises(vs.ScenarioError, match="not a run folder"):
        vs.view(str(tmp_path / "nowhere"))
