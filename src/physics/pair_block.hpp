// How many particles the pair loops take together (physics/momentum_equation.cpp and wetted_area_summation.cpp,
// and the neighbour ranges they read, neighbour_search.cpp). A block adds its particles' pairs offset by offset
// (j - i), so the loop over the block's particles reads consecutive entries and the compiler runs it in vector
// lanes. That pays where the vector units are wide (AVX2's 4 lanes, AVX-512's 8: SWESPH_NATIVE compiles those files
// for this machine); with SSE2's 2 lanes the per-particle loop is faster, and a block of one is that loop. Included
// by those files only, each with its own copy: the value depends on the options a file is compiled with.
#pragma once
#include <cstddef>

namespace swesph {
namespace {

#if defined(__AVX2__)
constexpr std::size_t kPairBlock = 64;
#else
constexpr std::size_t kPairBlock = 1;
#endif

}  // namespace
}  // namespace swesph
