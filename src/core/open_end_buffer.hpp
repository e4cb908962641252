// Buffer particles beyond an open end (Vacondio et al., J. Hydraul. Eng. 138(6) 2012).
//
// A layer of particles outside the channel, at least one kernel support deep, carries the boundary state
// (physics/open_boundary.hpp) into the sums: each has the boundary depth and velocity and moves with that
// velocity; it is not integrated. At an inflow, a buffer particle that crosses into the channel becomes fluid and
// new buffer particles are spawned at the outer edge, one spacing s beyond the outermost, each holding the volume
// V = A_B s of the boundary depth at that moment, so the inflow delivers V u_B / s = A_B u_B, the imposed
// discharge, without gaps or clumps (s is the end particle's initial spacing). At an outflow, a fluid particle
// that leaves is booked and removed, and the buffer is laid out afresh each step as a lattice continuing from the
// end particle at the spacing V / A_B of the boundary depth: the sums see the imposed depth, and the junction has
// neither gap nor clump. Every crossing of the end is counted with its volume.
#pragma once
#include <functional>

#include "core/particle_set.hpp"
#include "physics/bathymetry.hpp"
#include "physics/cross_section.hpp"
#include "physics/kernel.hpp"
#include "physics/open_boundary.hpp"

namespace swesph {

struct EndCrossings {
  double inflow_volume = 0.0, outflow_volume = 0.0;  // m^3 (m^2 per unit width)
  long long particles_in = 0, particles_out = 0;
};

class OpenEndBuffer {
 public:
  // spawn_spacing_m: the spacing of new inflow buffer particles; smoothing_ratio: l = ratio V / A.
  OpenEndBuffer(EndSide side, double end_position_m, double spawn_spacing_m, double smoothing_ratio);

  EndSide side() const { return side_; }
  double end_position_m() const { return end_m_; }
  const ParticleSet& particles() const { return buffer_; }
  const EndCondition& condition() const { return condition_; }

  void drift(double dt_s);  // move with the boundary velocity
  // Move particles across the end: buffer particles now inside the channel are appended to `fluid` (in the
  // order they entered; the caller sorts), fluid particles now outside join the buffer. Books both.
  // before_leaving (if set) sees the fluid flags of the particles leaving, before they are removed. Returns the
  // number of particles that entered: the last ones of `fluid`.
  std::size_t exchange(ParticleSet& fluid, EndCrossings& crossings,
                       const std::function<void(const std::vector<bool>&)>& before_leaving = {});
  // Give every buffer particle the boundary condition, delete those beyond the layer, refill the outer edge.
  void update(const EndCondition& condition, const ParticleSet& fluid, const CrossSection& section,
              const Bathymetry& bathymetry);

  // The buffer particles and the condition they carry, under prefix (output/checkpoint_file.hpp), and back.
  void save(CheckpointWriter& checkpoint, const std::string& prefix) const;
  void restore(const CheckpointReader& checkpoint, const std::string& prefix);

 private:
  double outward_distance(double x) const { return outward_normal(side_) * (x - end_m_); }
  double layer_depth_m(const ParticleSet& fluid, double spacing_m, double smoothing_length_m) const;

  EndSide side_;
  double end_m_;
  double spawn_spacing_m_;
  double smoothing_ratio_;
  EndCondition condition_;
  ParticleSet buffer_;  // ascending position
};

// The flow just inside an end: Shepard average of the particles' depth and velocity `supports_inside` kernel
// supports (of 2 l of the end particle) inside it, each particle weighted by its footprint V/A and its own kernel.
// Depth 0 (dry) when no particle reaches that point.
EndState interior_state(const ParticleSet& fluid, EndSide side, double end_position_m, const Kernel& kernel,
                        double supports_inside = 1.0);

}  // namespace swesph
