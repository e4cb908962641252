// Trimming the blanks (spaces and tabs) around a piece of text, as the CSV readers, the case reader's --set
// overrides and the command-line value lists all do; other whitespace (line breaks) is left alone.
#pragma once
#include <string_view>

namespace swesph {

// The text without leading and trailing spaces and tabs (a view into the same characters).
std::string_view trim_blanks(std::string_view text);

}  // namespace swesph
