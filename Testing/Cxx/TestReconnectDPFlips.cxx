// VTK-level tests of vtkReconnectDPFlips: the progress a long run reports to
// ParaView's progress bar, and abort (ParaView's abort sets AbortExecute) leaving
// a valid mesh with the changes made until then, and a warning.
#include "vtkReconnectDPFlips.h"

#include "TestGrids.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace
{
double TotalFlips(vtkReconnectDPFlips* filter)
{
  double total = 0;
  for (const char* name : { "EdgeRemovalsByRingSize", "FaceRemovalsByFaceCount" })
  {
    vtkDataArray* counts = filter->GetOutput()->GetFieldData()->GetArray(name);
    for (vtkIdType i = 0; i < counts->GetNumberOfTuples(); ++i)
    {
      total += counts->GetTuple1(i);
    }
  }
  return total;
}
}

TEST(vtkReconnectDPFlips, ReportsProgressToTheEnd)
{
  auto grid = JitteredBlock(12);
  vtkNew<vtkReconnectDPFlips> filter;
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&progress);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(call));
  });
  filter->AddObserver(vtkCommand::ProgressEvent, observer);
  filter->SetInputData(grid);
  filter->Update();
  ASSERT_GE(progress.size(), 10u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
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
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void* call) {
    if (*static_cast<double*>(call) > 0.3)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  std::string warnings;
  vtkNew<vtkCallbackCommand> warning;
  warning->SetClientData(&warnings);
  warning->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<std::string*>(client) += static_cast<const char*>(call);
  });
  filter->AddObserver(vtkCommand::WarningEvent, warning);
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_NE(warnings.find("aborted"), std::string::npos) << warnings;
  // a valid mesh of the same domain, with some but not all of the changes
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_GT(TotalFlips(filter), 0);
  EXPECT_LT(TotalFlips(filter), TotalFlips(full));
}
