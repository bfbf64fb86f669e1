// One fuzz case: a small mesh built from bytes (a Kuhn cube, its interior nodes
// moved, some pushed toward the plane of a face, the whole squashed; regions
// or none), one stage run on it, and the shared invariant checker on the
// result. The libFuzzer target and the randomized ctest both run it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace localremesh::fuzz
{
/// The invariants the stage broke on the mesh `data` describes (empty: none);
/// any crash, hang or sanitizer report is a failure too.
std::vector<std::string> RunStageCase(const std::uint8_t* data, std::size_t size);
} // namespace localremesh::fuzz
