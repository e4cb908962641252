#include "core/scene_sweep.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <ostream>
#include <thread>

#include "core/value_list.hpp"
#include "output/output_metadata.hpp"
#include "scene/case_file.hpp"
#include "scene/trim_blanks.hpp"

extern char** environ;

namespace swesph {

namespace {

using Clock = std::chrono::steady_clock;

// The key of a --set override ("a.b = 1" -> "a.b").
std::string override_key(const std::string& text) {
  return std::string(trim_blanks(std::string_view(text).substr(0, text.find('='))));
}

// Environment for the children: ours, with OMP_NUM_THREADS added when unset.
std::vector<std::string> child_environment(int jobs) {
  std::vector<std::string> entries;
  for (char** e = environ; *e != nullptr; ++e) entries.emplace_back(*e);
  if (std::getenv("OMP_NUM_THREADS") == nullptr)
    entries.push_back(fmt::format("OMP_NUM_THREADS={}", std::max(1, available_cores() / std::max(1, jobs))));
  return entries;
}

std::vector<char*> c_strings(std::vector<std::string>& texts) {
  std::vector<char*> pointers;
  pointers.reserve(texts.size() + 1);
  for (std::string& t : texts) pointers.push_back(t.data());
  pointers.push_back(nullptr);
  return pointers;
}

// Starts the member with its standard output and error going to its log; 0 if it could not start.
pid_t start_member(const SweepPlan& plan, const SweepMember& member, std::vector<std::string>& environment) {
  std::vector<std::string> arguments = member_arguments(plan, member);
  std::vector<char*> argv = c_strings(arguments);
  std::vector<char*> envp = c_strings(environment);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, member.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t child = 0;
  const int spawned = ::posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  return spawned == 0 ? child : 0;
}

}  // namespace

SweepGrid parse_sweep_grid(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos)
    throw SweepInputError(
        fmt::format("--set-grid {}: expected key=v1,v2,..., e.g. --set-grid friction.manning_n=0.02,0.03", text));
  SweepGrid grid{std::string(trim_blanks(std::string_view(text).substr(0, equals))), {}};
  if (grid.key.empty())
    throw SweepInputError(
        fmt::format("--set-grid {}: no key before '='; e.g. --set-grid friction.manning_n=0.02,0.03", text));
  for (std::string& value : split_top_level(std::string_view(text).substr(equals + 1))) {
    if (value.empty())
      throw SweepInputError(
          fmt::format("--set-grid {}: an empty value; give values such as {}=0.02,0.03", text, grid.key));
    if (std::find(grid.values.begin(), grid.values.end(), value) != grid.values.end())
      throw SweepInputError(fmt::format("--set-grid {}: {} is given twice", text, value));
    grid.values.push_back(std::move(value));
  }
  return grid;
}

std::filesystem::path sweep_file(const std::filesystem::path& prefix, const std::string& suffix) {
  return prefix.string() + "_" + suffix;
}

std::string member_settings(const SweepPlan& plan, const SweepMember& member) {
  std::string text;
  for (std::size_t g = 0; g < plan.grids.size(); ++g)
    text += fmt::format("{}{}={}", g == 0 ? "" : ", ", plan.grids[g].key, member.values[g]);
  return text;
}

SweepPlan plan_sweep(const std::filesystem::path& case_path, const std::vector<SweepGrid>& grids,
                     const std::vector<std::string>& common_overrides, const std::filesystem::path& prefix,
                     bool overwrite, const std::filesystem::path& program) {
  if (grids.empty())
    throw SweepInputError(
        "swesph sweep: give at least one --set-grid key=v1,v2,..., e.g. "
        "--set-grid friction.manning_n=0.02,0.03");
  if (prefix.empty() || !prefix.has_filename())
    throw SweepInputError(fmt::format(
        "-o '{}': give a prefix for PREFIX_member_NNN.nc and PREFIX_index.csv, e.g. -o ensemble", prefix.string()));
  const std::filesystem::path folder = prefix.has_parent_path() ? prefix.parent_path() : ".";
  if (!std::filesystem::is_directory(folder))
    throw SweepInputError(fmt::format("-o {}: the folder {} does not exist", prefix.string(), folder.string()));
  std::map<std::string, std::string> keys;  // key -> where it was given
  for (const std::string& text : common_overrides) keys.emplace(override_key(text), "--set");
  for (const SweepGrid& grid : grids) {
    if (const auto seen = keys.find(grid.key); seen != keys.end())
      throw SweepInputError(fmt::format("--set-grid {}=...: {} is also given with {}; give each key once", grid.key,
                                        grid.key, seen->second));
    keys.emplace(grid.key, "--set-grid");
  }

  // The case and the common overrides alone first, so that their errors are not blamed on member 0.
  (void)load_case(case_path, common_overrides);
  SweepPlan plan{case_path, prefix, program, std::filesystem::current_path(), grids, common_overrides, overwrite, {}};
  std::size_t count = 1;
  for (const SweepGrid& grid : grids) count *= grid.values.size();
  for (std::size_t index = 0; index < count; ++index) {
    // Mixed radix, the last grid fastest: member order is that of nested loops over the grids as given.
    SweepMember member;
    member.index = index;
    member.values.resize(grids.size());
    std::size_t rest = index;
    for (std::size_t g = grids.size(); g-- > 0;) {
      member.values[g] = grids[g].values[rest % grids[g].values.size()];
      rest /= grids[g].values.size();
    }
    member.overrides = common_overrides;
    for (std::size_t g = 0; g < grids.size(); ++g) member.overrides.push_back(grids[g].key + "=" + member.values[g]);
    const std::string stem = fmt::format("member_{:03d}", index);
    member.output = sweep_file(prefix, stem + ".nc");
    member.log = sweep_file(prefix, stem + ".log");
    try {
      member.outputs = output_paths(load_case(case_path, member.overrides), member.output);
    } catch (const CaseError& error) {
      // The reader names the key, value and what is allowed; say which member asked for it.
      throw CaseError(fmt::format("{} (sweep member {} of {}: {} from --set-grid; nothing was run or written)",
                                  error.what(), index, count, member_settings(plan, member)));
    }
    plan.members.push_back(std::move(member));
  }
  return plan;
}

void check_sweep_outputs(const SweepPlan& plan, const std::vector<std::string>& own_suffixes) {
  if (plan.overwrite) return;
  std::vector<std::filesystem::path> paths;
  for (const std::string& suffix : own_suffixes) paths.push_back(sweep_file(plan.prefix, suffix));
  for (const SweepMember& m : plan.members) {
    for (const auto& path : {std::optional(m.outputs.profile), m.outputs.stations, m.outputs.envelope,
                             m.outputs.particles, std::optional(m.log)})
      if (path) paths.push_back(*path);
  }
  for (const auto& path : paths) {
    std::error_code error;
    if (std::filesystem::exists(std::filesystem::symlink_status(path, error)))
      throw SweepInputError(
          fmt::format("{} exists; give --overwrite to replace the sweep's files, or another -o prefix", path.string()));
  }
}

std::vector<std::string> member_arguments(const SweepPlan& plan, const SweepMember& member) {
  std::vector<std::string> arguments = {plan.program.string(), "run", plan.case_path.string()};
  for (const std::string& text : member.overrides) {
    arguments.emplace_back("--set");
    arguments.push_back(text);
  }
  arguments.emplace_back("-o");
  arguments.push_back(member.output.string());
  if (plan.overwrite) arguments.emplace_back("--overwrite");
  return arguments;
}

std::vector<MemberOutcome> run_sweep(const SweepPlan& plan, int jobs, std::ostream& progress) {
  std::vector<MemberOutcome> outcomes(plan.members.size());
  std::vector<std::string> environment = child_environment(jobs);
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0;
  const auto report = [&](std::size_t index) {
    const MemberOutcome& o = outcomes[index];
    progress << fmt::format("member {:03d} ({}): {}, {:.2f} s\n", index, member_settings(plan, plan.members[index]),
                            o.exit_status == 0 ? std::string("exit 0")
                            : o.exit_status < 0
                                ? std::string("could not start")
                                : fmt::format("exit {} (see {})", o.exit_status, plan.members[index].log.string()),
                            o.wall_time_s)
             << std::flush;
  };
  while (next < plan.members.size() || !running.empty()) {
    while (next < plan.members.size() && static_cast<int>(running.size()) < std::max(1, jobs)) {
      const std::size_t index = next++;
      const Clock::time_point start = Clock::now();
      const pid_t child = start_member(plan, plan.members[index], environment);
      if (child == 0) {
        outcomes[index] = {true, -1, 0.0};
        report(index);
        continue;
      }
      running.emplace(child, std::pair{index, start});
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t ended = ::waitpid(-1, &status, 0);
    if (ended < 0) break;  // no children left to wait for (should not happen while running is not empty)
    const auto it = running.find(ended);
    if (it == running.end()) continue;  // not one of ours
    const auto [index, start] = it->second;
    running.erase(it);
    MemberOutcome& o = outcomes[index];
    o.ran = true;
    o.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
    o.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
    report(index);
  }
  return outcomes;
}

std::filesystem::path this_program() {
  std::error_code error;
  std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw SweepInputError(fmt::format("cannot find this program through /proc/self/exe: {}", error.message()));
  return path;
}

int available_cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

}  // namespace swesph
