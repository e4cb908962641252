// The flood envelope: per point, the worst the flood got over a run (maximum depth and when, maximum speed,
// maximum surface elevation) and when it arrived (the first time the depth reached a threshold), accumulated
// from the samples it is given (the output times), and its file, written once at the end of a run:
//   dims:  chainage (N), nv (2), and if stations are given: station (S), name_strlen
//   vars:  time (scalar, the last sample) with time_bounds(nv) [first sample, last sample]
//          chainage(chainage); x, y, lon, lat (chainage) if the nodes are placed; crs if a CRS is given
//          max_water_depth, max_speed, max_water_surface_elevation (chainage) float, cell_methods "time: maximum"
//          time_of_max_water_depth, arrival_time (chainage) double, in metadata.time_units, _FillValue where the
//          point stayed dry / never reached the threshold
//          with stations: station_name(station, name_strlen), station_chainage(station), station_x, station_y,
//          station_lon, station_lat (station) if placed, and station_<field> (station) for each field above
// Conventions "CF-1.8", no featureType (it is not a discrete sampling geometry). The file is not appendable, so it
// is written whole to "<path>.partial" and renamed onto path: a reader never sees half of it, and a failed write
// leaves nothing behind.
#pragma once
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "output/georeference.hpp"
#include "output/output_metadata.hpp"
#include "output/profile_interpolation.hpp"
#include "output/station_writer.hpp"

namespace swesph {

class CheckpointWriter;
class CheckpointReader;

class FloodEnvelope {
 public:
  // points: how many points each sample has. arrival_depth_m: the depth (m) at which the flood counts as arrived;
  // positive and finite (a zero threshold would count every dry point as arrived), else std::invalid_argument.
  FloodEnvelope(std::size_t points, double arrival_depth_m);

  // Takes one sample: time_s finite and after the previous sample's; water depth, surface elevation and velocity
  // one entry per point (NaN where dry, as interpolate_profile gives them). Throws std::invalid_argument otherwise,
  // without taking the sample. Maxima are over the samples only: a peak between two samples is missed.
  void add(double time_s, const ProfileFields& fields);

  std::size_t points() const { return max_water_depth_m_.size(); }
  double arrival_depth_m() const { return arrival_depth_m_; }
  std::size_t samples() const { return samples_; }
  double first_sample_time_s() const { return first_sample_time_s_; }  // NaN before the first sample
  double last_sample_time_s() const { return last_sample_time_s_; }    // NaN before the first sample

  // Per point; NaN before the first sample.
  const std::vector<double>& max_water_depth_m() const { return max_water_depth_m_; }
  // The first sample time at which max_water_depth_m was reached; NaN where the depth stayed 0.
  const std::vector<double>& time_of_max_water_depth_s() const { return time_of_max_water_depth_s_; }
  // max |velocity| over the wet samples; NaN where never wet.
  const std::vector<double>& max_speed_m_per_s() const { return max_speed_m_per_s_; }
  // NaN where never wet.
  const std::vector<double>& max_water_surface_elevation_m() const { return max_water_surface_elevation_m_; }
  // The first sample time at which depth >= arrival_depth_m; NaN where it never did.
  const std::vector<double>& arrival_time_s() const { return arrival_time_s_; }

  // Everything taken so far, under prefix (checkpoint_file.hpp), and back.
  void save(CheckpointWriter& checkpoint, const std::string& prefix) const;
  void restore(const CheckpointReader& checkpoint, const std::string& prefix);

 private:
  double arrival_depth_m_;
  std::size_t samples_ = 0;
  double first_sample_time_s_, last_sample_time_s_;
  std::vector<double> max_water_depth_m_, time_of_max_water_depth_s_, max_speed_m_per_s_,
      max_water_surface_elevation_m_, arrival_time_s_;
};

// Where the envelope's points are on the Earth; all optional.
struct EnvelopePlacement {
  const PlacedPoints* nodes = nullptr;     // x/y (and lon/lat) of the chainage points; nullptr: none written
  const PlacedPoints* stations = nullptr;  // of the stations, in station order; nullptr: none written
  DefineCrsVariable define_crs;            // empty: no CRS; else needs nodes or stations placed
};

// Writes the envelope file (schema above). chainage_m: the points of at_nodes, finite and strictly increasing.
// stations and at_stations: both empty/nullptr, or one envelope point per station. Both envelopes must hold at
// least one sample. Everything is checked first (OutputError); if path exists and overwrite is false, throws
// OutputError naming the file and --overwrite, before anything is written. A stale "<path>.partial" from a killed
// run is replaced; on any failure the partial file is removed and path is left as it was.
void write_envelope_file(const std::filesystem::path& path, std::span<const double> chainage_m,
                         const FloodEnvelope& at_nodes, std::span<const Station> stations,
                         const FloodEnvelope* at_stations, const EnvelopePlacement& placement,
                         const OutputMetadata& metadata, const WriterSettings& settings, bool overwrite);

}  // namespace swesph
