// The output fields' descriptions (see field_catalogue.hpp).
#include "output/field_catalogue.hpp"

namespace swesph {

FieldDescription describe_field(ProfileField field, bool per_unit_width) {
  switch (field) {
    case ProfileField::WaterDepth:
      return {"water_depth", "sea_floor_depth_below_sea_surface", "water depth", "m", "time: point", "",
              false,         &ProfileFields::water_depth_m};
    case ProfileField::WaterSurfaceElevation:
      return {"water_surface_elevation",
              "water_surface_height_above_reference_datum",
              "water surface elevation",
              "m",
              "time: point",
              "above the case's datum (bed elevations are measured from it)",
              true,
              &ProfileFields::water_surface_elevation_m};
    case ProfileField::Velocity:
      // CF has no name for a velocity along a channel; DESIGN section 6 takes the x component, with the comment.
      return {
          "velocity", "sea_water_x_velocity",          "depth-averaged velocity along the channel",
          "m s-1",    "time: point depth: mean",       "positive downstream (in the direction of increasing chainage)",
          false,      &ProfileFields::velocity_m_per_s};
    case ProfileField::Discharge:
      if (per_unit_width)
        return {"discharge",
                "",
                "discharge per metre of width",
                "m2 s-1",
                "time: point",
                "unit-width channel: volume flux per metre of width",
                false,
                &ProfileFields::discharge_m3_per_s};
      return {"discharge", "water_volume_transport_in_river_channel", "discharge", "m3 s-1", "time: point", "",
              false,       &ProfileFields::discharge_m3_per_s};
    case ProfileField::FroudeNumber:
      return {"froude_number",
              "",
              "Froude number |u| / sqrt(g d)",
              "1",
              "time: point",
              "above 1 supercritical, below 1 subcritical",
              false,
              &ProfileFields::froude_number};
    case ProfileField::Wet:
      break;
  }
  return {"wet", "", "wet/dry state", "1", "", "", false, nullptr};
}

}  // namespace swesph
