// Placing output points on the channel's centreline (see channel_placement.hpp).
#include "output/channel_placement.hpp"

namespace swesph {

ChannelPlacement::ChannelPlacement(const Scene& scene) {
  if (!scene.centreline) return;
  centreline_.emplace(scene.centreline->x_m, scene.centreline->y_m);
  crs_ = describe_crs(scene.centreline->crs);
  to_lon_lat_.emplace(scene.centreline->crs);
  scale_ = centreline_->length_m() / scene.channel.length_m;
}

PlacedPoints ChannelPlacement::place(std::span<const double> chainage_m) const {
  PlacedPoints points;
  for (const double s : chainage_m) {
    if (!centreline_) {
      points.x_m.push_back(s);
      points.y_m.push_back(0.0);
      continue;
    }
    const auto [x, y] = centreline_->point_at(s * scale_);
    const auto [lon, lat] = to_lon_lat_->lon_lat(x, y);
    points.x_m.push_back(x);
    points.y_m.push_back(y);
    points.lon_deg.push_back(lon);
    points.lat_deg.push_back(lat);
  }
  return points;
}

}  // namespace swesph
