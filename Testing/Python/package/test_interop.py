"""The package's meshes to and from meshio and pyvista (round trips keep the arrays;
regions and other cells), with plain python3 and pytest (no ParaView)."""
import numpy as np
import pytest

import kuhn
import localremesh as lr
from stagetest import check_invariants


def test_meshio_round_trip(tmp_path, remeshed):
    meshio = pytest.importorskip("meshio")
    path = str(tmp_path / "remeshed.vtu")
    meshio.write(path, lr.to_meshio(remeshed))
    back = lr.from_meshio(meshio.read(path))
    np.testing.assert_array_equal(back.points, remeshed.points)
    np.testing.assert_array_equal(back.tets, remeshed.tets)
    for data, other in ((back.point_data, remeshed.point_data), (back.cell_data, remeshed.cell_data)):
        assert data.keys() == other.keys()
        for name in data:
            np.testing.assert_array_equal(data[name], other[name], err_msg=name)
    again = lr.local_remesh(back)  # the carried TargetSize back in
    check_invariants(back, again)


def test_meshio_regions_and_other_cells():
    meshio = pytest.importorskip("meshio")
    points, tets = kuhn.jittered_block(3)
    material = (points[tets].mean(axis=1)[:, 0] >= 1.5).astype(np.int64)
    triangles = kuhn.boundary_faces(tets)
    m = meshio.Mesh(points, [("triangle", triangles), ("tetra", tets)],
                    cell_data={"gmsh:physical": [np.full(len(triangles), 7), material + 1]})
    with pytest.raises(lr.InputError, match="has %d triangle cells: a localremesh.Mesh holds tetra cells only"
                       % len(triangles)):
        lr.from_meshio(m)
    mesh = lr.from_meshio(m, regions="gmsh:physical", drop_other_cells=True)
    np.testing.assert_array_equal(mesh.tets, tets)
    np.testing.assert_array_equal(mesh.regions, material + 1)
    np.testing.assert_array_equal(mesh.cell_data["gmsh:physical"], material + 1)
    empty = meshio.Mesh(points, [("triangle", np.zeros((0, 3), int)), ("tetra", tets)])
    assert len(lr.from_meshio(empty).tets) == len(tets)  # an empty block is no other cell
    written = lr.to_meshio(lr.local_remesh(mesh))
    assert [b.type for b in written.cells] == ["tetra"] and "Region" in written.cell_data


def test_pyvista_round_trip(remeshed):
    pyvista = pytest.importorskip("pyvista")
    with pytest.raises(lr.InputError, match="8 cells that are not tetrahedra"):
        lr.from_pyvista(pyvista.ImageData(dimensions=(3, 3, 3)) if hasattr(pyvista, "ImageData")
                        else pyvista.UniformGrid(dimensions=(3, 3, 3)))
    grid = lr.to_pyvista(remeshed)
    assert grid.n_cells == len(remeshed.tets)
    assert list(grid.field_data["NodeChanges"]) == list(remeshed.summary["NodeChanges"].values())
    back = lr.from_pyvista(grid)
    np.testing.assert_array_equal(back.points, remeshed.points)
    np.testing.assert_array_equal(back.tets, remeshed.tets)
    for name in remeshed.point_data:
        np.testing.assert_array_equal(back.point_data[name], remeshed.point_data[name])
