// swesph: the command line. `swesph run [CASE] [-o OUT.nc] [--set key=value ...]` runs a scene (the
// embedded default, the wet dam break of ratio 0.1, when no case is given); `swesph check CASE`
// validates a case without running it; `swesph bench CASE...` times scenes. Exit codes: 0 success, 2 bad input (case
// file, option, output path), 3 a simulation that went unstable (its diagnosis printed, the records before it kept).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "core/scene_bench.hpp"
#include "core/scene_run.hpp"
#include "output/netcdf_file.hpp"
#include "scene/case_file.hpp"
#include "scene/parameter_table.hpp"

namespace {

constexpr int exit_bad_input = 2;
constexpr int exit_unstable = 3;

swesph::Scene load(const std::string& case_path, const std::vector<std::string>& overrides) {
  if (case_path.empty()) {
    if (overrides.empty()) return swesph::default_scene();
    return swesph::parse_case(swesph::default_case_text(), "<embedded default scene>", overrides);
  }
  return swesph::load_case(case_path, overrides);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      fmt::format("swesph {}: one-dimensional shallow-water flow in open channels by smoothed particle hydrodynamics.\n"
                  "Case files are TOML; `swesph check --list` prints every key with its unit, default and range.",
                  SWESPH_VERSION)};
  app.require_subcommand(1);
  app.set_version_flag("--version", SWESPH_VERSION);

  std::string case_path, output_path;
  std::vector<std::string> overrides;
  bool overwrite = false, list = false, markdown = false;

  CLI::App* run = app.add_subcommand("run",
                                     "Run a scene and write its netCDF profile file; print a summary "
                                     "(particles, steps, wall time, volume balance, error norms).");
  run->add_option("case", case_path, "Case file (TOML). Omitted: the embedded wet dam break, ratio 0.1.");
  run->add_option("-o,--output", output_path, "netCDF profile file to write (default: <scene name>.nc).");
  run->add_option("--set", overrides,
                  "Override a case key before validation, e.g. --set particles.count=2000 "
                  "(the value is TOML; repeatable).");
  run->add_flag("--overwrite", overwrite, "Replace the output file if it exists.");

  CLI::App* check = app.add_subcommand("check", "Validate a case file without running it.");
  check->add_option("case", case_path, "Case file (TOML).");
  check->add_option("--set", overrides, "Override a case key, as for run.");
  check->add_flag("--list", list, "List every case key with its unit, default, allowed values and meaning.");
  check->add_flag("--markdown", markdown, "With --list: print the listing as a Markdown table (as in the README).");

  std::vector<std::string> bench_paths;
  int runs = 3;
  CLI::App* bench = app.add_subcommand("bench",
                                       "Time whole scenes (median of several runs) and print a Markdown "
                                       "table of wall time, particle-steps per second and error norms.");
  bench->add_option("cases", bench_paths, "Case files (TOML).")->required();
  bench->add_option("--runs", runs, "Runs per case (the median is reported).")->check(CLI::Range(1, 100));
  bench->add_option("--set", overrides, "Override a key in every case, as for run.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }

  try {
    if (*check) {
      if (list) {
        std::cout << (markdown ? swesph::parameters_markdown() : swesph::describe_parameters());
        return 0;
      }
      if (case_path.empty()) {
        std::cerr << "swesph check: give a case file to validate (or --list)\n";
        return exit_bad_input;
      }
      const swesph::Scene scene = load(case_path, overrides);
      std::cout << fmt::format("{}: valid (scene '{}', {} particles, {} s)\n", case_path, scene.name,
                               scene.particles.count, scene.duration_s);
      return 0;
    }
    if (*bench) {
      std::cout << swesph::bench_cases({bench_paths.begin(), bench_paths.end()}, {runs, overrides});
      return 0;
    }
    const swesph::Scene scene = load(case_path, overrides);
    swesph::RunOptions options;
    options.output = output_path.empty() ? scene.name + ".nc" : output_path;
    options.overwrite = overwrite;
    const swesph::RunReport report = swesph::run_scene(scene, options);
    std::cout << swesph::format_report(report);
    return report.failure ? exit_unstable : 0;
  } catch (const swesph::CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const swesph::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
