// Writes the stations file (schema in station_writer.hpp): every argument checked before the file is created,
// the header and the station coordinates at construction, then one record per write_record, synced every
// sync_every records. Also the pieces the flood-envelope file shares with it (station names, placed coordinates,
// the existing-file rule).
#include "output/station_writer.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <system_error>

#include "output/field_catalogue.hpp"

namespace swesph {

namespace {

// The station fields, described as in the profile file (output/field_catalogue.hpp), so that both files read alike.
constexpr std::array<ProfileField, 4> station_fields{ProfileField::WaterDepth, ProfileField::WaterSurfaceElevation,
                                                     ProfileField::Velocity, ProfileField::Discharge};

// Names an extra field may not take: the file's own variables and dimensions.
const std::set<std::string, std::less<>> reserved_names{
    "time",        "station", "name_strlen", "station_name", "chainage",
    "x",           "y",       "lon",         "lat",          "crs",
    "water_depth", "wet",     "velocity",    "discharge",    "water_surface_elevation"};

// Stations are appended one record at a time but read one station at a time (a gauge's hydrograph), so a chunk
// holds many records: about 4096 values, at most 1024 records. Measured with 3 stations and 20000 records synced
// every 100: (1, S) chunks gave a 7.3 MB file in 32 s, these 0.37 MB in 1.3 s; re-writing the partly filled chunk
// at each sync did not grow the file.
std::size_t time_chunk_length_for(std::size_t station_count) {
  return std::clamp<std::size_t>(4096 / std::max<std::size_t>(station_count, 1), 1, 1024);
}

bool is_printable_ascii(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c <= 0x7E; });
}

// CF 1.8 section 2.3: a variable name starts with a letter and holds only letters, digits and underscores.
bool is_cf_variable_name(std::string_view name) {
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name.front())) == 0) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; });
}

// A value netCDF can store in a float variable: NaN (written as _FillValue) or finite within float range. An
// infinite value would be written as garbage with NC_ERANGE reported only after the slice went in.
bool storable_as_float(double value) {
  return std::isnan(value) || std::abs(value) <= static_cast<double>(std::numeric_limits<float>::max());
}

void check_extra_fields(const std::filesystem::path& path, std::span<const ExtraStationField> extra_fields) {
  std::set<std::string, std::less<>> seen;
  for (const ExtraStationField& field : extra_fields) {
    if (!is_cf_variable_name(field.name) || reserved_names.contains(field.name) || !seen.insert(field.name).second) {
      throw OutputError(fmt::format(
          "station file '{}': extra field name '{}' must start with a letter, hold only letters, digits and '_', "
          "and differ from the file's own variables and the other extra fields",
          path.string(), field.name));
    }
    if (field.long_name.empty() || field.units.empty()) {
      throw OutputError(
          fmt::format("station file '{}', variable '{}': an extra field needs a long_name and units "
                      "(\"1\" if dimensionless)",
                      path.string(), field.name));
    }
  }
}

// Checks every argument before anything touches the disk, so a rejected call leaves no file behind.
NetcdfFile create_station_file(const std::filesystem::path& path, std::span<const Station> stations,
                               const PlacedPoints* placement, const DefineCrsVariable& define_crs,
                               const WriterSettings& settings, bool overwrite,
                               std::span<const ExtraStationField> extra_fields) {
  check_stations(path, stations);
  if (placement != nullptr) check_placement(path, *placement, stations.size(), "stations");
  if (define_crs && placement == nullptr) {
    throw OutputError(fmt::format(
        "station file '{}': a CRS was given without station coordinates to refer to it (pass the placement)",
        path.string()));
  }
  if (settings.sync_every < 1) {
    throw OutputError(
        fmt::format("station file '{}': sync_every must be at least 1, not {}", path.string(), settings.sync_every));
  }
  check_extra_fields(path, extra_fields);
  return create_output_file(path, overwrite);
}

void put_field_attributes(NetcdfFile& file, VariableId variable, std::string_view standard_name,
                          std::string_view long_name, std::string_view units, std::string_view cell_methods,
                          std::string_view coordinates, std::string_view grid_mapping) {
  if (!standard_name.empty()) file.put_attribute(variable, "standard_name", ascii_only(standard_name));
  file.put_attribute(variable, "long_name", ascii_only(long_name));
  file.put_attribute(variable, "units", ascii_only(units));
  file.put_attribute(variable, "cell_methods", cell_methods);
  file.put_attribute(variable, "coordinates", coordinates);
  if (!grid_mapping.empty()) file.put_attribute(variable, "grid_mapping", grid_mapping);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Shared building blocks

void check_stations(const std::filesystem::path& path, std::span<const Station> stations) {
  if (stations.empty()) throw OutputError(fmt::format("output file '{}': no stations to write", path.string()));
  std::set<std::string_view> names;
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const Station& station = stations[k];
    // Printable ASCII: the names go into NC_CHAR, which readers decode as ASCII or Latin-1 (data/DESIGN.md
    // section 6), and a NUL would cut the padded name short.
    if (station.name.empty() || !is_printable_ascii(station.name)) {
      throw OutputError(
          fmt::format("output file '{}', variable 'station_name': station {} has name '{}'; names "
                      "must be non-empty printable ASCII",
                      path.string(), k, station.name));
    }
    if (!names.insert(station.name).second) {
      throw OutputError(
          fmt::format("output file '{}', variable 'station_name': two stations are named '{}'; names "
                      "must be unique, they are how a reader selects a station",
                      path.string(), station.name));
    }
    if (!std::isfinite(station.chainage_m)) {
      throw OutputError(fmt::format("output file '{}': station '{}' has chainage {} m; it must be finite",
                                    path.string(), station.name, station.chainage_m));
    }
  }
}

void check_placement(const std::filesystem::path& path, const PlacedPoints& placement, std::size_t point_count,
                     std::string_view points_description) {
  const auto check_column = [&](const std::vector<double>& values, std::string_view column) {
    if (values.size() != point_count) {
      throw OutputError(fmt::format("output file '{}': {} {} values for {} {}", path.string(), values.size(), column,
                                    point_count, points_description));
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!std::isfinite(values[k])) {
        throw OutputError(fmt::format("output file '{}': {} of {} point {} is {}; it must be finite", path.string(),
                                      column, points_description, k, values[k]));
      }
    }
  };
  check_column(placement.x_m, "x");
  check_column(placement.y_m, "y");
  if (!placement.lon_deg.empty() || !placement.lat_deg.empty()) {
    check_column(placement.lon_deg, "longitude");
    check_column(placement.lat_deg, "latitude");
  }
}

PlacedCoordinates define_placed_coordinates(NetcdfFile& file, DimensionId dimension, const PlacedPoints& placement,
                                            std::string_view prefix, std::string_view point_noun,
                                            std::string_view grid_mapping) {
  PlacedCoordinates coordinates;
  const auto define = [&](std::string_view name, const char* standard_name, const std::string& long_name,
                          const char* units, bool projected) {
    // Coordinates carry no _FillValue (CF 1.8 section 2.5.1): every point has a position.
    const VariableId variable = file.define_variable(name, NC_DOUBLE, std::array{dimension});
    file.put_attribute(variable, "standard_name", standard_name);
    file.put_attribute(variable, "long_name", ascii_only(long_name));
    file.put_attribute(variable, "units", units);
    if (projected && !grid_mapping.empty()) file.put_attribute(variable, "grid_mapping", grid_mapping);
    return variable;
  };
  const std::string x_name = fmt::format("{}x", prefix), y_name = fmt::format("{}y", prefix);
  const bool has_crs = !grid_mapping.empty();
  coordinates.x = define(x_name, "projection_x_coordinate",
                         has_crs ? fmt::format("easting of {}", point_noun)
                                 : fmt::format("x of {} in the channel's local frame", point_noun),
                         "m", true);
  coordinates.y = define(y_name, "projection_y_coordinate",
                         has_crs ? fmt::format("northing of {}", point_noun)
                                 : fmt::format("y of {} in the channel's local frame", point_noun),
                         "m", true);
  coordinates.coordinates_attribute = fmt::format("{} {}", x_name, y_name);
  coordinates.has_lon_lat = !placement.lon_deg.empty();
  if (coordinates.has_lon_lat) {
    const std::string lon_name = fmt::format("{}lon", prefix), lat_name = fmt::format("{}lat", prefix);
    coordinates.lon = define(lon_name, "longitude", fmt::format("longitude of {}", point_noun), "degrees_east", false);
    coordinates.lat = define(lat_name, "latitude", fmt::format("latitude of {}", point_noun), "degrees_north", false);
    coordinates.coordinates_attribute = fmt::format("{} {} {}", lon_name, lat_name, coordinates.coordinates_attribute);
  }
  return coordinates;
}

void put_placed_coordinates(NetcdfFile& file, const PlacedCoordinates& coordinates, const PlacedPoints& placement) {
  file.put_values(coordinates.x, placement.x_m);
  file.put_values(coordinates.y, placement.y_m);
  if (coordinates.has_lon_lat) {
    file.put_values(coordinates.lon, placement.lon_deg);
    file.put_values(coordinates.lat, placement.lat_deg);
  }
}

std::size_t longest_station_name(std::span<const Station> stations) {
  std::size_t longest = 1;  // a zero-length dimension would make the variable empty
  for (const Station& station : stations) longest = std::max(longest, station.name.size());
  return longest;
}

VariableId define_station_names(NetcdfFile& file, std::string_view variable_name, DimensionId station_dimension,
                                DimensionId name_length_dimension, bool timeseries_id) {
  const VariableId names =
      file.define_variable(variable_name, NC_CHAR, std::array{station_dimension, name_length_dimension});
  file.put_attribute(names, "long_name", "station name");
  if (timeseries_id) file.put_attribute(names, "cf_role", "timeseries_id");
  // netCDF's _Encoding convention: xarray then decodes the names to str rather than bytes, so that
  // sel(station_name="gauge A") works. The names are ASCII, a subset of UTF-8.
  file.put_attribute(names, "_Encoding", "utf-8");
  return names;
}

void put_station_names(NetcdfFile& file, VariableId variable, std::span<const Station> stations,
                       std::size_t name_length) {
  std::vector<std::string> names;
  names.reserve(stations.size());
  for (const Station& station : stations) names.push_back(station.name);
  file.put_strings(variable, names, name_length);
}

std::string variable_name(const NetcdfFile& file, VariableId variable) {
  char name[NC_MAX_NAME + 1] = {};
  const int status = nc_inq_varname(file.ncid(), variable.value, name);
  if (status != NC_NOERR) {
    throw OutputError(fmt::format("netCDF error in file '{}', variable id {}, while looking up its name: {}",
                                  file.path().string(), variable.value, nc_strerror(status)));
  }
  return name;
}

// ---------------------------------------------------------------------------------------------------------------
// StationWriter

StationWriter::StationWriter(const std::filesystem::path& path, std::span<const Station> stations,
                             const PlacedPoints* placement, const DefineCrsVariable& define_crs,
                             const OutputMetadata& metadata, const WriterSettings& settings, bool overwrite,
                             std::span<const ExtraStationField> extra_fields)
    : file_(create_station_file(path, stations, placement, define_crs, settings, overwrite, extra_fields)),
      settings_(settings),
      station_count_(stations.size()),
      time_chunk_length_(time_chunk_length_for(stations.size())) {
  try {
    define_header(stations, placement, define_crs, metadata, extra_fields);
    file_.sync();  // a run killed before its first record still leaves a readable header
  } catch (...) {
    discard_new_file(file_, path);
    throw;
  }
}

StationWriter::StationWriter(const std::filesystem::path& path, std::span<const Station> stations,
                             const OutputMetadata& metadata, const WriterSettings& settings,
                             std::span<const ExtraStationField> extra_fields, const ResumePoint& resume)
    : file_(NetcdfFile::open(path, NetcdfFile::OpenMode::ReadWrite)),
      settings_(settings),
      station_count_(stations.size()),
      time_chunk_length_(time_chunk_length_for(stations.size())) {
  check_resume_point(file_, resume);
  time_variable_ = file_.variable("time");
  for (const ProfileField station_field : station_fields)
    field_variables_.push_back(file_.variable(describe_field(station_field, metadata.per_unit_width).name));
  wet_variable_ = file_.variable("wet");
  for (const ExtraStationField& field : extra_fields) {
    extra_variables_.push_back(file_.variable(field.name));
    extra_names_.push_back(field.name);
  }
  records_written_ = resume.records;
  last_time_s_ = resume.last_time_s;
}

void StationWriter::define_header(std::span<const Station> stations, const PlacedPoints* placement,
                                  const DefineCrsVariable& define_crs, const OutputMetadata& metadata,
                                  std::span<const ExtraStationField> extra_fields) {
  const DimensionId time_dimension = file_.define_dimension("time", NetcdfFile::unlimited);
  const DimensionId station_dimension = file_.define_dimension("station", station_count_);
  const std::size_t name_length = longest_station_name(stations);
  const DimensionId name_length_dimension = file_.define_dimension("name_strlen", name_length);

  const VariableId names = define_station_names(file_, "station_name", station_dimension, name_length_dimension,
                                                /*timeseries_id=*/true);

  const VariableId chainage = file_.define_variable("chainage", NC_DOUBLE, std::array{station_dimension});
  file_.put_attribute(chainage, "long_name", "distance along channel centreline from upstream boundary");
  file_.put_attribute(chainage, "units", "m");

  const std::string grid_mapping = define_crs ? variable_name(file_, define_crs(file_)) : std::string();
  PlacedCoordinates placed;
  std::string coordinates = "time chainage station_name";
  if (placement != nullptr) {
    placed = define_placed_coordinates(file_, station_dimension, *placement, "", "station", grid_mapping);
    coordinates += " " + placed.coordinates_attribute;
  }

  time_variable_ = file_.define_variable("time", NC_DOUBLE, std::array{time_dimension});
  file_.define_chunking(time_variable_, std::array{time_chunk_length_});
  file_.put_attribute(time_variable_, "standard_name", "time");
  file_.put_attribute(time_variable_, "long_name", "time");
  file_.put_attribute(time_variable_, "units", ascii_only(metadata.time_units));
  file_.put_attribute(time_variable_, "calendar", "standard");
  file_.put_attribute(time_variable_, "axis", "T");

  const std::array record_dimensions{time_dimension, station_dimension};
  const std::array record_chunk{time_chunk_length_, station_count_};
  field_variables_.clear();
  WriterSettings exact = settings_;  // elevations are never quantised to significant digits
  exact.significant_digits = 0;
  for (const ProfileField station_field : station_fields) {
    const FieldDescription field = describe_field(station_field, metadata.per_unit_width);
    const VariableId variable =
        define_float_field(file_, field.name, record_dimensions, record_chunk, field.elevation ? exact : settings_);
    put_field_attributes(file_, variable, field.standard_name, field.long_name, field.units, field.cell_methods,
                         coordinates, grid_mapping);
    if (!field.comment.empty()) file_.put_attribute(variable, "comment", field.comment);
    field_variables_.push_back(variable);
  }

  wet_variable_ = define_wet_flag(file_, record_dimensions, record_chunk, settings_);
  file_.put_attribute(wet_variable_, "cell_methods", "time: point");
  file_.put_attribute(wet_variable_, "coordinates", coordinates);
  if (!grid_mapping.empty()) file_.put_attribute(wet_variable_, "grid_mapping", grid_mapping);

  extra_variables_.clear();
  extra_names_.clear();
  for (const ExtraStationField& field : extra_fields) {
    const VariableId variable = define_float_field(file_, field.name, record_dimensions, record_chunk, settings_);
    put_field_attributes(file_, variable, field.standard_name, field.long_name, field.units, "time: point", coordinates,
                         grid_mapping);
    extra_variables_.push_back(variable);
    extra_names_.push_back(field.name);
  }

  const std::string scene = metadata.scene_name.empty() ? std::string("unnamed scene") : metadata.scene_name;
  write_global_attributes(file_, metadata, fmt::format("swesph 1D SPH shallow-water station time series: {}", scene),
                          "CF-1.8", "timeSeries");
  file_.put_attribute(global_attributes, "comment",
                      "Particle quantities interpolated at the stations' chainage with the run's SPH kernel, as in "
                      "the profile file; dry stations have water_depth 0 and other fields _FillValue");

  file_.end_definitions();
  put_station_names(file_, names, stations, name_length);
  std::vector<double> station_chainage;
  for (const Station& station : stations) station_chainage.push_back(station.chainage_m);
  file_.put_values(chainage, station_chainage);
  if (placement != nullptr) put_placed_coordinates(file_, placed, *placement);
}

void StationWriter::check_record(double time_s, const ProfileFields& at_stations,
                                 std::span<const std::vector<double>> extra_values) const {
  const auto check_values = [&](std::span<const double> values, std::string_view variable) {
    if (values.size() != station_count_) {
      throw OutputError(fmt::format("station file '{}', variable '{}': record has {} values, the file has {} stations",
                                    file_.path().string(), variable, values.size(), station_count_));
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!storable_as_float(values[k])) {
        throw OutputError(
            fmt::format("station file '{}', variable '{}': value {} at station {} is not finite (NaN "
                        "is written as missing)",
                        file_.path().string(), variable, values[k], k));
      }
    }
  };
  for (const ProfileField station_field : station_fields) {
    const FieldDescription field = describe_field(station_field, false);
    check_values(at_stations.*field.values, field.name);
  }

  if (at_stations.wet.size() != station_count_) {
    throw OutputError(fmt::format("station file '{}', variable 'wet': record has {} values, the file has {} stations",
                                  file_.path().string(), at_stations.wet.size(), station_count_));
  }
  for (std::size_t k = 0; k < station_count_; ++k) {
    if (at_stations.wet[k] != 0 && at_stations.wet[k] != 1) {
      throw OutputError(fmt::format("station file '{}', variable 'wet': flag {} at station {} is neither 0 nor 1",
                                    file_.path().string(), static_cast<int>(at_stations.wet[k]), k));
    }
  }

  if (extra_values.size() != extra_variables_.size()) {
    throw OutputError(fmt::format("station file '{}': record has {} extra fields, the file has {}",
                                  file_.path().string(), extra_values.size(), extra_variables_.size()));
  }
  for (std::size_t e = 0; e < extra_values.size(); ++e) check_values(extra_values[e], extra_names_[e]);

  if (!std::isfinite(time_s) || (records_written_ > 0 && !(time_s > last_time_s_))) {
    throw OutputError(fmt::format(
        "station file '{}', variable 'time': record time {} s must be finite and after the previous record's {} s",
        file_.path().string(), time_s, last_time_s_));
  }
}

void StationWriter::write_record(double time_s, const ProfileFields& at_stations,
                                 std::span<const std::vector<double>> extra_values) {
  check_record(time_s, at_stations, extra_values);
  const std::array<std::size_t, 1> time_start{records_written_};
  const std::array<std::size_t, 1> time_count{1};
  const std::array<std::size_t, 2> start{records_written_, 0};
  const std::array<std::size_t, 2> count{1, station_count_};

  // Time first: if a kill lands mid-record, the partial record has a valid time and fill-valued fields.
  file_.put_slice(time_variable_, time_start, time_count, std::span<const double>(&time_s, 1));
  for (std::size_t k = 0; k < station_fields.size(); ++k) {
    const FieldDescription field = describe_field(station_fields[k], false);
    file_.put_slice(field_variables_[k], start, count, with_fill_values(at_stations.*field.values));
  }
  file_.put_slice(wet_variable_, start, count, at_stations.wet);
  for (std::size_t e = 0; e < extra_values.size(); ++e) {
    file_.put_slice(extra_variables_[e], start, count, with_fill_values(extra_values[e]));
  }
  ++records_written_;
  last_time_s_ = time_s;
  // Without a sync nothing written survives a killed run (data/DESIGN.md section 6); sync_every > 1 trades the
  // last few records for fewer flushes when records are frequent.
  if (records_written_ % static_cast<std::size_t>(settings_.sync_every) == 0) file_.sync();
}

}  // namespace swesph
