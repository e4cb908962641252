// Accumulates the flood envelope from samples and writes its file (schema in flood_envelope.hpp) whole, through a
// temporary "<path>.partial" renamed onto path, so that the file is either complete or absent.
#include "output/flood_envelope.hpp"

#include <fcntl.h>  // AT_FDCWD
#include <fmt/format.h>
#include <netcdf.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>  // renameat2, RENAME_NOREPLACE (glibc >= 2.28)
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

#include "output/checkpoint_file.hpp"

namespace swesph {

namespace {

constexpr double not_yet = std::numeric_limits<double>::quiet_NaN();

// Time variables are double (a float second count loses whole seconds after 194 days) with the schema's fill.
constexpr double time_fill_value = static_cast<double>(field_fill_value);

// One envelope variable and the FloodEnvelope accessor it is written from.
struct EnvelopeField {
  const char* name;
  const char* standard_name;  // "": none
  const char* long_name;
  const char* units;         // nullptr: a time, in the metadata's time units
  const char* cell_methods;  // nullptr: none
  const char* comment;       // nullptr: none (arrival_time's comment names the threshold, so it is made per file)
  const std::vector<double>& (FloodEnvelope::*values)() const;
};

const std::array<EnvelopeField, 5> envelope_fields{{
    {"max_water_depth", "sea_floor_depth_below_sea_surface", "maximum water depth", "m", "time: maximum",
     "0 where the point stayed dry", &FloodEnvelope::max_water_depth_m},
    {"time_of_max_water_depth", "", "time of the maximum water depth", nullptr, nullptr,
     "the first sample time at which max_water_depth was reached; _FillValue where the point stayed dry",
     &FloodEnvelope::time_of_max_water_depth_s},
    {"max_speed", "sea_water_speed", "maximum depth-averaged speed along the channel", "m s-1", "time: maximum",
     "maximum of |velocity| over the samples at which the point was wet, in either direction",
     &FloodEnvelope::max_speed_m_per_s},
    {"max_water_surface_elevation", "water_surface_height_above_reference_datum", "maximum water surface elevation",
     "m", "time: maximum", "_FillValue where the point stayed dry", &FloodEnvelope::max_water_surface_elevation_m},
    {"arrival_time", "", "flood arrival time", nullptr, nullptr, nullptr, &FloodEnvelope::arrival_time_s},
}};

void check_envelope_points(const std::filesystem::path& path, const FloodEnvelope& envelope, std::size_t points,
                           std::string_view what) {
  if (envelope.points() != points) {
    throw OutputError(fmt::format("envelope file '{}': the {} envelope has {} points for {} {}", path.string(), what,
                                  envelope.points(), points, what));
  }
  if (envelope.samples() == 0) {
    throw OutputError(fmt::format("envelope file '{}': the {} envelope holds no samples", path.string(), what));
  }
}

void check_envelope_arguments(const std::filesystem::path& path, std::span<const double> chainage_m,
                              const FloodEnvelope& at_nodes, std::span<const Station> stations,
                              const FloodEnvelope* at_stations, const EnvelopePlacement& placement) {
  if (chainage_m.empty()) throw OutputError(fmt::format("envelope file '{}': no chainage points", path.string()));
  for (std::size_t i = 0; i < chainage_m.size(); ++i) {
    // A coordinate variable must be monotonic (CF 1.8 section 1.3), and xarray's sel needs it so.
    if (!std::isfinite(chainage_m[i]) || (i > 0 && !(chainage_m[i] > chainage_m[i - 1]))) {
      throw OutputError(fmt::format(
          "envelope file '{}', variable 'chainage': chainage must be finite and strictly increasing, but point {} "
          "is {} m",
          path.string(), i, chainage_m[i]));
    }
  }
  check_envelope_points(path, at_nodes, chainage_m.size(), "chainage");
  if (stations.empty() != (at_stations == nullptr)) {
    throw OutputError(
        fmt::format("envelope file '{}': stations and their envelope must be given together", path.string()));
  }
  if (!stations.empty()) {
    check_stations(path, stations);
    check_envelope_points(path, *at_stations, stations.size(), "station");
  }
  if (placement.nodes != nullptr) check_placement(path, *placement.nodes, chainage_m.size(), "chainage points");
  if (placement.stations != nullptr) {
    if (stations.empty()) {
      throw OutputError(fmt::format("envelope file '{}': station placement given without stations", path.string()));
    }
    check_placement(path, *placement.stations, stations.size(), "stations");
  }
  if (placement.define_crs && placement.nodes == nullptr && placement.stations == nullptr) {
    throw OutputError(fmt::format(
        "envelope file '{}': a CRS was given without node or station coordinates to refer to it", path.string()));
  }
}

std::vector<double> nan_replaced_by(const std::vector<double>& values, double fill) {
  std::vector<double> filled(values);
  for (double& value : filled) {
    if (std::isnan(value)) value = fill;
  }
  return filled;
}

// The envelope variables over one dimension, named <prefix><field name> (define mode).
std::vector<VariableId> define_envelope_fields(NetcdfFile& file, std::string_view prefix, DimensionId dimension,
                                               const FloodEnvelope& envelope, const OutputMetadata& metadata,
                                               const WriterSettings& settings, std::string_view coordinates,
                                               std::string_view grid_mapping) {
  std::vector<VariableId> variables;
  for (const EnvelopeField& field : envelope_fields) {
    const std::string name = fmt::format("{}{}", prefix, field.name);
    VariableId variable;
    if (field.units != nullptr) {
      // Elevations are never quantised to significant digits (3 digits would store 250.37 m as 250 m).
      WriterSettings field_settings = settings;
      if (name.find("elevation") != std::string::npos) field_settings.significant_digits = 0;
      variable = define_float_field(file, name, std::array{dimension}, {}, field_settings);
      file.put_attribute(variable, "units", field.units);
    } else {
      // Times stay exact (no quantisation) and carry the time units, so that readers decode them to dates.
      variable = file.define_variable(name, NC_DOUBLE, std::array{dimension});
      file.define_fill_value(variable, time_fill_value);
      file.put_attribute(variable, "units", ascii_only(metadata.time_units));
      file.put_attribute(variable, "calendar", "standard");
    }
    if (*field.standard_name != '\0') file.put_attribute(variable, "standard_name", field.standard_name);
    file.put_attribute(variable, "long_name", field.long_name);
    if (field.cell_methods != nullptr) file.put_attribute(variable, "cell_methods", field.cell_methods);
    if (field.comment != nullptr) {
      file.put_attribute(variable, "comment", field.comment);
    } else {  // arrival_time
      file.put_attribute(variable, "comment",
                         fmt::format("the first sample time at which the water depth reached {} m (the arrival "
                                     "threshold); _FillValue where it never did",
                                     envelope.arrival_depth_m()));
      file.put_attribute(variable, "arrival_depth_threshold", std::array{envelope.arrival_depth_m()});
    }
    file.put_attribute(variable, "coordinates", coordinates);
    if (!grid_mapping.empty()) file.put_attribute(variable, "grid_mapping", grid_mapping);
    variables.push_back(variable);
  }
  return variables;
}

void put_envelope_fields(NetcdfFile& file, const std::vector<VariableId>& variables, const FloodEnvelope& envelope) {
  for (std::size_t k = 0; k < envelope_fields.size(); ++k) {
    const EnvelopeField& field = envelope_fields[k];
    const double fill = field.units != nullptr ? static_cast<double>(field_fill_value) : time_fill_value;
    file.put_values(variables[k], nan_replaced_by((envelope.*field.values)(), fill));
  }
}

void write_envelope_contents(NetcdfFile& file, std::span<const double> chainage_m, const FloodEnvelope& at_nodes,
                             std::span<const Station> stations, const FloodEnvelope* at_stations,
                             const EnvelopePlacement& placement, const OutputMetadata& metadata,
                             const WriterSettings& settings) {
  const DimensionId chainage_dimension = file.define_dimension("chainage", chainage_m.size());
  const DimensionId bounds_dimension = file.define_dimension("nv", 2);

  // A scalar time coordinate with bounds says over which window the maxima were taken (CF 1.8 section 7.3.1).
  const VariableId time = file.define_variable("time", NC_DOUBLE, std::span<const DimensionId>{});
  file.put_attribute(time, "standard_name", "time");
  file.put_attribute(time, "long_name", "time of the last sample of the envelope");
  file.put_attribute(time, "units", ascii_only(metadata.time_units));
  file.put_attribute(time, "calendar", "standard");
  file.put_attribute(time, "bounds", "time_bounds");
  const VariableId time_bounds = file.define_variable("time_bounds", NC_DOUBLE, std::array{bounds_dimension});

  const VariableId chainage = file.define_variable("chainage", NC_DOUBLE, std::array{chainage_dimension});
  file.put_attribute(chainage, "long_name", "distance along channel centreline from upstream boundary");
  file.put_attribute(chainage, "units", "m");

  const std::string grid_mapping =
      placement.define_crs ? variable_name(file, placement.define_crs(file)) : std::string();

  PlacedCoordinates node_coordinates;
  std::string node_coordinates_attribute = "time";
  if (placement.nodes != nullptr) {
    node_coordinates =
        define_placed_coordinates(file, chainage_dimension, *placement.nodes, "", "output node", grid_mapping);
    node_coordinates_attribute += " " + node_coordinates.coordinates_attribute;
  }
  const std::vector<VariableId> node_fields =
      define_envelope_fields(file, "", chainage_dimension, at_nodes, metadata, settings, node_coordinates_attribute,
                             placement.nodes != nullptr ? std::string_view(grid_mapping) : std::string_view());

  VariableId station_names, station_chainage;
  PlacedCoordinates station_coordinates;
  std::vector<VariableId> station_fields;
  std::size_t name_length = 0;
  if (!stations.empty()) {
    const DimensionId station_dimension = file.define_dimension("station", stations.size());
    name_length = longest_station_name(stations);
    const DimensionId name_length_dimension = file.define_dimension("name_strlen", name_length);
    station_names = define_station_names(file, "station_name", station_dimension, name_length_dimension,
                                         /*timeseries_id=*/false);
    station_chainage = file.define_variable("station_chainage", NC_DOUBLE, std::array{station_dimension});
    file.put_attribute(station_chainage, "long_name",
                       "station distance along channel centreline from upstream boundary");
    file.put_attribute(station_chainage, "units", "m");
    std::string station_coordinates_attribute = "time station_chainage station_name";
    if (placement.stations != nullptr) {
      station_coordinates =
          define_placed_coordinates(file, station_dimension, *placement.stations, "station_", "station", grid_mapping);
      station_coordinates_attribute += " " + station_coordinates.coordinates_attribute;
    }
    station_fields = define_envelope_fields(
        file, "station_", station_dimension, *at_stations, metadata, settings, station_coordinates_attribute,
        placement.stations != nullptr ? std::string_view(grid_mapping) : std::string_view());
  }

  const std::string scene = metadata.scene_name.empty() ? std::string("unnamed scene") : metadata.scene_name;
  write_global_attributes(file, metadata, fmt::format("swesph 1D SPH shallow-water flood envelope: {}", scene),
                          "CF-1.8");
  file.put_attribute(
      global_attributes, "comment",
      fmt::format("Flood envelope over {} samples from {} s to {} s: the output times, not every solver step, so a "
                  "peak between two samples is missed. Arrival: the first sample with water depth >= {} m.",
                  at_nodes.samples(), at_nodes.first_sample_time_s(), at_nodes.last_sample_time_s(),
                  at_nodes.arrival_depth_m()));

  file.end_definitions();
  const double last_sample_time_s = at_nodes.last_sample_time_s();
  file.put_values(time, std::span<const double>(&last_sample_time_s, 1));
  file.put_values(time_bounds, std::array{at_nodes.first_sample_time_s(), last_sample_time_s});
  file.put_values(chainage, chainage_m);
  if (placement.nodes != nullptr) put_placed_coordinates(file, node_coordinates, *placement.nodes);
  put_envelope_fields(file, node_fields, at_nodes);
  if (!stations.empty()) {
    put_station_names(file, station_names, stations, name_length);
    std::vector<double> station_chainage_m;
    for (const Station& station : stations) station_chainage_m.push_back(station.chainage_m);
    file.put_values(station_chainage, station_chainage_m);
    if (placement.stations != nullptr) put_placed_coordinates(file, station_coordinates, *placement.stations);
    put_envelope_fields(file, station_fields, *at_stations);
  }
}

// Renames the finished partial file onto path. Without overwrite, RENAME_NOREPLACE makes "never replace an
// existing file" atomic, as NC_NOCLOBBER does for the appendable writers; a file system that lacks it gets a
// check and a plain rename.
void move_into_place(const std::filesystem::path& partial, const std::filesystem::path& path, bool overwrite) {
  if (!overwrite) {
    if (::renameat2(AT_FDCWD, partial.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0) return;
    const int error = errno;
    if (error == EEXIST) {
      refuse_existing_output(path, false);  // throws: path appeared while the envelope was written
    } else if (error != EINVAL && error != ENOSYS) {
      throw OutputError(fmt::format("envelope file '{}': could not rename '{}' onto it: {}", path.string(),
                                    partial.string(), std::strerror(error)));
    }
    refuse_existing_output(path, false);
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) {
    throw OutputError(fmt::format("envelope file '{}': could not rename '{}' onto it: {}", path.string(),
                                  partial.string(), error.message()));
  }
}

}  // namespace

FloodEnvelope::FloodEnvelope(std::size_t points, double arrival_depth_m)
    : arrival_depth_m_(arrival_depth_m),
      first_sample_time_s_(not_yet),
      last_sample_time_s_(not_yet),
      max_water_depth_m_(points, not_yet),
      time_of_max_water_depth_s_(points, not_yet),
      max_speed_m_per_s_(points, not_yet),
      max_water_surface_elevation_m_(points, not_yet),
      arrival_time_s_(points, not_yet) {
  if (!std::isfinite(arrival_depth_m) || !(arrival_depth_m > 0.0)) {
    throw std::invalid_argument(
        fmt::format("FloodEnvelope: the arrival depth must be positive and finite, not {} m", arrival_depth_m));
  }
}

void FloodEnvelope::save(CheckpointWriter& checkpoint, const std::string& prefix) const {
  checkpoint.put_integer(prefix + "samples", static_cast<long long>(samples_));
  checkpoint.put(prefix + "first_sample_time_s", first_sample_time_s_);
  checkpoint.put(prefix + "last_sample_time_s", last_sample_time_s_);
  checkpoint.put(prefix + "max_water_depth_m", max_water_depth_m_);
  checkpoint.put(prefix + "time_of_max_water_depth_s", time_of_max_water_depth_s_);
  checkpoint.put(prefix + "max_speed_m_per_s", max_speed_m_per_s_);
  checkpoint.put(prefix + "max_water_surface_elevation_m", max_water_surface_elevation_m_);
  checkpoint.put(prefix + "arrival_time_s", arrival_time_s_);
}

void FloodEnvelope::restore(const CheckpointReader& checkpoint, const std::string& prefix) {
  const auto load = [&](const char* name, std::vector<double>& values) {
    const std::vector<double>& saved = checkpoint.array(prefix + name);
    if (saved.size() != values.size())
      throw CheckpointError(fmt::format("checkpoint '{}': {}{} has {} points, the run {}", checkpoint.path().string(),
                                        prefix, name, saved.size(), values.size()));
    values = saved;
  };
  samples_ = static_cast<std::size_t>(checkpoint.integer(prefix + "samples"));
  first_sample_time_s_ = checkpoint.number(prefix + "first_sample_time_s");
  last_sample_time_s_ = checkpoint.number(prefix + "last_sample_time_s");
  load("max_water_depth_m", max_water_depth_m_);
  load("time_of_max_water_depth_s", time_of_max_water_depth_s_);
  load("max_speed_m_per_s", max_speed_m_per_s_);
  load("max_water_surface_elevation_m", max_water_surface_elevation_m_);
  load("arrival_time_s", arrival_time_s_);
}

void FloodEnvelope::add(double time_s, const ProfileFields& fields) {
  const std::size_t n = points();
  for (const auto& [column, name] : {std::pair{&fields.water_depth_m, "water depth"},
                                     std::pair{&fields.water_surface_elevation_m, "water surface elevation"},
                                     std::pair{&fields.velocity_m_per_s, "velocity"}}) {
    if (column->size() != n) {
      throw std::invalid_argument(
          fmt::format("FloodEnvelope::add: {} has {} values for {} points", name, column->size(), n));
    }
  }
  // Strictly increasing times make "first time" well defined: a repeated sample cannot move an arrival earlier.
  if (!std::isfinite(time_s) || (samples_ > 0 && !(time_s > last_sample_time_s_))) {
    throw std::invalid_argument(
        fmt::format("FloodEnvelope::add: sample time {} s must be finite and after the previous sample's {} s", time_s,
                    last_sample_time_s_));
  }

  // A NaN compares false, so `!(old >= new)` takes the first value and then every strictly larger one: the time
  // kept is the first time the maximum was reached.
  const auto raise_to = [](double& maximum, double value) {
    if (std::isnan(value) || maximum >= value) return false;
    maximum = value;
    return true;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double depth_m = fields.water_depth_m[i];
    // A dry point's depth 0 sets the maximum to 0 but no time of it: "when was it deepest" has no answer there.
    if (raise_to(max_water_depth_m_[i], depth_m) && depth_m > 0.0) time_of_max_water_depth_s_[i] = time_s;
    raise_to(max_speed_m_per_s_[i], std::abs(fields.velocity_m_per_s[i]));
    raise_to(max_water_surface_elevation_m_[i], fields.water_surface_elevation_m[i]);
    if (std::isnan(arrival_time_s_[i]) && depth_m >= arrival_depth_m_) arrival_time_s_[i] = time_s;
  }
  if (samples_ == 0) first_sample_time_s_ = time_s;
  last_sample_time_s_ = time_s;
  ++samples_;
}

void write_envelope_file(const std::filesystem::path& path, std::span<const double> chainage_m,
                         const FloodEnvelope& at_nodes, std::span<const Station> stations,
                         const FloodEnvelope* at_stations, const EnvelopePlacement& placement,
                         const OutputMetadata& metadata, const WriterSettings& settings, bool overwrite) {
  check_envelope_arguments(path, chainage_m, at_nodes, stations, at_stations, placement);
  refuse_existing_output(path, overwrite);

  std::filesystem::path partial = path;
  partial += ".partial";
  std::error_code ignored;
  // A partial file is only ever ours, left by a killed run; removing it (not writing through it) also drops a
  // symlink of that name instead of following it.
  std::filesystem::remove(partial, ignored);
  try {
    NetcdfFile file = NetcdfFile::create(partial, NetcdfFile::CreateMode::FailIfExists);
    write_envelope_contents(file, chainage_m, at_nodes, stations, at_stations, placement, metadata, settings);
    file.close();  // reports a failed final flush, which the destructor would swallow
    move_into_place(partial, path, overwrite);
  } catch (...) {
    // The try block's NetcdfFile is already closed here: locals are destroyed before the handler runs.
    std::filesystem::remove(partial, ignored);
    throw;
  }
}

}  // namespace swesph
