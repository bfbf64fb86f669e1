// VTK-level tests of Pseudo-Elastic Deform: float input, the array selection,
// errors that pass the input through, progress and abort.
#include "vtkPseudoElasticDeform.h"

#include "TestHelpers.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
struct Block
{
  vtkNew<vtkUnstructuredGrid> Grid;
  std::vector<char> Boundary;
};

// JitteredBlock(n) with float points and a float displacement array: the
// boundary sheared, NaN at the interior nodes (ignored: they are solved for).
Block FloatBlock(int n)
{
  Block block;
  auto grid = JitteredBlock(n);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkFloatArray> d;
  d->SetName("Displacement");
  d->SetNumberOfComponents(3);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        const vtkIdType v = i + (n + 1) * (j + (n + 1) * k);
        double x[3];
        grid->GetPoint(v, x);
        points->InsertNextPoint(x);
        const bool boundary = i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
        block.Boundary.push_back(boundary);
        const float value[3] = { boundary ? 0.01f * float(x[1]) : NAN, 0.0f, boundary ? 0.02f : NAN };
        d->InsertNextTypedTuple(value);
      }
  block.Grid->ShallowCopy(grid);
  block.Grid->SetPoints(points);
  block.Grid->GetPointData()->AddArray(d);
  return block;
}
}

TEST(vtkPseudoElasticDeform, FloatInputPrescribedNodesLandExactlyAndInteriorNaNIsIgnored)
{
  Block block = FloatBlock(6);
  vtkNew<vtkPseudoElasticDeform> filter;
  filter->SetInputData(block.Grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Displacement");
  std::string errors;
  RecordErrors(filter, errors);
  std::vector<double> progress;
  RecordProgress(filter, progress);
  filter->Update();
  ASSERT_TRUE(errors.empty()) << errors;
  vtkUnstructuredGrid* out = filter->GetOutput();
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_DOUBLE);
  vtkDataArray* d = block.Grid->GetPointData()->GetArray("Displacement");
  vtkDataArray* moved = out->GetPointData()->GetArray("MeshDisplacement");
  ASSERT_NE(moved, nullptr);
  int interior = 0;
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    double x[3], y[3], dv[3], m[3];
    block.Grid->GetPoint(v, x);
    out->GetPoint(v, y);
    d->GetTuple(v, dv);
    moved->GetTuple(v, m);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(y[a], x[a] + m[a]);
      if (block.Boundary[v])
        EXPECT_EQ(y[a], x[a] + dv[a]) << "node " << v;
      else
        EXPECT_TRUE(std::isfinite(m[a]));
    }
    interior += !block.Boundary[v];
  }
  EXPECT_EQ(interior, 125);
  EXPECT_EQ(out->GetCells(), block.Grid->GetCells()); // connectivity shared, unchanged
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(FieldSum(out->GetFieldData(), "InvertedTets"), 0);
}

TEST(vtkPseudoElasticDeform, BadArraysAreErrorsAndPassTheInputThrough)
{
  Block block = FloatBlock(3);
  vtkNew<vtkDoubleArray> cellVectors;
  cellVectors->SetName("CellVectors");
  cellVectors->SetNumberOfComponents(3);
  cellVectors->SetNumberOfTuples(block.Grid->GetNumberOfCells());
  cellVectors->Fill(0.0);
  block.Grid->GetCellData()->AddArray(cellVectors);
  struct Case
  {
    const char* Array;
    int Association;
    const char* Message;
  };
  const Case cases[] = { { nullptr, vtkDataObject::FIELD_ASSOCIATION_POINTS, "No DisplacementArray chosen" },
    { "Nope", vtkDataObject::FIELD_ASSOCIATION_POINTS, "The input has no point array 'Nope'" },
    { "CellVectors", vtkDataObject::FIELD_ASSOCIATION_CELLS, "DisplacementArray 'CellVectors' is not a point array" } };
  for (const Case& c : cases)
  {
    vtkNew<vtkPseudoElasticDeform> filter;
    filter->SetInputData(block.Grid);
    if (c.Array)
      filter->SetInputArrayToProcess(0, 0, 0, c.Association, c.Array);
    std::string errors;
    RecordErrors(filter, errors);
    filter->Update();
    EXPECT_NE(errors.find(c.Message), std::string::npos) << errors;
    EXPECT_NE(errors.find("the input is passed through unchanged"), std::string::npos) << errors;
    EXPECT_EQ(filter->GetOutput()->GetPoints(), block.Grid->GetPoints());
    EXPECT_EQ(filter->GetOutput()->GetPointData()->GetArray("MeshDisplacement"), nullptr);
  }
}

TEST(vtkPseudoElasticDeform, AbortPassesTheInputThroughWithAWarning)
{
  Block block = FloatBlock(12);
  vtkNew<vtkPseudoElasticDeform> filter;
  filter->SetInputData(block.Grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Displacement");
  filter->SetSolver(vtkPseudoElasticDeform::CONJUGATE_GRADIENT);
  filter->SetTolerance(1e-14);
  filter->SetRigidLayers(0);
  std::string warnings;
  RecordWarnings(filter, warnings);
  AbortAfter(filter, 0.3);
  filter->Update();
  EXPECT_NE(warnings.find("aborted"), std::string::npos) << warnings;
  EXPECT_EQ(filter->GetOutput()->GetPoints(), block.Grid->GetPoints());
}
