#include "output/resume_point.hpp"

#include <fmt/format.h>
#include <netcdf.h>

namespace swesph {

void check_resume_point(const NetcdfFile& file, const ResumePoint& point) {
  const VariableId time = file.variable("time");
  int dimension = 0;
  std::size_t records = 0;
  if (nc_inq_vardimid(file.ncid(), time.value, &dimension) != NC_NOERR ||
      nc_inq_dimlen(file.ncid(), dimension, &records) != NC_NOERR)
    throw OutputError(fmt::format("'{}': cannot read its time dimension", file.path().string()));
  const auto not_this_run = [&](const std::string& what) {
    return OutputError(
        fmt::format("'{}' {}; it is not the file the checkpoint's run wrote (restart with the output "
                    "path of the run that wrote the checkpoint, -o)",
                    file.path().string(), what));
  };
  if (records < point.records)
    throw not_this_run(fmt::format("has {} records, the checkpoint follows record {}", records, point.records));
  if (point.records == 0) return;
  const std::size_t last = point.records - 1;
  double value = 0.0;
  if (nc_get_var1_double(file.ncid(), time.value, &last, &value) != NC_NOERR || value != point.last_time_s)
    throw not_this_run(fmt::format("has record {} at t = {:.17g} s, the checkpoint's at t = {:.17g} s", last + 1, value,
                                   point.last_time_s));
}

}  // namespace swesph
