"""`fsq crosscheck -o FILE.vtp`: the per-particle table as VTK PolyData, read back with the
standard library's XML parser (not fsq's writer) and held to the CSV written by the same run,
bit for bit."""

import csv
import os
import pathlib
import subprocess
import tempfile
import xml.etree.ElementTree as ET

import pytest


def run_crosscheck(source_dir, output):
    binary = os.environ.get("FSQ_BINARY")
    if not binary or not os.path.exists(binary):
        pytest.skip("FSQ_BINARY (the fsq command line) is not set")
    data = source_dir / "tests" / "particles" / "data"
    r = subprocess.run([binary, "crosscheck", str(data / "dualsphysics_paraview.csv"),
                        str(data / "dualsphysics_paraview.scene.json"), "--columns",
                        "x=Points:0,y=Points:2,p=Press,rho=Rhop,mass=Mass,u=Vel:0,v=Vel:2",
                        "-o", str(output)], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr


def test_the_vtp_holds_every_csv_column_to_the_bit(source_dir):
    with tempfile.TemporaryDirectory() as d:
        vtp, table = pathlib.Path(d) / "out.vtp", pathlib.Path(d) / "out.csv"
        run_crosscheck(source_dir, vtp)
        run_crosscheck(source_dir, table)
        root = ET.parse(vtp).getroot()
        with open(table) as f:
            rows = list(csv.DictReader(f))
    assert root.get("type") == "PolyData"
    piece = root.find("PolyData/Piece")
    n = int(piece.get("NumberOfPoints"))
    assert n == len(rows) == 96 and int(piece.get("NumberOfVerts")) == n
    points = [float(v) for v in piece.find("Points/DataArray").text.split()]
    assert points[0::3] == [float(r["x"]) for r in rows]
    assert points[1::3] == [float(r["y"]) for r in rows]
    assert set(points[2::3]) == {0.0}
    offsets = piece.find("Verts/DataArray[@Name='offsets']").text.split()
    assert [int(o) for o in offsets] == list(range(1, n + 1))
    arrays = {a.get("Name"): [float(v) for v in a.text.split()]
              for a in piece.findall("PointData/DataArray")}
    assert set(arrays) == set(rows[0]) - {"x", "y"}
    for name, values in arrays.items():
        assert values == [float(r[name]) for r in rows], name
