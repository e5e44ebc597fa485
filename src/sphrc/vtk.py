"""ParaView output: particle snapshots as VTK XML unstructured grids (.vtu, one vertex cell
per particle) and a .pvd collection that ParaView opens as a time series. Arrays are written
as ASCII, which needs no extra library and stays readable."""

from pathlib import Path

import numpy as np


def _array(name, values):
    values = np.asarray(values)
    ncomp = 1 if values.ndim == 1 else values.shape[1]
    kind = "Int32" if values.dtype.kind in "iub" else "Float64"
    body = " ".join(f"{v:.9g}" if kind == "Float64" else str(int(v)) for v in values.ravel())
    return (f'<DataArray type="{kind}" Name="{name}" NumberOfComponents="{ncomp}" format="ascii">'
            f"{body}</DataArray>")


def write_vtu(path, points, fields):
    """One snapshot: ``points`` (N, 3) and ``fields`` name -> (N,) or (N, k) arrays."""
    n = len(points)
    cells = " ".join(str(i) for i in range(n))
    offsets = " ".join(str(i + 1) for i in range(n))
    types = " ".join("1" for _ in range(n))  # VTK_VERTEX
    data = "".join(_array(k, v) for k, v in fields.items())
    xml = (
        '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">'
        f'<UnstructuredGrid><Piece NumberOfPoints="{n}" NumberOfCells="{n}">'
        f"<Points>{_array('position', points)}</Points>"
        f'<Cells><DataArray type="Int32" Name="connectivity" format="ascii">{cells}</DataArray>'
        f'<DataArray type="Int32" Name="offsets" format="ascii">{offsets}</DataArray>'
        f'<DataArray type="UInt8" Name="types" format="ascii">{types}</DataArray></Cells>'
        f"<PointData>{data}</PointData></Piece></UnstructuredGrid></VTKFile>\n")
    Path(path).write_text(xml)


def write_series(directory, stem, snapshots):
    """Write ``snapshots`` [(time, points, fields)] as stem_000.vtu ... and stem.pvd."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    entries = []
    for k, (t, points, fields) in enumerate(snapshots):
        name = f"{stem}_{k:03d}.vtu"
        write_vtu(directory / name, points, fields)
        entries.append(f'<DataSet timestep="{t:.9g}" part="0" file="{name}"/>')
    pvd = ('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1"><Collection>'
           + "".join(entries) + "</Collection></VTKFile>\n")
    (directory / f"{stem}.pvd").write_text(pvd)
    return directory / f"{stem}.pvd"


def snapshots_from_dataset(ds):
    """(time, deformed positions, fields) of every snapshot in an impact run's Dataset."""
    out = []
    for k, t in enumerate(ds.snapshot.values):
        X = ds["snapshot_reference_position"].values[k]
        u = ds["snapshot_displacement"].values[k]
        fields = {
            "displacement": u,
            "damage": ds["snapshot_damage"].values[k].max(axis=1),
            "equivalent_plastic_strain": ds["snapshot_equivalent_plastic_strain"].values[k],
            "volumetric_plastic_strain": ds["snapshot_volumetric_plastic_strain"].values[k],
            "pressure": ds["snapshot_pressure"].values[k],
            "von_mises_stress": ds["snapshot_von_mises_stress"].values[k],
            "material": ds["snapshot_material_index"].values[k].astype(np.int32),
        }
        out.append((float(t), X + u, fields))
    return out
