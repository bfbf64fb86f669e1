#include "Repair/CavityMemory.h"

#include <cstring>

namespace localremesh
{
std::vector<std::int64_t> PlanKey(const RepairPlan& plan)
{
  std::vector<std::int64_t> key = { std::int64_t(plan.Kind), plan.Centre, plan.Moves };
  for (double x : plan.Position)
  {
    std::int64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    key.push_back(bits);
  }
  key.insert(key.end(), plan.Deleted.begin(), plan.Deleted.end());
  key.push_back(kNoIndex); // (between the deleted nodes and the cavity)
  key.insert(key.end(), plan.Cavity.begin(), plan.Cavity.end());
  return key;
}
} // namespace localremesh
