// Size control's split (Fig. 4): a long edge gets a new node at its midpoint,
// joined to the faces of the tets around it, under the size rule (SizeRule.h).
#pragma once

#include "Size/SizeRule.h"

namespace localremesh
{
/// The split of edge e (seed: a live tet with both ends), or none (Found false).
SizeChange SplitLongEdge(const SizeRule& rule, const SizedEdge& e, Index seed);
} // namespace localremesh
