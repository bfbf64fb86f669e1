// VTK-level tests of vtkReconnectDPFlips: the progress a long run reports to
// ParaView's progress bar, and abort (ParaView's abort sets AbortExecute) leaving
// a valid mesh with the changes made until then, and a warning.
#include "vtkReconnectDPFlips.h"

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
// n^3 cubes of six Kuhn tets each, interior nodes jittered, squashed z' = z/3:
// thousands of poor tets for the sweep.
vtkNew<vtkUnstructuredGrid> JitteredBlock(int n)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  unsigned state = 12345;
  auto jitter = [&state]() {
    state = state * 1103515245u + 12345u;
    return ((state >> 8) % 1000) / 1000.0 - 0.5;
  };
  auto id = [n](int i, int j, int k) { return vtkIdType(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const bool inside = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
        const double d = inside ? 0.4 : 0.0;
        points->InsertNextPoint(i + d * jitter(), j + d * jitter(), (k + d * jitter()) / 3.0);
      }
    }
  }
  grid->SetPoints(points);
  const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        for (const auto& a : axes)
        {
          std::array<int, 3> c = { i, j, k };
          vtkIdType ids[4];
          ids[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[a[s]];
            ids[s + 1] = id(c[0], c[1], c[2]);
          }
          const bool even = (a[0] + 1) % 3 == a[1]; // permutation parity: orientation
          if (!even)
          {
            std::swap(ids[1], ids[2]);
          }
          grid->InsertNextCell(VTK_TETRA, 4, ids);
        }
      }
    }
  }
  return grid;
}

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
