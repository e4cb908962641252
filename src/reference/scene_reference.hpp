// Which analytic solution, if any, a scene can be compared with:
//   dam break, flat bed, wet downstream -> Stoker;  dry downstream -> Ritter;
//   dam break up a bed step             -> the step Riemann solution (energy closure; momentum reported);
//   lake at rest                         -> still water (friction or not: nothing moves);
//   open ends with constant values (steady flows; compared at the final record only):
//     bed step                           -> the steady step (energy closure; inflow depth from the energy balance)
//     parabolic bump                     -> Bernoulli with critical control and the Rankine-Hugoniot shock
//     flat, Manning, supercritical inflow and a tailwater -> the frictional jump (gradually-varied flow)
//     flat, frictionless, a supercritical reach against its Belanger conjugate -> the stationary jump.
// Dam breaks with Manning friction have none.
// valid_until_s is when the exact solution stops applying: the first wave reaching a wall it ignores.
#pragma once
#include <limits>
#include <memory>

#include "reference/reference_solution.hpp"
#include "scene/scene.hpp"

namespace swesph {

struct SceneReference {
  std::unique_ptr<ReferenceSolution> solution;  // null: no reference for this scene
  double valid_until_s = std::numeric_limits<double>::infinity();
  double shock_threshold_depth_m = 0.0;  // > 0 where a shock position is reported
  bool rising_shock = false;             // a standing shock or jump (depth rises downstream), not a bore
  bool steady = false;                   // a steady solution: compare the final record only
  double shock_position_m(double t_s) const;
};

SceneReference reference_for(const Scene& scene, StepClosure closure = StepClosure::Energy);

}  // namespace swesph
