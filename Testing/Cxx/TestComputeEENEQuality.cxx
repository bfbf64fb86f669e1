// VTK-level tests of vtkComputeEENEQuality: progress, abort, and errors
// reported the VTK way (ErrorEvent), which is what ParaView shows the user.
#include "vtkComputeEENEQuality.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
// A column of n tets between two parallel triangles stacked in z.
vtkNew<vtkUnstructuredGrid> Column(int n)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < n + 3; ++i)
  {
    const double angle = 2.0 * M_PI * i / 3.0;
    points->InsertNextPoint(std::cos(angle), std::sin(angle), 0.5 * i);
  }
  grid->SetPoints(points);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType ids[4] = { i, i + 1, i + 2, i + 3 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  return grid;
}

struct Events
{
  std::vector<double> Progress;
  std::string Errors;
};

void Observe(vtkComputeEENEQuality* filter, Events& events)
{
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&events);
  progress->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    static_cast<Events*>(client)->Progress.push_back(*static_cast<double*>(call));
  });
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  vtkNew<vtkCallbackCommand> error;
  error->SetClientData(&events);
  error->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    static_cast<Events*>(client)->Errors += static_cast<const char*>(call);
  });
  filter->AddObserver(vtkCommand::ErrorEvent, error);
}
}

TEST(vtkComputeEENEQuality, ReportsProgressToTheEnd)
{
  auto grid = Column(1000);
  vtkNew<vtkComputeEENEQuality> filter;
  Events events;
  Observe(filter, events);
  filter->SetInputData(grid);
  filter->Update();
  ASSERT_GE(events.Progress.size(), 10u);
  EXPECT_DOUBLE_EQ(events.Progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(events.Progress.begin(), events.Progress.end()));
  EXPECT_EQ(filter->GetOutput()->GetCellData()->GetArray("DegenerateType")->GetNumberOfTuples(), 1000);
}

TEST(vtkComputeEENEQuality, HonoursAbort)
{
  auto grid = Column(1000);
  vtkNew<vtkComputeEENEQuality> filter;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void* call) {
    if (*static_cast<double*>(call) > 0.2)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkComputeEENEQuality, NonFiniteCoordinatesAreAnError)
{
  auto grid = Column(4);
  grid->GetPoints()->SetPoint(2, 0.0, std::nan(""), 0.0);
  grid->GetPoints()->SetPoint(5, INFINITY, 0.0, 0.0);
  vtkNew<vtkComputeEENEQuality> filter;
  Events events;
  Observe(filter, events);
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_NE(events.Errors.find("2 point(s) have NaN or infinite coordinates (the first is point 2)"),
    std::string::npos)
    << events.Errors;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkComputeEENEQuality, PointIdsOutOfRangeAreAnError)
{
  auto grid = Column(4);
  const vtkIdType bad[4] = { 0, 1, 2, 99 };
  grid->InsertNextCell(VTK_TETRA, 4, bad);
  vtkNew<vtkComputeEENEQuality> filter;
  Events events;
  Observe(filter, events);
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_NE(events.Errors.find("refer to point ids from 0 to 99 but the grid has 7 points"),
    std::string::npos)
    << events.Errors;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkComputeEENEQuality, ThresholdsAreClamped)
{
  vtkNew<vtkComputeEENEQuality> filter;
  EXPECT_DOUBLE_EQ(filter->GetEASThreshold(), 0.2);
  filter->SetEASThreshold(3.0);
  EXPECT_DOUBLE_EQ(filter->GetEASThreshold(), 1.0);
  filter->SetSEThreshold(-1.0);
  EXPECT_DOUBLE_EQ(filter->GetSEThreshold(), 0.0);
}
