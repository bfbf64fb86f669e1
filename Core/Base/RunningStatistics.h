// Min / mean / max of a measure, mergeable across threads and MPI ranks
// (count and sum travel, not the mean).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>

namespace localremesh
{
struct RunningStatistics
{
  double Min = std::numeric_limits<double>::infinity();
  double Max = -std::numeric_limits<double>::infinity();
  double Sum = 0.0;
  std::int64_t Count = 0;

  void Add(double value)
  {
    this->Min = std::min(this->Min, value);
    this->Max = std::max(this->Max, value);
    this->Sum += value;
    ++this->Count;
  }
  void Merge(const RunningStatistics& other)
  {
    this->Min = std::min(this->Min, other.Min);
    this->Max = std::max(this->Max, other.Max);
    this->Sum += other.Sum;
    this->Count += other.Count;
  }
  double Mean() const { return this->Count > 0 ? this->Sum / this->Count : 0.0; }
};
} // namespace localremesh
