#include "core/output_room.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <system_error>

namespace swesph {

std::optional<std::string> OutputRoom::shortage(std::uintmax_t checkpoint_bytes) {
  std::uintmax_t total_growth = 0, largest_file = 0, largest_file_growth = 0;
  const bool first = last_size_.empty();  // the headers are the baseline, not growth
  last_size_.resize(files_.size(), 0);
  for (std::size_t k = 0; k < files_.size(); ++k) {
    std::error_code missing;
    const std::uintmax_t size = std::filesystem::file_size(files_[k], missing);
    if (missing) continue;  // not written yet
    const std::uintmax_t growth = !first && size > last_size_[k] ? size - last_size_[k] : 0;
    total_growth += growth;
    largest_file_growth = std::max(largest_file_growth, growth);
    largest_file = std::max(largest_file, size);
    last_size_[k] = size;
  }
  largest_growth_ = std::max(largest_growth_, total_growth);
  largest_file_growth_ = std::max(largest_file_growth_, largest_file_growth);
  const std::uintmax_t needed = kRecordsAhead * largest_growth_ + checkpoint_bytes + kSlackBytes;

  std::error_code unknown;
  const std::filesystem::path folder =
      files_.front().has_parent_path() ? files_.front().parent_path() : std::filesystem::path(".");
  const std::filesystem::space_info space = std::filesystem::space(folder, unknown);
  if (!unknown && space.available < needed)
    return fmt::format(
        "the disk holding {} has {} bytes free, less than the next {} records and a checkpoint need "
        "({} bytes): free some space, then restart",
        folder.string(), space.available, kRecordsAhead, needed);
  rlimit limit{};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    // The checkpoint is a file of its own.
    const std::uintmax_t file_needed =
        std::max(largest_file + kRecordsAhead * largest_file_growth_ + kSlackBytes, checkpoint_bytes);
    if (file_needed > limit.rlim_cur)
      return fmt::format(
          "the largest output file ({} bytes) would pass this process's file size limit (ulimit -f: "
          "{} bytes) within the next {} records: raise the limit, then restart",
          largest_file, static_cast<std::uintmax_t>(limit.rlim_cur), kRecordsAhead);
  }
  return std::nullopt;
}

}  // namespace swesph
