#include "reference/scene_reference.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "physics/bathymetry.hpp"
#include "reference/ritter_dam_break.hpp"
#include "reference/step_dam_break.hpp"
#include "reference/still_water.hpp"
#include "reference/stoker_dam_break.hpp"

namespace swesph {

double SceneReference::shock_position_m(double t_s) const {
  if (const auto* stoker = dynamic_cast<const StokerDamBreak*>(solution.get())) return stoker->shock_position_m(t_s);
  if (const auto* step = dynamic_cast<const StepDamBreak*>(solution.get())) return step->shock_position_m(t_s);
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

// The exact dam-break solutions ignore the channel ends; they hold until the first wave reaches a wall
// (the rarefaction head moving upstream at sqrt(g d_upstream), the shock or front moving downstream). An
// open end lets the wave leave, so it sets no limit.
double wall_limit(const Scene& scene, double to_left_end_s, double to_right_end_s) {
  double limit = std::numeric_limits<double>::infinity();
  if (scene.channel.left == BoundaryType::Wall) limit = std::min(limit, to_left_end_s);
  if (scene.channel.right == BoundaryType::Wall) limit = std::min(limit, to_right_end_s);
  return limit;
}

}  // namespace

SceneReference reference_for(const Scene& scene, StepClosure closure) {
  SceneReference ref;
  const double length = scene.channel.length_m;
  const InitialSpec& init = scene.initial;
  const double g = scene.gravity_m_per_s2;
  if (init.type == InitialStateType::LakeAtRest) {
    Bathymetry bed(scene.bed);
    ref.solution =
        std::make_unique<StillWater>(init.surface_elevation_m, [bed](double x) { return bed.elevation_m(x); });
    return ref;
  }
  // The dam-break solutions are frictionless; with Manning friction the scene has no exact solution.
  if (scene.friction && scene.friction->manning_n > 0.0) return ref;
  if (scene.bed.shape == BedShape::Flat) {
    if (init.downstream_depth_m == 0.0) {
      auto ritter = std::make_unique<RitterDamBreak>(init.upstream_depth_m, init.dam_position_m, g);
      ref.valid_until_s = wall_limit(scene, init.dam_position_m / std::sqrt(g * init.upstream_depth_m),
                                     (length - init.dam_position_m) / (2.0 * std::sqrt(g * init.upstream_depth_m)));
      ref.solution = std::move(ritter);
    } else if (init.downstream_depth_m < init.upstream_depth_m) {
      auto stoker =
          std::make_unique<StokerDamBreak>(init.upstream_depth_m, init.downstream_depth_m, init.dam_position_m, g);
      ref.shock_threshold_depth_m = 0.5 * (stoker->intermediate_depth_m() + init.downstream_depth_m);
      ref.valid_until_s = wall_limit(scene, init.dam_position_m / std::sqrt(g * init.upstream_depth_m),
                                     (length - init.dam_position_m) / stoker->shock_speed_m_per_s());
      ref.solution = std::move(stoker);
    }
  } else if (scene.bed.shape == BedShape::Step && scene.bed.step_position_m == init.dam_position_m &&
             scene.bed.step_height_m > 0.0 && init.downstream_depth_m > 0.0) {
    std::unique_ptr<StepDamBreak> step;
    try {
      step = std::make_unique<StepDamBreak>(init.upstream_depth_m, init.downstream_depth_m, scene.bed.step_position_m,
                                            scene.bed.step_height_m, closure, g);
    } catch (const std::invalid_argument&) {
      return ref;  // a wave structure the solution does not cover (e.g. supercritical flow on the step)
    }
    ref.shock_threshold_depth_m = 0.5 * (step->step_intermediate_depth_m() + init.downstream_depth_m);
    ref.valid_until_s = wall_limit(scene, init.dam_position_m / std::sqrt(g * init.upstream_depth_m),
                                   (length - init.dam_position_m) / step->shock_speed_m_per_s());
    ref.solution = std::move(step);
  }
  return ref;
}

}  // namespace swesph
