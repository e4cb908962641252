// Reading a case file (TOML) into a validated Scene.
// Strict: unknown tables and keys, wrong types, missing required keys and out-of-range values are errors, each
// reported as a CaseError that names the file, line and column, the key path, the offending value and what is
// allowed, with a suggestion where one is obvious. The allowed keys and ranges come from parameter_table.hpp.
// `--set key.path=value` overrides are applied before validation; the value is TOML (a bare word is accepted as a
// string for string-valued keys, because the shell strips the quotes of --set bed.shape="step").
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.hpp"

namespace swesph {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates the case file at `path`. The file name in messages is `path` as given.
Scene load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

// Parses and validates case text; `source_name` names it in messages and becomes Scene::source_file.
Scene parse_case(std::string_view toml_text, const std::string& source_name,
                 const std::vector<std::string>& overrides = {});

// The built-in case: the wet-bed dam break of depth ratio 0.1 (Stoker), identical to
// cases/dam_break_wet_0.1.toml. Scene::source_file is empty.
Scene default_scene();
// The TOML text default_scene() parses, e.g. for writing a starter case file.
std::string_view default_case_text();

}  // namespace swesph
