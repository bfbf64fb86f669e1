// Grids and observers shared by the VTK-level tests of the long-running filters.
#pragma once

#include "vtkAlgorithm.h"
#include "vtkCheckMeshInvariants.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <array>
#include <string>
#include <utility>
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


/// Every progress value the filter reports goes to `progress`.
void RecordProgress(vtkAlgorithm* filter, std::vector<double>& progress)
{
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&progress);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(call));
  });
  filter->AddObserver(vtkCommand::ProgressEvent, observer);
}

/// Runs `filter` on `grid` and checks what it reports to ParaView's progress
/// bar: at least `reports` values, rising, ending at 1.
void ExpectProgressToTheEnd(vtkAlgorithm* filter, vtkDataObject* grid, std::size_t reports = 2)
{
  std::vector<double> progress;
  RecordProgress(filter, progress);
  filter->SetInputDataObject(grid);
  filter->Update();
  ASSERT_GE(progress.size(), reports);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
}

/// The filter's warnings go to `warnings`.
void RecordWarnings(vtkAlgorithm* filter, std::string& warnings)
{
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&warnings);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<std::string*>(client) += static_cast<const char*>(call);
  });
  filter->AddObserver(vtkCommand::WarningEvent, observer);
}

/// The filter's errors go to `errors` (and not to the terminal).
void RecordErrors(vtkAlgorithm* filter, std::string& errors)
{
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&errors);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<std::string*>(client) += static_cast<const char*>(call);
  });
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
}

/// Aborts the filter (as ParaView's abort does) at the first progress beyond `fraction`.
void AbortAfter(vtkAlgorithm* filter, double fraction)
{
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(new double(fraction));
  observer->SetClientDataDeleteCallback([](void* client) { delete static_cast<double*>(client); });
  observer->SetCallback([](vtkObject* caller, unsigned long, void* client, void* call) {
    if (*static_cast<double*>(call) > *static_cast<double*>(client))
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, observer);
}

/// Sum of a one-component field data array of the output.
double FieldSum(vtkFieldData* fd, const char* name)
{
  vtkDataArray* array = fd->GetArray(name);
  double total = 0;
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    total += array->GetTuple1(i);
  }
  return total;
}

/// The shared checker (Check Mesh Invariants) between a stage's input and its
/// output: the violations, empty when every invariant holds.
std::string Violations(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool allowMoved = true)
{
  vtkNew<vtkCheckMeshInvariants> check;
  check->SetInputData(0, input);
  check->SetInputData(1, output);
  check->SetAllowMovedNodes(allowMoved);
  check->Update();
  vtkFieldData* fd = check->GetOutput()->GetFieldData();
  std::string text;
  auto* violations = vtkStringArray::SafeDownCast(fd->GetAbstractArray("InvariantViolations"));
  for (vtkIdType i = 0; violations && i < violations->GetNumberOfValues(); ++i)
  {
    text += violations->GetValue(i) + "; ";
  }
  return fd->GetArray("InvariantsPassed") && fd->GetArray("InvariantsPassed")->GetTuple1(0) == 1 ? "" : "failed: " + text;
}
}
