// libFuzzer entry (clang -fsanitize=fuzzer,address,undefined): a broken
// invariant aborts, so the fuzzer keeps the input that broke it.
#include "StageCase.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  for (const std::string& violation : localremesh::fuzz::RunStageCase(data, size))
  {
    std::fprintf(stderr, "invariant broken: %s\n", violation.c_str());
    std::abort();
  }
  return 0;
}
