// Initial particles from the scene's initial water profile.
//   equal_volume spacing: every particle holds the same volume, so the spacing is proportional to
//     1/A(x) (1/depth in a prismatic channel); this avoids a depth spike at a dam-break contact and a
//     4-10x smaller time step;
//   uniform spacing: equal spacing, V_i = A(x_i) dx.
// Each particle's smoothing constant is C_i = smoothing_ratio * V_i, so l_i = C_i / A_i is
// smoothing_ratio times its local spacing V_i / A_i.
#pragma once
#include <functional>

#include "core/particle_set.hpp"
#include "physics/cross_section.hpp"
#include "scene/scene.hpp"

namespace swesph {

// Target depth of the initial state at x (m), 0 where dry.
std::function<double(double)> initial_depth_profile(const Scene& scene, const std::function<double(double)>& bed);

// Places scene.particles.count particles over the wet part of the channel.
ParticleSet place_particles(const Scene& scene, const CrossSection& section,
                            const std::function<double(double)>& target_depth,
                            const std::function<double(double)>& bed);

}  // namespace swesph
