// The API's stages on an ArrayMesh: what they say about bad input (the
// filters' words), the same result on any number of threads, and the data a
// mesh carries through an edit (unchanged nodes bit for bit, new nodes'
// values interpolated, integer arrays rounded, cell data from the origin).
#include "Api/InputProblems.h"
#include "Api/Stages.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace localremesh;
using api::ArrayMesh;

namespace
{
ArrayMesh FromCore(const TetMesh& mesh)
{
  ArrayMesh m;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    m.Points.push_back(mesh.Point(v));
  }
  for (const Tet& t : fixtures::TetsOf(mesh))
  {
    m.Tets.push_back({ t[0], t[1], t[2], t[3] });
  }
  return m;
}

// A squashed, jittered cube (degenerate tets to repair) with a real, an integer
// and a 3-component point array and an integer cell array.
ArrayMesh Squashed()
{
  ArrayMesh m = FromCore(fixtures::DeformedKuhnCube(6, 0.25, 7, 5.0));
  api::DataArray x{ "X", 1, false, {} }, id{ "Id", 1, true, {} }, p{ "P", 3, false, {} };
  for (std::size_t v = 0; v < m.Points.size(); ++v)
  {
    x.Values.push_back(m.Points[v][0]);
    id.Values.push_back(double(v));
    p.Values.insert(p.Values.end(), m.Points[v].begin(), m.Points[v].end());
  }
  api::DataArray cell{ "Cell", 1, true, {} };
  for (std::size_t c = 0; c < m.Tets.size(); ++c)
  {
    cell.Values.push_back(double(c));
  }
  m.PointData = { x, id, p };
  m.CellData = { cell };
  return m;
}

std::string ErrorOf(const std::function<void()>& run)
{
  try
  {
    run();
  }
  catch (const api::InputError& e)
  {
    return e.what();
  }
  return {};
}

bool SameMesh(const ArrayMesh& a, const ArrayMesh& b)
{
  if (a.Points != b.Points || a.Tets != b.Tets || a.PointData.size() != b.PointData.size() ||
    a.CellData.size() != b.CellData.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < a.PointData.size(); ++i)
  {
    if (a.PointData[i].Name != b.PointData[i].Name || a.PointData[i].Values != b.PointData[i].Values)
    {
      return false;
    }
  }
  for (std::size_t i = 0; i < a.CellData.size(); ++i)
  {
    if (a.CellData[i].Name != b.CellData[i].Name || a.CellData[i].Values != b.CellData[i].Values)
    {
      return false;
    }
  }
  return true;
}
} // namespace

TEST(Stages, BadInputInTheFiltersWords)
{
  ArrayMesh m = Squashed();
  m.Points[3][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ErrorOf([&] { api::LocalRemesh(m); }), api::PointsProblem(m.Points));
  EXPECT_NE(ErrorOf([&] { api::LocalRemesh(m); }).find("NaN or infinite coordinates (the first is point 3)"),
    std::string::npos);

  m = Squashed();
  m.Tets[5][2] = static_cast<std::int64_t>(m.Points.size());
  EXPECT_EQ(ErrorOf([&] { api::Reconnect(m); }),
    api::ConnectivityProblem(0, static_cast<std::int64_t>(m.Points.size()), static_cast<std::int64_t>(m.Points.size())));

  m = Squashed();
  m.Tets.push_back(m.Tets[0]); // a duplicate tet: its faces are shared three times
  m.CellData.clear();
  const std::string notAMesh = ErrorOf([&] { api::RemoveDegenerateTets(m); });
  EXPECT_EQ(notAMesh.rfind("the tetrahedra do not form a valid mesh: ", 0), 0u) << notAMesh;

  m = Squashed();
  EXPECT_EQ(ErrorOf([&] { api::PseudoElasticDeform(m); }), "The input has no point array 'Displacement' (DisplacementArray)");
  api::DeformOptions deform;
  deform.Displacement = "X";
  EXPECT_EQ(ErrorOf([&] { api::PseudoElasticDeform(m, deform); }),
    "DisplacementArray 'X' has 1 component(s); a displacement needs 3");

  api::RemeshOptions remesh;
  remesh.SizeArray = "P";
  EXPECT_EQ(ErrorOf([&] { api::LocalRemesh(m, remesh); }), api::SizeArrayProblem("P"));
  remesh = {};
  remesh.Remesh.Size.SplitAbove = 1.0;
  EXPECT_EQ(ErrorOf([&] { api::LocalRemesh(m, remesh); }), api::SizeBandProblem(1.0, remesh.Remesh.Size.CollapseBelow));
  remesh = {};
  remesh.RegionArray = "Nothing";
  EXPECT_EQ(ErrorOf([&] { api::LocalRemesh(m, remesh); }), api::RegionArrayProblem("Nothing"));

  m.PointData[0].Values.pop_back();
  EXPECT_NE(ErrorOf([&] { api::ComputeQuality(m); }).find("the point array 'X' has"), std::string::npos);
}

TEST(Stages, SameOnAnyNumberOfThreads)
{
  const ArrayMesh m = Squashed();
  api::RemeshOptions one, two;
  one.Parallel.Count = 1;
  two.Parallel.Count = 2;
  const ArrayMesh a = api::LocalRemesh(m, one), b = api::LocalRemesh(m, two);
  EXPECT_TRUE(SameMesh(a, b));
  EXPECT_GT(a.FindSummary("NodeChanges")->Values[1] + a.FindSummary("NodeChanges")->Values[2], 0); // it edited
}

TEST(Stages, DataCarriedThroughAnEdit)
{
  const ArrayMesh m = Squashed();
  const ArrayMesh out = api::LocalRemesh(m);
  const api::DataArray& origin = *out.FindPointArray("NodeOrigin");
  const api::DataArray& original = *out.FindPointArray("OriginalPointId");
  const api::DataArray& x = *out.FindPointArray("X");
  const api::DataArray& id = *out.FindPointArray("Id");
  const api::DataArray& p = *out.FindPointArray("P");
  ASSERT_EQ(x.Values.size(), out.Points.size());
  ASSERT_EQ(p.Values.size(), 3 * out.Points.size());
  std::size_t created = 0;
  for (std::size_t v = 0; v < out.Points.size(); ++v)
  {
    if (origin.Values[v] == 0) // kept: bit for bit, with its own data
    {
      const std::size_t was = std::size_t(original.Values[v]);
      EXPECT_EQ(out.Points[v], m.Points[was]);
      EXPECT_EQ(x.Values[v], m.PointData[0].Values[was]);
      EXPECT_EQ(id.Values[v], double(was));
    }
    else // interpolated from its sources: X is linear, so it is the new x; Id is rounded
    {
      created += origin.Values[v] == 1;
      EXPECT_NEAR(x.Values[v], out.Points[v][0], 1e-12);
      EXPECT_NEAR(p.Values[3 * v + 1], out.Points[v][1], 1e-12);
      EXPECT_EQ(id.Values[v], std::round(id.Values[v]));
    }
  }
  EXPECT_GT(created, 0u);
  const api::DataArray& cell = *out.FindCellArray("Cell");
  const api::DataArray& repair = *out.FindCellArray("RepairType");
  ASSERT_EQ(cell.Values.size(), out.Tets.size());
  for (std::size_t c = 0; c < out.Tets.size(); ++c)
  {
    EXPECT_GE(cell.Values[c], 0); // from an input tet
    EXPECT_LT(cell.Values[c], double(m.Tets.size()));
    EXPECT_GE(repair.Values[c], 0);
  }
  ASSERT_NE(out.FindSummary("MinDihedralAngle"), nullptr);
  ASSERT_NE(out.FindPointArray("TargetSize"), nullptr);
  // the next stage's summary is its own: none of the upstream records stays
  const ArrayMesh q = api::ComputeQuality(out);
  EXPECT_EQ(q.FindSummary("MinDihedralAngle"), nullptr);
  EXPECT_NE(q.FindSummary("DegenerateTypeCounts"), nullptr);
  EXPECT_EQ(q.FindCellArray("DegenerateType")->Values.size(), out.Tets.size());
}

TEST(Stages, DeformMovesThePrescribedNodesExactly)
{
  ArrayMesh m = FromCore(fixtures::CubeWithHole(6, 1.0 / 3, 2.0 / 3));
  api::DataArray d{ "Displacement", 3, false, std::vector<double>(3 * m.Points.size(), 0.0) };
  for (std::size_t v = 0; v < m.Points.size(); ++v)
  {
    const Vec3& x = m.Points[v];
    const bool onHole = std::max({ std::abs(x[0] - 0.5), std::abs(x[1] - 0.5), std::abs(x[2] - 0.5) }) < 0.1667 + 1e-9 &&
      !fixtures::OnUnitCubeBoundary(x);
    d.Values[3 * v] = onHole ? 0.05 : 0.0;
  }
  m.PointData = { d };
  const ArrayMesh out = api::PseudoElasticDeform(m);
  ASSERT_NE(out.FindPointArray("MeshDisplacement"), nullptr);
  EXPECT_EQ(out.Tets, m.Tets);
  for (std::size_t v = 0; v < m.Points.size(); ++v)
  {
    if (fixtures::OnUnitCubeBoundary(m.Points[v]))
    {
      EXPECT_EQ(out.Points[v], m.Points[v]);
    }
  }
  EXPECT_EQ(out.FindSummary("InvertedTets")->Values[1], 0);
}
