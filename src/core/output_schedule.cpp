// Output times and sampling clocks (see output_schedule.hpp).
#include "core/output_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "output/checkpoint_file.hpp"

namespace swesph {

std::vector<double> record_times(const Scene& scene) {
  const double duration = scene.duration_s;
  const double tolerance = 1e-9 * std::max(1.0, duration);
  // The times a user wrote (the listed ones and the end) win over interval multiples that round-off puts near
  // them: 3 x 0.1 s is 0.30000000000000004 s, and a listed 0.3 s is the record.
  std::vector<double> times = scene.output.times_s;
  times.push_back(duration);
  if (scene.output.interval_s > 0.0) {
    const std::size_t written = times.size();
    for (long long k = 0;; ++k) {
      const double t = static_cast<double>(k) * scene.output.interval_s;
      if (t > duration + tolerance) break;
      if (!std::any_of(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(written),
                       [&](double u) { return std::abs(u - t) <= tolerance; }))
        times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  std::vector<double> merged;
  for (const double t : times)
    if (merged.empty() || t - merged.back() > tolerance) merged.push_back(t);
  return merged;
}

void SampleClock::take(double time_s) {
  last_taken_s_ = time_s;
  taken_any_ = true;
  next_ = std::max(next_ + 1, static_cast<long long>(std::floor(time_s / interval_s_ + 1e-9)) + 1);
}

void SampleClock::save(CheckpointWriter& checkpoint, const std::string& prefix) const {
  checkpoint.put_integer(prefix + "next", next_);
  checkpoint.put(prefix + "last_taken_s", last_taken_s_);
  checkpoint.put_integer(prefix + "taken_any", taken_any_ ? 1 : 0);
}

void SampleClock::restore(const CheckpointReader& checkpoint, const std::string& prefix) {
  next_ = checkpoint.integer(prefix + "next");
  last_taken_s_ = checkpoint.number(prefix + "last_taken_s");
  taken_any_ = checkpoint.integer(prefix + "taken_any") != 0;
}

}  // namespace swesph
