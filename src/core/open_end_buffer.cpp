#include "core/open_end_buffer.hpp"

#include <algorithm>
#include <cmath>

#include "output/checkpoint_file.hpp"

namespace swesph {

OpenEndBuffer::OpenEndBuffer(EndSide side, double end_position_m, double spawn_spacing_m, double smoothing_ratio)
    : side_(side), end_m_(end_position_m), spawn_spacing_m_(spawn_spacing_m), smoothing_ratio_(smoothing_ratio) {}

void OpenEndBuffer::drift(double dt_s) { buffer_.position_m += dt_s * condition_.state.velocity_m_per_s; }

std::size_t OpenEndBuffer::exchange(ParticleSet& fluid, EndCrossings& crossings,
                                    const std::function<void(const std::vector<bool>&)>& before_leaving) {
  std::vector<bool> entering(buffer_.size(), false), leaving(fluid.size(), false);
  bool any_entering = false, any_leaving = false;
  for (std::size_t k = 0; k < buffer_.size(); ++k) {
    if (outward_distance(buffer_.position_m[static_cast<Eigen::Index>(k)]) <= 0.0) entering[k] = any_entering = true;
  }
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    if (outward_distance(fluid.position_m[static_cast<Eigen::Index>(k)]) > 0.0) leaving[k] = any_leaving = true;
  }
  const std::size_t fluid_before = fluid.size();
  for (std::size_t k = 0; k < entering.size(); ++k) {
    if (!entering[k]) continue;
    fluid.append_from(buffer_, k);
    crossings.inflow_volume += buffer_.volume[static_cast<Eigen::Index>(k)];
    ++crossings.particles_in;
  }
  for (std::size_t k = 0; k < fluid_before; ++k) {
    if (!leaving[k]) continue;
    buffer_.append_from(fluid, k);
    crossings.outflow_volume += fluid.volume[static_cast<Eigen::Index>(k)];
    ++crossings.particles_out;
  }
  if (any_entering) {
    entering.resize(buffer_.size(), false);  // the particles that just left stay
    buffer_.erase(entering);
  }
  const std::size_t entered = fluid.size() - fluid_before;
  if (any_leaving) {
    leaving.resize(fluid.size(), false);  // the particles that just entered stay
    if (before_leaving) before_leaving(leaving);
    fluid.erase(leaving);
  }
  buffer_.sort_by_position();
  return entered;
}

double OpenEndBuffer::layer_depth_m(const ParticleSet& fluid, double spacing_m, double smoothing_length_m) const {
  // The sums of fluid particles reach 2 max(l_i, l_j) beyond the end: take the longest smoothing length among
  // the fluid particles near the end and the buffer's own, with a spacing to spare.
  double longest = smoothing_length_m;
  const std::size_t n = fluid.size();
  // The end particles whose supports can reach beyond the end: at l/dx <= 3 (the case file's cap) a support of
  // 2 l spans at most 6 spacings, so 8 particles cover it.
  const std::size_t near = std::min<std::size_t>(n, 8);
  for (std::size_t k = 0; k < near; ++k) {
    const std::size_t i = side_ == EndSide::Left ? k : n - 1 - k;
    longest = std::max(longest, fluid.smoothing_length_m[static_cast<Eigen::Index>(i)]);
  }
  for (Eigen::Index k = 0; k < buffer_.smoothing_length_m.size(); ++k)
    longest = std::max(longest, buffer_.smoothing_length_m[k]);
  return Kernel::support_factor * longest + spacing_m;
}

void OpenEndBuffer::update(const EndCondition& condition, const ParticleSet& fluid, const CrossSection& section,
                           const Bathymetry& bathymetry) {
  condition_ = condition;
  if (!(condition.state.depth_m > 0.0)) {  // a dry end that imposes nothing: no buffer
    buffer_.resize(0);
    return;
  }
  const double n = outward_normal(side_);
  const double depth = condition.state.depth_m;
  const double end_area = section.area_m2(depth, end_m_);
  const bool outflow = condition.state.velocity_m_per_s * n > 0.0 && fluid.size() > 0;
  const Eigen::Index end_particle = side_ == EndSide::Left ? 0 : static_cast<Eigen::Index>(fluid.size()) - 1;

  // An outflow's buffer is laid out afresh each step: a lattice continuing from the end particle at the spacing
  // V/A_B that the boundary depth gives its volume, so that the sums see the imposed depth (in SPH the pressure
  // acts through the particle density, not the depth a particle is labelled with). An inflow's buffer moves in
  // with the boundary velocity and is refilled at its outer edge at the spawn volume's spacing.
  const double volume = outflow ? fluid.volume[end_particle] : end_area * spawn_spacing_m_;
  const double spacing = volume / end_area;
  const double layer = layer_depth_m(fluid, spacing, smoothing_ratio_ * spacing);
  if (outflow) buffer_.resize(0);

  // Delete the particles beyond the layer.
  std::vector<bool> beyond(buffer_.size(), false);
  bool any_beyond = false;
  for (std::size_t k = 0; k < buffer_.size(); ++k)
    if (outward_distance(buffer_.position_m[static_cast<Eigen::Index>(k)]) > layer + spacing)
      beyond[k] = any_beyond = true;
  if (any_beyond) buffer_.erase(beyond);

  // Refill outwards from the outermost particle (buffer, else fluid, else the end itself).
  double outermost;
  if (buffer_.size() > 0) {
    outermost = buffer_.position_m[side_ == EndSide::Left ? 0 : buffer_.position_m.size() - 1];
  } else if (fluid.size() > 0) {
    outermost = fluid.position_m[end_particle];
  } else {
    outermost = end_m_ - 0.5 * n * spacing;
  }
  // Never inside the channel: water there would be booked as inflow on the next step (a dry reach next to the
  // end would fill at once). The first new particle then stands half a spacing beyond the end.
  if (outward_distance(outermost + n * spacing) <= 0.0) outermost = end_m_ - 0.5 * n * spacing;
  const std::size_t kept = buffer_.size();
  std::vector<double> spawned;
  while (outward_distance(outermost) < layer) {
    outermost += n * spacing;
    spawned.push_back(outermost);
  }
  buffer_.resize(kept + spawned.size());
  for (std::size_t k = 0; k < spawned.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(kept + k);
    buffer_.position_m[i] = spawned[k];
    buffer_.volume[i] = volume;
    buffer_.smoothing_constant[i] = smoothing_ratio_ * volume;
  }
  buffer_.sort_by_position();

  // The boundary state on every buffer particle.
  for (Eigen::Index i = 0; i < buffer_.position_m.size(); ++i) {
    const double x = buffer_.position_m[i];
    buffer_.velocity_m_per_s[i] = condition.state.velocity_m_per_s;
    buffer_.depth_m[i] = depth;
    buffer_.wetted_area[i] = section.area_m2(depth, x);
    buffer_.smoothing_length_m[i] = buffer_.smoothing_constant[i] / buffer_.wetted_area[i];
    buffer_.grad_h_omega[i] = 1.0;
    buffer_.bed_elevation_m[i] = bathymetry.elevation_m(x);
    buffer_.acceleration_m_per_s2[i] = 0.0;
  }
}

EndState interior_state(const ParticleSet& fluid, EndSide side, double end_position_m, const Kernel& kernel,
                        double supports_inside) {
  const std::size_t n = fluid.size();
  if (n == 0) return {};
  const auto at = [&](std::size_t k) { return static_cast<Eigen::Index>(side == EndSide::Left ? k : n - 1 - k); };
  const double inward = -outward_normal(side);
  const double probe =
      end_position_m + inward * supports_inside * Kernel::support_factor * fluid.smoothing_length_m[at(0)];
  double weight_sum = 0.0, depth_sum = 0.0, velocity_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Index i = at(k);
    const double l = fluid.smoothing_length_m[i];
    const double r = fluid.position_m[i] - probe;
    // Sorted from the end inwards: once a particle is two supports past the probe, no later one reaches it.
    if (inward * r > 2.0 * Kernel::support_factor * l) break;
    const double w = kernel.value(r, l) * fluid.volume[i] / fluid.wetted_area[i];
    weight_sum += w;
    depth_sum += w * fluid.depth_m[i];
    velocity_sum += w * fluid.velocity_m_per_s[i];
  }
  if (!(weight_sum > 0.0)) return {};  // no water within reach of the end: dry
  return {depth_sum / weight_sum, velocity_sum / weight_sum};
}

void OpenEndBuffer::save(CheckpointWriter& checkpoint, const std::string& prefix) const {
  buffer_.save(checkpoint, prefix + "particles.");
  checkpoint.put(prefix + "condition.depth_m", condition_.state.depth_m);
  checkpoint.put(prefix + "condition.velocity_m_per_s", condition_.state.velocity_m_per_s);
  checkpoint.put_integer(prefix + "condition.regime", static_cast<long long>(condition_.regime));
  checkpoint.put_integer(prefix + "condition.critical_limited", condition_.critical_limited ? 1 : 0);
}

void OpenEndBuffer::restore(const CheckpointReader& checkpoint, const std::string& prefix) {
  buffer_.restore(checkpoint, prefix + "particles.");
  condition_.state.depth_m = checkpoint.number(prefix + "condition.depth_m");
  condition_.state.velocity_m_per_s = checkpoint.number(prefix + "condition.velocity_m_per_s");
  condition_.regime = static_cast<EndRegime>(checkpoint.integer(prefix + "condition.regime"));
  condition_.critical_limited = checkpoint.integer(prefix + "condition.critical_limited") != 0;
}

}  // namespace swesph
