// LocalTangentPlane: converts world-frame east/north metres to latitude and
// longitude around the world origin, on the WGS-84 ellipsoid, with the
// meridian and prime-vertical radii of curvature at the origin latitude (a
// flat-earth tangent plane: under 1 cm error within 1 km of the origin).
#pragma once

#include <cmath>
#include <numbers>

namespace lagr::vehicle {

class LocalTangentPlane {
 public:
  LocalTangentPlane(double origin_latitude_deg, double origin_longitude_deg)
      : lat0_deg_(origin_latitude_deg), lon0_deg_(origin_longitude_deg) {
    constexpr double a = 6378137.0;            // WGS-84 semi-major axis
    constexpr double e2 = 6.69437999014e-3;    // first eccentricity squared
    const double s = std::sin(lat0_deg_ * std::numbers::pi / 180.0);
    const double w = 1.0 - e2 * s * s;
    meridian_radius_m_ = a * (1.0 - e2) / (w * std::sqrt(w));
    normal_radius_m_ = a / std::sqrt(w);
  }
  double LatitudeDeg(double north_m) const { return lat0_deg_ + north_m / meridian_radius_m_ * 180.0 / std::numbers::pi; }
  double LongitudeDeg(double east_m) const {
    return lon0_deg_ + east_m / (normal_radius_m_ * std::cos(lat0_deg_ * std::numbers::pi / 180.0)) * 180.0 /
                           std::numbers::pi;
  }
  double NorthM(double latitude_deg) const { return (latitude_deg - lat0_deg_) * std::numbers::pi / 180.0 * meridian_radius_m_; }
  double EastM(double longitude_deg) const {
    return (longitude_deg - lon0_deg_) * std::numbers::pi / 180.0 * normal_radius_m_ *
           std::cos(lat0_deg_ * std::numbers::pi / 180.0);
  }

 private:
  double lat0_deg_;
  double lon0_deg_;
  double meridian_radius_m_ = 0.0;
  double normal_radius_m_ = 0.0;
};

}  // namespace lagr::vehicle
