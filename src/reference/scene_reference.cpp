#include "reference/scene_reference.hpp"

#include <functional>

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

SceneReference reference_for(const Scene& scene, StepClosure closure) {
  SceneReference ref;
  const InitialSpec& init = scene.initial;
  const double g = scene.gravity_m_per_s2;
  if (init.type == InitialStateType::LakeAtRest) {
    Bathymetry bed(scene.bed);
    ref.solution = std::make_unique<StillWater>(init.surface_elevation_m,
                                                [bed](double x) { return bed.elevation_m(x); });
    return ref;
  }
  // The dam-break solutions are frictionless; with Manning friction the scene has no exact solution.
  if (scene.friction && scene.friction->manning_n > 0.0) return ref;
  if (scene.bed.shape == BedShape::Flat) {
    if (init.downstream_depth_m == 0.0) {
      auto ritter = std::make_unique<RitterDamBreak>(init.upstream_depth_m, init.dam_position_m, g);
      if (scene.channel.left == BoundaryType::Wall) ref.valid_until_s = ritter->valid_until_s(0.0);
      ref.solution = std::move(ritter);
    } else if (init.downstream_depth_m < init.upstream_depth_m) {
      auto stoker = std::make_unique<StokerDamBreak>(init.upstream_depth_m, init.downstream_depth_m,
                                                     init.dam_position_m, g);
      ref.shock_threshold_depth_m = 0.5 * (stoker->intermediate_depth_m() + init.downstream_depth_m);
      ref.solution = std::move(stoker);
    }
  } else if (scene.bed.shape == BedShape::Step && scene.bed.step_position_m == init.dam_position_m &&
             init.downstream_depth_m > 0.0) {
    auto step = std::make_unique<StepDamBreak>(init.upstream_depth_m, init.downstream_depth_m,
                                               scene.bed.step_position_m, scene.bed.step_height_m, closure, g);
    ref.shock_threshold_depth_m = 0.5 * (step->step_intermediate_depth_m() + init.downstream_depth_m);
    ref.solution = std::move(step);
  }
  return ref;
}

}  // namespace swesph
