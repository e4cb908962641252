// The profile file: one netCDF-4 file per run holding the fields interpolated onto fixed chainage points,
// one record per output time (data/DESIGN.md section 6, data/channel_profiles.cdl).
//   dims:  time (unlimited), chainage (N)
//   vars:  time(time), chainage(chainage), mesh1d_node_z(chainage),
//          water_depth, water_surface_elevation, velocity, discharge, wet (time, chainage),
//          water_volume, cumulative_inflow_volume, cumulative_outflow_volume (time): the volume ledger;
//          steady_water_depth, steady_velocity, steady_discharge (chainage): steady-window means, if steady
// Every record is followed by nc_sync, so a killed run keeps every record it wrote.
// The UGRID 1D mesh, the centreline geometry and the crs variable are a later issue: they will be defined in the
// constructor from new, defaulted Metadata members, so that callers of this interface do not change.
#pragma once
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "output/netcdf_file.hpp"
#include "output/profile_interpolation.hpp"

namespace swesph {

// The volume ledger at a record, m^3 (m^2 per unit width): water in the channel, and what has crossed the
// open ends since t = 0, so that initial + inflow - outflow = volume can be checked from the file.
struct VolumeRecord {
  double volume = 0.0, cumulative_inflow = 0.0, cumulative_outflow = 0.0;
};

class ProfileWriter {
 public:
  // Free text, stored as ASCII global attributes (non-ASCII characters become '?').
  struct Metadata {
    std::string title;             // empty: a generic title naming the scene
    std::string source_case_file;  // path of the case file; empty for the embedded default scene
    std::string scene_name;
    std::string history;  // empty: one line with the creation time (UTC) and the swesph version
  };

  // Creates the file and writes its header. chainage_m: the output points (m), strictly increasing.
  // If path exists and overwrite is false, throws OutputError without touching the file.
  ProfileWriter(const std::filesystem::path& path, std::span<const double> chainage_m, const Metadata& metadata,
                bool overwrite);

  // Appends one record and syncs it to disk. time_s: seconds since the scene start, strictly increasing.
  // Every field must have one value per chainage point; NaN values are written as _FillValue.
  void write_record(double time_s, const ProfileFields& fields, const VolumeRecord& volumes = {});

  // The steady profile: means over the run's last steady window [start_s, end_s] of depth, velocity and discharge
  // at every chainage point, written once, as steady_water_depth, steady_velocity, steady_discharge (chainage) with
  // cell_methods "steady_time: mean" over a scalar steady_time coordinate with bounds (CF 1.8 section 7.3).
  void write_steady_means(std::span<const double> depth_m, std::span<const double> velocity_m_per_s,
                          std::span<const double> discharge_m3_per_s, double start_s, double end_s);

  std::size_t records_written() const { return records_written_; }

  // Closes the file and reports a failed close (the destructor closes too, but silently).
  void close() { file_.close(); }

 private:
  void define_dimensions_and_coordinates(std::span<const double> chainage_m);
  void define_field_variables();
  void define_global_attributes(const Metadata& metadata);
  void check_record(double time_s, const ProfileFields& fields) const;

  NetcdfFile file_;
  std::size_t chainage_count_ = 0;
  DimensionId time_dimension_;
  DimensionId chainage_dimension_;
  VariableId time_variable_;
  VariableId chainage_variable_;
  VariableId bed_variable_;
  std::vector<VariableId> record_variables_;  // one per entry of the field table in profile_writer.cpp
  VariableId wet_variable_;
  std::vector<VariableId> volume_variables_;     // water_volume, cumulative_inflow_volume, cumulative_outflow_volume
  std::vector<double> written_bed_elevation_m_;  // the time-independent bed, as written with the first record
  std::size_t records_written_ = 0;
  double last_time_s_ = 0.0;
};

}  // namespace swesph
