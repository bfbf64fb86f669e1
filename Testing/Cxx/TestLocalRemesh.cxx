// VTK-level tests of vtkLocalRemesh: progress to the end, and abort (what
// ParaView's abort does) at the start and midway, each leaving a mesh that
// keeps every invariant and a warning.
#include "vtkLocalRemesh.h"

#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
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
