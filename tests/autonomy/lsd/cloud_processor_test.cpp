#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <pcl/common/transforms.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "autonomy/lsd/cloud_processor.hpp"
#include "lsd_test_support.hpp"

namespace msh::autonomy::lsd {
namespace {

// What PCL itself makes of a frame: its valid points through pcl::VoxelGrid, then
// pcl::transformPointCloud by the frame's pose — the reference CloudProcessor must equal.
struct PclReference {
  std::size_t camera_points = 0;
  std::size_t voxels = 0;
  pcl::PointCloud<pcl::PointXYZ> world;
};

PclReference pcl_reference(const DepthFrame& f, const LsdParams& p) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cam(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3f& q : f.points_C)
    if (q.allFinite() && q.z() > 0.0F && q.squaredNorm() <= p.max_range * p.max_range)
      cam->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  const auto leaf = static_cast<float>(p.voxel_leaf);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(cam);
  pcl::PointCloud<pcl::PointXYZ> ds;
  grid.filter(ds);
  Eigen::Affine3f t = Eigen::Affine3f::Identity();
  t.linear() = f.q_WC.normalized().toRotationMatrix().cast<float>();
  t.translation() = f.p_WC.cast<float>();
  PclReference r;
  r.camera_points = cam->size();
  r.voxels = ds.size();
  pcl::transformPointCloud(ds, r.world, t);
  return r;
}

// Bit for bit: the samples are the reference's points, in its order.
void expect_equal_to_reference(const std::vector<HeightSample>& out,
                               const pcl::PointCloud<pcl::PointXYZ>& world,
                               const std::string& what) {
  ASSERT_EQ(out.size(), world.size()) << what;
  for (std::size_t i = 0; i < out.size(); ++i) {
    ASSERT_EQ(out[i].p_W.x(), world.points[i].x) << what << " " << i;
    ASSERT_EQ(out[i].p_W.y(), world.points[i].y) << what << " " << i;
    ASSERT_EQ(out[i].p_W.z(), world.points[i].z) << what << " " << i;
  }
}

TEST(CloudProcessor, DownsamplesTransformsAndAssignsRangeSigma) {
  LsdParams p;
  CloudProcessor cp(p);
  test::FrameSpec spec;
  spec.p_WC = Eigen::Vector3d(100.0, -50.0, 12.0);
  spec.min_xy = Eigen::Vector2d(95.0, -55.0);
  spec.max_xy = Eigen::Vector2d(105.0, -45.0);
  spec.spacing = 0.03;  // denser than the 0.1 m leaf
  spec.k = 0.0005F;
  spec.add_noise = false;
  const DepthFrame f = test::make_frame([](double, double) { return 2.0; }, spec);
  std::vector<HeightSample> out;
  cp.process(f, &out);
  ASSERT_FALSE(out.empty());
  EXPECT_LT(out.size(), f.points_C.size() / 4);  // 0.03 m grid into 0.1 m voxels
  for (const HeightSample& s : out) {
    EXPECT_NEAR(s.p_W.z(), 2.0, 1e-3);  // the plane, in the world frame
    EXPECT_GE(s.p_W.x(), 94.9F);
    EXPECT_LE(s.p_W.x(), 105.1F);
    const double range = (s.p_W.cast<double>() - spec.p_WC).norm();
    EXPECT_NEAR(s.sigma, std::max(p.min_point_sigma, 0.0005 * range * range), 2e-3);
  }
}

// Sparse frames (pixels farther apart than the leaf) skip pcl::VoxelGrid; dense ones do not.
// Either way the samples are bit for bit what VoxelGrid + transformPointCloud give. The patch
// sizes give voxel indices of one, two and three radix digits.
TEST(CloudProcessor, SamplesEqualPclVoxelGridBitForBit) {
  LsdParams p;
  struct Case {
    double spacing;
    double half;   // half side of the patch [m]
    bool oblique;  // camera 30 deg down (depths to max_range), else nadir
  };
  for (const auto [spacing, half, oblique] : {Case{0.23, 10.0, false}, Case{0.031, 10.0, false},
                                              Case{0.23, 1.2, false}, Case{0.6, 40.0, true}}) {
    CloudProcessor cp(p);
    test::FrameSpec spec;
    spec.p_WC = Eigen::Vector3d(40.0, 7.0, 9.0);
    if (oblique) spec.q_WC = test::tilted(M_PI / 6.0, 0.0);
    spec.min_xy = Eigen::Vector2d(40.0 - half, 7.0 - half);
    spec.max_xy = Eigen::Vector2d(40.0 + half, 7.0 + half);
    spec.spacing = spacing;
    spec.k = oblique ? 0.0001F : 0.0002F;  // no point beyond max_point_sigma
    const DepthFrame f = test::make_frame(
        [](double x, double y) { return 0.3 * std::sin(0.7 * x) + 0.02 * y; }, spec);
    std::vector<HeightSample> out;
    cp.process(f, &out);

    const PclReference ref = pcl_reference(f, p);
    if (spacing > 0.2) {
      EXPECT_EQ(ref.voxels, ref.camera_points) << "sparse: every point its own voxel";
    } else {
      EXPECT_LT(ref.voxels, ref.camera_points / 2) << "dense: voxels merge points";
    }
    // No point is too noisy here: every voxel gives a sample.
    expect_equal_to_reference(out, ref.world, "spacing " + std::to_string(spacing));
  }
}

// Voxel indices of points beyond +-2^22 leaves take the float floor expression, not the exact
// integer one: still bit for bit what VoxelGrid + transformPointCloud give.
TEST(CloudProcessor, FarCloudEqualsPclVoxelGridBitForBit) {
  LsdParams p;
  p.max_range = 1e7;
  CloudProcessor cp(p);
  DepthFrame f;
  f.range_sigma_per_m = 0.0F;
  f.p_WC = Eigen::Vector3d(1.0, 2.0, 3.0);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i)
      f.points_C.emplace_back(-5.3F + 0.9F * static_cast<float>(i),
                              4.1F - 0.8F * static_cast<float>(j),
                              5.0e5F + 0.7F * static_cast<float>((i * 5 + j * 3) % 11));
  std::vector<HeightSample> out;
  cp.process(f, &out);
  const PclReference ref = pcl_reference(f, p);
  ASSERT_EQ(ref.camera_points, f.points_C.size());  // every point valid
  ASSERT_EQ(ref.voxels, ref.camera_points);         // one point per voxel
  expect_equal_to_reference(out, ref.world, "far cloud");
}

TEST(CloudProcessor, DropsFarNoisyAndInvalidPoints) {
  LsdParams p;
  p.max_range = 20.0;
  CloudProcessor cp(p);
  DepthFrame f;
  f.range_sigma_per_m = 0.001F;  // sigma 0.3 m at 17.3 m
  f.points_C = {Eigen::Vector3f(0, 0, 5), Eigen::Vector3f(0, 0, 18), Eigen::Vector3f(0, 0, 25),
                Eigen::Vector3f(0, 0, -5), Eigen::Vector3f(std::nanf(""), 0, 5)};
  std::vector<HeightSample> out;
  cp.process(f, &out);
  ASSERT_EQ(out.size(), 1U);  // 18 m is too noisy, 25 m too far, -5 behind, NaN invalid
  EXPECT_NEAR(out[0].p_W.z(), 5.0F, 1e-5);
}

std::vector<HeightSample> plane_with_outliers() {
  test::TestRng rng(7);
  std::vector<HeightSample> pts;
  const double g = std::tan(4.0 * M_PI / 180.0);
  for (int i = 0; i < 400; ++i) {
    const double x = 300.0 + 2.0 * rng.uniform();
    const double y = -20.0 + 2.0 * rng.uniform();
    double z = 10.0 + g * x + 0.005 * rng.normal();
    if (i % 5 == 0) {
      z += 0.3 + rng.uniform();  // 20 % outliers above
    }
    pts.push_back(
        {Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
         0.01F});
  }
  return pts;
}

TEST(CloudProcessor, RansacFindsThePlaneUnderOutliers) {
  LsdParams p;
  CloudProcessor cp(p);
  const auto pts = plane_with_outliers();
  const PlaneFit fit = cp.fit_plane(pts);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.slope, 4.0 * M_PI / 180.0, 0.01);
  EXPECT_NEAR(fit.inlier_fraction, 0.8, 0.02);
  EXPECT_NEAR(fit.rock_points, 80, 5);
  // Plane through (300, -20, 10 + g * 300).
  const Eigen::Vector3d q(300.0, -20.0, 10.0 + std::tan(4.0 * M_PI / 180.0) * 300.0);
  EXPECT_NEAR(fit.coefficients.head<3>().dot(q) + fit.coefficients[3], 0.0, 0.01);
}

TEST(CloudProcessor, RansacIsDeterministicForAFixedSeed) {
  LsdParams p;
  const auto pts = plane_with_outliers();
  CloudProcessor a(p);
  CloudProcessor b(p);
  const PlaneFit f1 = a.fit_plane(pts);
  const PlaneFit f2 = a.fit_plane(pts);  // same object again: the sampler restarts from the seed
  const PlaneFit f3 = b.fit_plane(pts);
  ASSERT_TRUE(f1.ok);
  EXPECT_EQ(std::memcmp(f1.coefficients.data(), f2.coefficients.data(), sizeof(double) * 4), 0);
  EXPECT_EQ(std::memcmp(f1.coefficients.data(), f3.coefficients.data(), sizeof(double) * 4), 0);
  EXPECT_EQ(f1.inlier_fraction, f3.inlier_fraction);
  // Another seed is just as good a plane (and is honoured: the fits are not required to differ,
  // but both must be valid).
  p.ransac_seed = 987654321U;
  CloudProcessor c(p);
  const PlaneFit f4 = c.fit_plane(pts);
  ASSERT_TRUE(f4.ok);
  EXPECT_NEAR(f4.slope, f1.slope, 0.01);
}

}  // namespace
}  // namespace msh::autonomy::lsd
