"""Tests of the batch command build/bin/localremesh (scripts/localremesh.in): Gmsh 2.2 and
4.1 files with physical groups through it (read back by gmsh and meshio, groups and boundary
triangles kept), a .vtu round trip, --help against the filters' proxies, --deform, bad input."""
import os
import re
import stat
import subprocess
import unittest

import lrtest
import meshio
import numpy as np
from lrtest import servermanager, simple

COMMAND = os.environ["LOCALREMESH_COMMAND"]
REMESH, DEFORM = "LocalRemesh", "PseudoElasticDeform"
OUT = os.path.join(lrtest.OUTPUT, "cli")
os.makedirs(OUT, exist_ok=True)

# A unit cube with a volume group and three surface groups (one of them four surfaces).
CUBE_GEO = """
lc = 0.15;
Point(1) = {0, 0, 0, lc};
l[] = Extrude {1, 0, 0} { Point{1}; };
s[] = Extrude {0, 1, 0} { Line{l[1]}; };
v[] = Extrude {0, 0, 1} { Surface{s[1]}; };
Physical Volume("fluid", 1) = {v[1]};
Physical Surface("bottom", 2) = {s[1]};
Physical Surface("top", 3) = {v[0]};
Physical Surface("sides", 4) = {v[2], v[3], v[4], v[5]};
"""


def run(*args, env=None):
    result = subprocess.run([COMMAND] + [str(a) for a in args], capture_output=True, text=True,
                            timeout=600, env=env)
    return result.returncode, result.stdout, result.stderr


def shear_msh(text, version):
    """The node coordinates of an ASCII .msh text sheared z' = z + 1.5 y (section 3.2)."""
    lines = text.split("\n")
    i = lines.index("$Nodes")
    if version == "2.2":
        for j in range(i + 2, i + 2 + int(lines[i + 1])):
            tag, x, y, z = lines[j].split()
            lines[j] = "%s %s %s %.17g" % (tag, x, y, float(z) + 1.5 * float(y))
    else:
        blocks, j = int(lines[i + 1].split()[0]), i + 2
        for _ in range(blocks):
            dim, tag, parametric, n = (int(x) for x in lines[j].split())
            assert parametric == 0
            for k in range(j + 1 + n, j + 1 + 2 * n):
                x, y, z = (float(v) for v in lines[k].split())
                lines[k] = "%.17g %.17g %.17g" % (x, y, z + 1.5 * y)
            j += 1 + 2 * n
    return "\n".join(lines)


def cube_msh(version, sheared=True):
    path = os.path.join(OUT, "cube%s%s.msh" % (version.replace(".", ""), "_sheared" if sheared else ""))
    if not os.path.exists(path):
        geo = os.path.join(OUT, "cube.geo")
        with open(geo, "w") as f:
            f.write(CUBE_GEO)
        plain = path + ".plain"
        subprocess.run(["gmsh", "-3", "-nt", "1", "-format", "msh" + version.replace(".", ""), "-v", "1",
                        "-o", plain, geo], check=True, stdout=subprocess.DEVNULL)
        with open(plain) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(shear_msh(text, version) if sheared else text)
    return path


def read(path):
    """meshio.read, for .msh without trying (and printing the failure of) its Ansys reader."""
    return meshio.read(path, file_format="gmsh" if path.endswith(".msh") else None)


def groups(mesh):
    """{(cell type, physical tag): count}."""
    count = {}
    for block, physical in zip(mesh.cells, mesh.cell_data["gmsh:physical"]):
        for tag, n in zip(*np.unique(physical, return_counts=True)):
            key = (block.type, int(tag))
            count[key] = count.get(key, 0) + int(n)
    return count


def triangles(mesh):
    """The boundary triangles as sorted corner coordinates with their physical tag."""
    out = []
    for block, physical in zip(mesh.cells, mesh.cell_data["gmsh:physical"]):
        if block.type == "triangle":
            out += [(int(p),) + tuple(sorted(map(tuple, mesh.points[t]))) for t, p in zip(block.data, physical)]
    return sorted(out)


def tets(mesh):
    return np.concatenate([b.data for b in mesh.cells if b.type == "tetra"])


def volume(points, tet):
    a, b, c, d = (points[tet[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6


def stage_properties(name):
    proxy = getattr(servermanager.filters, name)()
    return [p for p in proxy.ListProperties() if not proxy.GetProperty(p).SMProperty.IsA("vtkSMProxyProperty")], proxy


def has_filter(name):
    return hasattr(servermanager.filters, name)


class Build(unittest.TestCase):
    def test_the_build_writes_the_command(self):
        self.assertTrue(os.path.isfile(COMMAND), COMMAND)
        self.assertTrue(os.stat(COMMAND).st_mode & stat.S_IXUSR)
        with open(COMMAND) as f:
            text = f.read()
        self.assertTrue(text.startswith("#!/") and "pvpython" in text.split("\n")[0], text[:80])
        self.assertIn('PLUGIN = "%s"' % lrtest.PLUGIN, text)  # the built plugin, baked in
        self.assertNotIn("@LOCALREMESH_PLUGIN@", text)

    def test_and_a_link_under_the_name_the_package_command_looks_for(self):
        # python/localremesh/cli.py hands ParaView's formats to localremesh-pvpython on PATH
        link = os.path.join(os.path.dirname(COMMAND), "localremesh-pvpython")
        self.assertTrue(os.path.islink(link), link)
        self.assertEqual(os.path.realpath(link), os.path.realpath(COMMAND))


class Help(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        status, cls.text, err = run("--help")
        assert status == 0, err
        cls.flat = " ".join(cls.text.split())

    def test_the_epilog_names_the_package_command(self):
        self.assertIn("Without ParaView, for meshio's formats: the Python package's command localremesh", self.flat)

    def check_stage(self, name, prefix):
        self.assertTrue(has_filter(name), "the plugin has no %s" % name)
        names, proxy = stage_properties(name)
        self.assertGreater(len(names), 3)
        for prop in names:
            self.assertIn("[%s]" % prop, self.flat, (name, prop))
            doc = proxy.GetProperty(prop).SMProperty.GetDocumentation()
            self.assertIsNotNone(doc, (name, prop))
            start = "".join(doc.GetDescription().split()[:8])  # the help wraps lines anywhere
            self.assertIn(start, "".join(self.text.split()), (name, prop))
        # Every property line says its default.
        for prop in names:
            line = self.flat[self.flat.index("[%s]" % prop):]
            line = line[:line.index("Default:") + 40] if "Default:" in line else line
            self.assertIn("Default:", line, (name, prop))

    def test_every_local_remesh_property_is_listed(self):
        self.check_stage(REMESH, "")

    def test_every_deform_property_is_listed_with_its_prefix(self):
        if not has_filter(DEFORM):
            self.skipTest("the plugin has no %s" % DEFORM)
        self.check_stage(DEFORM, "--deform-")
        for prop in stage_properties(DEFORM)[0]:
            if prop not in ("RegionArray", "DisplacementArray"):
                self.assertRegex(self.text, r"--deform-[a-z-]+", prop)
        self.assertIn("--deform-rigid-layers", self.text)
        self.assertIn("--region-array", self.text)

    def test_options_check_their_domain(self):
        """A value outside a property's range domain is refused (exit 2, argparse's usage error)."""
        _, proxy = stage_properties(REMESH)
        for prop in proxy.ListProperties():
            smp = proxy.GetProperty(prop).SMProperty
            domain = smp.FindDomain("vtkSMIntRangeDomain")
            if domain is not None and domain.GetMinimumExists(0):
                flag = re.search(r"(--[a-z0-9-]+) N\s+\[%s\]" % prop, self.text).group(1)
                status, _, err = run(flag, domain.GetMinimum(0) - 1, "a.msh", "b.msh")
                self.assertEqual(status, 2, err)
                self.assertIn("outside", err)
                return
        self.skipTest("no integer property with a range")


class Gmsh(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.results = {}
        for version in ("2.2", "4.1"):
            source = cube_msh(version)
            out = os.path.join(OUT, "out%s.msh" % version.replace(".", ""))
            if os.path.exists(out):
                os.unlink(out)
            cls.results[version] = (source, out) + run(source, out)

    def test_exit_status_and_summary(self):
        for version, (source, out, status, stdout, stderr) in self.results.items():
            self.assertEqual(status, 0, stderr)
            self.assertRegex(stdout, r"Nodes created \d+, moved \d+, deleted \d+", version)
            self.assertIn("Gmsh " + version, stdout)
            self.assertEqual(len(stdout.strip().split("\n")), 1, stdout)
            self.assertNotIn("Traceback", stderr)

    def test_gmsh_reads_the_output(self):
        for version, (_, out, *_rest) in self.results.items():
            with open(out) as f:
                self.assertEqual(f.read(40).split("\n")[1].split()[0], version)  # the version read
            check = subprocess.run(["gmsh", "-check", out], capture_output=True, text=True, timeout=300)
            self.assertEqual(check.returncode, 0, check.stdout + check.stderr)
            self.assertNotIn("Error", check.stdout + check.stderr)
            again = os.path.join(OUT, "again%s.msh" % version.replace(".", ""))
            convert = subprocess.run(["gmsh", out, "-0", "-format", "msh22", "-o", again, "-v", "1"],
                                     capture_output=True, text=True, timeout=300)
            self.assertEqual(convert.returncode, 0, convert.stdout + convert.stderr)
            back = read(again)
            self.assertEqual(groups(back), groups(read(out)), version)

    def test_groups_and_boundary_triangles_are_kept(self):
        for version, (source, out, *_rest) in self.results.items():
            before, after = read(source), read(out)
            g0, g1 = groups(before), groups(after)
            self.assertEqual(sorted(g0), sorted(g1), version)  # same (type, tag) pairs
            for key in g0:
                if key[0] == "triangle":
                    self.assertEqual(g0[key], g1[key], (version, key))
            self.assertEqual(triangles(before), triangles(after), version)
            self.assertEqual(after.field_data.keys(), before.field_data.keys())
            for name in before.field_data:
                np.testing.assert_array_equal(after.field_data[name], before.field_data[name])

    def test_point_count_and_volume_are_consistent(self):
        for version, (source, out, _, stdout, _) in self.results.items():
            before, after = read(source), read(out)
            moved, created, deleted = (int(re.search(r"%s (\d+)" % w, stdout).group(1))
                                       for w in ("moved", "created", "deleted"))
            self.assertGreater(created + deleted, 0, stdout)  # the sheared cube needs repairs
            self.assertEqual(len(after.points), len(before.points) + created - deleted, version)
            original = after.point_data["OriginalPointId"].astype(int)
            self.assertEqual(np.count_nonzero(original < 0), created)
            used = np.zeros(len(after.points), bool)
            for block in after.cells:
                used[block.data.ravel()] = True
            self.assertTrue(used.all(), version)  # no orphan node
            kept = (original >= 0) & (after.point_data["NodeOrigin"] == 0)
            np.testing.assert_array_equal(after.points[kept], before.points[original[kept]])
            v0, v1 = volume(before.points, tets(before)), volume(after.points, tets(after))
            self.assertTrue(np.all(v1 > 0), version)
            self.assertAlmostEqual(v1.sum(), v0.sum(), places=10)
            if version == "4.1":  # every node in an entity of the file's
                dim_tags = after.point_data["gmsh:dim_tags"]
                entities = set(map(tuple, before.point_data["gmsh:dim_tags"].tolist()))
                self.assertTrue(set(map(tuple, dim_tags.tolist())) <= entities)

    def test_its_own_output_goes_through_again(self):
        """A solver loop feeds each step's output back in."""
        for version, (_, out, *_rest) in self.results.items():
            again = os.path.join(OUT, "twice%s.msh" % version.replace(".", ""))
            status, stdout, stderr = run(out, again, "--quiet")
            self.assertEqual(status, 0, stderr)
            self.assertEqual(stdout, "")
            self.assertEqual(triangles(read(again)), triangles(read(out)))

    def test_conversion_between_versions_keeps_the_groups(self):
        for source_version, target, header in (("2.2", "gmsh", "4.1"), ("4.1", "gmsh22", "2.2")):
            source = cube_msh(source_version)
            out = os.path.join(OUT, "converted_to_%s.msh" % target)
            status, _, stderr = run(source, out, "--output-format", target, "-q")
            self.assertEqual(status, 0, stderr)
            with open(out) as f:
                self.assertEqual(f.read(40).split("\n")[1].split()[0], header)
            check = subprocess.run(["gmsh", "-check", out], capture_output=True, text=True, timeout=300)
            self.assertEqual(check.returncode, 0, check.stdout + check.stderr)
            self.assertNotIn("Error", check.stdout + check.stderr)
            self.assertEqual(sorted(groups(read(out))), sorted(groups(read(source))))
            self.assertEqual(triangles(read(out)), triangles(read(source)))

    def test_binary_41_is_written_binary(self):
        source = cube_msh("4.1")
        binary, out = os.path.join(OUT, "cube41_binary.msh"), os.path.join(OUT, "out41_binary.msh")
        subprocess.run(["gmsh", source, "-0", "-bin", "-format", "msh41", "-v", "1", "-o", binary], check=True)
        status, stdout, stderr = run(binary, out)
        self.assertEqual(status, 0, stderr)
        self.assertIn("Gmsh 4.1 binary", stdout)
        with open(out, "rb") as f:
            self.assertEqual(f.read(20).split(b"\n")[1], b"4.1 1 8")
        check = subprocess.run(["gmsh", "-check", out], capture_output=True, text=True, timeout=300)
        self.assertEqual(check.returncode, 0, check.stdout + check.stderr)
        self.assertEqual(triangles(read(out)), triangles(read(source)))

    def test_cell_data_of_a_22_file_is_read_and_kept(self):
        """meshio 7 cannot read $ElementData of 2.2 files; the command can, and writes it back."""
        mesh = read(cube_msh("2.2"))
        mesh.cell_data["Material"] = [np.full(len(b.data), 7.0) for b in mesh.cells]
        source, out = os.path.join(OUT, "material22.msh"), os.path.join(OUT, "material22_out.msh")
        meshio.write(source, mesh, file_format="gmsh22", binary=False)
        status, _, stderr = run(source, out, "-q")
        self.assertEqual(status, 0, stderr)
        with open(out) as f:
            text = f.read()
        self.assertIn('$ElementData\n1\n"Material"', text)
        self.assertNotIn('"RepairType"', text)  # added cell arrays are left out of 2.2 files
        check = subprocess.run(["gmsh", "-check", out], capture_output=True, text=True, timeout=300)
        self.assertEqual(check.returncode, 0, check.stdout + check.stderr)
        again = os.path.join(OUT, "material22_again.vtu")
        status, _, stderr = run(out, again, "-q")  # read back (by the command's reader)
        self.assertEqual(status, 0, stderr)
        material = lrtest.cell_array(lrtest.fetch(simple.XMLUnstructuredGridReader(FileName=[again])), "Material")
        self.assertTrue(np.all(material == 7.0))

    def test_progress_bar(self):
        source = cube_msh("4.1")
        status, _, stderr = run(source, os.path.join(OUT, "progress.msh"), "--progress", "-q")
        self.assertEqual(status, 0, stderr)
        self.assertIn("100%", stderr)
        self.assertIn("[" + "#" * 30 + "]", stderr)
        status, _, stderr = run(source, os.path.join(OUT, "progress.msh"), "-q")  # stderr is no terminal
        self.assertEqual(status, 0, stderr)
        self.assertNotIn("%", stderr)


TWO_BOXES_GEO = """
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 0.5};
Box(2) = {0, 0, 0.5, 1, 1, 0.5};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.CharacteristicLengthMax = 0.15;
Physical Volume("lower", 1) = {1};
Physical Volume("upper", 2) = {2};
"""


def interface(path):
    """The faces between tets of the two volumes, as sorted corner coordinates; the volume
    of a tet from gmsh:physical, or from the Abaqus element set "lower"."""
    mesh = read(path)
    tet = tets(mesh)
    if "gmsh:physical" in mesh.cell_data:
        tag = np.concatenate([t for b, t in zip(mesh.cells, mesh.cell_data["gmsh:physical"]) if b.type == "tetra"])
    else:
        first = next(i for i, b in enumerate(mesh.cells) if b.type == "tetra")
        assert all(b.type == "tetra" for b in mesh.cells[first:])
        tag = np.zeros(len(tet), int)
        starts = np.cumsum([0] + [len(b.data) for b in mesh.cells[first:]])
        for b, ids in enumerate(mesh.cell_sets["lower"][first:]):
            tag[starts[b] + np.asarray(ids, dtype=int)] = 1
    return sorted(tuple(sorted(map(tuple, mesh.points[face]))) for face in lrtest.meshes.interface_faces(tet, tag))


class Regions(unittest.TestCase):
    """Two volumes meshed together, no surface group between them: the interface is kept by
    RegionArray alone (gmsh:physical by default; for Abaqus, the element sets)."""

    @classmethod
    def setUpClass(cls):
        geo, plain = os.path.join(OUT, "two_boxes.geo"), os.path.join(OUT, "two_boxes_plain.msh")
        with open(geo, "w") as f:
            f.write(TWO_BOXES_GEO)
        subprocess.run(["gmsh", "-3", "-nt", "1", "-format", "msh22", "-v", "1", "-o", plain, geo], check=True)
        cls.msh = os.path.join(OUT, "two_boxes.msh")
        with open(plain) as f, open(cls.msh, "w") as g:
            g.write(shear_msh(f.read(), "2.2"))
        cls.inp = os.path.join(OUT, "two_boxes.inp")
        subprocess.run(["gmsh", cls.msh, "-0", "-v", "1", "-o", cls.inp], check=True)

    def check(self, source):
        before = interface(source)
        self.assertGreater(len(before), 50)
        base, ext = os.path.splitext(source)
        kept, free = base + "_out" + ext, base + "_none" + ext
        status, stdout, stderr = run(source, kept)
        self.assertEqual(status, 0, stderr)
        self.assertIn("Nodes created", stdout)
        self.assertEqual(interface(kept), before)
        status, _, stderr = run(source, free, "--region-array", "none")
        self.assertEqual(status, 0, stderr)
        self.assertNotEqual(interface(free), before)  # without it the interface changes here

    def test_gmsh_physical_volumes(self):
        self.check(self.msh)

    def test_abaqus_element_sets(self):
        self.check(self.inp)
        after = read(os.path.splitext(self.inp)[0] + "_out.inp")
        self.assertEqual(sorted(after.cell_sets), sorted(read(self.inp).cell_sets))
        self.assertEqual(sum(len(ids) for ids in after.cell_sets["lower"])
                         + sum(len(ids) for ids in after.cell_sets["upper"]), len(tets(after)))


class Vtu(unittest.TestCase):
    def test_round_trip_keeps_arrays(self):
        points, tet = lrtest.meshes.cube_mesh(0.1, "shear", lrtest.OUTPUT)
        grid = lrtest.meshes.to_unstructured_grid(points, tet)
        from vtkmodules.util.numpy_support import numpy_to_vtk
        arrays = {"Pressure": (grid.GetPointData(), points @ [1.0, 2.0, 3.0]),
                  "Velocity": (grid.GetPointData(), points.copy()),
                  "Material": (grid.GetCellData(), np.arange(len(tet), dtype=np.int32) % 3)}
        for name, (data, values) in arrays.items():
            array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
            array.SetName(name)
            data.AddArray(array)
        source, out = os.path.join(OUT, "arrays.vtu"), os.path.join(OUT, "arrays_out.vtu")
        lrtest.meshes.write_vtu(grid, source)
        status, stdout, stderr = run(source, out)
        self.assertEqual(status, 0, stderr)
        self.assertIn("(vtu)", stdout)
        result = lrtest.fetch(simple.XMLUnstructuredGridReader(FileName=[out]))
        self.assertGreater(result.GetNumberOfCells(), 0)
        for name, (data, values) in arrays.items():
            where = result.GetPointData() if data is grid.GetPointData() else result.GetCellData()
            array = where.GetArray(name)
            self.assertIsNotNone(array, name)
            self.assertEqual(array.GetNumberOfComponents(), 1 if values.ndim == 1 else values.shape[1])
        xyz = lrtest.vtk_to_numpy(result.GetPoints().GetData())
        pressure = lrtest.vtk_to_numpy(result.GetPointData().GetArray("Pressure"))
        np.testing.assert_allclose(pressure, xyz @ [1.0, 2.0, 3.0], atol=1e-9)  # interpolated exactly
        material = lrtest.cell_array(result, "Material")
        self.assertTrue(set(np.unique(material)) <= {0, 1, 2})
        self.assertIsNone(result.GetCellData().GetArray("localremesh:InputCell"))
        # meshio reads it too, and writing .msh from it works.
        self.assertEqual(len(read(out).points), result.GetNumberOfPoints())
        status, _, stderr = run(out, os.path.join(OUT, "arrays_out.msh"), "-q")
        self.assertEqual(status, 0, stderr)
        check = subprocess.run(["gmsh", "-check", os.path.join(OUT, "arrays_out.msh")], capture_output=True)
        self.assertEqual(check.returncode, 0)


    def test_a_vtu_as_paraview_saves_it_by_default(self):
        """SaveData's default .vtu (appended raw data), which ParaView 5.11 itself cannot read back
        with some Debian expat builds (docs/setup.md); the command then reads it through meshio."""
        source = os.path.join(OUT, "saved_default.vtu")
        simple.SaveData(source, proxy=lrtest.cube_source(0.1, "shear"))
        with open(source, "rb") as f:
            self.assertIn(b'format="appended"', f.read(2000))
        status, stdout, stderr = run(source, os.path.join(OUT, "saved_default_out.vtu"))
        self.assertEqual(status, 0, stderr)
        self.assertRegex(stdout, r"Nodes created \d+")


class Deform(unittest.TestCase):
    def test_deform_moves_the_boundary_then_remeshes(self):
        if not has_filter(DEFORM):
            self.skipTest("the plugin has no %s filter" % DEFORM)
        mesh = read(cube_msh("4.1", sheared=False))
        shift = np.column_stack([np.zeros(len(mesh.points)), np.zeros(len(mesh.points)), 0.6 * mesh.points[:, 1]])
        mesh.point_data["Displacement"] = shift
        source, out = os.path.join(OUT, "displaced.msh"), os.path.join(OUT, "displaced_out.msh")
        meshio.write(source, mesh, file_format="gmsh", binary=False)
        status, stdout, stderr = run(source, out, "--deform", "Displacement", "--deform-rigid-layers", "1")
        self.assertEqual(status, 0, stderr)
        self.assertIn("Deform", stdout)
        after = read(out)
        self.assertIn("MeshDisplacement", after.point_data)
        self.assertEqual(triangles(after), sorted(
            (p,) + tuple(sorted(map(tuple, mesh.points[t] + shift[t])))
            for b, ph in zip(mesh.cells, mesh.cell_data["gmsh:physical"]) if b.type == "triangle"
            for t, p in zip(b.data, ph.tolist())))  # the boundary moved by the displacement
        self.assertTrue(np.all(volume(after.points, tets(after)) > 0))
        check = subprocess.run(["gmsh", "-check", out], capture_output=True)
        self.assertEqual(check.returncode, 0)

    def test_a_solver_loop_in_place_carries_the_target_size(self):
        """IN = OUT, step after step; TargetSize of a step is the next step's SizeArray."""
        if not has_filter(DEFORM):
            self.skipTest("the plugin has no %s filter" % DEFORM)
        path = os.path.join(OUT, "loop.msh")
        mesh = read(cube_msh("4.1", sheared=False))
        sizes = []
        for step in range(2):
            shift = np.zeros_like(mesh.points)
            shift[:, 2] = 0.3 * mesh.points[:, 1]  # the solver's boundary motion of this step
            mesh.point_data["Displacement"] = shift
            meshio.write(path, mesh, file_format="gmsh", binary=False)
            status, stdout, stderr = run(path, path, "--deform", "Displacement", "--deform-rigid-layers", "1")
            self.assertEqual(status, 0, stderr)
            mesh = read(path)
            self.assertAlmostEqual(mesh.points[:, 2].max(), 1 + 0.3 * (step + 1), places=12)
            sizes.append((mesh.point_data["TargetSize"].copy(), mesh.point_data["OriginalPointId"].astype(int)))
        self.assertEqual([n for n in os.listdir(OUT) if n.endswith(".part")], [])  # written, then renamed
        (first, _), (second, original) = sizes
        kept = original >= 0
        np.testing.assert_array_equal(second[kept], first[original[kept]])  # carried, not recomputed

    def test_deform_without_that_array_is_an_error(self):
        if not has_filter(DEFORM):
            self.skipTest("the plugin has no %s filter" % DEFORM)
        status, _, stderr = run(cube_msh("2.2"), os.path.join(OUT, "x.msh"), "--deform", "Nothing")
        self.assertEqual(status, 1)
        self.assertEqual(len(stderr.strip().split("\n")), 1, stderr)
        self.assertIn("Nothing", stderr)


class BadInput(unittest.TestCase):
    def assertFailsWithOneLine(self, *args, contains=""):
        status, stdout, stderr = run(*args)
        self.assertEqual(status, 1, stderr)
        lines = stderr.strip().split("\n")
        self.assertEqual(len(lines), 1, stderr)
        self.assertTrue(lines[0].startswith("localremesh: error: "), stderr)
        self.assertIn(contains, lines[0])
        self.assertNotIn("Traceback", stderr)
        return lines[0]

    def test_missing_file(self):
        self.assertFailsWithOneLine(os.path.join(OUT, "missing.msh"), os.path.join(OUT, "x.msh"),
                                    contains="no such file")

    def test_unreadable_files(self):
        garbage = os.path.join(OUT, "garbage.msh")
        with open(garbage, "w") as f:
            f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\nthis is not a mesh\n")
        self.assertFailsWithOneLine(garbage, os.path.join(OUT, "x.msh"), contains="cannot read")
        broken = os.path.join(OUT, "broken.vtu")
        with open(broken, "w") as f:
            f.write("<VTKFile type='UnstructuredGrid'><UnstructuredGrid><Piece NumberOfPoints='3'")
        self.assertFailsWithOneLine(broken, os.path.join(OUT, "x.vtu"))
        unknown = os.path.join(OUT, "mesh.unknownformat")
        with open(unknown, "w") as f:
            f.write("1 2 3\n")
        self.assertFailsWithOneLine(unknown, os.path.join(OUT, "x.vtu"), contains="cannot read")

    def test_a_mesh_without_tets(self):
        geo = os.path.join(OUT, "square.geo")
        with open(geo, "w") as f:
            f.write("Point(1) = {0, 0, 0, 0.2};\nl[] = Extrude {1, 0, 0} { Point{1}; };\n"
                    "s[] = Extrude {0, 1, 0} { Line{l[1]}; };\nPhysical Surface(1) = {s[1]};\n")
        surface = os.path.join(OUT, "square.msh")
        subprocess.run(["gmsh", "-2", "-format", "msh41", "-v", "1", "-o", surface, geo], check=True)
        self.assertFailsWithOneLine(surface, os.path.join(OUT, "x.msh"), contains="no tetrahedra")

    def test_unknown_output_format(self):
        self.assertFailsWithOneLine(cube_msh("2.2"), os.path.join(OUT, "x.unknownformat"),
                                    contains="unknown output format")

    def test_debug_gives_the_traceback(self):
        status, _, stderr = run(os.path.join(OUT, "missing.msh"), os.path.join(OUT, "x.msh"), "--debug")
        self.assertNotEqual(status, 0)
        self.assertIn("Traceback", stderr)


if __name__ == "__main__":
    unittest.main()
