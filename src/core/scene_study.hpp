// Speed-accuracy studies: one case run at several particle counts and/or several values of one case key (the
// cross product), each setting timed over several runs (the median wall time counts, after one untimed warm-up run;
// profiles go to a scratch folder) and compared with the case's analytic solution at the last record that has one.
// Between successive particle counts N_k < N_{k+1} at the same value of the varied key, with errors e_k and e_{k+1},
// the observed order of convergence is
//     p = log(e_k / e_{k+1}) / log(N_{k+1} / N_k)
// (the particle spacing falls as 1/N, so p is the order in the spacing); it is computed for the RMS depth error on
// the output grid and for the paper's L2 depth norm at the particles. Results go to a CSV file and a Markdown table;
// tools/plot_study.py draws the work-precision plot from the CSV.
#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swesph {

// Bad study input (list, --vary, output path, a case without a reference): exit code 2, nothing written.
class StudyInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run of the study that went unstable: the study stops, nothing is written.
class StudyRunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One case key and the values it takes, as `--vary key=v1,v2,...` gives them (each value TOML, as for --set).
struct StudyVariation {
  std::string key;
  std::vector<std::string> values;
};

struct StudyOptions {
  std::vector<std::size_t> particle_counts;  // ascending; empty: the case's own count
  std::optional<StudyVariation> variation;   // absent: nothing but the particle count varies
  int runs = 3;                              // per setting; the median wall time is reported
  std::vector<std::string> overrides;        // --set key=value, applied to every setting before the study's own
};

// "500,1000,2000" -> {500, 1000, 2000}, sorted ascending. StudyInputError for an empty list, an entry that is not a
// positive integer, or a count given twice (the observed order would divide by log 1).
std::vector<std::size_t> parse_particle_counts(const std::string& list);
// "numerics.cfl=0.3,0.6" -> {"numerics.cfl", {"0.3", "0.6"}}. Commas inside brackets, braces or quotes do not
// split (a TOML array is one value). StudyInputError without '=', with no key or no value, or a value given twice.
// The key itself is checked by the case reader, as for --set.
StudyVariation parse_variation(const std::string& text);

struct StudyRow {
  std::string case_name;                    // the scene's name
  std::string varied_key, varied_value;     // empty when nothing but the particle count varies
  std::size_t particles = 0;                // at t = 0
  long long steps = 0, particle_steps = 0;  // of the last run (the same in every run: the solver is deterministic)
  double wall_time_s = 0.0;                 // median over the runs, the whole scene with output
  double particle_steps_per_s = 0.0;
  double record_time_s = 0.0;  // the last record with a reference: where the norms below are taken
  double paper_l2_depth_particles = 0.0, paper_l2_depth_grid = 0.0;
  double rms_depth_grid_m = 0.0, linf_depth_grid_m = 0.0;
  // Against the previous (coarser) count at the same varied value; absent for the first count, or where an error
  // is zero or not finite.
  std::optional<double> observed_order_rms_grid, observed_order_l2_particles;
};

struct StudyResult {
  std::string case_path, reference_name, machine;
  int runs = 0;
  std::vector<StudyRow> rows;  // grouped by varied value (in the order given), particle counts ascending within
};

// p = log(e_coarse / e_fine) / log(n_fine / n_coarse); absent unless both errors are finite and positive.
std::optional<double> observed_order(double error_coarse, double error_fine, std::size_t particles_coarse,
                                     std::size_t particles_fine);

// Loads every setting first (so that a bad key or value, or a case without a reference, stops the study before
// anything runs), then runs them. CaseError from the case reader, StudyInputError, StudyRunFailure.
StudyResult run_study(const std::filesystem::path& case_path, const StudyOptions& options);

// The CSV file: '#' comment lines (the machine, the command, what the columns mean), a header row, one row per
// setting. Numbers in full precision; an absent observed order is an empty field.
std::string study_csv(const StudyResult& result, const std::string& command);
// The same as a Markdown table, with the machine named above it.
std::string study_markdown(const StudyResult& result);

// Refuses (StudyInputError) when PREFIX.csv or PREFIX.png exists and overwrite is false, or PREFIX's folder does
// not exist: checked before the study runs.
void check_study_outputs(const std::filesystem::path& prefix, bool overwrite);
// Writes text to path through a temporary file renamed into place, so that an interrupted write leaves no half file.
void write_study_csv(const std::filesystem::path& path, const std::string& text);

enum class PlotOutcome { Drawn, NoMatplotlib, Failed };
// Runs `python tools/plot_study.py CSV PNG` (no shell in between). NoMatplotlib when the interpreter cannot import
// matplotlib.
PlotOutcome plot_study(const std::filesystem::path& python, const std::filesystem::path& csv,
                       const std::filesystem::path& png);
// The script beside the sources this binary was built from.
std::filesystem::path plot_study_script();

}  // namespace swesph
