// The motion's node lists and the order of its unknowns: the neighbour lists
// the same on any number of threads, and reverse Cuthill-McKee a permutation
// of the included nodes that brings a node's neighbours near it.
#include "Motion/CompactStiffness.h"
#include "Motion/NodeGraph.h"
#include "Motion/NodeOrdering.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <thread>

using namespace localremesh;

namespace
{
// The Kuhn cube with its nodes numbered at random (a mesher's numbering
// need not follow the geometry).
TetMesh ShuffledCube(int n)
{
  const TetMesh cube = fixtures::KuhnCube(n);
  std::vector<Index> to(cube.NumberOfPoints());
  std::iota(to.begin(), to.end(), 0);
  std::shuffle(to.begin(), to.end(), std::mt19937(5));
  std::vector<Vec3> points(cube.NumberOfPoints());
  for (Index v = 0; v < cube.NumberOfPoints(); ++v)
    points[to[v]] = cube.Point(v);
  std::vector<Tet> tets;
  for (Index t = 0; t < cube.NumberOfSlots(); ++t)
  {
    Tet n = cube.Nodes(t);
    for (Index& v : n)
      v = to[v];
    tets.push_back(n);
  }
  return TetMesh(points, tets);
}

// The largest distance in `order` between two neighbours.
std::int64_t Bandwidth(const NodeLists& neighbours, const std::vector<Index>& order)
{
  std::vector<std::int64_t> position(neighbours.Offsets.size() - 1, -1);
  for (std::size_t k = 0; k < order.size(); ++k)
    position[order[k]] = static_cast<std::int64_t>(k);
  std::int64_t widest = 0;
  for (Index v : order)
    for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
      if (position[*w] >= 0)
        widest = std::max(widest, std::abs(position[*w] - position[v]));
  return widest;
}
}

TEST(NodeOrdering, NeighbourListsAreTheSameOnTwoThreads)
{
  const TetMesh mesh = ShuffledCube(20); // 9,261 nodes: three chunks
  const NodeLists tets = NodeTets(mesh);
  const ParallelForFunction twoThreads = [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    std::thread other(body, n / 2, n);
    body(0, n / 2);
    other.join();
  };
  const NodeLists serial = NodeNeighbours(mesh, tets), parallel = NodeNeighbours(mesh, tets, twoThreads);
  EXPECT_EQ(serial.Offsets, parallel.Offsets);
  EXPECT_EQ(serial.Items, parallel.Items);
  // node 0's neighbours: every other node of its tets, once, sorted
  std::vector<Index> expected;
  for (const Index* t = tets.begin(0); t != tets.end(0); ++t)
    for (Index v : mesh.Nodes(*t))
      if (v != 0)
        expected.push_back(v);
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_EQ(std::vector<Index>(serial.begin(0), serial.end(0)), expected);
}

TEST(NodeOrdering, ReverseCuthillMcKeeIsAPermutationThatBringsNeighboursNear)
{
  const TetMesh mesh = ShuffledCube(16);
  const NodeGraph graph(mesh);
  std::vector<char> include(mesh.NumberOfPoints(), 1);
  for (Index v = 0; v < mesh.NumberOfPoints(); v += 7)
    include[v] = 0;
  const std::vector<Index> order = ReverseCuthillMcKee(graph.Neighbours, include);
  std::vector<Index> sorted = order, expected;
  std::sort(sorted.begin(), sorted.end());
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (include[v])
      expected.push_back(v);
  EXPECT_EQ(sorted, expected); // each included node once, no other
  const std::int64_t shuffled = Bandwidth(graph.Neighbours, expected);
  const std::int64_t rcm = Bandwidth(graph.Neighbours, order);
  EXPECT_GT(shuffled, 3000); // of ~4,200 nodes
  EXPECT_LT(rcm, shuffled / 5) << rcm << " against " << shuffled;
  EXPECT_EQ(order, ReverseCuthillMcKee(graph.Neighbours, include)); // deterministic
}

TEST(NodeOrdering, TheCompactProductIsTheRowSumPlusTheDifferences)
{
  // two nodes, one off-diagonal block each way: y_k = S_k x_k + F_kj (x_j - x_k)
  CompactStiffness op;
  op.Start = { 0, 1, 2 };
  op.Columns = { 3, 0 };
  op.Blocks = { 1, 2, 0, 0, 1, 0, 0, 0, 4, /* */ 1, 0, 0, 2, 1, 0, 0, 0, 4 };
  op.Sums = { 1, 0, 0, 0, 1, 0, 0, 0, 1, /* */ 2, 0, 0, 0, 2, 0, 0, 0, 2 };
  const double x[6] = { 1, 2, 3, 5, 7, 11 };
  double y[6];
  op.Multiply(x, y, nullptr, 1);
  // node 0: S x0 = (1, 2, 3); F (x1 - x0) = F (4, 5, 8) = (4 + 10, 5, 32)
  EXPECT_EQ(std::vector<double>(y, y + 3), (std::vector<double>{ 15, 7, 35 }));
  // node 1: S x1 = (10, 14, 22); F^T-like block (x0 - x1) = (-4, -8 - 5, -32)
  EXPECT_EQ(std::vector<double>(y + 3, y + 6), (std::vector<double>{ 6, 1, -10 }));
  // a translation: only the row sums act
  const double t[6] = { 1, 1, 1, 1, 1, 1 };
  op.Multiply(t, y, nullptr, 1);
  EXPECT_EQ(std::vector<double>(y, y + 6), (std::vector<double>{ 1, 1, 1, 2, 2, 2 }));
}
