#include "core/steady_state.hpp"

#include <cmath>
#include <limits>

#include "output/checkpoint_file.hpp"

namespace swesph {

SteadyStateMonitor::SteadyStateMonitor(const SteadySpec& spec, std::size_t grid_points)
    : spec_(spec),
      depth_sum_(grid_points, 0.0),
      discharge_sum_(grid_points, 0.0),
      velocity_sum_(grid_points, 0.0),
      wet_samples_(grid_points, 0),
      depth_residual_(std::numeric_limits<double>::infinity()),
      discharge_residual_(std::numeric_limits<double>::infinity()) {
  last_window_.water_depth_m.assign(grid_points, 0.0);
  last_window_.discharge_m3_per_s.assign(grid_points, 0.0);
  last_window_.velocity_m_per_s.assign(grid_points, std::numeric_limits<double>::quiet_NaN());
}

void SteadyStateMonitor::add_sample(double time_s, const ProfileFields& grid) {
  for (std::size_t k = 0; k < depth_sum_.size(); ++k) {
    depth_sum_[k] += grid.water_depth_m[k];
    const double q = grid.discharge_m3_per_s[k];
    discharge_sum_[k] += std::isnan(q) ? 0.0 : q;
    if (!std::isnan(grid.velocity_m_per_s[k])) {
      velocity_sum_[k] += grid.velocity_m_per_s[k];
      ++wet_samples_[k];
    }
  }
  if (++samples_ < kSamplesPerWindow) return;

  double depth_change = 0.0, discharge_change = 0.0, depth_scale = 0.0, discharge_scale = 0.0;
  WindowMeans& means = last_window_;  // the previous window's, until overwritten here
  for (std::size_t k = 0; k < depth_sum_.size(); ++k) {
    const double depth = depth_sum_[k] / samples_, discharge = discharge_sum_[k] / samples_;
    depth_change += std::pow(depth - means.water_depth_m[k], 2);
    discharge_change += std::pow(discharge - means.discharge_m3_per_s[k], 2);
    depth_scale = std::max(depth_scale, depth);
    discharge_scale = std::max(discharge_scale, std::abs(discharge));
    means.water_depth_m[k] = depth;
    means.discharge_m3_per_s[k] = discharge;
    means.velocity_m_per_s[k] =
        wet_samples_[k] > 0 ? velocity_sum_[k] / wet_samples_[k] : std::numeric_limits<double>::quiet_NaN();
    depth_sum_[k] = discharge_sum_[k] = velocity_sum_[k] = 0.0;
    wet_samples_[k] = 0;
  }
  means.start_s = window_start_s_;
  means.end_s = window_start_s_ = time_s;
  samples_ = 0;
  const auto points = static_cast<double>(depth_sum_.size());
  depth_change = std::sqrt(depth_change / points);
  discharge_change = std::sqrt(discharge_change / points);
  if (++windows_ < 2) return;
  depth_residual_ = depth_scale > 0.0 ? depth_change / depth_scale : 0.0;
  discharge_residual_ = discharge_scale > 0.0 ? discharge_change / discharge_scale : 0.0;
  const bool quiet = depth_residual_ < spec_.tolerance && discharge_residual_ < spec_.tolerance;
  quiet_windows_ = quiet ? quiet_windows_ + 1 : 0;
  if (!steady_ && quiet_windows_ >= kQuietWindows) {
    steady_ = true;
    steady_time_s_ = time_s;
  }
}

void SteadyStateMonitor::save(CheckpointWriter& checkpoint, const std::string& prefix) const {
  checkpoint.put(prefix + "depth_sum", depth_sum_);
  checkpoint.put(prefix + "discharge_sum", discharge_sum_);
  checkpoint.put(prefix + "velocity_sum", velocity_sum_);
  checkpoint.put(prefix + "wet_samples", std::vector<double>(wet_samples_.begin(), wet_samples_.end()));
  checkpoint.put(prefix + "last_window.water_depth_m", last_window_.water_depth_m);
  checkpoint.put(prefix + "last_window.velocity_m_per_s", last_window_.velocity_m_per_s);
  checkpoint.put(prefix + "last_window.discharge_m3_per_s", last_window_.discharge_m3_per_s);
  checkpoint.put(prefix + "last_window.start_s", last_window_.start_s);
  checkpoint.put(prefix + "last_window.end_s", last_window_.end_s);
  checkpoint.put(prefix + "window_start_s", window_start_s_);
  checkpoint.put_integer(prefix + "samples", samples_);
  checkpoint.put_integer(prefix + "windows", windows_);
  checkpoint.put_integer(prefix + "quiet_windows", quiet_windows_);
  checkpoint.put_integer(prefix + "steady", steady_ ? 1 : 0);
  checkpoint.put(prefix + "steady_time_s", steady_time_s_);
  checkpoint.put(prefix + "depth_residual", depth_residual_);
  checkpoint.put(prefix + "discharge_residual", discharge_residual_);
}

void SteadyStateMonitor::restore(const CheckpointReader& checkpoint, const std::string& prefix) {
  const std::size_t points = depth_sum_.size();
  if (checkpoint.array(prefix + "depth_sum").size() != points)
    throw CheckpointError("checkpoint '" + checkpoint.path().string() + "': its steady-state windows have " +
                          std::to_string(checkpoint.array(prefix + "depth_sum").size()) +
                          " grid points, this run's grid " + std::to_string(points));
  depth_sum_ = checkpoint.array(prefix + "depth_sum");
  discharge_sum_ = checkpoint.array(prefix + "discharge_sum");
  velocity_sum_ = checkpoint.array(prefix + "velocity_sum");
  const std::vector<double>& wet = checkpoint.array(prefix + "wet_samples");
  wet_samples_.assign(wet.begin(), wet.end());
  last_window_.water_depth_m = checkpoint.array(prefix + "last_window.water_depth_m");
  last_window_.velocity_m_per_s = checkpoint.array(prefix + "last_window.velocity_m_per_s");
  last_window_.discharge_m3_per_s = checkpoint.array(prefix + "last_window.discharge_m3_per_s");
  last_window_.start_s = checkpoint.number(prefix + "last_window.start_s");
  last_window_.end_s = checkpoint.number(prefix + "last_window.end_s");
  window_start_s_ = checkpoint.number(prefix + "window_start_s");
  samples_ = static_cast<int>(checkpoint.integer(prefix + "samples"));
  windows_ = static_cast<int>(checkpoint.integer(prefix + "windows"));
  quiet_windows_ = static_cast<int>(checkpoint.integer(prefix + "quiet_windows"));
  steady_ = checkpoint.integer(prefix + "steady") != 0;
  steady_time_s_ = checkpoint.number(prefix + "steady_time_s");
  depth_residual_ = checkpoint.number(prefix + "depth_residual");
  discharge_residual_ = checkpoint.number(prefix + "discharge_residual");
  for (const std::size_t size : {discharge_sum_.size(), velocity_sum_.size(), wet_samples_.size()})
    if (size != points)
      throw CheckpointError("checkpoint '" + checkpoint.path().string() + "': its steady-state sums are incomplete");
}

}  // namespace swesph
