// `swesph study` as a user meets it: the real binary in a real process, small studies of the wet dam break (ratio
// 0.5, shortened to 2 s) at a few hundred particles, the CSV it writes read back, the work-precision PNG, and the
// bad input that must stop it with exit code 2 before anything is written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/scratch_directory_test.hpp"

namespace {

using swesph::testing::CommandOutcome;
using swesph::testing::quoted;

CommandOutcome run(const std::string& arguments) {
  return swesph::testing::run_command(std::string(SWESPH_BINARY) + " " + arguments);
}

// The same with a Python that has no matplotlib (/bin/false fails every command, the import probe included): the
// study without its plot, for tests about something else (drawing costs a second or more of Python start-up).
CommandOutcome run_without_plot(const std::string& arguments) {
  return swesph::testing::run_command("SWESPH_PYTHON=/bin/false " + std::string(SWESPH_BINARY) + " " + arguments);
}

std::string wet_case() { return quoted(std::filesystem::path(SWESPH_CASES_DIR) / "dam_break_wet_0.5.toml"); }

// The Stoker solution at 2 s still lies well inside the 200 m channel; a few hundred particles run in milliseconds.
const std::string kShortened = "--runs 1 --set scene.duration=2.0 --set 'output.times=[2.0]'";

const std::vector<std::string> kColumns = {"case",
                                           "varied_key",
                                           "varied_value",
                                           "particles",
                                           "steps",
                                           "particle_steps",
                                           "wall_time_s",
                                           "particle_steps_per_s",
                                           "record_time_s",
                                           "paper_l2_depth_particles",
                                           "paper_l2_depth_grid",
                                           "rms_depth_grid_m",
                                           "linf_depth_grid_m",
                                           "observed_order",
                                           "observed_order_l2_particles"};

struct StudyCsv {
  std::vector<std::string> comments, header;
  std::vector<std::map<std::string, std::string>> rows;
  [[nodiscard]] double number(std::size_t row, const std::string& column) const {
    return std::stod(rows.at(row).at(column));
  }
};

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// The fields of these studies hold no commas or quotes, so a plain split reads them.
StudyCsv read_study_csv(const std::filesystem::path& path) {
  StudyCsv csv;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      csv.comments.push_back(line);
    } else if (csv.header.empty()) {
      csv.header = split_fields(line);
    } else {
      const std::vector<std::string> fields = split_fields(line);
      std::map<std::string, std::string> row;
      for (std::size_t i = 0; i < csv.header.size() && i < fields.size(); ++i) row[csv.header[i]] = fields[i];
      csv.rows.push_back(row);
    }
  }
  return csv;
}

bool has_comment_starting(const StudyCsv& csv, const std::string& start) {
  for (const std::string& c : csv.comments)
    if (c.rfind(start, 0) == 0) return true;
  return false;
}

bool python_has_matplotlib() { return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0; }

// The eight-byte PNG signature and more than a header's worth of image.
void expect_png(const std::filesystem::path& path) {
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
  std::ifstream in(path, std::ios::binary);
  std::string signature(8, '\0');
  in.read(signature.data(), 8);
  EXPECT_EQ(signature, std::string("\x89PNG\r\n\x1a\n", 8));
}

class Study : public swesph::testing::ScratchDirectoryTest {};

TEST_F(Study, ErrorFallsWithParticlesAndOrderIsReported) {
  const auto prefix = output_dir_ / "wet";
  const CommandOutcome outcome =
      run("study " + wet_case() + " --particles 1000,250,500 " + kShortened + " -o " + quoted(prefix));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("| dam_break_wet_0.5 | 250 |"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("machine: "), std::string::npos) << outcome.output;

  const StudyCsv csv = read_study_csv(prefix.string() + ".csv");
  EXPECT_EQ(csv.header, kColumns);
  EXPECT_TRUE(has_comment_starting(csv, "# machine: ")) << csv.comments.size();
  EXPECT_TRUE(has_comment_starting(csv, "# command: swesph study ")) << csv.comments.size();
  ASSERT_EQ(csv.rows.size(), 3u);
  const std::vector<double> counts = {250, 500, 1000};  // sorted, whatever order they were given in
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(csv.rows[k].at("case"), "dam_break_wet_0.5");
    EXPECT_EQ(csv.rows[k].at("varied_key"), "");
    EXPECT_EQ(csv.number(k, "particles"), counts[k]);
    EXPECT_DOUBLE_EQ(csv.number(k, "record_time_s"), 2.0);
    EXPECT_GT(csv.number(k, "wall_time_s"), 0.0);
    EXPECT_NEAR(csv.number(k, "particle_steps_per_s"), csv.number(k, "particle_steps") / csv.number(k, "wall_time_s"),
                1e-5 * csv.number(k, "particle_steps_per_s"));
    EXPECT_GE(csv.number(k, "linf_depth_grid_m"), csv.number(k, "rms_depth_grid_m"));
  }
  EXPECT_EQ(csv.rows[0].at("observed_order"), "");
  EXPECT_EQ(csv.rows[0].at("observed_order_l2_particles"), "");
  for (std::size_t k = 1; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_LT(csv.number(k, "rms_depth_grid_m"), csv.number(k - 1, "rms_depth_grid_m"));
    EXPECT_LT(csv.number(k, "paper_l2_depth_particles"), csv.number(k - 1, "paper_l2_depth_particles"));
    EXPECT_GT(csv.number(k, "steps"), csv.number(k - 1, "steps"));  // finer spacing, shorter CFL step
    const double order = csv.number(k, "observed_order");
    EXPECT_GT(order, 0.0);
    EXPECT_NEAR(order,
                std::log(csv.number(k - 1, "rms_depth_grid_m") / csv.number(k, "rms_depth_grid_m")) /
                    std::log(counts[k] / counts[k - 1]),
                1e-9);
    EXPECT_GT(csv.number(k, "observed_order_l2_particles"), 0.0);
  }
  if (python_has_matplotlib())
    expect_png(prefix.string() + ".png");
  else
    EXPECT_NE(outcome.output.find("matplotlib"), std::string::npos) << outcome.output;
}

TEST_F(Study, VariesAKnobAtEveryParticleCount) {
  const auto prefix = output_dir_ / "cfl";
  const CommandOutcome outcome = run("study " + wet_case() + " --particles 250,500 --vary numerics.cfl=0.3,0.6 " +
                                     kShortened + " -o " + quoted(prefix));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("`numerics.cfl`"), std::string::npos) << outcome.output;
  const StudyCsv csv = read_study_csv(prefix.string() + ".csv");
  ASSERT_EQ(csv.rows.size(), 4u);
  const std::vector<std::string> values = {"0.3", "0.3", "0.6", "0.6"};
  const std::vector<double> counts = {250, 500, 250, 500};
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(csv.rows[k].at("varied_key"), "numerics.cfl");
    EXPECT_EQ(csv.rows[k].at("varied_value"), values[k]);
    EXPECT_EQ(csv.number(k, "particles"), counts[k]);
  }
  // The order is taken within one CFL number, never across two.
  EXPECT_EQ(csv.rows[0].at("observed_order"), "");
  EXPECT_EQ(csv.rows[2].at("observed_order"), "");
  EXPECT_GT(csv.number(1, "observed_order"), 0.0);
  EXPECT_GT(csv.number(3, "observed_order"), 0.0);
  // Half the Courant number, about twice the steps: the knob costs time.
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_NEAR(csv.number(k, "steps") / csv.number(k + 2, "steps"), 2.0, 0.1) << counts[k];
  if (python_has_matplotlib()) expect_png(prefix.string() + ".png");
}

TEST_F(Study, VariesAKnobAloneAtTheCaseParticleCount) {
  const auto prefix = output_dir_ / "kernel";
  const CommandOutcome outcome = run_without_plot("study " + wet_case() +
                                                  " --vary particles.kernel=cubic_spline,wendland_c2 "
                                                  "--set particles.count=300 " +
                                                  kShortened + " -o " + quoted(prefix));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const StudyCsv csv = read_study_csv(prefix.string() + ".csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(csv.number(k, "particles"), 300.0);
    EXPECT_EQ(csv.rows[k].at("observed_order"), "");  // one count per value: no order to observe
  }
  EXPECT_EQ(csv.rows[1].at("varied_value"), "wendland_c2");
}

TEST_F(Study, BadInputExitsWithTwoNamingTheProblemAndWritesNothing) {
  const std::string prefix = quoted(output_dir_ / "bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--particles '' ", "the list is empty"},
      {"--particles 250,0 ", "'0' is not a positive particle count"},
      {"--particles 250,-500 ", "'-500' is not a positive particle count"},
      {"--particles 250,lots ", "'lots' is not a positive particle count"},
      {"--particles 250,250 ", "250 is given twice"},
      {"--vary numerics.cfl ", "expected key=v1,v2,..."},
      {"--vary numerics.cfl= ", "an empty value"},
      {"--vary numerics.cfll=0.3,0.6 ", "unknown key 'numerics.cfll'"},
      {"--vary numerics.cfl=0.3,1.5 ", "numerics.cfl = 1.5 is out of range"},
      {"--particles 5 ", "particles.count"},
      {"", "give --particles LIST, --vary key=v1,v2,... or both"},
      {"--particles 250,500 --set friction.manning_n=0.03 ", "has no analytic reference solution"},
      {"--particles 250 --runs 0 ", "--runs"},
  };
  for (const auto& [arguments, message] : cases) {
    SCOPED_TRACE(arguments);
    const CommandOutcome outcome = run("study " + wet_case() + " " + arguments + kShortened + " -o " + prefix);
    EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
    EXPECT_NE(outcome.output.find(message), std::string::npos) << outcome.output;
    EXPECT_TRUE(std::filesystem::is_empty(output_dir_)) << outcome.output;
  }
  const CommandOutcome no_output = run("study " + wet_case() + " --particles 250 " + kShortened);
  EXPECT_EQ(no_output.exit_code, 2) << no_output.output;
  EXPECT_NE(no_output.output.find("--output"), std::string::npos) << no_output.output;
}

TEST_F(Study, RefusesToReplaceAnEarlierStudyUnlessAskedTo) {
  const auto prefix = output_dir_ / "kept";
  std::ofstream(prefix.string() + ".csv") << "precious\n";
  const std::string command = "study " + wet_case() + " --particles 250 " + kShortened + " -o " + quoted(prefix);
  const CommandOutcome refused = run_without_plot(command);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("--overwrite"), std::string::npos) << refused.output;
  EXPECT_EQ(read_study_csv(prefix.string() + ".csv").header, std::vector<std::string>{"precious"});
  EXPECT_FALSE(std::filesystem::exists(prefix.string() + ".png"));

  const CommandOutcome replaced = run_without_plot(command + " --overwrite");
  EXPECT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_EQ(read_study_csv(prefix.string() + ".csv").header, kColumns);
}

// A Python without matplotlib costs the plot, not the study.
TEST_F(Study, WithoutMatplotlibSaysSoAndStillWritesTheCsv) {
  const auto prefix = output_dir_ / "plain";
  const CommandOutcome outcome =
      run_without_plot("study " + wet_case() + " --particles 250,500 " + kShortened + " -o " + quoted(prefix));
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("/bin/false cannot import matplotlib"), std::string::npos) << outcome.output;
  EXPECT_EQ(read_study_csv(prefix.string() + ".csv").rows.size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(prefix.string() + ".png"));
}

TEST_F(Study, HelpNamesEveryOption) {
  const CommandOutcome help = run("study --help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  for (const char* option : {"--particles", "--vary", "--runs", "--set", "--output", "--overwrite"})
    EXPECT_NE(help.output.find(option), std::string::npos) << option;
  EXPECT_NE(run("--help").output.find("study"), std::string::npos);
}

}  // namespace
