// The fields the output files share (profile, stations), described once: variable name, CF standard name, long
// name, units, cell methods, and the ProfileFields column each is written from. Units follow the section: a
// unit-width channel's discharge is m2 s-1 (per metre of width), and then has no CF standard name (CF's
// water_volume_transport_in_river_channel is m3 s-1).
// Standard names from data/DESIGN.md section 6, checked against the CF table v83
// (data/cf_standard_names_v83_used.csv; tests/regression/output_readers_test.cpp checks every file against it).
#pragma once
#include <string>
#include <vector>

#include "output/profile_interpolation.hpp"
#include "scene/scene.hpp"

namespace swesph {

struct FieldDescription {
  std::string name, standard_name, long_name, units, cell_methods, comment;  // empty: none
  bool elevation = false;  // an elevation above the datum: never quantised to significant digits (250.37 m -> 250)
  std::vector<double> ProfileFields::*values = nullptr;  // nullptr for the byte flag `wet`
};

FieldDescription describe_field(ProfileField field, bool per_unit_width);

// Volumes: m3, or m2 (per metre of width) for a unit-width channel.
inline const char* volume_units(bool per_unit_width) { return per_unit_width ? "m2" : "m3"; }

}  // namespace swesph
