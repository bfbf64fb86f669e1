// The order of the unknowns of the motion's solve. CG's product reads, for
// each node, the vector it multiplies at the node's neighbours: in the mesh's
// own numbering (a mesher's, with the nodes a remesh made at the end) those
// lie anywhere in a vector larger than the cache, and the product waits on
// memory for each. In reverse Cuthill-McKee order a node's neighbours lie
// near it, so that the product reads them from cache.
#pragma once

#include "Motion/NodeGraph.h"

#include <vector>

namespace localremesh
{
/// The nodes with `include` set, in reverse Cuthill-McKee order over their
/// `neighbours` that are included: breadth first from a node of least degree
/// (of each connected part, the parts in the order of their least node), each
/// node's unvisited neighbours by increasing degree, then the whole reversed.
std::vector<Index> ReverseCuthillMcKee(const NodeLists& neighbours, const std::vector<char>& include);
} // namespace localremesh
