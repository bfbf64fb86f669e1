// VTK-level tests of vtkReconnectDPFlips: the progress a long run reports to
// ParaView's progress bar, and abort (ParaView's abort sets AbortExecute) leaving
// a valid mesh with the changes made until then, and a warning.
#include "vtkReconnectDPFlips.h"

#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace
{
double TotalFlips(vtkReconnectDPFlips* filter)
{
  vtkFieldData* fd = filter->GetOutput()->GetFieldData();
  return FieldSum(fd, "EdgeRemovalsByRingSize") + FieldSum(fd, "FaceRemovalsByFaceCount");
}
}

TEST(vtkReconnectDPFlips, ReportsProgressToTheEnd)
{
  auto grid = JitteredBlock(12);
  vtkNew<vtkReconnectDPFlips> filter;
  ExpectProgressToTheEnd(filter, grid, 10);
  EXPECT_GT(TotalFlips(filter), 100);
  // the block is valid input: no inverted tets before or after
  vtkDataArray* inverted = filter->GetOutput()->GetFieldData()->GetArray("InvertedTets");
  EXPECT_EQ(inverted->GetComponent(0, 0), 0.0);
  EXPECT_EQ(inverted->GetComponent(0, 1), 0.0);
}

TEST(vtkReconnectDPFlips, AbortKeepsTheChangesMadeSoFarAndWarns)
{
  auto grid = JitteredBlock(12);
  vtkNew<vtkReconnectDPFlips> full;
  full->SetInputData(grid);
  full->Update();

  vtkNew<vtkReconnectDPFlips> filter;
  AbortAfter(filter, 0.3);
  std::string warnings;
  RecordWarnings(filter, warnings);
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_NE(warnings.find("aborted"), std::string::npos) << warnings;
  // a valid mesh of the same domain, with some but not all of the changes
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_GT(TotalFlips(filter), 0);
  EXPECT_LT(TotalFlips(filter), TotalFlips(full));
  EXPECT_EQ(Violations(grid, filter->GetOutput(), false), ""); // no node moved, every invariant kept
  EXPECT_NE(Violations(grid, JitteredBlock(8), false), ""); // (the check can fail: another mesh)
}
