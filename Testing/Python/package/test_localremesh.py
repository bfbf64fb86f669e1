"""Tests of the Python package localremesh (python/), with plain python3 and pytest
(no ParaView): each stage on small numpy meshes with the invariants the filters'
tests check (volume kept, boundary and interfaces unchanged and their nodes bit
for bit, no inverted tet, every array carried, the summary), bad input, the
options and their defaults (against the plugin XML), the GIL. meshio and pyvista:
test_interop.py; the package's command: test_command.py. Run by CTest as Python.package
(PYTHONPATH=<build>/python), or after `pip install .` as `python3 -m pytest Testing/Python/package`.
The comparison with the filters, bit for bit, is Testing/Python/test_package_filters.py (pvpython)."""
import os
import re
import shutil
import threading
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import kuhn
import localremesh as lr
from stagetest import STAGE_FUNCTIONS, STAGES, check_invariants, interface_set, with_arrays

SOURCE_DIR = os.environ.get("LOCALREMESH_SOURCE_DIR",
                            os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
def test_the_shared_checker_finds_what_is_broken(block):
    """check_invariants is no rubber stamp: a moved boundary node, a lost array, a
    flipped tet are each reported."""
    good = lr.local_remesh(block)
    assert lr.check_invariants(block, good, allow_moved_nodes=True)["passed"]
    assert lr.check_invariants(block, lr.reconnect(block))["passed"]  # (no node moves at all)
    moved = good.copy()
    boundary = np.nonzero(kuhn.boundary_nodes(moved.tets, len(moved.points)))[0]
    moved.points[boundary[0]] += 1e-3
    assert not lr.check_invariants(block, moved, allow_moved_nodes=True)["passed"]
    lost = good.copy()
    name = next(iter(block.point_data))
    del lost.point_data[name]
    assert "point array '%s' is missing" % name in lr.check_invariants(block, lost)["violations"]
    flipped = good.copy()
    flipped.tets[0, [0, 1]] = flipped.tets[0, [1, 0]]
    check = lr.check_invariants(block, flipped)
    assert not check["passed"] and check["inverted"][1] >= 1


# ----------------------------------------------------------------------------- the stages
def test_quality_gives_per_tet_arrays_and_the_summary(block):
    q = lr.quality(block)
    assert isinstance(q, dict)
    for name in ("DegenerateType", "EAS", "SF", "NSR", "MinDihedralAngle", "EE", "NE", "SE", "NF", "NFReal",
                 "EECrossing"):
        assert q[name].shape == (len(block.tets),), name
    assert q["DegenerateType"].dtype == np.int64 and q["EAS"].dtype == np.float64
    counts = q.summary["DegenerateTypeCounts"]
    assert list(counts) == ["NotATet", "Fine", "TypeI", "TypeII", "TypeIII", "TypeIV", "Inverted"]
    assert list(counts.values()) == list(np.bincount(q["DegenerateType"] + 1, minlength=7))
    assert counts["TypeI"] + counts["TypeII"] + counts["TypeIII"] > 0  # the block is poor
    assert q.summary["ClassificationThresholds"] == {"SE": 0.2, "NE": 0.21, "EAS": 0.2, "EE": 0.18}
    assert q.summary["EASStatistics"]["Minimum"] == q["EAS"].min()
    # thresholds change the classification
    strict = lr.quality(block, eas_threshold=0.5)
    assert np.count_nonzero(strict["DegenerateType"]) > np.count_nonzero(q["DegenerateType"])
    assert strict.summary["ClassificationThresholds"]["EAS"] == 0.5


def test_reconnect_moves_no_node(block, reconnected):
    out = reconnected
    check_invariants(block, out)
    np.testing.assert_array_equal(out.points, block.points)
    for name, values in block.point_data.items():
        np.testing.assert_array_equal(out.point_data[name], values)
    assert out.cell_data["SweepMemory"].dtype == np.uint64
    assert sum(out.summary["EdgeRemovalsByRingSize"].values()) + sum(out.summary["FaceRemovalsByFaceCount"].values()) > 0
    assert out.summary["ObjectiveAfter"]["Minimum"] > out.summary["ObjectiveBefore"]["Minimum"]
    assert list(out.summary["SweepThresholds"].values()) == [0.1, 0.2, 0.3, 0.4]


def test_reconnect_again_with_its_memory_changes_nothing(reconnected):
    again = lr.reconnect(reconnected)
    np.testing.assert_array_equal(again.tets, reconnected.tets)
    assert sum(again.summary["EdgeRemovalsByRingSize"].values()) == 0
    assert sum(again.summary["FaceRemovalsByFaceCount"].values()) == 0


def test_remove_degenerate_repairs_and_keeps_the_invariants(block, repaired):
    check_invariants(block, repaired)
    assert sum(repaired.summary["DegenerateFound"].values()) > 0
    assert sum(repaired.summary["DegenerateLeft"].values()) < sum(repaired.summary["DegenerateFound"].values())
    origin = repaired.point_data["NodeOrigin"]
    assert set(np.unique(origin)) <= {0, 1, 2}
    nodes = repaired.summary["NodeChanges"]
    assert nodes["Created"] == np.count_nonzero(origin == 1) and nodes["Moved"] == np.count_nonzero(origin == 2)
    assert set(np.unique(repaired.cell_data["RepairType"])) <= set(range(11))


@pytest.mark.parametrize("stage", [lr.remove_degenerate, lr.local_remesh])
def test_tets_given_up_for_the_locked_surface_are_flagged_with_their_bound(stage):
    points, tets = kuhn.knife_prism(6.0)
    mesh = lr.Mesh(points, tets)
    out = stage(mesh)
    check_invariants(mesh, out)
    bound = out.cell_data["SurfaceBound"]
    flagged = bound > 0
    assert np.count_nonzero(flagged) == sum(out.summary["LeftBoundedBySurface"].values()) >= 4
    # EAS <= the 6-degree wedge over the ideal dihedral angle, at the knife edge (nodes 0, 3, 6, ...)
    assert np.all(bound[flagged] <= 6.0 / np.degrees(np.arccos(1.0 / 3.0)) + 1e-12)
    original = out.point_data["OriginalPointId"][out.tets[flagged]]
    assert np.all(np.count_nonzero((original >= 0) & (original % 3 == 0), axis=1) == 2)


@pytest.mark.parametrize("stage", [lr.remove_degenerate, lr.local_remesh])
def test_flip_planar_boundary_retriangulates_only_planar_faces(stage):
    """Beyond the paper (off by default): a block squashed sevenfold has flat tets
    whose nodes are all on its faces; flips of its planar faces change its boundary
    triangles, and the checker accepts that only under its planar rule."""
    mesh = with_arrays(*kuhn.jittered_block(4, squash=7.0, jitter=0.3))
    flipped = stage(mesh, flip_planar_boundary=True)
    check = lr.check_invariants(mesh, flipped, allow_moved_nodes=True, planar_patches_may_change=True)
    assert check["passed"], check["violations"]
    assert not lr.check_invariants(mesh, flipped, allow_moved_nodes=True)["passed"]
    assert np.all(kuhn.signed_volumes(flipped.points, flipped.tets) > 0)
    assert kuhn.signed_volumes(flipped.points, flipped.tets).sum() == pytest.approx(
        kuhn.signed_volumes(mesh.points, mesh.tets).sum(), rel=1e-12)
    assert set(flipped.point_data) >= set(mesh.point_data) and set(flipped.cell_data) >= set(mesh.cell_data)


def test_local_remesh_leaves_no_degenerate_interior_tet(block, remeshed):
    check_invariants(block, remeshed)
    s = remeshed.summary
    assert s["DegenerateInterior"]["Before"] > 0 and s["DegenerateInterior"]["After"] == 0
    assert s["MinDihedralAngle"]["After"] > s["MinDihedralAngle"]["Before"]
    q = lr.quality(remeshed)
    assert list(q.summary["DegenerateTypeCounts"].values()) == list(s["DegenerateTypeCountsAfter"].values())
    assert s["MinDihedralAngle"]["After"] == pytest.approx(q["MinDihedralAngle"].min(), abs=1e-9)
    assert np.all(remeshed.point_data["TargetSize"] > 0)
    assert abs(len(remeshed.points) - len(block.points)) < 0.2 * len(block.points)


def test_local_remesh_polishes_what_the_paper_leaves(block, remeshed):
    """PolishBelow 0.3 by default: fewer tets under EAS 0.3 than the paper's loop leaves (polish_below=0),
    no more degenerate ones, and the field data counts them."""
    paper = lr.local_remesh(block, polish_below=0)
    check_invariants(block, paper)
    assert paper.summary["Polished"]["Tets"] == 0 and remeshed.summary["Polished"]["Tets"] > 0
    poor = [np.count_nonzero(lr.quality(m)["EAS"] < 0.3) for m in (paper, remeshed)]
    assert poor[1] < poor[0]
    assert remeshed.summary["DegenerateInterior"]["After"] <= paper.summary["DegenerateInterior"]["After"]
    assert lr.remove_degenerate(block).summary["Polished"]["Tets"] == 0  # the paper's removal: off


def test_kept_nodes_are_bit_identical_and_fields_interpolated(block, remeshed):
    original, origin = remeshed.point_data["OriginalPointId"], remeshed.point_data["NodeOrigin"]
    kept = origin == 0
    np.testing.assert_array_equal(remeshed.points[kept], block.points[original[kept]])
    for name, values in block.point_data.items():
        np.testing.assert_array_equal(remeshed.point_data[name][kept], values[original[kept]], err_msg=name)
    # a linear field stays linear at new and moved nodes
    np.testing.assert_allclose(remeshed.point_data["x"], remeshed.points[:, 0], atol=1e-12)
    np.testing.assert_allclose(remeshed.point_data["vector"], 2.0 * remeshed.points, atol=1e-12)
    assert set(np.unique(remeshed.point_data["flag"])) <= {0, 1}


def test_the_input_mesh_is_not_changed(block):
    copy = block.copy()
    lr.local_remesh(block, max_iterations=1)
    np.testing.assert_array_equal(copy.points, block.points)
    np.testing.assert_array_equal(copy.tets, block.tets)
    assert copy.point_data.keys() == block.point_data.keys()


def test_regions_keep_their_interfaces():
    points, tets = kuhn.jittered_block(6)
    regions = (points[tets].mean(axis=1)[:, 0] >= 3.0).astype(np.int64)
    by_regions = lr.local_remesh(lr.Mesh(points, tets, regions=regions))
    by_array = lr.local_remesh(lr.Mesh(points, tets, cell_data={"Material": regions.astype(np.int32)}),
                               region_array="Material")
    for out, values in ((by_regions, by_regions.regions), (by_array, by_array.cell_data["Material"])):
        assert values is not None and len(values) == len(out.tets)
        original = out.point_data["OriginalPointId"]
        mapped = {tuple(sorted(original[list(f)])) for f in interface_set(out.tets, values)}
        assert mapped == interface_set(tets, regions)
        assert np.all(original[np.unique(list(interface_set(out.tets, values)))] >= 0)
    np.testing.assert_array_equal(by_regions.points, by_array.points)
    np.testing.assert_array_equal(by_regions.tets, by_array.tets)


def test_pseudo_elastic_deform_moves_the_boundary_exactly():
    points, tets = kuhn.jittered_block(5)
    d = kuhn.shear(points)
    mesh = lr.Mesh(points, tets, point_data={"Displacement": d, "x": points[:, 0].copy()})
    out = lr.pseudo_elastic_deform(mesh)
    np.testing.assert_array_equal(out.tets, tets)
    boundary = kuhn.boundary_nodes(tets, len(points))
    np.testing.assert_array_equal(out.points[boundary], (points + d)[boundary])
    np.testing.assert_array_equal(out.point_data["MeshDisplacement"][boundary], d[boundary])
    np.testing.assert_array_equal(out.point_data["x"], points[:, 0])  # carried as it was
    assert np.all(kuhn.signed_volumes(out.points, out.tets) > 0)
    assert out.summary["InvertedTets"] == {"Before": 0, "After": 0}
    assert "DeformIterations" in out.summary
    # the displacement as an array, or under another name
    by_array = lr.pseudo_elastic_deform(lr.Mesh(points, tets), d)
    np.testing.assert_array_equal(by_array.points, out.points)
    renamed = lr.pseudo_elastic_deform(lr.Mesh(points, tets, point_data={"D": d}), "D")
    np.testing.assert_array_equal(renamed.points, out.points)
    aliased = lr.pseudo_elastic_deform(lr.Mesh(points, tets, point_data={"D": d}), displacement_array="D")
    np.testing.assert_array_equal(aliased.points, out.points)
    # options reach the solve
    cg = lr.pseudo_elastic_deform(mesh, solver="ConjugateGradient", preconditioner="Jacobi", tolerance=1e-10)
    assert cg.summary["DeformIterations"]
    np.testing.assert_allclose(cg.points, out.points, atol=1e-5)


def test_local_remesh_with_the_motion_inside():
    points, tets = kuhn.jittered_block(5)
    d = kuhn.shear(points, 0.8)
    mesh = lr.Mesh(points, tets, point_data={"D": d})
    out = lr.local_remesh(mesh, displacement_array="D", substeps=2)
    check_invariants(mesh, out, moved_boundary=points + d)
    assert out.summary["Substeps"]["Parts"] == 2
    # the summary counts what every part did: the polishing of each (it once read 0 with a motion)
    assert out.summary["Polished"]["Tets"] > 0
    repaired = sum(out.summary["DegenerateRepaired"].values())
    assert repaired == sum(out.summary["RepairsByMethod"].values())


def test_threads_do_not_change_the_result(block, remeshed):
    one = lr.local_remesh(block, threads=1)
    np.testing.assert_array_equal(one.points, remeshed.points)
    np.testing.assert_array_equal(one.tets, remeshed.tets)
    for name in remeshed.point_data:
        np.testing.assert_array_equal(one.point_data[name], remeshed.point_data[name])


def test_a_gmsh_cube_sheared_as_in_the_paper():
    if shutil.which("gmsh") is None:
        pytest.skip("no gmsh")
    points, tets = kuhn.meshes.cube_mesh(0.2, "shear", os.environ.get("LOCALREMESH_TEST_OUTPUT"))
    mesh = with_arrays(points, tets)
    out = lr.local_remesh(mesh)
    check_invariants(mesh, out)
    assert out.summary["DegenerateInterior"]["After"] == 0


# ----------------------------------------------------------------------------- arrays
def test_integer_arrays_come_back_int64_and_float_arrays_float64(remeshed):
    assert remeshed.point_data["ids"].dtype == np.int64  # int32 in
    assert remeshed.point_data["flag"].dtype == np.int64  # bool in
    assert remeshed.point_data["single"].dtype == np.float64  # float32 in
    assert remeshed.point_data["vector"].shape == (len(remeshed.points), 3)
    for name in ("NodeOrigin", "OriginalPointId"):
        assert remeshed.point_data[name].dtype == np.int64
    assert remeshed.cell_data["RepairType"].dtype == np.int64
    assert remeshed.points.dtype == np.float64 and remeshed.tets.dtype == np.int64


def test_the_summary_is_component_named_with_integral_counts(remeshed):
    s = remeshed.summary
    assert list(s["NodeChanges"]) == ["Moved", "Created", "Deleted"]
    assert all(isinstance(v, int) for v in s["DegenerateTypeCountsAfter"].values())
    assert isinstance(s["MinDihedralAngle"]["After"], float)
    assert s["NodeChanges"]["Created"] == np.count_nonzero(remeshed.point_data["NodeOrigin"] == 1)


# ----------------------------------------------------------------------------- bad input
def test_input_error_is_a_value_error():
    assert issubclass(lr.InputError, ValueError)
    assert lr.InputError.__module__ == "localremesh"


@pytest.mark.parametrize("points, tets", [
    (np.zeros((4, 2)), [[0, 1, 2, 3]]),
    (np.zeros((4, 3)), [[0, 1, 2]]),
    (np.zeros((4, 3)), [[0.0, 1.0, 2.0, 3.0]]),
    (np.array([["a", "b", "c"]] * 4), [[0, 1, 2, 3]]),
])
def test_malformed_arrays(points, tets):
    with pytest.raises(lr.InputError):
        lr.Mesh(points, tets)


def test_arrays_of_the_wrong_length():
    points, tets = kuhn.jittered_block(2)
    with pytest.raises(lr.InputError, match="point array 'x' has 3 tuples for 27 points"):
        lr.Mesh(points, tets, point_data={"x": np.zeros(3)})
    with pytest.raises(lr.InputError, match="cell array 'c' has"):
        lr.Mesh(points, tets, cell_data={"c": np.zeros(3)})
    with pytest.raises(lr.InputError, match="regions must be one integer per tet"):
        lr.Mesh(points, tets, regions=np.zeros(3))


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_point_ids_out_of_range(stage):
    points, tets = kuhn.jittered_block(2)
    tets = tets.copy()
    tets[5, 2] = len(points)
    mesh = lr.Mesh(points, tets, point_data={"Displacement": np.zeros((len(points), 3))})
    with pytest.raises(lr.InputError) as error:
        STAGE_FUNCTIONS[stage](mesh)
    assert str(error.value) == "the cells refer to point ids from 0 to 27 but the grid has 27 points"


def test_non_finite_coordinates():
    points, tets = kuhn.jittered_block(2)
    points = points.copy()
    points[13, 1] = np.nan
    with pytest.raises(lr.InputError, match=re.escape(
            "1 point(s) have NaN or infinite coordinates (the first is point 13); fix the input mesh first")):
        lr.local_remesh(lr.Mesh(points, tets))
    with pytest.raises(lr.InputError, match="NaN or infinite coordinates"):
        lr.quality(lr.Mesh(points, tets))


def test_tets_that_do_not_form_a_mesh():
    points, tets = kuhn.jittered_block(2)
    a, b, c = tets[0, 1], tets[0, 2], tets[0, 3]
    points = np.vstack([points, [[0.3, 0.3, -1.0], [0.3, 0.3, -2.0]]])
    n = len(points)
    bad = np.vstack([tets, [[a, c, b, n - 2]], [[a, c, b, n - 1]]])  # a face of three tets
    with pytest.raises(lr.InputError, match="^the tetrahedra do not form a valid mesh: "):
        lr.remove_degenerate(lr.Mesh(points, bad))


def test_bad_options_of_the_filters_words(block):
    with pytest.raises(lr.InputError, match=re.escape(
            "SplitAbove (1) must be at least twice CollapseBelow (0.62): otherwise the halves of a split edge "
            "are collapsed again")):
        lr.local_remesh(block, split_above=1.0)
    with pytest.raises(lr.InputError, match=re.escape("The input has no point array 'Displacement' (DisplacementArray)")):
        lr.pseudo_elastic_deform(block)
    with pytest.raises(lr.InputError, match=re.escape(
            "DisplacementArray 'x' has 1 component(s); a displacement needs 3")):
        lr.pseudo_elastic_deform(block, "x")
    with pytest.raises(lr.InputError, match=re.escape(
            "SizeArray 'nope' is not a one-component point array of the input")):
        lr.local_remesh(block, size_array="nope")
    with pytest.raises(lr.InputError, match=re.escape(
            "the region array 'nope' is not a one-component cell array of the input")):
        lr.reconnect(block, region_array="nope")


def test_a_size_array_that_is_not_positive(block):
    size = np.ones(len(block.points))
    size[7] = 0.0
    mesh = lr.Mesh(block.points, block.tets, point_data={"size": size})
    with pytest.raises(lr.InputError, match=re.escape(
            "SizeArray 'size' has a value that is not a positive number at point 7")):
        lr.local_remesh(mesh, size_array="size")


# ----------------------------------------------------------------------------- options
def snake(name):
    s = re.sub(r"([a-z0-9])([A-Z])", r"\1_\2", name)
    return re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1_\2", s).lower()


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_keywords_are_the_properties_in_snake_case(stage):
    for keyword, (_, prop, doc) in lr.options(stage).items():
        assert doc
        if keyword == "displacement":  # Pseudo-Elastic Deform's array: the API's name (also displacement_array)
            assert prop == "DisplacementArray"
        elif prop:
            assert keyword == snake(prop)
        else:
            assert keyword == "threads"  # the API's, not a property


def plugin_xml(path):
    """A filter's server-manager XML as the build makes it (Plugin/CMakeLists.txt):
    each @LOCALREMESH_<GROUP>_PROPERTIES@ replaced by Plugin/Properties/<Group>.xml."""
    groups = os.path.join(SOURCE_DIR, "Plugin", "Properties")
    with open(os.path.join(SOURCE_DIR, "Plugin", path)) as f:
        text = f.read()
    for name in os.listdir(groups):
        with open(os.path.join(groups, name)) as f:
            text = text.replace("@LOCALREMESH_%s_PROPERTIES@" % name[:-4].upper(), f.read().rstrip("\n"))
    return text


def xml_properties(proxy):
    for path in sorted(os.listdir(os.path.join(SOURCE_DIR, "Plugin"))):
        if path.endswith((".xml", ".xml.in")):
            root = ET.fromstring(plugin_xml(path))
            for element in root.iter("SourceProxy"):
                if element.get("name") == proxy:
                    return {p.get("name"): p for p in element if p.get("name")}
    raise AssertionError("no proxy " + proxy)


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_defaults_are_the_plugin_properties_defaults(stage):
    properties = xml_properties(STAGES[stage])
    for keyword, (default, prop, _) in lr.options(stage).items():
        if not prop or (stage, keyword) == ("pseudo_elastic_deform", "displacement"):
            continue  # (the filter has no default array; the API's is "Displacement")
        element = properties[prop]
        values = element.get("default_values").split()
        entries = {e.get("text"): e.get("value") for e in element.iter("Entry")}
        if entries:
            assert entries[default] == values[0], (stage, keyword)
        elif isinstance(default, bool):
            assert values == [str(int(default))], (stage, keyword)
        elif isinstance(default, list):
            assert [float(v) for v in values] == default, (stage, keyword)
        elif default is None:
            assert values == ["(none)"], (stage, keyword)
        else:
            assert type(default)(values[0]) == default, (stage, keyword)


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_unknown_options_are_a_type_error_naming_them(stage, block):
    with pytest.raises(TypeError, match=r"%s\(\) got an unexpected keyword argument 'se_treshold'" % stage):
        STAGE_FUNCTIONS[stage](block, se_treshold=0.1)
    with pytest.raises(TypeError, match="takes a localremesh.Mesh"):
        STAGE_FUNCTIONS[stage]((block.points, block.tets))


def test_option_types_are_checked(block):
    with pytest.raises(TypeError, match="max_iterations must be an integer, not str"):
        lr.local_remesh(block, max_iterations="3")
    with pytest.raises(TypeError, match="max_iterations must be an integer, not float"):
        lr.local_remesh(block, max_iterations=2.5)
    with pytest.raises(TypeError, match="keep_size must be True or False"):
        lr.local_remesh(block, keep_size="yes")
    with pytest.raises(TypeError, match="split_above must be a number"):
        lr.local_remesh(block, split_above="2")
    with pytest.raises(ValueError, match="objective must be one of 'EAS' .*not 'best'"):
        lr.reconnect(block, objective="best")
    with pytest.raises(ValueError, match="objective must be one of"):
        lr.reconnect(block, objective=7)
    with pytest.raises(TypeError, match="threshold_sweep twice"):
        lr.reconnect(block, threshold_sweep=[0.2], sweep_thresholds=[0.2])


def test_options_reach_the_stage(block):
    base = lr.reconnect(block)
    assert lr.reconnect(block, objective=None).summary["ObjectiveAfter"] == base.summary["ObjectiveAfter"]
    short = lr.reconnect(block, threshold_sweep=[0.15])
    assert list(short.summary["SweepThresholds"].values()) == [0.15]
    alias = lr.reconnect(block, sweep_thresholds=np.array([0.15]))
    np.testing.assert_array_equal(alias.tets, short.tets)
    by_number = lr.reconnect(block, objective=1)
    by_text = lr.reconnect(block, objective="sf")
    np.testing.assert_array_equal(by_number.tets, by_text.tets)
    assert by_number.summary["ObjectiveAfter"] != base.summary["ObjectiveAfter"]
    one = lr.local_remesh(block, max_iterations=1, keep_size=False)
    assert one.summary["LocalRemeshIterations"]["Iterations"] == 1
    assert one.summary["SizeChanges"]["Splits"] == 0 and one.summary["SizeChanges"]["Collapses"] == 0


def test_signatures_show_the_core_defaults():
    import inspect
    signature = inspect.signature(lr.local_remesh)
    assert signature.parameters["split_above"].default == 1.7
    assert signature.parameters["threshold_sweep"].default == [0.1, 0.2, 0.3, 0.4]
    assert inspect.signature(lr.pseudo_elastic_deform).parameters["displacement"].default == "Displacement"
    assert "se_threshold=0.2 [SEThreshold]" in lr.quality.__doc__


# ----------------------------------------------------------------------------- the GIL
def test_the_gil_is_released_while_a_stage_runs():
    mesh = lr.Mesh(*kuhn.jittered_block(9))
    ticks, done = [], threading.Event()

    def work():
        lr.local_remesh(mesh)
        done.set()

    worker = threading.Thread(target=work)
    start = time.perf_counter()
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    seconds = time.perf_counter() - start
    assert seconds > 0.1, "too quick to tell"
    # this thread ran all along: no gap anywhere near the stage's time
    gaps = np.diff([start] + ticks)
    assert len(ticks) > 20 and gaps.max() < 0.5 * seconds, (len(ticks), gaps.max(), seconds)
