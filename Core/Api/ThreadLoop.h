// The core's parallel loop without VTK: std::threads taking chunks of the
// range in turn (what vtkSMPTools' STDThread backend does for the filters).
// Every stage gives the same result on any number of threads (tested).
#pragma once

#include "Base/ParallelFor.h"

namespace localremesh
{
namespace api
{
/// How many threads `threads` means (0: every core).
int ThreadCount(int threads);
/// A ParallelForFunction on ThreadCount(threads) threads (one: the calling thread only).
ParallelForFunction ThreadLoop(int threads);
} // namespace api
} // namespace localremesh
