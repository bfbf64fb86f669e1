// VTK-level tests of vtkRemoveDegenerateTets: progress to the end, and abort
// (what ParaView's abort does) leaving a valid mesh and a warning.
#include "vtkRemoveDegenerateTets.h"

#include "TestGrids.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

TEST(vtkRemoveDegenerateTets, ReportsProgressToTheEnd)
{
  auto grid = JitteredBlock(10);
  vtkNew<vtkRemoveDegenerateTets> filter;
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&progress);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(call));
  });
  filter->AddObserver(vtkCommand::ProgressEvent, observer);
  filter->SetInputData(grid);
  filter->Update();
  ASSERT_GE(progress.size(), 2u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  vtkDataArray* repaired = filter->GetOutput()->GetFieldData()->GetArray("DegenerateRepaired");
  ASSERT_NE(repaired, nullptr);
  double total = 0;
  for (vtkIdType i = 0; i < repaired->GetNumberOfTuples(); ++i)
  {
    total += repaired->GetTuple1(i);
  }
  EXPECT_GT(total, 0);
}

TEST(vtkRemoveDegenerateTets, AbortLeavesAValidMeshAndWarns)
{
  auto grid = JitteredBlock(10);
  vtkNew<vtkRemoveDegenerateTets> filter;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void* call) {
    if (*static_cast<double*>(call) >= 0.0 && *static_cast<double*>(call) < 1.0)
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
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), grid->GetNumberOfPoints());
}
