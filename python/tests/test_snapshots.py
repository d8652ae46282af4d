"""Snapshots in the formats codes write (fsq.read_snapshot) and cross-check results written back
(write_vtu, write_vtp, write_pvd): every round trip gives back the same doubles, and the
cross-check of a snapshot read from a file is the cross-check of its arrays, bit for bit."""

import base64
import csv
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import pytest

import fsq

SCENE = {"kernel": {"type": "wendland_c2", "h": 0.05}, "surface": {"type": "flat"},
         "p": "-y", "u": ["x", "-y"], "quantities": ["Gamma", "gradp:std,B", "divu:B"]}


@pytest.fixture(scope="module")
def lattice():
    """A 3-D lattice's x-z plane (DualSPHysics' 2-D layout): 20 x 12 particles under y = 0."""
    dx = 0.025
    i, k = np.meshgrid(np.arange(20), np.arange(12), indexing="ij")
    x, z = (i.ravel() + 0.5) * dx, -(k.ravel() + 0.5) * dx
    rho = np.full(x.size, 1000.0) + 1e-3 * np.sin(x)
    return {"points": np.column_stack([x, np.zeros(x.size), z]), "rho": rho,
            "mass": rho * dx * dx, "p": -z * 9810.0, "vel": np.column_stack([x, 0 * x, -z])}


def mesh_of(s):
    return meshio.Mesh(s["points"], [("vertex", np.arange(len(s["rho"])).reshape(-1, 1))],
                       point_data={"Rhop": s["rho"], "Mass": s["mass"], "Press": s["p"],
                                   "Vel": s["vel"]})


def expect_snapshot(read, s, rtol=0.0):
    """rtol 0: the same doubles; meshio's ASCII VTU writer prints 11 significant digits."""
    def same(a, b):
        return np.array_equal(a, b) if rtol == 0 else np.allclose(a, b, rtol=rtol, atol=0)
    assert same(read["x"], s["points"][:, 0]) and same(read["y"], s["points"][:, 2])
    assert same(read["p"], s["p"])
    assert same(read["u"], s["vel"][:, 0]) and same(read["v"], s["vel"][:, 2])
    assert same(read["volume"], s["mass"] / s["rho"])


@pytest.mark.parametrize("suffix,options,rtol", [(".vtu", {}, 0), (".vtu", {"binary": False}, 1e-10),
                                                 (".vtk", {}, 0), (".vtk", {"binary": False}, 0),
                                                 (".xdmf", {}, 0)])
def test_meshio_formats_round_trip(lattice, tmp_path, suffix, options, rtol):
    path = tmp_path / f"snapshot{suffix}"
    meshio.write(path, mesh_of(lattice), **options)
    expect_snapshot(fsq.read_snapshot(path, plane="xz"), lattice, rtol)


def test_csv_round_trips(lattice, tmp_path):
    path = tmp_path / "snapshot.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["Points:0", "Points:2", "Rhop", "Mass", "Press", "Vel:0", "Vel:2"])
        for q, r, m, p, v in zip(lattice["points"], lattice["rho"], lattice["mass"],
                                 lattice["p"], lattice["vel"]):
            w.writerow([repr(q[0]), repr(q[2]), repr(r), repr(m), repr(p), repr(v[0]), repr(v[2])])
    read = fsq.read_snapshot(path, columns={"x": "Points:0", "y": "Points:2", "u": "Vel:0",
                                            "v": "Vel:2"})
    expect_snapshot(read, lattice)


def test_pysph_npz_round_trips(lattice, tmp_path):
    """PySPH's NumpyOutput layout, version 2: {"particles": {name: {"arrays": {prop: data},
    "properties": ..., "constants": ...}}, "solver_data": ...}."""
    s = lattice
    arrays = {"x": s["points"][:, 0], "y": s["points"][:, 2], "rho": s["rho"], "m": s["mass"],
              "p": s["p"], "u": s["vel"][:, 0], "v": s["vel"][:, 2]}
    particles = {"fluid": {"arrays": arrays, "properties": {}, "constants": {}},
                 "solid": {"arrays": {"x": np.zeros(1)}, "properties": {}, "constants": {}}}
    path = tmp_path / "dam_100.npz"
    np.savez(path, version=2, particles=particles, solver_data={"t": 0.5, "dt": 1e-4})
    expect_snapshot(fsq.read_snapshot(path), s)
    with pytest.raises(ValueError, match="no particle array 'water'"):
        fsq.read_snapshot(path, particle_array="water")


def test_binary_vtp_as_vtk_writes_it(lattice, tmp_path):
    """Base64 binary with a UInt64 byte count, header and data encoded apart, as vtkXMLWriter
    does; written here by hand."""
    def data_array(name, values, components=1):
        raw = np.ascontiguousarray(values, dtype="<f8").tobytes()
        text = (base64.b64encode(np.array([len(raw)], "<u8").tobytes()) +
                base64.b64encode(raw)).decode()
        return (f'<DataArray type="Float64" Name="{name}" NumberOfComponents="{components}" '
                f'format="binary">{text}</DataArray>')
    s, n = lattice, len(lattice["rho"])
    body = "".join(data_array(k, s[v], c) for k, v, c in
                   [("Rhop", "rho", 1), ("Mass", "mass", 1), ("Press", "p", 1), ("Vel", "vel", 3)])
    (tmp_path / "s.vtp").write_text(
        '<?xml version="1.0"?><VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
        f'header_type="UInt64"><PolyData><Piece NumberOfPoints="{n}" NumberOfVerts="0">'
        f'<Points>{data_array("Points", s["points"], 3)}</Points><PointData>{body}</PointData>'
        '</Piece></PolyData></VTKFile>')
    expect_snapshot(fsq.read_snapshot(tmp_path / "s.vtp", plane="xz"), s)


def test_missing_arrays_are_named(lattice, tmp_path):
    mesh = mesh_of(lattice)
    del mesh.point_data["Press"]
    meshio.write(tmp_path / "s.vtu", mesh)
    with pytest.raises(ValueError, match="no 'p' array .*Mass, Rhop, Vel"):
        fsq.read_snapshot(tmp_path / "s.vtu", plane="xz")
    with pytest.raises(ValueError, match="unknown snapshot format '.h5part'"):
        fsq.read_snapshot(tmp_path / "s.h5part")


def test_a_crosscheck_from_a_file_and_back(lattice, tmp_path):
    meshio.write(tmp_path / "s.vtu", mesh_of(lattice))
    snap = fsq.read_snapshot(tmp_path / "s.vtu", plane="xz")
    fields = {k: snap[k] for k in ("x", "y", "volume", "p", "u", "v")}
    from_file = fsq.crosscheck(scene=SCENE, **fields)
    direct = fsq.crosscheck(scene=SCENE, x=lattice["points"][:, 0], y=lattice["points"][:, 2],
                            volume=lattice["mass"] / lattice["rho"], p=lattice["p"],
                            u=lattice["vel"][:, 0], v=lattice["vel"][:, 2])
    arrays = fsq.snapshots.result_arrays(direct)
    assert all(np.array_equal(a, fsq.snapshots.result_arrays(from_file)[k])
               for k, a in arrays.items())
    fsq.write_vtu(tmp_path / "r.vtu", snap["x"], snap["y"], direct)
    fsq.write_vtp(tmp_path / "r.vtp", snap["x"], snap["y"], direct)
    back_vtu = meshio.read(tmp_path / "r.vtu").point_data
    _, back_vtp = fsq.snapshots.read_vtp(tmp_path / "r.vtp")
    for name, a in arrays.items():
        assert np.array_equal(back_vtu[name], a) and np.array_equal(back_vtp[name], a), name
    fsq.write_pvd(tmp_path / "series.pvd", [(0.0, tmp_path / "r.vtu"), (0.5, tmp_path / "r.vtp")])
    sets = ET.parse(tmp_path / "series.pvd").getroot().findall("Collection/DataSet")
    assert [(d.get("timestep"), d.get("file")) for d in sets] == [("0.0", "r.vtu"),
                                                                   ("0.5", "r.vtp")]
