// Where points along the channel lie, for the output files: on the case's centreline, chainage scaled onto the
// polyline's length (which the case reader has checked to agree with channel.length within 0.1 %), with lon/lat
// from PROJ; or, without a centreline, on a local straight line (x = chainage, y = 0) with no CRS.
#pragma once
#include <optional>
#include <span>

#include "output/georeference.hpp"
#include "scene/scene.hpp"

namespace swesph {

class ChannelPlacement {
 public:
  explicit ChannelPlacement(const Scene& scene);

  PlacedPoints place(std::span<const double> chainage_m) const;
  const std::optional<Centreline>& centreline() const { return centreline_; }
  const std::optional<CoordinateReferenceSystem>& crs() const { return crs_; }

 private:
  std::optional<Centreline> centreline_;
  std::optional<CoordinateReferenceSystem> crs_;
  std::optional<GeographicTransform> to_lon_lat_;
  double scale_ = 1.0;  // polyline length / channel length
};

}  // namespace swesph
