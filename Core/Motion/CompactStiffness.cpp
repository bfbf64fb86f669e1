#include "Motion/CompactStiffness.h"

namespace localremesh
{
void CompactStiffness::Multiply(
  const double* x, double* y, const ParallelForFunction& parallelFor, std::int64_t parallelMinimum) const
{
  const std::int64_t nodes = static_cast<std::int64_t>(this->Start.size()) - 1;
  RunParallel(parallelFor, nodes, [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t k = first; k < last; ++k)
    {
      const double* own = x + 3 * k;
      const double* s = this->Sums.data() + 9 * k;
      double sum[3];
      for (int a = 0; a < 3; ++a)
      {
        sum[a] = s[3 * a] * own[0] + s[3 * a + 1] * own[1] + s[3 * a + 2] * own[2];
      }
      for (std::int64_t q = this->Start[k]; q < this->Start[k + 1]; ++q)
      {
        const double* other = x + this->Columns[q];
        const double d[3] = { other[0] - own[0], other[1] - own[1], other[2] - own[2] };
        const float* f = this->Blocks.data() + 9 * q;
        for (int a = 0; a < 3; ++a)
        {
          sum[a] += f[3 * a] * d[0] + f[3 * a + 1] * d[1] + f[3 * a + 2] * d[2];
        }
      }
      y[3 * k] = sum[0];
      y[3 * k + 1] = sum[1];
      y[3 * k + 2] = sum[2];
    }
  }, parallelMinimum);
}
} // namespace localremesh
