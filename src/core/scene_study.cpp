#include "core/scene_study.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

#include "core/scene_bench.hpp"
#include "core/scene_run.hpp"
#include "core/value_list.hpp"
#include "reference/scene_reference.hpp"
#include "scene/case_file.hpp"
#include "scene/trim_blanks.hpp"

extern char** environ;

namespace swesph {

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

std::string csv_number(const std::optional<double>& value) { return value ? fmt::format("{:.17g}", *value) : ""; }

std::string markdown_order(const std::optional<double>& value) { return value ? fmt::format("{:.2f}", *value) : "-"; }

// A scratch folder of this process's own (parallel studies must not share profile files), removed however the study
// ends.
class ScratchFolder {
 public:
  ScratchFolder()
      : path_(std::filesystem::temp_directory_path() / fmt::format("swesph-study-{}", static_cast<long>(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct StudySetting {
  std::string varied_value;  // empty when nothing is varied
  Scene scene;
};

// Runs argv[0] with these arguments, no shell in between; the exit code, or -1 if it could not start or was killed.
int run_program(const std::vector<std::string>& arguments, bool quiet) {
  std::vector<char*> argv;
  argv.reserve(arguments.size() + 1);
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t child = 0;
  const int spawned = ::posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (::waitpid(child, &status, 0) != child) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::vector<std::size_t> parse_particle_counts(const std::string& list) {
  if (trim_blanks(list).empty())
    throw StudyInputError("--particles: the list is empty; give particle counts such as --particles 500,1000,2000");
  std::vector<std::size_t> counts;
  for (const std::string& entry : split_top_level(list)) {
    unsigned long long count = 0;
    const auto [end, error] = std::from_chars(entry.data(), entry.data() + entry.size(), count);
    if (entry.empty() || error != std::errc() || end != entry.data() + entry.size() || count == 0)
      throw StudyInputError(fmt::format(
          "--particles {}: '{}' is not a positive particle count; give counts such as --particles 500,1000,2000", list,
          entry));
    counts.push_back(static_cast<std::size_t>(count));
  }
  std::sort(counts.begin(), counts.end());
  if (const auto twice = std::adjacent_find(counts.begin(), counts.end()); twice != counts.end())
    throw StudyInputError(fmt::format("--particles {}: {} is given twice", list, *twice));
  return counts;
}

StudyVariation parse_variation(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos)
    throw StudyInputError(
        fmt::format("--vary {}: expected key=v1,v2,..., e.g. --vary numerics.cfl=0.3,0.45,0.6", text));
  StudyVariation variation{std::string(trim_blanks(std::string_view(text).substr(0, equals))), {}};
  if (variation.key.empty())
    throw StudyInputError(fmt::format("--vary {}: no key before '='; e.g. --vary numerics.cfl=0.3,0.6", text));
  if (variation.key == "particles.count")
    throw StudyInputError(fmt::format("--vary {}: vary the particle count with --particles", text));
  for (std::string& value : split_top_level(std::string_view(text).substr(equals + 1))) {
    if (value.empty())
      throw StudyInputError(
          fmt::format("--vary {}: an empty value; give values such as {}=0.3,0.6", text, variation.key));
    if (std::find(variation.values.begin(), variation.values.end(), value) != variation.values.end())
      throw StudyInputError(fmt::format("--vary {}: {} is given twice", text, value));
    variation.values.push_back(std::move(value));
  }
  return variation;
}

std::optional<double> observed_order(double error_coarse, double error_fine, std::size_t particles_coarse,
                                     std::size_t particles_fine) {
  const bool usable = std::isfinite(error_coarse) && std::isfinite(error_fine) && error_coarse > 0.0 &&
                      error_fine > 0.0 && particles_coarse != particles_fine;
  if (!usable) return std::nullopt;
  return std::log(error_coarse / error_fine) /
         std::log(static_cast<double>(particles_fine) / static_cast<double>(particles_coarse));
}

StudyResult run_study(const std::filesystem::path& case_path, const StudyOptions& options) {
  if (options.runs < 1) throw StudyInputError(fmt::format("--runs {}: give at least one run", options.runs));
  if (options.variation && options.variation->values.empty())
    throw StudyInputError(fmt::format("--vary {}=: no values", options.variation->key));

  // Every setting is read and checked before the first run, so that a bad value costs no simulation time.
  const std::vector<std::string> varied_values =
      options.variation ? options.variation->values : std::vector<std::string>{std::string()};
  std::vector<StudySetting> settings;
  for (const std::string& value : varied_values) {
    std::vector<std::string> overrides = options.overrides;
    if (options.variation) overrides.push_back(options.variation->key + "=" + value);
    const auto add = [&](const std::vector<std::string>& setting_overrides) {
      try {
        settings.push_back({value, load_case(case_path, setting_overrides)});
      } catch (const CaseError& error) {
        // The reader names the override as --set; say which study setting produced it.
        std::string setting =
            options.variation ? fmt::format("{}={} from --vary", options.variation->key, value) : std::string();
        if (!options.particle_counts.empty())
          setting += fmt::format("{}{} from --particles", setting.empty() ? "" : ", ", setting_overrides.back());
        throw CaseError(setting.empty() ? error.what() : fmt::format("{} (study setting: {})", error.what(), setting));
      }
      const Scene& scene = settings.back().scene;
      if (!reference_for(scene).solution)
        throw StudyInputError(
            fmt::format("{}: scene '{}' has no analytic reference solution, and a study needs one to measure the error "
                        "(frictionless dam breaks, lakes at rest and the steady step, hump and jump flows have one)",
                        case_path.string(), scene.name));
    };
    if (options.particle_counts.empty()) {
      add(overrides);
    } else {
      for (const std::size_t count : options.particle_counts) {
        std::vector<std::string> with_count = overrides;
        with_count.push_back(fmt::format("particles.count={}", count));
        add(with_count);
      }
    }
  }

  StudyResult result;
  result.case_path = case_path.string();
  result.machine = machine_description();
  result.runs = options.runs;
  const ScratchFolder scratch;
  // An untimed first run: the process's first scene pays tens of milliseconds once (netCDF/HDF5 start-up, first
  // page faults, cold caches), which would otherwise be charged to the first setting, at a few hundred particles
  // several times its own cost, and bend the work-precision line at its cheap end.
  (void)run_scene(settings.front().scene, {scratch.path() / "warm_up.nc", true});
  for (const StudySetting& setting : settings) {
    std::vector<double> wall_s;
    RunReport last;
    for (int run = 0; run < options.runs; ++run) {
      last = run_scene(setting.scene, {scratch.path() / (setting.scene.name + ".nc"), true});
      if (last.failure)
        throw StudyRunFailure(fmt::format(
            "{}: the run at {} particles{} went unstable: {}", case_path.string(), setting.scene.particles.count,
            options.variation ? fmt::format(", {} = {}", options.variation->key, setting.varied_value) : "",
            *last.failure));
      wall_s.push_back(last.wall_time_s);
    }
    const auto compared = std::find_if(last.records.rbegin(), last.records.rend(),
                                       [](const RecordReport& r) { return r.at_particles && r.on_grid; });
    if (compared == last.records.rend())
      throw StudyInputError(
          fmt::format("{}: scene '{}' has no output time at which its reference ({}) applies; add one to output.times",
                      case_path.string(), setting.scene.name, last.reference_name));
    result.reference_name = last.reference_name;
    StudyRow row;
    row.case_name = setting.scene.name;
    if (options.variation) {
      row.varied_key = options.variation->key;
      row.varied_value = setting.varied_value;
    }
    row.particles = last.initial_particles;
    row.steps = last.steps;
    row.particle_steps = last.particle_steps;
    row.wall_time_s = median(wall_s);
    row.particle_steps_per_s = static_cast<double>(last.particle_steps) / row.wall_time_s;
    row.record_time_s = compared->time_s;
    row.paper_l2_depth_particles = compared->at_particles->paper_l2_depth;
    row.paper_l2_depth_grid = compared->on_grid->paper_l2_depth;
    row.rms_depth_grid_m = compared->on_grid->rms_depth_m;
    row.linf_depth_grid_m = compared->on_grid->linf_depth_m;
    // Settings come grouped by varied value with the counts ascending: the previous row is the coarser count of the
    // same group when its value matches.
    if (!result.rows.empty() && result.rows.back().varied_value == row.varied_value) {
      const StudyRow& coarser = result.rows.back();
      row.observed_order_rms_grid =
          observed_order(coarser.rms_depth_grid_m, row.rms_depth_grid_m, coarser.particles, row.particles);
      row.observed_order_l2_particles = observed_order(coarser.paper_l2_depth_particles, row.paper_l2_depth_particles,
                                                       coarser.particles, row.particles);
    }
    result.rows.push_back(std::move(row));
  }
  return result;
}

std::string study_csv(const StudyResult& result, const std::string& command) {
  std::string text = fmt::format("# swesph {} study of {}: speed against accuracy\n", SWESPH_VERSION, result.case_path);
  text += fmt::format("# machine: {}\n", result.machine);
  text += fmt::format("# command: {}\n", command);
  text += fmt::format(
      "# wall_time_s: median of {} runs of the whole scene (output included), after one untimed warm-up run; norms "
      "at the last record with a "
      "reference (record_time_s), against {}, over wet points\n",
      result.runs, result.reference_name);
  text +=
      "# observed_order: p = log(e_k/e_{k+1}) / log(N_{k+1}/N_k) of rms_depth_grid_m between successive particle "
      "counts at the same varied value; observed_order_l2_particles: the same of paper_l2_depth_particles\n";
  text +=
      "case,varied_key,varied_value,particles,steps,particle_steps,wall_time_s,particle_steps_per_s,record_time_s,"
      "paper_l2_depth_particles,paper_l2_depth_grid,rms_depth_grid_m,linf_depth_grid_m,observed_order,"
      "observed_order_l2_particles\n";
  for (const StudyRow& r : result.rows)
    text += fmt::format("{},{},{},{},{},{},{:.9g},{:.9g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{}\n",
                        csv_field(r.case_name), csv_field(r.varied_key), csv_field(r.varied_value), r.particles,
                        r.steps, r.particle_steps, r.wall_time_s, r.particle_steps_per_s, r.record_time_s,
                        r.paper_l2_depth_particles, r.paper_l2_depth_grid, r.rms_depth_grid_m, r.linf_depth_grid_m,
                        csv_number(r.observed_order_rms_grid), csv_number(r.observed_order_l2_particles));
  return text;
}

std::string study_markdown(const StudyResult& result) {
  const bool varied = !result.rows.empty() && !result.rows.front().varied_key.empty();
  std::string table = fmt::format("machine: {}; median of {} runs; norms against {}\n\n", result.machine, result.runs,
                                  result.reference_name);
  table += "| case |";
  if (varied) table += fmt::format(" `{}` |", result.rows.front().varied_key);
  table +=
      " particles | steps | particle-steps | wall time (s) | particle-steps/s | at t (s) | paper L2 depth at "
      "particles (grid) | RMS depth grid (m) | Linf depth grid (m) | observed order: grid RMS (particle L2) |\n";
  table += varied ? "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
                  : "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StudyRow& r : result.rows) {
    table += fmt::format("| {} |", r.case_name);
    if (varied) table += fmt::format(" {} |", r.varied_value);
    const std::string order = r.observed_order_rms_grid || r.observed_order_l2_particles
                                  ? fmt::format("{} ({})", markdown_order(r.observed_order_rms_grid),
                                                markdown_order(r.observed_order_l2_particles))
                                  : "-";
    table +=
        fmt::format(" {} | {} | {} | {:.3f} | {:.3g} | {:g} | {:.4f} ({:.4f}) | {:.3e} | {:.3e} | {} |\n", r.particles,
                    r.steps, r.particle_steps, r.wall_time_s, r.particle_steps_per_s, r.record_time_s,
                    r.paper_l2_depth_particles, r.paper_l2_depth_grid, r.rms_depth_grid_m, r.linf_depth_grid_m, order);
  }
  return table;
}

void check_study_outputs(const std::filesystem::path& prefix, bool overwrite) {
  if (prefix.empty() || !prefix.has_filename())
    throw StudyInputError(
        fmt::format("-o '{}': give a prefix for PREFIX.csv and PREFIX.png, e.g. -o study_wet", prefix.string()));
  const std::filesystem::path folder = prefix.has_parent_path() ? prefix.parent_path() : ".";
  if (!std::filesystem::is_directory(folder))
    throw StudyInputError(fmt::format("-o {}: the folder {} does not exist", prefix.string(), folder.string()));
  if (overwrite) return;
  for (const char* extension : {".csv", ".png"}) {
    const std::filesystem::path file = prefix.string() + extension;
    if (std::filesystem::exists(file))
      throw StudyInputError(
          fmt::format("{} exists; give --overwrite to replace it, or another -o prefix", file.string()));
  }
}

void write_study_csv(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw StudyInputError(fmt::format("{}: cannot write", partial.string()));
  }
  std::filesystem::rename(partial, path);
}

PlotOutcome plot_study(const std::filesystem::path& python, const std::filesystem::path& csv,
                       const std::filesystem::path& png) {
  if (run_program({python.string(), "-c", "import matplotlib"}, true) != 0) return PlotOutcome::NoMatplotlib;
  const int code = run_program({python.string(), plot_study_script().string(), csv.string(), png.string()}, false);
  return code == 0 ? PlotOutcome::Drawn : PlotOutcome::Failed;
}

std::filesystem::path plot_study_script() { return std::filesystem::path(SWESPH_SOURCE_DIR) / "tools/plot_study.py"; }

}  // namespace swesph
