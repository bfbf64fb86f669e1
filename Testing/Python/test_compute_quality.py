"""pvpython tests of Compute EE/NE Quality on generated meshes."""
import math
import unittest

import lrtest
import numpy as np
from lrtest import simple

MEASURES = ["SF", "NSR", "QS", "QSNormalized", "EAS", "MinDihedralAngle", "MaxDihedralAngle",
            "EE", "NE", "SE", "NF"]
TYPE_NAMES = ["NotATet", "Fine", "TypeI", "TypeII", "TypeIII", "TypeIV", "Inverted"]


class ComputeQualityOnDeformedCubes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.outputs = {}
        for deformation in ["none", "stretch", "compress", "shear"]:
            source = lrtest.cube_source(0.1, deformation)
            quality = simple.ComputeEENEQuality(Input=source)
            cls.outputs[deformation] = lrtest.fetch(quality)

    def test_every_array_is_there_and_finite(self):
        for deformation, data in self.outputs.items():
            n = data.GetNumberOfCells()
            self.assertGreater(n, 4000)
            for name in MEASURES:
                values = lrtest.cell_array(data, name)
                self.assertEqual(len(values), n, name)
                self.assertTrue(np.all(np.isfinite(values)), name)
            types = lrtest.cell_array(data, "DegenerateType")
            self.assertEqual(data.GetCellData().GetScalars().GetName(), "DegenerateType")
            self.assertTrue(np.all((types >= 0) & (types <= 4)), deformation)  # gmsh: no inverted
            self.assertEqual(data.GetCellData().GetArray("DegenerateType").GetDataTypeAsString(), "int")

    def test_ranges(self):
        for data in self.outputs.values():
            for name in ["NSR", "EAS", "QSNormalized", "SF"]:
                values = lrtest.cell_array(data, name)
                self.assertTrue(np.all(values > 0) and np.all(values <= 1 + 1e-12), name)
            low = lrtest.cell_array(data, "MinDihedralAngle")
            high = lrtest.cell_array(data, "MaxDihedralAngle")
            self.assertTrue(np.all(low <= 70.5288) and np.all(high >= 70.5287) and np.all(high < 180))

    def test_deformation_degrades_quality(self):
        eas = {k: lrtest.cell_array(d, "EAS").min() for k, d in self.outputs.items()}
        for deformation in ["stretch", "compress", "shear"]:
            self.assertLess(eas[deformation], eas["none"], deformation)
        counts = lrtest.field_tuple(self.outputs["compress"], "DegenerateTypeCounts")
        self.assertGreater(counts[2:6].sum(), 0)  # compression makes flat tets

    def test_field_data_matches_arrays(self):
        for data in self.outputs.values():
            types = lrtest.cell_array(data, "DegenerateType")
            counts = lrtest.field_tuple(data, "DegenerateTypeCounts")
            for index, name in enumerate(TYPE_NAMES):
                self.assertEqual(counts[index], np.count_nonzero(types == index - 1), name)
            self.assertEqual(data.GetFieldData().GetArray("DegenerateTypeCounts").GetComponentName(2), "TypeI")
            for name in MEASURES:
                values = lrtest.cell_array(data, name)
                stats = lrtest.field_tuple(data, name + "Statistics")
                np.testing.assert_allclose(stats, [values.min(), values.mean(), values.max(), len(values)],
                                           rtol=1e-12, err_msg=name)

    def test_classification_follows_the_thresholds_in_priority_order(self):
        fine_with_short_ne = 0
        for data in self.outputs.values():
            t = lrtest.cell_array(data, "DegenerateType")
            se, ne, eas, ee = (lrtest.cell_array(data, n) for n in ["SE", "NE", "EAS", "EE"])
            nf_real = lrtest.cell_array(data, "NFReal").astype(bool)
            low = eas < 0.2  # only low-quality tets are degenerate (§3.2)
            self.assertTrue(np.all((t == 4) == (low & (se < 0.2))))
            self.assertTrue(np.all((t == 2) == (low & (se >= 0.2) & (ne < 0.21))))
            self.assertTrue(np.all((t == 3) == (low & (se >= 0.2) & (ne >= 0.21) & nf_real)))
            self.assertTrue(np.all(low[t == 1] & (ee[t == 1] < 0.18)))
            self.assertTrue(np.all(~((t == 0) & low & (se < 0.2))))
            fine_with_short_ne += np.count_nonzero((t == 0) & (ne < 0.21))
        self.assertGreater(fine_with_short_ne, 0)  # a short NE with good angles is not degenerate

    def test_thresholds_are_properties(self):
        source = lrtest.cube_source(0.1, "compress")
        quality = simple.ComputeEENEQuality(Input=source)
        self.assertEqual([quality.SEThreshold, quality.NEThreshold, quality.EASThreshold,
                          quality.EEThreshold], [0.2, 0.21, 0.2, 0.18])
        before = lrtest.field_tuple(lrtest.fetch(quality), "DegenerateTypeCounts")
        quality.SEThreshold = 0.5
        after_data = lrtest.fetch(quality)
        after = lrtest.field_tuple(after_data, "DegenerateTypeCounts")
        self.assertGreater(after[5], before[5])  # more Type IV
        np.testing.assert_array_equal(lrtest.field_tuple(after_data, "ClassificationThresholds"),
                                      [0.5, 0.21, 0.2, 0.18])


class CrossValidationWithVTKMeshQuality(unittest.TestCase):
    """SF = Shape, NSR = 1/RadiusRatio, QSNormalized = 1/AspectGamma, per tet."""

    def test_against_verdict(self):
        from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
        for deformation in ["none", "shear", "compress"]:
            source = lrtest.cube_source(0.1, deformation)
            ours = lrtest.fetch(simple.ComputeEENEQuality(Input=source))
            grid = source.GetClientSideObject().GetOutputDataObject(0)
            for measure, ours_name, transform in [("Shape", "SF", lambda v: v),
                                                  ("RadiusRatio", "NSR", lambda v: 1.0 / v),
                                                  ("AspectGamma", "QSNormalized", lambda v: 1.0 / v)]:
                mq = vtkMeshQuality()
                mq.SetInputData(grid)
                getattr(mq, "SetTetQualityMeasureTo" + measure)()
                mq.Update()
                theirs = lrtest.cell_array(mq.GetOutput(), "Quality")
                np.testing.assert_allclose(lrtest.cell_array(ours, ours_name), transform(theirs),
                                           rtol=1e-9, atol=1e-12, err_msg=deformation + " " + measure)


def mixed_grid():
    """Two tets (one inverted, one flat and exactly coplanar) and a hexahedron."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, VTK_TETRA, vtkUnstructuredGrid
    pts = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.3, 0.3, 0),
              (2, 0, 0), (3, 0, 0), (3, 1, 0), (2, 1, 0), (2, 0, 1), (3, 0, 1), (3, 1, 1), (2, 1, 1)]:
        pts.InsertNextPoint(p)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    grid.InsertNextCell(VTK_TETRA, 4, [1, 0, 2, 3])   # inverted
    grid.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 4])   # zero volume
    grid.InsertNextCell(VTK_HEXAHEDRON, 8, list(range(5, 13)))
    grid.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])   # regular-ish, positive
    return grid


class UnusualInput(unittest.TestCase):
    def test_non_tet_inverted_and_flat_cells(self):
        data = lrtest.fetch(simple.ComputeEENEQuality(Input=lrtest.producer(mixed_grid())))
        types = lrtest.cell_array(data, "DegenerateType")
        np.testing.assert_array_equal(types, [5, 5, -1, 0])
        for name in MEASURES:
            values = lrtest.cell_array(data, name)
            self.assertTrue(np.all(np.isfinite(values)), name)
            self.assertEqual(values[2], 0.0, name)
        self.assertLess(lrtest.cell_array(data, "SF")[0], 0)
        self.assertEqual(lrtest.field_tuple(data, "SFStatistics")[3], 3)  # the hex is left out
        self.assertEqual(data.GetNumberOfPoints(), 13)

    def test_point_and_cell_data_pass_through(self):
        from vtkmodules.vtkCommonCore import vtkDoubleArray
        grid = mixed_grid()
        a = vtkDoubleArray()
        a.SetName("Pressure")
        for i in range(grid.GetNumberOfPoints()):
            a.InsertNextValue(i * 0.5)
        grid.GetPointData().AddArray(a)
        data = lrtest.fetch(simple.ComputeEENEQuality(Input=lrtest.producer(grid)))
        np.testing.assert_array_equal(
            lrtest.vtk_to_numpy(data.GetPointData().GetArray("Pressure")),
            np.arange(13) * 0.5)

    def test_empty_input(self):
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
        data = lrtest.fetch(simple.ComputeEENEQuality(Input=lrtest.producer(vtkUnstructuredGrid())))
        self.assertEqual(data.GetNumberOfCells(), 0)

    def test_nan_coordinates_give_an_error_not_a_crash(self):
        code = """
import lrtest, math
from lrtest import simple
from test_compute_quality import mixed_grid
g = mixed_grid()
g.GetPoints().SetPoint(4, math.nan, 0, 0)
out = lrtest.fetch(simple.ComputeEENEQuality(Input=lrtest.producer(g)))
print("CELLS", out.GetNumberOfCells())
"""
        status, text = lrtest.run_pvpython(code)
        self.assertEqual(status, 0, text)
        self.assertIn("NaN or infinite coordinates", text)
        self.assertIn("CELLS 0", text)


    def test_a_face_of_three_tets_gives_a_warning(self):
        code = """
import lrtest
from lrtest import simple
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid, VTK_TETRA
g = vtkUnstructuredGrid()
p = vtkPoints()
for x in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0.3, 0.3, 1), (0.3, 0.3, -1), (0.4, 0.2, 0.8)]:
    p.InsertNextPoint(x)
g.SetPoints(p)
for t in [(0, 1, 2, 3), (0, 2, 1, 4), (0, 1, 2, 5)]:  # face (0, 1, 2) in all three
    g.InsertNextCell(VTK_TETRA, 4, t)
out = lrtest.fetch(simple.ComputeEENEQuality(Input=lrtest.producer(g), CheckConformity=CHECK))
print("CELLS", out.GetNumberOfCells(), "EAS", out.GetCellData().GetArray("EAS").GetNumberOfTuples())
"""
        status, text = lrtest.run_pvpython(code.replace("CHECK", "1"))
        self.assertEqual(status, 0, text)
        self.assertIn("1 face(s) shared by three or more tets", text)
        self.assertIn("the first: face (0, 1, 2) of cell 0 is shared by 3 tets", text)
        self.assertIn("CELLS 3 EAS 3", text)  # rated all the same
        status, text = lrtest.run_pvpython(code.replace("CHECK", "0"))
        self.assertEqual(status, 0, text)
        self.assertNotIn("shared by three", text)
        self.assertIn("CELLS 3 EAS 3", text)


class ParallelBackend(unittest.TestCase):
    def test_stdthread_gives_the_sequential_result(self):
        results = lrtest.results_per_backend(self, "quality", """
out = lrtest.fetch(simple.ComputeEENEQuality(Input=lrtest.cube_source(0.1, "shear")))
result = np.vstack([lrtest.cell_array(out, n) for n in ["EAS", "EE", "NE", "SF", "DegenerateType"]])""")
        np.testing.assert_array_equal(results["Sequential"], results["STDThread"])


class CategoricalColours(unittest.TestCase):
    def test_degenerate_type_lookup_table_is_categorical_with_names(self):
        lut = simple.GetColorTransferFunction("DegenerateType")
        self.assertEqual(lut.InterpretValuesAsCategories, 1)
        annotations = list(lut.Annotations)
        self.assertEqual(annotations[:4], ["-1", "Not a tet", "0", "Fine"])
        self.assertIn("Type III", annotations)
        self.assertEqual(len(lut.IndexedColors), 21)
        # other arrays keep ParaView's usual continuous map
        self.assertEqual(simple.GetColorTransferFunction("EAS").InterpretValuesAsCategories, 0)


if __name__ == "__main__":
    unittest.main()
