// SHA-256 (FIPS 180-4) as lowercase hex, for the case file digest that output files record in their `source`
// attribute, so a result can be traced to the exact bytes of the case that produced it.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace swesph {

// The 64 hex digits of the SHA-256 digest of bytes.
std::string sha256_hex(std::string_view bytes);

// The SHA-256 digest of a file's bytes, read in blocks (the file is never held whole in memory); the same digits
// `sha256sum` prints. Throws std::runtime_error naming the file if it cannot be opened or read.
std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace swesph
