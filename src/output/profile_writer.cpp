// Writes the profile file (schema in profile_writer.hpp and data/DESIGN.md section 6): header at construction, then one
// synced record per write_record. Field variables are float: 7 significant digits resolve 1 um of a 10 m depth and
// 0.1 mm of a 1000 m surface elevation, and halve the file against double.
#include "output/profile_writer.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <netcdf.h>

#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <system_error>

namespace swesph {

namespace {

#ifdef SWESPH_VERSION
constexpr const char* swesph_version_text = "swesph " SWESPH_VERSION;
#else
constexpr const char* swesph_version_text = "swesph";
#endif

// Dry nodes and other missing values; the value of data/channel_profiles.cdl, far outside any physical field.
constexpr float field_fill_value = -9999.0f;
// data/DESIGN.md section 6 asks for deflate level 1-4; 2 is most of level 4's gain at a fraction of its cost.
constexpr int deflate_level = 2;

// One (time, chainage) float field of the file and the ProfileFields column it is written from.
struct RecordField {
  const char* name;
  const char* standard_name;
  const char* long_name;
  const char* units;
  const char* cell_methods;
  const char* comment;  // nullptr: none
  std::vector<double> ProfileFields::*values;
};

// Names and standard names from data/DESIGN.md section 6 (checked against the CF standard name table v83). When the
// UGRID mesh is added, the `mesh`, `location` and `coordinates` attributes go on every entry here.
const std::array<RecordField, 4> record_fields{{
    {"water_depth", "sea_floor_depth_below_sea_surface", "water depth", "m", "time: point", nullptr,
     &ProfileFields::water_depth_m},
    {"water_surface_elevation", "water_surface_height_above_reference_datum", "water surface elevation", "m",
     "time: point", nullptr, &ProfileFields::water_surface_elevation_m},
    {"velocity", "sea_water_x_velocity", "depth-averaged velocity along the channel", "m s-1",
     "time: point depth: mean", "positive downstream (in the direction of increasing chainage)",
     &ProfileFields::velocity_m_per_s},
    {"discharge", "water_volume_transport_in_river_channel", "discharge", "m3 s-1", "time: point", nullptr,
     &ProfileFields::discharge_m3_per_s},
}};

// Checks the arguments before anything touches the disk, so a rejected call leaves no half-written file.
NetcdfFile create_profile_file(const std::filesystem::path& path, std::span<const double> chainage_m, bool overwrite) {
  if (chainage_m.empty()) {
    throw OutputError(fmt::format("profile file '{}': no chainage points to write", path.string()));
  }
  for (std::size_t i = 1; i < chainage_m.size(); ++i) {
    if (!(chainage_m[i] > chainage_m[i - 1])) {  // a coordinate must be monotonic for xarray's sel
      throw OutputError(fmt::format(
          "profile file '{}', variable 'chainage': chainage must be strictly increasing, but point {} is {} m "
          "after {} m",
          path.string(), i, chainage_m[i], chainage_m[i - 1]));
    }
  }
  std::error_code error;
  // symlink_status: a dangling symlink is an existing entry that nc_create would follow and write through.
  const bool exists = std::filesystem::exists(std::filesystem::symlink_status(path, error));
  if (exists && !overwrite) {
    throw OutputError(fmt::format(
        "output file '{}' already exists; pass --overwrite to replace it, or choose another -o path", path.string()));
  }
  // Even when not overwriting, NC_NOCLOBBER keeps a file created between the check and the create intact.
  return NetcdfFile::create(path, overwrite ? NetcdfFile::CreateMode::Overwrite : NetcdfFile::CreateMode::FailIfExists);
}

std::string utc_timestamp_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", utc);
}

// Missing values (NaN) become the fill value; netCDF converts the doubles to the float variable and reports
// NC_ERANGE for an infinite or out-of-range value, so a blown-up run fails loudly instead of writing garbage.
std::vector<double> with_fill_values(const std::vector<double>& values) {
  std::vector<double> filled(values);
  for (double& value : filled) {
    if (std::isnan(value)) value = static_cast<double>(field_fill_value);
  }
  return filled;
}

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

ProfileWriter::ProfileWriter(const std::filesystem::path& path, std::span<const double> chainage_m,
                             const Metadata& metadata, bool overwrite)
    : file_(create_profile_file(path, chainage_m, overwrite)), chainage_count_(chainage_m.size()) {
  define_dimensions_and_coordinates(chainage_m);
  define_field_variables();
  define_global_attributes(metadata);
  file_.end_definitions();
  file_.put_values(chainage_variable_, chainage_m);
  file_.sync();  // a run killed before its first record still leaves a readable header
}

void ProfileWriter::define_dimensions_and_coordinates(std::span<const double> chainage_m) {
  time_dimension_ = file_.define_dimension("time", NetcdfFile::unlimited);
  chainage_dimension_ = file_.define_dimension("chainage", chainage_m.size());

  // The scene has no calendar start yet, so time 0 of the run is mapped to the Unix epoch: decoded times are
  // then 1970-01-01 plus the simulated time. When scenes gain a start date it goes here (data/DESIGN.md:
  // "seconds since <scene start>").
  time_variable_ = file_.define_variable("time", NC_DOUBLE, std::array{time_dimension_});
  file_.put_attribute(time_variable_, "standard_name", "time");
  file_.put_attribute(time_variable_, "long_name", "time");
  file_.put_attribute(time_variable_, "axis", "T");
  file_.put_attribute(time_variable_, "units", "seconds since 1970-01-01 00:00:00");
  file_.put_attribute(time_variable_, "calendar", "standard");

  // Coordinates carry no _FillValue (CF) and chainage no axis attribute: it is a distance along a curved
  // centreline, not an X axis (data/DESIGN.md section 6).
  chainage_variable_ = file_.define_variable("chainage", NC_DOUBLE, std::array{chainage_dimension_});
  file_.put_attribute(chainage_variable_, "long_name", "distance along channel centreline from upstream boundary");
  file_.put_attribute(chainage_variable_, "units", "m");
}

void ProfileWriter::define_field_variables() {
  const std::array<std::size_t, 2> record_chunk{1, chainage_count_};  // one chunk per record: appends stay cheap
  const std::array record_dimensions{time_dimension_, chainage_dimension_};

  // The bed does not change during a run (the Exner bed update is off), so it is stored once, over chainage.
  bed_variable_ = file_.define_variable("mesh1d_node_z", NC_FLOAT, std::array{chainage_dimension_});
  file_.define_fill_value(bed_variable_, field_fill_value);
  file_.put_attribute(bed_variable_, "standard_name", "ground_level_altitude");
  file_.put_attribute(bed_variable_, "long_name", "channel bed elevation");
  file_.put_attribute(bed_variable_, "units", "m");
  file_.put_attribute(bed_variable_, "positive", "up");

  record_variables_.clear();
  for (const RecordField& field : record_fields) {
    const VariableId variable = file_.define_variable(field.name, NC_FLOAT, record_dimensions);
    file_.define_chunking(variable, record_chunk);
    file_.define_compression(variable, /*shuffle=*/true, deflate_level);
    file_.define_fill_value(variable, field_fill_value);
    file_.put_attribute(variable, "standard_name", field.standard_name);
    file_.put_attribute(variable, "long_name", field.long_name);
    file_.put_attribute(variable, "units", field.units);
    file_.put_attribute(variable, "cell_methods", field.cell_methods);
    if (field.comment != nullptr) file_.put_attribute(variable, "comment", field.comment);
    record_variables_.push_back(variable);
  }

  // No _FillValue on the flag: every node is either wet or dry, and a fill attribute would make xarray decode
  // the flag to float with NaN. CF gives it no standard name; units "1" marks it dimensionless.
  wet_variable_ = file_.define_variable("wet", NC_BYTE, record_dimensions);
  file_.define_chunking(wet_variable_, record_chunk);
  file_.define_compression(wet_variable_, /*shuffle=*/true, deflate_level);
  file_.put_attribute(wet_variable_, "long_name", "wet/dry state");
  file_.put_attribute(wet_variable_, "units", "1");
  file_.put_attribute(wet_variable_, "flag_values", std::array<signed char, 2>{0, 1});
  file_.put_attribute(wet_variable_, "flag_meanings", "dry wet");

  // The volume ledger, in double: it closes to round-off, and float would hide that.
  volume_variables_.clear();
  const std::array<std::pair<const char*, const char*>, 3> ledger{
      {{"water_volume", "volume of water in the channel"},
       {"cumulative_inflow_volume", "volume that entered through the open ends since the start"},
       {"cumulative_outflow_volume", "volume that left through the open ends since the start"}}};
  for (const auto& [name, long_name] : ledger) {
    const VariableId variable = file_.define_variable(name, NC_DOUBLE, std::array{time_dimension_});
    file_.put_attribute(variable, "long_name", long_name);
    file_.put_attribute(variable, "units", "m3");
    file_.put_attribute(variable, "comment", "m2 (per metre of width) for a unit-width channel");
    volume_variables_.push_back(variable);
  }
}

void ProfileWriter::define_global_attributes(const Metadata& metadata) {
  const std::string scene = metadata.scene_name.empty() ? std::string("unnamed scene") : metadata.scene_name;
  const std::string case_file =
      metadata.source_case_file.empty() ? std::string("embedded default scene") : metadata.source_case_file;
  const std::string title =
      metadata.title.empty() ? fmt::format("swesph 1D SPH shallow-water profiles: {}", scene) : metadata.title;
  const std::string history = metadata.history.empty()
                                  ? fmt::format("{} {}: profile output of scene '{}' from {}", utc_timestamp_now(),
                                                swesph_version_text, scene, case_file)
                                  : metadata.history;

  // "CF-1.8" alone until the UGRID mesh is written; then "CF-1.8 UGRID-1.0" (not CF-1.11: GDAL 3.6 misreads it).
  file_.put_attribute(global_attributes, "Conventions", "CF-1.8");
  file_.put_attribute(global_attributes, "title", ascii_only(title));
  file_.put_attribute(global_attributes, "source",
                      ascii_only(fmt::format("{}; case file: {}", swesph_version_text, case_file)));
  file_.put_attribute(global_attributes, "history", ascii_only(history));
  file_.put_attribute(global_attributes, "references",
                      "SPH shallow water: Vacondio et al., J. Hydraul. Eng. 138(6), 2012; "
                      "CF conventions 1.8: https://cfconventions.org");
  file_.put_attribute(
      global_attributes, "comment",
      "Particle quantities interpolated onto fixed chainage nodes with the run's SPH kernel: depth by "
      "summation, velocity and discharge (the particles' volume flux) Shepard-normalised; dry nodes have depth 0 "
      "and other fields _FillValue");
  file_.put_attribute(global_attributes, "scene_name", ascii_only(scene));
}

void ProfileWriter::check_record(double time_s, const ProfileFields& fields) const {
  const auto check_length = [&](std::size_t length, const char* variable) {
    if (length != chainage_count_) {
      throw OutputError(
          fmt::format("profile file '{}', variable '{}': record has {} values, the file has {} "
                      "chainage points",
                      file_.path().string(), variable, length, chainage_count_));
    }
  };
  for (const RecordField& field : record_fields) check_length((fields.*field.values).size(), field.name);
  check_length(fields.bed_elevation_m.size(), "mesh1d_node_z");
  check_length(fields.wet.size(), "wet");

  if (!std::isfinite(time_s) || (records_written_ > 0 && !(time_s > last_time_s_))) {
    throw OutputError(
        fmt::format("profile file '{}', variable 'time': record time {} s must be finite and after "
                    "the previous record's {} s",
                    file_.path().string(), time_s, last_time_s_));
  }
  if (records_written_ > 0) {
    for (std::size_t i = 0; i < chainage_count_; ++i) {
      if (!same_value(fields.bed_elevation_m[i], written_bed_elevation_m_[i])) {
        throw OutputError(fmt::format(
            "profile file '{}', variable 'mesh1d_node_z': bed elevation at point {} changed from {} m to {} m, "
            "but this writer stores a time-independent bed (a moving bed needs a (time, chainage) variable)",
            file_.path().string(), i, written_bed_elevation_m_[i], fields.bed_elevation_m[i]));
      }
    }
  }
}

void ProfileWriter::write_steady_means(std::span<const double> depth_m, std::span<const double> velocity_m_per_s,
                                       std::span<const double> discharge_m3_per_s, double start_s, double end_s) {
  for (const auto field : {depth_m, velocity_m_per_s, discharge_m3_per_s}) {
    if (field.size() != chainage_count_)
      throw std::invalid_argument(
          fmt::format("write_steady_means: {} values for {} chainage points", field.size(), chainage_count_));
  }
  file_.redefine();
  const DimensionId bounds_dimension = file_.define_dimension("nv", 2);
  const VariableId time = file_.define_variable("steady_time", NC_DOUBLE, std::span<const DimensionId>{});
  file_.put_attribute(time, "standard_name", "time");
  file_.put_attribute(time, "long_name", "time of the steady window (its end)");
  file_.put_attribute(time, "units", "seconds since 1970-01-01 00:00:00");
  file_.put_attribute(time, "calendar", "standard");
  file_.put_attribute(time, "bounds", "steady_time_bounds");
  const VariableId bounds = file_.define_variable("steady_time_bounds", NC_DOUBLE, std::array{bounds_dimension});
  struct Mean {
    const char* name;
    const char* standard_name;
    const char* long_name;
    const char* units;
    std::span<const double> values;
  };
  const std::array<Mean, 3> means{{
      {"steady_water_depth", "sea_floor_depth_below_sea_surface", "water depth, mean over the steady window", "m",
       depth_m},
      {"steady_velocity", "sea_water_x_velocity", "depth-averaged velocity, mean over the steady window", "m s-1",
       velocity_m_per_s},
      {"steady_discharge", "water_volume_transport_in_river_channel", "discharge, mean over the steady window",
       "m3 s-1", discharge_m3_per_s},
  }};
  std::vector<VariableId> variables;
  for (const Mean& mean : means) {
    const VariableId variable = file_.define_variable(mean.name, NC_FLOAT, std::array{chainage_dimension_});
    file_.define_fill_value(variable, field_fill_value);
    file_.put_attribute(variable, "standard_name", mean.standard_name);
    file_.put_attribute(variable, "long_name", mean.long_name);
    file_.put_attribute(variable, "units", mean.units);
    file_.put_attribute(variable, "coordinates", "steady_time");
    file_.put_attribute(variable, "cell_methods", "steady_time: mean");
    variables.push_back(variable);
  }
  file_.end_definitions();
  file_.put_values(time, std::span<const double>(&end_s, 1));
  file_.put_values(bounds, std::array{start_s, end_s});
  for (std::size_t k = 0; k < means.size(); ++k)
    file_.put_values(variables[k],
                     with_fill_values(std::vector<double>(means[k].values.begin(), means[k].values.end())));
  file_.sync();
}

void ProfileWriter::write_record(double time_s, const ProfileFields& fields, const VolumeRecord& volumes) {
  check_record(time_s, fields);
  const std::array<std::size_t, 1> time_start{records_written_};
  const std::array<std::size_t, 1> time_count{1};
  const std::array<std::size_t, 2> start{records_written_, 0};
  const std::array<std::size_t, 2> count{1, chainage_count_};

  // Time first: if a kill lands mid-record, the partial record has a valid time and fill-valued (NaN) fields.
  file_.put_slice(time_variable_, time_start, time_count, std::span<const double>(&time_s, 1));
  if (records_written_ == 0) {
    file_.put_values(bed_variable_, with_fill_values(fields.bed_elevation_m));
    written_bed_elevation_m_ = fields.bed_elevation_m;
  }
  for (std::size_t k = 0; k < record_fields.size(); ++k) {
    file_.put_slice(record_variables_[k], start, count, with_fill_values(fields.*record_fields[k].values));
  }
  file_.put_slice(wet_variable_, start, count, fields.wet);
  const std::array ledger{volumes.volume, volumes.cumulative_inflow, volumes.cumulative_outflow};
  for (std::size_t k = 0; k < ledger.size(); ++k)
    file_.put_slice(volume_variables_[k], time_start, time_count, std::span<const double>(&ledger[k], 1));
  file_.sync();  // without it, nothing written survives a killed run (data/DESIGN.md section 6)

  ++records_written_;
  last_time_s_ = time_s;
}

}  // namespace swesph
