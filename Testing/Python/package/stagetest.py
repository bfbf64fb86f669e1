"""What the package's test files share: the stages and their filters, a Mesh with
arrays of every kind, and the invariants every stage keeps (the fixtures built from
them are conftest.py's)."""
import numpy as np
import pytest

import kuhn
import localremesh as lr

STAGES = {  # stage -> the ParaView filter (Plugin/*.xml.in)
    "quality": "ComputeEENEQuality", "reconnect": "ReconnectDPFlips", "remove_degenerate": "RemoveDegenerateTets",
    "pseudo_elastic_deform": "PseudoElasticDeform", "local_remesh": "LocalRemesh"}
STAGE_FUNCTIONS = {"quality": lr.quality, "reconnect": lr.reconnect, "remove_degenerate": lr.remove_degenerate,
                   "pseudo_elastic_deform": lr.pseudo_elastic_deform, "local_remesh": lr.local_remesh}


def with_arrays(points, tets, regions=None):
    """A Mesh with a linear field, integer, bool, float32 and vector arrays."""
    n, m = len(points), len(tets)
    point_data = {"x": points[:, 0].copy(), "ids": np.arange(n, dtype=np.int32), "flag": points[:, 0] > 2.5,
                  "single": points[:, 1].astype(np.float32), "vector": points * 2.0}
    cell_data = {"cell": np.arange(m, dtype=np.int64), "weight": np.linspace(0.0, 1.0, m)}
    return lr.Mesh(points, tets, point_data, cell_data, regions)


def interface_set(tets, regions):
    """The faces between tets of different regions (sorted node triples, unique)."""
    return {tuple(f) for f in kuhn.meshes.interface_faces(tets, regions)}


def check_invariants(before, after, moved_boundary=None):
    """What every stage keeps: the shared checker's verdict (localremesh.check_invariants,
    the core's MeshInvariants as the Check Mesh Invariants filter runs it; a motion moves
    the boundary), and again here, by other means: no inverted tet, the volume, the
    boundary faces and their nodes bit for bit, every array carried, the summary."""
    # (a repair may move an interior node where it needs to, as the loop's check allows)
    check = lr.check_invariants(before, after, allow_moved_nodes=True)
    if moved_boundary is None:
        assert check["passed"], check["violations"]
    else:  # (a motion changes the volume and the boundary: those are the two it may break)
        assert all("volume" in v.lower() or "surface" in v.lower() or "boundary" in v.lower()
                   for v in check["violations"]), check["violations"]
    assert check["inverted"][1] == 0
    assert len(after.tets) and after.tets.min() >= 0 and after.tets.max() < len(after.points)
    assert np.all(kuhn.signed_volumes(after.points, after.tets) > 0), "an inverted or flat tet"
    if moved_boundary is None:
        assert kuhn.signed_volumes(after.points, after.tets).sum() == pytest.approx(
            kuhn.signed_volumes(before.points, before.tets).sum(), rel=1e-12)
    original = after.point_data.get("OriginalPointId", np.arange(len(after.points)))
    assert original.dtype == np.int64
    kept = original >= 0
    target = before.points if moved_boundary is None else moved_boundary
    boundary_in = kuhn.boundary_nodes(before.tets, len(before.points))
    # every boundary node is kept, bit for bit
    assert np.all(np.isin(np.nonzero(boundary_in)[0], original[kept]))
    boundary_out = kuhn.boundary_nodes(after.tets, len(after.points))
    assert np.all(kept[boundary_out])
    np.testing.assert_array_equal(after.points[boundary_out], target[original[boundary_out]])
    # the boundary's faces are the input's
    mapped = {tuple(sorted(f)) for f in original[kuhn.boundary_faces(after.tets)]}
    assert mapped == {tuple(f) for f in kuhn.boundary_faces(before.tets)}
    # every array carried, float as float64, integral as int64
    for name, values in before.point_data.items():
        out = after.point_data[name]
        assert out.shape[0] == len(after.points) and out.shape[1:] == values.shape[1:], name
        assert out.dtype == (np.float64 if values.dtype.kind == "f" else np.int64), name
    for name, values in before.cell_data.items():
        out = after.cell_data[name]
        assert out.shape[0] == len(after.tets) and out.dtype == (np.float64 if values.dtype.kind == "f" else np.int64)
        assert set(np.unique(out)) <= set(np.unique(values)), name  # a new tet takes an input tet's data
    assert isinstance(after.summary, dict) and after.summary
    for name, entry in after.summary.items():
        assert isinstance(entry, dict) and entry, name
