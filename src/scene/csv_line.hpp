// One line of the plain CSV files the scene reads (time series, tables): split at every comma, with no quoting, each
// field trimmed of spaces and tabs. Shared so that the readers agree on what a field is.
#pragma once
#include <string_view>
#include <vector>

namespace swesph {

// " 1.5 , 2,,x " -> {"1.5", "2", "", "x"}; an empty line gives one empty field. The fields view into `line`.
std::vector<std::string_view> split_csv_line(std::string_view line);

}  // namespace swesph
