#include "core/sweep_index.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "core/sweep_emit.hpp"
#include "core/value_list.hpp"
#include "output/netcdf_file.hpp"
#include "output/output_metadata.hpp"

namespace swesph {

namespace {

// The value as a number when the whole TOML text is one (0.02, 5, 1e-3, +2); otherwise absent and stored as text.
std::optional<double> as_number(const std::string& text) {
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

// The member file's name as seen from the index's folder (both carry the same prefix, hence the same folder), so that
// the sweep's files can be moved together.
std::string file_name(const SweepMember& member) { return member.output.filename().string(); }

std::size_t longest(const std::vector<std::string>& texts) {
  std::size_t length = 1;  // a zero-length dimension would make the variable empty
  for (const std::string& t : texts) length = std::max(length, t.size());
  return length;
}

}  // namespace

void write_sweep_index_csv(const std::filesystem::path& path, const SweepPlan& plan,
                           const std::vector<MemberOutcome>& outcomes) {
  std::string text = "member";
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "," + string.
  for (const SweepGrid& grid : plan.grids) text.append(",").append(csv_field(grid.key));
  text += ",file,exit_status,wall_time_s\n";
  for (const SweepMember& m : plan.members) {
    const MemberOutcome& o = outcomes.at(m.index);
    text += fmt::format("{}", m.index);
    for (const std::string& value : m.values) text.append(",").append(csv_field(value));
    text += fmt::format(",{},{},{}\n", csv_field(file_name(m)), o.ran ? fmt::format("{}", o.exit_status) : "",
                        o.ran ? fmt::format("{:.3f}", o.wall_time_s) : "");
  }
  write_text_file(path, text);  // renamed into place: an interrupted write leaves no half index
}

void write_sweep_index_netcdf(const std::filesystem::path& path, const SweepPlan& plan,
                              const std::vector<MemberOutcome>& outcomes) {
  NetcdfFile file = create_output_file(path, plan.overwrite);
  const std::size_t count = plan.members.size();
  const DimensionId member_dim = file.define_dimension("member", count);

  OutputMetadata metadata;
  metadata.scene_name = plan.prefix.filename().string();  // the sweep has no scene of its own: name it by prefix
  metadata.case_file = plan.case_path.string();
  metadata.overrides = plan.common_overrides;
  write_global_attributes(file, metadata, "swesph sweep index: one row per ensemble member", "CF-1.8");
  std::string keys;
  for (const SweepGrid& grid : plan.grids) {
    if (!keys.empty()) keys.push_back(' ');
    keys.append(grid.key);
  }
  file.put_attribute(global_attributes, "swept_keys", ascii_only(keys));

  const VariableId member = file.define_variable("member", NC_INT, std::array{member_dim});
  file.put_attribute(member, "long_name", "ensemble member (N in PREFIX_member_NNN.nc)");

  struct KeyVariable {
    VariableId id;
    std::vector<double> numbers;     // when every value is a number
    std::vector<std::string> texts;  // otherwise
    std::size_t length = 0;
  };
  std::vector<KeyVariable> key_variables;
  for (std::size_t g = 0; g < plan.grids.size(); ++g) {
    KeyVariable kv;
    bool numeric = true;
    for (const SweepMember& m : plan.members) {
      kv.texts.push_back(m.values[g]);
      const std::optional<double> number = as_number(m.values[g]);
      numeric = numeric && number.has_value();
      if (number) kv.numbers.push_back(*number);
    }
    const std::string& key = plan.grids[g].key;
    if (numeric) {
      kv.texts.clear();
      kv.id = file.define_variable(key, NC_DOUBLE, std::array{member_dim});
    } else {
      kv.numbers.clear();
      kv.length = longest(kv.texts);
      const DimensionId length = file.define_dimension(key + "_strlen", kv.length);
      kv.id = file.define_variable(key, NC_CHAR, std::array{member_dim, length});
      file.put_attribute(kv.id, "_Encoding", "utf-8");  // xarray then decodes str, not bytes
    }
    file.put_attribute(kv.id, "long_name", ascii_only(fmt::format("case key {} (as --set {}=VALUE)", key, key)));
    file.put_attribute(kv.id, "swesph_key", ascii_only(key));
    key_variables.push_back(std::move(kv));
  }

  std::vector<std::string> names;
  for (const SweepMember& m : plan.members) names.push_back(file_name(m));
  const std::size_t name_length = longest(names);
  const DimensionId name_dim = file.define_dimension("file_strlen", name_length);
  const VariableId files = file.define_variable("file", NC_CHAR, std::array{member_dim, name_dim});
  file.put_attribute(files, "long_name", "the member's profile file, relative to this file's folder");
  file.put_attribute(files, "_Encoding", "utf-8");

  const VariableId status = file.define_variable("exit_status", NC_INT, std::array{member_dim});
  file.put_attribute(status, "long_name", "exit code of the member's swesph run (0 success, 2 bad input, 3 unstable)");
  file.put_attribute(status, "comment", "-1: not run by this sweep (--emit), or could not be started");
  const VariableId wall = file.define_variable("wall_time", NC_DOUBLE, std::array{member_dim});
  file.put_attribute(wall, "long_name", "wall time of the member's run");
  file.put_attribute(wall, "units", "s");
  file.define_fill_value(wall, std::numeric_limits<double>::quiet_NaN());
  file.end_definitions();

  std::vector<int> indices, statuses;
  std::vector<double> walls;
  for (const SweepMember& m : plan.members) {
    const MemberOutcome& o = outcomes.at(m.index);
    indices.push_back(static_cast<int>(m.index));
    statuses.push_back(o.ran ? o.exit_status : -1);
    walls.push_back(o.ran ? o.wall_time_s : std::numeric_limits<double>::quiet_NaN());
  }
  file.put_values(member, indices);
  for (const KeyVariable& kv : key_variables) {
    if (kv.length == 0)
      file.put_values(kv.id, kv.numbers);
    else
      file.put_strings(kv.id, kv.texts, kv.length);
  }
  file.put_strings(files, names, name_length);
  file.put_values(status, statuses);
  file.put_values(wall, walls);
  file.close();
}

}  // namespace swesph
