// VTK-level tests of vtkLocalRemesh: progress to the end, and abort (what
// ParaView's abort does) at the start and midway, each leaving a mesh that
// keeps every invariant and a warning; field data and warnings that describe
// the output, not an upstream stage's; the carried TargetSize used by default.
#include "vtkLocalRemesh.h"

#include "vtkComputeEENEQuality.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPseudoElasticDeform.h"

#include "Quality/DegenerateClassification.h"
#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

TEST(vtkLocalRemesh, ReportsProgressToTheEnd)
{
  auto grid = JitteredBlock(8);
  vtkNew<vtkLocalRemesh> filter;
  ExpectProgressToTheEnd(filter, grid);
  EXPECT_EQ(Violations(grid, filter->GetOutput()), "");
}

TEST(vtkLocalRemesh, AbortLeavesAValidMeshAndWarns)
{
  auto grid = JitteredBlock(8);
  for (const double fraction : { -1.0, 0.5 }) // at the first progress report, and midway
  {
    vtkNew<vtkLocalRemesh> filter;
    AbortAfter(filter, fraction);
    std::string warnings;
    RecordWarnings(filter, warnings);
    filter->SetInputData(grid);
    filter->Update();
    EXPECT_NE(warnings.find("aborted"), std::string::npos) << fraction << ": " << warnings;
    EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0) << fraction;
    EXPECT_EQ(Violations(grid, filter->GetOutput()), "") << fraction;
  }
}

namespace
{
/// Inverted tets of a grid, counted by Compute EE/NE Quality (exact test).
double InvertedIn(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkComputeEENEQuality> quality;
  quality->SetInputData(grid);
  quality->Update();
  vtkDataArray* counts = quality->GetOutput()->GetFieldData()->GetArray("DegenerateTypeCounts");
  return counts->GetComponent(0, localremesh::Inverted - localremesh::NotATet);
}

void AddFieldTuple(vtkUnstructuredGrid* grid, const char* name, std::vector<double> values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(int(values.size()));
  array->InsertNextTuple(values.data());
  grid->GetFieldData()->AddArray(array);
}
} // namespace

TEST(vtkLocalRemesh, FieldDataDescribesItsOwnOutput)
{
  // An upstream stage's records (as Pseudo-Elastic Deform writes them after a
  // motion that inverted tets) and a user's own array on a valid mesh.
  auto grid = JitteredBlock(6);
  AddFieldTuple(grid, "InvertedTets", { 0.0, 5.0 });
  AddFieldTuple(grid, "DeformSeconds", { 1.0 });
  AddFieldTuple(grid, "TimeValue", { 0.25 });
  vtkNew<vtkLocalRemesh> filter;
  std::string warnings;
  RecordWarnings(filter, warnings);
  filter->SetInputData(grid);
  filter->Update();
  vtkFieldData* fd = filter->GetOutput()->GetFieldData();
  EXPECT_EQ(warnings.find("inverted"), std::string::npos) << warnings;
  ASSERT_NE(fd->GetArray("InvertedTets"), nullptr);
  EXPECT_EQ(fd->GetArray("InvertedTets")->GetComponent(0, 1), InvertedIn(filter->GetOutput()));
  EXPECT_EQ(fd->GetArray("InvertedTets")->GetComponent(0, 1), 0.0);
  EXPECT_EQ(fd->GetArray("DeformSeconds"), nullptr); // another stage's record, about the mesh before
  ASSERT_NE(fd->GetArray("TimeValue"), nullptr);      // not a stage's: carried
  EXPECT_EQ(fd->GetArray("TimeValue")->GetTuple1(0), 0.25);
  EXPECT_NE(fd->GetArray("Untangled"), nullptr);
  EXPECT_NE(fd->GetArray("InvertedLeft"), nullptr);
}

namespace
{
// JitteredBlock(6) with regions either side of x = 3 (cell array Material)
// and the point array Displacement: the middle of the interface pushed 1.3
// cells along x, the walls held. Pseudo-Elastic Deform (RigidLayers 0)
// inverts 16 tets.
vtkSmartPointer<vtkUnstructuredGrid> PushedInterfaceBlock()
{
  auto grid = JitteredBlock(6);
  vtkNew<vtkIntArray> region;
  region->SetName("Material");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    double centre[3] = { 0, 0, 0 }, x[3];
    vtkIdType n;
    const vtkIdType* ids;
    grid->GetCellPoints(c, n, ids);
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(ids[k], x);
      centre[0] += x[0] / 4;
    }
    region->InsertNextValue(centre[0] < 3.0 ? 0 : 1);
  }
  grid->GetCellData()->AddArray(region);
  vtkNew<vtkDoubleArray> d;
  d->SetName("Displacement");
  d->SetNumberOfComponents(3);
  for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v)
  {
    double x[3];
    grid->GetPoint(v, x);
    const bool middle = std::abs(x[0] - 3.0) < 0.3 && x[1] > 1.5 && x[1] < 4.5 && x[2] > 0.5 && x[2] < 1.5;
    d->InsertNextTuple3(middle ? 1.3 : 0.0, 0.0, 0.0);
  }
  grid->GetPointData()->AddArray(d);
  return grid;
}
} // namespace

TEST(vtkLocalRemesh, AfterADeformThatInvertsItCountsItsOwnOutput)
{
  auto grid = PushedInterfaceBlock();
  vtkNew<vtkPseudoElasticDeform> deform;
  deform->SetInputData(grid);
  deform->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Displacement");
  deform->SetRegionArray("Material");
  deform->SetRigidLayers(0);
  vtkNew<vtkLocalRemesh> filter;
  filter->SetInputConnection(deform->GetOutputPort());
  filter->SetRegionArray("Material");
  std::string warnings;
  RecordWarnings(filter, warnings);
  filter->Update();
  vtkUnstructuredGrid* out = filter->GetOutput();
  EXPECT_GT(InvertedIn(deform->GetOutput()), 0.0);
  const double inverted = InvertedIn(out);
  EXPECT_EQ(out->GetFieldData()->GetArray("InvertedTets")->GetComponent(0, 1), inverted);
  EXPECT_EQ(out->GetFieldData()->GetArray("InvertedTets")->GetComponent(0, 0),
    deform->GetOutput()->GetFieldData()->GetArray("InvertedTets")->GetComponent(0, 1));
  EXPECT_EQ(inverted, 0.0);
  EXPECT_EQ(warnings.find("inverted"), std::string::npos) << warnings;
  EXPECT_EQ(Violations(deform->GetOutput(), out), "");
}

namespace
{
/// Local Remesh of the pushed block with the motion inside, in `substeps` parts.
vtkSmartPointer<vtkUnstructuredGrid> MoveAndRemesh(vtkUnstructuredGrid* grid, int substeps, std::string& warnings)
{
  vtkNew<vtkLocalRemesh> filter;
  filter->SetInputData(grid);
  filter->SetRegionArray("Material");
  filter->SetDisplacementArray("Displacement");
  filter->SetRigidLayers(0);
  filter->SetSubsteps(substeps);
  RecordWarnings(filter, warnings);
  filter->Update();
  return filter->GetOutput();
}

/// The pushed block moved by Pseudo-Elastic Deform alone (RigidLayers 0).
vtkSmartPointer<vtkUnstructuredGrid> Deformed(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkPseudoElasticDeform> deform;
  deform->SetInputData(grid);
  deform->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Displacement");
  deform->SetRegionArray("Material");
  deform->SetRigidLayers(0);
  deform->Update();
  return deform->GetOutput();
}
} // namespace

TEST(vtkLocalRemesh, TheMotionInsideInOnePartIsDeformThenLocalRemesh)
{
  auto grid = PushedInterfaceBlock();
  // the same targets for both (else each takes its input's edges: the moved
  // mesh's after Deform, the unmoved one's with the motion inside)
  vtkNew<vtkDoubleArray> target;
  target->SetName("TargetSize");
  target->SetNumberOfValues(grid->GetNumberOfPoints());
  target->Fill(1.0);
  grid->GetPointData()->AddArray(target);
  auto deformed = Deformed(grid);
  vtkNew<vtkLocalRemesh> twoStages;
  twoStages->SetInputData(deformed);
  twoStages->SetRegionArray("Material");
  twoStages->Update();
  vtkUnstructuredGrid* expected = twoStages->GetOutput();
  std::string warnings;
  auto out = MoveAndRemesh(grid, 1, warnings);
  ASSERT_EQ(out->GetNumberOfPoints(), expected->GetNumberOfPoints());
  ASSERT_EQ(out->GetNumberOfCells(), expected->GetNumberOfCells());
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    out->GetPoint(v, a);
    expected->GetPoint(v, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << v; // bit for bit
  }
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType na, nb;
    const vtkIdType *a, *b;
    out->GetCellPoints(c, na, a);
    expected->GetCellPoints(c, nb, b);
    ASSERT_TRUE(na == nb && std::equal(a, a + na, b)) << "cell " << c;
  }
  vtkFieldData* fd = out->GetFieldData();
  ASSERT_NE(fd->GetArray("Substeps"), nullptr);
  EXPECT_EQ(fd->GetArray("Substeps")->GetComponent(0, 0), 1.0);
  EXPECT_EQ(fd->GetArray("Substeps")->GetComponent(0, 1), InvertedIn(deformed)); // what the move inverted
  EXPECT_EQ(fd->GetArray("DeformIterations")->GetTuple1(0),
    deformed->GetFieldData()->GetArray("DeformIterations")->GetTuple1(0));
  EXPECT_EQ(InvertedIn(out), 0.0);
}

TEST(vtkLocalRemesh, TheMotionInsideInAutomaticPartsInvertsNothing)
{
  auto grid = PushedInterfaceBlock();
  std::string warnings;
  auto out = MoveAndRemesh(grid, 0, warnings);
  vtkFieldData* fd = out->GetFieldData();
  ASSERT_NE(fd->GetArray("Substeps"), nullptr);
  EXPECT_GT(fd->GetArray("Substeps")->GetComponent(0, 0), 1.0);
  EXPECT_EQ(fd->GetArray("Substeps")->GetComponent(0, 1), 0.0);
  EXPECT_EQ(InvertedIn(out), 0.0);
  EXPECT_EQ(fd->GetArray("InvertedTets")->GetComponent(0, 1), 0.0);
  EXPECT_TRUE(warnings.empty()) << warnings;
  // the boundary and interfaces where Deform puts them, every invariant kept
  // (against Deform's output without its own MeshDisplacement)
  auto reference = Deformed(grid);
  reference->GetPointData()->RemoveArray("MeshDisplacement");
  EXPECT_EQ(Violations(reference, out), "");
  // a node that did not move is NodeOrigin 0, bit for bit; the moved ones 2
  vtkDataArray* origin = out->GetPointData()->GetArray("NodeOrigin");
  vtkDataArray* ids = out->GetPointData()->GetArray("OriginalPointId");
  int moved = 0;
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    const vtkIdType id = static_cast<vtkIdType>(ids->GetTuple1(v));
    if (id < 0)
    {
      continue;
    }
    double a[3], b[3];
    out->GetPoint(v, a);
    grid->GetPoint(id, b);
    const bool same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    EXPECT_EQ(origin->GetTuple1(v), same ? 0.0 : 2.0) << v;
    moved += !same;
  }
  EXPECT_GT(moved, 0);
}

TEST(vtkLocalRemesh, UsesTheCarriedTargetSizeUnlessToldOtherwise)
{
  // A TargetSize of twice every edge: used, the mesh coarsens; SizeFromMesh: not.
  auto grid = JitteredBlock(5);
  vtkNew<vtkDoubleArray> size;
  size->SetName("TargetSize");
  size->SetNumberOfValues(grid->GetNumberOfPoints());
  size->Fill(2.0);
  grid->GetPointData()->AddArray(size);
  vtkIdType points[2];
  for (const bool fromMesh : { false, true })
  {
    vtkNew<vtkLocalRemesh> filter;
    filter->SetInputData(grid);
    filter->SetSizeFromMesh(fromMesh);
    filter->Update();
    points[fromMesh] = filter->GetOutput()->GetNumberOfPoints();
    EXPECT_EQ(Violations(grid, filter->GetOutput()), "");
  }
  EXPECT_LT(points[0], points[1]);
}
