#include "core/scene_bench.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/scene_run.hpp"
#include "scene/case_file.hpp"

namespace swesph {

int threads_used() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

std::string machine_description() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown processor";
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return fmt::format("{}, {} hardware threads, {} used (OMP_NUM_THREADS)", model, std::thread::hardware_concurrency(),
                     threads_used());
}

std::string bench_cases(const std::vector<std::filesystem::path>& cases, const BenchOptions& options) {
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / "swesph-bench";
  std::filesystem::create_directories(scratch);
  std::string table = fmt::format("machine: {}; median of {} runs\n\n", machine_description(), options.runs);
  table +=
      "| case | particles | steps | wall time (s) | particle-steps/s | paper L2 depth at particles (grid) | shock / "
      "front error (m) | volume imbalance | profile file (kB per record) |\n";
  table += "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& path : cases) {
    const Scene scene = load_case(path, options.overrides);
    std::vector<double> wall;
    RunReport last;
    for (int run = 0; run < options.runs; ++run) {
      last = run_scene(scene, {scratch / (scene.name + ".nc"), true});
      wall.push_back(last.wall_time_s);
      if (last.failure)
        throw std::runtime_error(fmt::format("{}: run {} failed: {}", path.string(), run + 1, *last.failure));
    }
    std::sort(wall.begin(), wall.end());
    const double median = wall[wall.size() / 2];
    std::string norms, positions;
    for (const RecordReport& r : last.records) {
      if (!r.at_particles) continue;
      norms += fmt::format("{}{:g} s: {:.4f} ({:.4f})", norms.empty() ? "" : "; ", r.time_s,
                           r.at_particles->paper_l2_depth, r.on_grid->paper_l2_depth);
      if (r.shock_position_m)
        positions +=
            fmt::format("{}{:+.4f}", positions.empty() ? "" : "; ", *r.shock_position_m - *r.exact_shock_position_m);
      if (r.front_position_m)
        positions +=
            fmt::format("{}{:+.3f}", positions.empty() ? "" : "; ", *r.front_position_m - *r.exact_front_position_m);
    }
    if (last.still_water)
      norms = fmt::format("surface change {:.1e} m, max \\|u\\| {:.1e} m/s", last.max_surface_change_m,
                          last.max_speed_m_per_s);
    const auto particle_steps = static_cast<double>(last.particle_steps);
    // The whole file (header, mesh and coordinates included) over its records: what a run costs on disk per record.
    const double kilobytes_per_record = static_cast<double>(std::filesystem::file_size(last.outputs.profile)) / 1000.0 /
                                        static_cast<double>(std::max<std::size_t>(1, last.records.size()));
    const std::string particles = last.final_particles == last.initial_particles
                                      ? fmt::format("{}", last.initial_particles)
                                      : fmt::format("{} ({} at the end)", last.initial_particles, last.final_particles);
    table += fmt::format("| {} | {} | {} | {:.3f} | {:.3g} | {} | {} | {:.1e} | {:.1f} |\n", scene.name, particles,
                         last.steps, median, particle_steps / median, norms.empty() ? "-" : norms,
                         positions.empty() ? "-" : positions, last.relative_volume_imbalance, kilobytes_per_record);
  }
  return table;
}

}  // namespace swesph
