// Timing whole scenes: each case is run several times (profiles written to a scratch folder) and the
// median wall time, particle-steps per second and the error norms of the last run are reported as a
// Markdown table, with the machine's processor named. Timings come from here, never from tests.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace swesph {

struct BenchOptions {
  int runs = 3;
  std::vector<std::string> overrides;  // --set key=value applied to every case
};

std::string bench_cases(const std::vector<std::filesystem::path>& cases, const BenchOptions& options);
std::string machine_description();  // processor, hardware threads, threads used
int threads_used();                 // OpenMP's thread count (OMP_NUM_THREADS), 1 without OpenMP

}  // namespace swesph
