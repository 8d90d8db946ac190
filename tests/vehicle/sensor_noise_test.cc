// Noise statistics of the GPS and INS models against their configured sigmas
// (within 10 % over long runs), and the tangent-plane conversion.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "vehicle/model/gps_sensor.h"
#include "vehicle/model/imu_sensor.h"
#include "vehicle/model/local_tangent_plane.h"

namespace lagr::vehicle {
namespace {

struct Stats {
  double mean = 0.0;
  double stddev = 0.0;
};
Stats Compute(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.stddev += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(v.size() - 1));
  return s;
}

const LocalTangentPlane kPlane(39.1357, -77.2165);

// East errors of n fixes at `rate_hz` of a robot standing at (3, 4).
std::vector<double> GpsEastErrors(const GpsConfig& c, int n, uint64_t seed) {
  GpsSensor gps(c, kPlane, seed);
  std::vector<double> e;
  for (int i = 0; i < n; ++i) {
    const GpsFix f = gps.Sample(i / c.rate_hz, Eigen::Vector2d(3, 4));
    if (f.valid) e.push_back(f.east_m - 3.0);
  }
  return e;
}

TEST(SensorNoiseTest, GpsWhiteNoiseMatchesSigma) {
  GpsConfig c;
  c.white_sigma_m = 0.3;
  c.bias_sigma_m = 0.0;
  const Stats s = Compute(GpsEastErrors(c, 20000, 7));
  EXPECT_NEAR(s.stddev, c.white_sigma_m, 0.1 * c.white_sigma_m) << "mean " << s.mean;
  EXPECT_NEAR(s.mean, 0.0, 0.02);
}

TEST(SensorNoiseTest, GpsBiasWandersWithConfiguredSigmaAndCorrelation) {
  GpsConfig c;
  c.white_sigma_m = 0.0;
  c.bias_sigma_m = 0.5;
  c.bias_tau_s = 2.0;
  const std::vector<double> e = GpsEastErrors(c, 100000, 11);  // 20000 s, 10000 correlation times
  const Stats s = Compute(e);
  EXPECT_NEAR(s.stddev, c.bias_sigma_m, 0.1 * c.bias_sigma_m) << "mean " << s.mean;
  // Lag-one correlation of a Gauss-Markov process: exp(-dt / tau).
  double num = 0, den = 0;
  for (size_t i = 1; i < e.size(); ++i) num += (e[i] - s.mean) * (e[i - 1] - s.mean);
  for (double x : e) den += (x - s.mean) * (x - s.mean);
  EXPECT_NEAR(num / den, std::exp(-0.2 / c.bias_tau_s), 0.02);
}

TEST(SensorNoiseTest, GpsDropoutsTakeTheExpectedShare) {
  GpsConfig c;
  c.dropout_rate_per_s = 0.05;
  c.dropout_mean_s = 4.0;
  GpsSensor gps(c, kPlane, 3);
  int invalid = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) invalid += gps.Sample(i / c.rate_hz, Eigen::Vector2d::Zero()).valid ? 0 : 1;
  // Alternating renewal: share = rate * mean / (1 + rate * mean).
  const double expected = c.dropout_rate_per_s * c.dropout_mean_s / (1 + c.dropout_rate_per_s * c.dropout_mean_s);
  EXPECT_NEAR(static_cast<double>(invalid) / n, expected, 0.1 * expected);
}

TEST(SensorNoiseTest, LatitudeLongitudeRoundTripAndScale) {
  // One degree of latitude near 39 deg N is about 111.0 km.
  EXPECT_NEAR(kPlane.NorthM(39.1357 + 1.0), 111010.0, 200.0);
  EXPECT_NEAR(kPlane.EastM(kPlane.LongitudeDeg(123.4)), 123.4, 1e-6);
  EXPECT_NEAR(kPlane.NorthM(kPlane.LatitudeDeg(-56.7)), -56.7, 1e-6);
  GpsConfig c;
  c.white_sigma_m = 0.0;
  c.bias_sigma_m = 0.0;
  GpsSensor gps(c, kPlane, 1);
  const GpsFix f = gps.Sample(0.0, Eigen::Vector2d(100.0, -50.0));
  EXPECT_NEAR(kPlane.EastM(f.longitude_deg), 100.0, 1e-6);
  EXPECT_NEAR(kPlane.NorthM(f.latitude_deg), -50.0, 1e-6);
}

TEST(SensorNoiseTest, ImuWhiteNoiseMatchesSigmasAtRest) {
  ImuConfig c;
  c.accel_bias_sigma_mps2 = 0.0;
  c.gyro_bias_sigma_radps = 0.0;
  ImuSensor imu(c, 9.81, 5);
  imu.Initialize(0.0, Eigen::Matrix3d::Identity());
  std::vector<double> ax, az, gz;
  for (int i = 1; i <= 20000; ++i) {
    const ImuSample s = imu.Sample(i / c.rate_hz, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Zero());
    ax.push_back(s.accel_mps2.x());
    az.push_back(s.accel_mps2.z());
    gz.push_back(s.gyro_radps.z());
  }
  EXPECT_NEAR(Compute(ax).stddev, c.accel_sigma_mps2, 0.1 * c.accel_sigma_mps2);
  EXPECT_NEAR(Compute(az).stddev, c.accel_sigma_mps2, 0.1 * c.accel_sigma_mps2);
  EXPECT_NEAR(Compute(az).mean, 9.81, 0.005) << "specific force at rest is +g";
  EXPECT_NEAR(Compute(gz).stddev, c.gyro_sigma_radps, 0.1 * c.gyro_sigma_radps);
}

TEST(SensorNoiseTest, ImuBiasesSpreadWithTheirSigmas) {
  ImuConfig c;
  std::vector<double> gyro_biases, accel_biases;
  for (uint64_t seed = 0; seed < 1000; ++seed) {
    ImuSensor imu(c, 9.81, seed);
    for (int i = 0; i < 3; ++i) {
      gyro_biases.push_back(imu.gyro_bias()[i]);
      accel_biases.push_back(imu.accel_bias()[i]);
    }
  }
  EXPECT_NEAR(Compute(gyro_biases).stddev, c.gyro_bias_sigma_radps, 0.1 * c.gyro_bias_sigma_radps);
  EXPECT_NEAR(Compute(accel_biases).stddev, c.accel_bias_sigma_mps2, 0.1 * c.accel_bias_sigma_mps2);
}

TEST(SensorNoiseTest, InsHeadingDriftsWithGyroBiasWhileLevelStaysLevel) {
  ImuConfig c;
  c.accel_sigma_mps2 = 0.0;
  c.gyro_sigma_radps = 0.0;
  ImuSensor imu(c, 9.81, 9);
  imu.Initialize(0.0, Eigen::Matrix3d::Identity());
  ImuSample s;
  for (int i = 1; i <= 120 * 100; ++i) {
    s = imu.Sample(i / c.rate_hz, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  // 100 s of a constant gyro z bias: yaw = bias * 100 s (levelling never touches yaw).
  EXPECT_NEAR(s.yaw_rad, imu.gyro_bias().z() * 100.0, 0.05 * std::abs(imu.gyro_bias().z() * 100.0) + 1e-4);
  // Roll and pitch are held near the accelerometers' level (bias / g) despite gyro bias.
  EXPECT_LT(std::abs(s.roll_rad), 0.01);
  EXPECT_LT(std::abs(s.pitch_rad), 0.01);
}

}  // namespace
}  // namespace lagr::vehicle
