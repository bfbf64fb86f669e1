// VTK-level tests of vtkRemoveDegenerateTets: progress to the end, and abort
// (what ParaView's abort does) leaving a valid mesh and a warning.
#include "vtkRemoveDegenerateTets.h"

#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

TEST(vtkRemoveDegenerateTets, ReportsProgressToTheEnd)
{
  auto grid = JitteredBlock(10);
  vtkNew<vtkRemoveDegenerateTets> filter;
  ExpectProgressToTheEnd(filter, grid);
  EXPECT_GT(FieldSum(filter->GetOutput()->GetFieldData(), "DegenerateRepaired"), 0);
}

TEST(vtkRemoveDegenerateTets, AbortLeavesAValidMeshAndWarns)
{
  auto grid = JitteredBlock(10);
  vtkNew<vtkRemoveDegenerateTets> filter;
  AbortAfter(filter, -1.0); // at the first progress report
  std::string warnings;
  RecordWarnings(filter, warnings);
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_NE(warnings.find("aborted"), std::string::npos) << warnings;
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), grid->GetNumberOfPoints());
  EXPECT_EQ(Violations(grid, filter->GetOutput()), ""); // what abort leaves keeps every invariant
}
