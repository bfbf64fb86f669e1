// Size control's collapse (Fig. 5): a short edge's free end merges into the
// other, which stays where it is, under the size rule (SizeRule.h).
#pragma once

#include "Size/SizeRule.h"

namespace localremesh
{
/// The better collapse of edge e (either free end may go), or none (Found false).
SizeChange CollapseShortEdge(const SizeRule& rule, const SizedEdge& e);
} // namespace localremesh
