// Wall-clock seconds of a stage, for the reports' timings.
#pragma once

#include <chrono>

namespace localremesh
{
class Stopwatch
{
public:
  /// Seconds since construction or the last Lap, and restarts.
  double Lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - Start).count();
    Start = now;
    return seconds;
  }
  /// Seconds since construction or the last Lap.
  double Seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - Start).count(); }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};
} // namespace localremesh
