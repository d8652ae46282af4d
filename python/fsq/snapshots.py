"""Particle snapshots in the formats SPH codes write, and cross-check results written back for
ParaView (docs/python.md#snapshots).

read_snapshot() gives the arrays crosscheck() and particle_sums() take (x, y, volume, p, u, v,
and the code's own values where the file has them) from
  .csv            a header row, the names of fsq crosscheck (docs/crosscheck.md#snapshots);
  .vtk .vtu .xdmf through meshio (VTK legacy, VTK XML unstructured grids, XDMF/HDF5);
  .vtp            VTK XML PolyData (ASCII or uncompressed base64 binary);
  .npz            PySPH's output (version 1 or 2), one particle array of it.
write_vtu() / write_vtp() write a crosscheck() result a particle per vertex, every column a
point-data array; write_pvd() the ParaView series (.pvd) of several such files over time.
"""

import base64
import csv
import pathlib
import xml.etree.ElementTree as ET

import numpy as np

#: what each snapshot array may be called in a file, tried in order (case-sensitive first)
ALIASES = {
    "p": ("p", "pressure", "Press", "Pressure"),
    "rho": ("rho", "density", "Rhop", "Rho", "Density"),
    "mass": ("m", "mass", "Mass"),
    "volume": ("volume", "V", "Volume", "vol"),
    "velocity": ("velocity", "Vel", "vel", "Velocity", "U"),
    "u": ("u", "Vel:0", "velocity:0"),
    "v": ("v", "Vel:1", "velocity:1"),
    "gradp_x": ("gradp_x",), "gradp_y": ("gradp_y",), "divu": ("divu",),
    "gamma": ("gamma", "Gamma"),
}
CODE_COLUMNS = ("gradp_x", "gradp_y", "divu", "gamma")
PLANES = {"xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}


def read_snapshot(path, *, plane="xy", columns=None, particle_array="fluid"):
    """The particles of a snapshot file as a dict of 1-D float arrays: x, y, volume, p, u, v,
    and "code" (a dict of the code's own gradp_x, gradp_y, divu, gamma found in the file).

    plane: which two coordinates of 3-D points are fsq's x and y ("xy", "xz" for DualSPHysics'
        2-D runs, "yz"); velocity vectors are taken in the same plane.
    columns: {fsq name: the file's name} where the aliases (ALIASES) do not find one.
    particle_array: for PySPH's .npz, the array to read.
    The volume is the file's, or mass / density. Raises ValueError naming what is missing.
    """
    path = pathlib.Path(path)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        fields, points = _read_csv(path), None
    elif suffix == ".vtp":
        points, fields = read_vtp(path)
    elif suffix == ".npz":
        fields, points = _read_pysph(path, particle_array), None
    elif suffix in (".vtk", ".vtu", ".xdmf", ".xmf"):
        import meshio  # only for these formats
        mesh = meshio.read(path)
        points, fields = mesh.points, dict(mesh.point_data)
    else:
        raise ValueError(f"{path.name}: unknown snapshot format '{suffix}' (expected .csv, .vtk, "
                         ".vtu, .vtp, .xdmf or .npz)")
    return _snapshot_arrays(path.name, fields, points, plane, columns or {})


def _snapshot_arrays(name, fields, points, plane, columns):
    if plane not in PLANES:
        raise ValueError(f"plane: '{plane}' (expected xy, xz or yz)")
    i, j = PLANES[plane]

    def find(key, required=True):
        for candidate in ((columns[key],) if key in columns else ALIASES.get(key, (key,))):
            if candidate in fields:
                return np.asarray(fields[candidate], dtype=float)
        if required:
            raise ValueError(f"{name}: no '{key}' array (looked for "
                             f"{', '.join(columns.get(key, ALIASES.get(key, (key,))))}; "
                             f"the file has {', '.join(sorted(fields))})")
        return None

    out = {}
    if points is not None and "x" not in columns:
        out["x"], out["y"] = np.asarray(points[:, i], float), np.asarray(points[:, j], float)
    else:
        out["x"], out["y"] = find("x"), find("y")
    out["p"] = find("p")
    velocity = find("velocity", required=False) if "u" not in columns else None
    if velocity is not None and velocity.ndim == 2:
        out["u"], out["v"] = velocity[:, i], velocity[:, j]
    else:
        out["u"], out["v"] = find("u"), find("v")
    volume = find("volume", required=False)
    out["volume"] = volume if volume is not None else find("mass") / find("rho")
    out["code"] = {c: a for c in CODE_COLUMNS if (a := find(c, required=False)) is not None}
    return out


def _read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path.name}: empty file")
    header = [h.strip().strip('"') for h in rows[0]]
    data = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=float)
    return {h: data[:, k] for k, h in enumerate(header)}


def _read_pysph(path, particle_array):
    # PySPH's own loader (pysph.solver.utils.load) reads the same pickled dicts: open trusted files
    data = np.load(path, allow_pickle=True, encoding="bytes")
    if "version" not in data.files:
        raise ValueError(f"{path.name}: not a PySPH output file (no 'version')")
    version = int(data["version"])
    if version == 1:
        arrays = data["arrays"].item()
    elif version == 2:
        arrays = {name: info["arrays"] for name, info in data["particles"].item().items()}
    else:
        raise ValueError(f"{path.name}: PySPH output version {version} (expected 1 or 2)")
    arrays = {k.decode() if isinstance(k, bytes) else k: v for k, v in arrays.items()}
    if particle_array not in arrays:
        raise ValueError(f"{path.name}: no particle array '{particle_array}' "
                         f"(the file has {', '.join(sorted(arrays))})")
    return {k.decode() if isinstance(k, bytes) else k: v
            for k, v in arrays[particle_array].items()}


# ---- VTK XML PolyData ---------------------------------------------------------------------

_VTK_TYPES = {"Float32": "<f4", "Float64": "<f8", "Int8": "<i1", "Int16": "<i2", "Int32": "<i4",
              "Int64": "<i8", "UInt8": "<u1", "UInt16": "<u2", "UInt32": "<u4", "UInt64": "<u8"}


def read_vtp(path):
    """The points (N, 3) and point-data arrays of a VTK XML PolyData file (ASCII, or binary
    base64 uncompressed; not the appended raw form)."""
    root = ET.parse(path).getroot()
    if root.get("type") != "PolyData":
        raise ValueError(f"{pathlib.Path(path).name}: not VTK PolyData")
    header = _VTK_TYPES[root.get("header_type", "UInt32")]
    compressed = root.get("compressor") is not None
    piece = root.find("PolyData/Piece")
    n = int(piece.get("NumberOfPoints"))
    points = _vtk_array(piece.find("Points/DataArray"), header, compressed).reshape(n, 3)
    fields = {}
    for a in piece.findall("PointData/DataArray"):
        values = _vtk_array(a, header, compressed)
        k = int(a.get("NumberOfComponents", "1"))
        fields[a.get("Name")] = values.reshape(n, k) if k > 1 else values
    return points, fields


def _vtk_array(element, header, compressed):
    dtype = np.dtype(_VTK_TYPES[element.get("type")])
    fmt = element.get("format", "ascii")
    if fmt == "ascii":
        return np.array(element.text.split(), dtype=dtype)
    if fmt != "binary" or compressed:
        raise ValueError(f"VTK DataArray format '{fmt}'{' compressed' if compressed else ''} "
                         "(read: ascii, and binary uncompressed; ParaView's Save Data converts)")
    text = "".join(element.text.split())
    size = np.dtype(header).itemsize
    # the byte count, then the data: encoded as one base64 stream or as two (VTK writes two)
    head_chars = 4 * -(-size // 3)
    count = int(np.frombuffer(base64.b64decode(text[:head_chars])[:size], dtype=header)[0])
    data = base64.b64decode(text[head_chars:])
    if len(data) != count:
        data = base64.b64decode(text)[size:size + count]
    return np.frombuffer(data, dtype=dtype)


# ---- cross-check results back to files ----------------------------------------------------

def result_arrays(result):
    """A crosscheck() result as flat point-data arrays: depth_h, and per column NAME_continuous,
    NAME_error, NAME_particle, NAME_exact, NAME_smoothing, NAME_discretisation (and NAME_code),
    the names of `fsq crosscheck -o`'s CSV plus the oracle's error bound."""
    out = {"depth_h": np.asarray(result["depth"]) / result["h"]}
    for name, c in result["columns"].items():
        out[f"{name}_continuous"] = c["continuous"]
        out[f"{name}_error"] = c["continuous_error"]
        out[f"{name}_particle"] = c["particle"]
        out[f"{name}_exact"] = c["exact"]
        out[f"{name}_smoothing"] = c["continuous"] - c["exact"]
        out[f"{name}_discretisation"] = c["particle"] - c["continuous"]
        if "code" in c:
            out[f"{name}_code"] = c["code"]
    return {k: np.ascontiguousarray(v, dtype=float) for k, v in out.items()}


def write_vtu(path, x, y, result):
    """A crosscheck() result as a VTK XML unstructured grid of vertices (meshio), binary."""
    import meshio
    points = np.column_stack([x, y, np.zeros(len(x))])
    cells = [("vertex", np.arange(len(x)).reshape(-1, 1))]
    meshio.write(path, meshio.Mesh(points, cells, point_data=result_arrays(result)))


def write_vtp(path, x, y, result):
    """A crosscheck() result as VTK XML PolyData, ASCII, 17 significant digits (the same doubles
    read back), as `fsq crosscheck -o FILE.vtp` writes it."""
    n = len(x)
    arrays = result_arrays(result)
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
             'header_type="UInt64">', "<PolyData>",
             f'  <Piece NumberOfPoints="{n}" NumberOfVerts="{n}" NumberOfLines="0" '
             'NumberOfStrips="0" NumberOfPolys="0">',
             '  <Points>', '    <DataArray type="Float64" NumberOfComponents="3" format="ascii">']
    lines += [f"     {a!r} {b!r} 0" for a, b in zip(map(float, x), map(float, y))]
    lines += ["    </DataArray>", "  </Points>", "  <Verts>"]
    for name, first in (("connectivity", 0), ("offsets", 1)):
        lines.append(f'    <DataArray type="Int64" Name="{name}" format="ascii">')
        lines.append(" ".join(str(k + first) for k in range(n)))
        lines.append("    </DataArray>")
    lines += ["  </Verts>", "  <PointData>"]
    for name, values in arrays.items():
        lines.append(f'    <DataArray type="Float64" Name="{name}" format="ascii">')
        lines += [f"     {float(v)!r}" for v in values]
        lines.append("    </DataArray>")
    lines += ["  </PointData>", "  </Piece>", "</PolyData>", "</VTKFile>", ""]
    pathlib.Path(path).write_text("\n".join(lines))


def write_pvd(path, files):
    """A ParaView series: files is [(time, file), ...]; each file is written relative to the
    .pvd's folder when it lies below it."""
    path = pathlib.Path(path)
    root = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    collection = ET.SubElement(root, "Collection")
    for time, f in files:
        f = pathlib.Path(f)
        try:
            f = f.resolve().relative_to(path.parent.resolve())
        except ValueError:
            pass
        ET.SubElement(collection, "DataSet", timestep=repr(float(time)), part="0", file=str(f))
    ET.indent(root)
    ET.ElementTree(root).write(path, xml_declaration=True, encoding="utf-8")
