// The fuzz cases in the normal suite: three thousand seeded random byte strings
// and the corpus kept in Testing/Fuzz/corpus, every stage's invariants checked.
#include "StageCase.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

namespace
{
void ExpectKept(const std::vector<std::uint8_t>& bytes, const std::string& name)
{
  for (const std::string& violation : localremesh::fuzz::RunStageCase(bytes.data(), bytes.size()))
  {
    ADD_FAILURE() << name << ": " << violation;
  }
}
} // namespace

TEST(StageCases, SeededRandomCases)
{
  // (LOCALREMESH_FUZZ_CASES: fewer for the slower sanitizer build)
  const char* count = std::getenv("LOCALREMESH_FUZZ_CASES");
  const int cases = count ? std::atoi(count) : 3000;
  std::mt19937 random(20261216);
  for (int c = 0; c < cases; ++c)
  {
    std::vector<std::uint8_t> bytes(4 + random() % 200);
    for (std::uint8_t& b : bytes)
    {
      b = static_cast<std::uint8_t>(random());
    }
    ExpectKept(bytes, "case " + std::to_string(c));
  }
}

TEST(StageCases, Corpus)
{
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LOCALREMESH_FUZZ_CORPUS))
  {
    std::ifstream file(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ExpectKept(bytes, entry.path().filename().string());
    ++cases;
  }
  EXPECT_GT(cases, 0);
}
