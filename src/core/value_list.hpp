// Comma-separated lists of case values on the command line (`study --vary key=v1,v2`, `sweep --set-grid key=v1,v2`):
// each value is TOML, as for --set, so a comma inside brackets, braces or quotes does not split (a TOML array or a
// quoted string stays one value). Also the other direction: a value written as one field of a CSV file.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace swesph {

// "0.3, [1.0, 2.0], 'a,b'" -> {"0.3", "[1.0, 2.0]", "'a,b'"}: split at commas outside brackets, braces and quotes,
// each part trimmed. An empty text gives one empty part.
std::vector<std::string> split_top_level(std::string_view text);

// The text as one CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break, as TOML values may.
std::string csv_field(const std::string& text);

}  // namespace swesph
