#include "autonomy/lsd/hazard_segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace msh::autonomy::lsd {
namespace {

// Summed-area-table channels.
enum Channel : int {
  kN,
  kX,
  kY,
  kZ,
  kXX,
  kXY,
  kYY,
  kXZ,
  kYZ,
  kZZ,
  kVar,
  kSpread,
  kFine,
  kChannels
};

double clamp01(double v) {
  return std::min(1.0, std::max(0.0, v));
}

}  // namespace

const HazardCell* HazardGrid::at(double x, double y) const {
  const double fc = std::floor((x - origin.x()) / resolution);
  const double fr = std::floor((y - origin.y()) / resolution);
  if (!(fc >= 0.0 && fr >= 0.0 && fc < cells && fr < cells)) {
    return nullptr;
  }
  return &data[static_cast<std::size_t>(fr) * static_cast<std::size_t>(cells) +
               static_cast<std::size_t>(fc)];
}

double HazardGrid::hazard_distance(const Eigen::Vector2d& xy, double max_radius) const {
  if (cells == 0) {
    return max_radius;
  }
  const double fc = std::floor((xy.x() - origin.x()) / resolution);
  const double fr = std::floor((xy.y() - origin.y()) / resolution);
  const int reach = static_cast<int>(std::ceil(max_radius / resolution));
  if (!(fc > -reach - 1 && fr > -reach - 1 && fc < cells + reach && fr < cells + reach)) {
    return max_radius;
  }
  const int c0 = static_cast<int>(fc);
  const int r0 = static_cast<int>(fr);
  double best2 = max_radius * max_radius;
  for (int r = std::max(0, r0 - reach); r <= std::min(cells - 1, r0 + reach); ++r) {
    for (int c = std::max(0, c0 - reach); c <= std::min(cells - 1, c0 + reach); ++c) {
      const HazardCell& h = data[static_cast<std::size_t>(r) * static_cast<std::size_t>(cells) +
                                 static_cast<std::size_t>(c)];
      if (h.observed && !h.safe_terrain) {
        best2 = std::min(best2, (centre(c, r) - xy).squaredNorm());
      }
    }
  }
  return std::sqrt(best2);
}

HazardSegmenter::HazardSegmenter(const LsdParams& params, bool everywhere)
    : params_(params), everywhere_(everywhere) {
  // DESIGN.md: OpenCV inside a trial runs single-threaded.
  cv::setNumThreads(1);
}

float HazardSegmenter::confidence(const HazardCell& h) const {
  const double k = params_.hazard_sigma_margin * static_cast<double>(h.sigma);
  const double c_clear = clamp01(static_cast<double>(h.clearance) / params_.full_clearance);
  const double c_slope = clamp01(1.0 - static_cast<double>(h.slope) / params_.max_slope);
  const double c_rough =
      clamp01(1.0 - std::max((static_cast<double>(h.roughness) + k) / params_.max_roughness,
                             (static_cast<double>(h.rock) + k) / params_.rock_test_limit()));
  const double c_unc =
      std::min(clamp01(1.0 - static_cast<double>(h.sigma) / params_.max_height_sigma),
               clamp01(static_cast<double>(h.coverage)));
  const double wsum = params_.weight_clearance + params_.weight_slope + params_.weight_roughness +
                      params_.weight_uncertainty;
  return static_cast<float>((params_.weight_clearance * c_clear + params_.weight_slope * c_slope +
                             params_.weight_roughness * c_rough +
                             params_.weight_uncertainty * c_unc) /
                            wsum);
}

void HazardSegmenter::segment(const ElevationMap& map, HazardGrid* out) {
  const int n = map.cells();
  const auto un = static_cast<std::size_t>(n);
  const double res = map.resolution(0);
  const int rad = static_cast<int>(std::ceil(params_.footprint_radius / res - 1e-9));
  const double window_cells = static_cast<double>((2 * rad + 1) * (2 * rad + 1));
  out->cells = n;
  out->resolution = res;
  out->origin = map.origin(0);
  out->data.assign(un * un, HazardCell{});
  cells_ = n;
  resolution_ = res;
  origin_ = out->origin;
  has_plane_.assign(un * un, 0);

  // 0. Where can a cell be observed at all (its window's finest-layer coverage reaching
  // min_coverage, exactly as h.observed below)? Planes and steps are needed only there and
  // within one footprint window of there (the rock max filter); elsewhere the cells stay
  // unobserved without the fit. At cruise height nothing qualifies (docs/lsd.md) and the whole
  // segmentation is skipped. Everything a caller can see of observed cells is unchanged.
  if (!mark_fit_cells(map, rad, window_cells)) {
    return;
  }
  map.fuse(&fused_);

  // Heights relative to the mean observed height keep the moment sums well conditioned.
  double z_ref = 0.0;
  std::size_t observed = 0;
  for (const FusedCell& f : fused_) {
    if (f.level >= 0) {
      z_ref += f.mean;
      ++observed;
    }
  }
  if (observed == 0) {
    return;
  }
  z_ref /= static_cast<double>(observed);
  z_ref_ = z_ref;

  // 1. Summed-area tables of the plane-fit moments, (n + 1)^2 entries per channel.
  const std::size_t stride = un + 1;
  // Only the zero row and column need clearing: every other entry is written below.
  integral_.resize(stride * stride * kChannels);
  std::fill(integral_.begin(), integral_.begin() + static_cast<std::ptrdiff_t>(stride * kChannels),
            0.0);
  for (std::size_t r = 1; r < stride; ++r) {
    std::fill_n(integral_.begin() + static_cast<std::ptrdiff_t>(r * stride * kChannels), kChannels,
                0.0);
  }
  auto sat = [&](std::size_t c, std::size_t r) { return &integral_[(r * stride + c) * kChannels]; };
  for (std::size_t r = 0; r < un; ++r) {
    double row[kChannels] = {};
    for (std::size_t c = 0; c < un; ++c) {
      const FusedCell& f = fused_[r * un + c];
      if (f.level >= 0) {
        // Cell units, at the centroid of the points behind the mean.
        const double x = static_cast<double>(c) + f.dx / res;
        const double y = static_cast<double>(r) + f.dy / res;
        const double z = f.mean - z_ref;
        row[kN] += 1.0;
        row[kX] += x;
        row[kY] += y;
        row[kZ] += z;
        row[kXX] += x * x;
        row[kXY] += x * y;
        row[kYY] += y * y;
        row[kXZ] += x * z;
        row[kYZ] += y * z;
        row[kZZ] += z * z;
        row[kVar] += f.variance;
        row[kSpread] += f.intrinsic_std * f.intrinsic_std;
        row[kFine] += f.level == 0 ? 1.0 : 0.0;
      }
      const double* up = sat(c + 1, r);
      double* dst = sat(c + 1, r + 1);
      for (int k = 0; k < kChannels; ++k) {
        dst[k] = up[k] + row[k];
      }
    }
  }

  // 2. Least-squares plane per footprint window, in coordinates centred on the cell.
  top_.assign(un * un, 0.0F);
  grad_.assign(2 * un * un, 0.0F);
  plane_.assign(un * un, 0.0F);
  has_plane_.assign(un * un, 0);
  bottom_.assign(un * un, 0.0F);
  const double tan_unit = 1.0 / res;
  for (int r = 0; r < n; ++r) {
    const auto r0 = static_cast<std::size_t>(std::max(0, r - rad));
    const auto r1 = static_cast<std::size_t>(std::min(n - 1, r + rad)) + 1;
    for (int c = 0; c < n; ++c) {
      if (fit_[static_cast<std::size_t>(r) * un + static_cast<std::size_t>(c)] == 0) {
        continue;
      }
      const auto c0 = static_cast<std::size_t>(std::max(0, c - rad));
      const auto c1 = static_cast<std::size_t>(std::min(n - 1, c + rad)) + 1;
      double s[kChannels];
      const double* a = sat(c1, r1);
      const double* b = sat(c0, r1);
      const double* d = sat(c1, r0);
      const double* e = sat(c0, r0);
      for (int k = 0; k < kChannels; ++k) {
        s[k] = a[k] - b[k] - d[k] + e[k];
      }
      const double cnt = s[kN];
      if (cnt < 6.0) {
        continue;
      }
      const double cx = c;
      const double cy = r;
      const double su = s[kX] - cnt * cx;
      const double sv = s[kY] - cnt * cy;
      const double suu = s[kXX] - 2.0 * cx * s[kX] + cnt * cx * cx;
      const double svv = s[kYY] - 2.0 * cy * s[kY] + cnt * cy * cy;
      const double suv = s[kXY] - cx * s[kY] - cy * s[kX] + cnt * cx * cy;
      const double suz = s[kXZ] - cx * s[kZ];
      const double svz = s[kYZ] - cy * s[kZ];
      const double sz = s[kZ];
      // Symmetric 3x3 normal equations [suu suv su; suv svv sv; su sv cnt] [ga gb z0] = rhs.
      const double m00 = svv * cnt - sv * sv;
      const double m01 = su * sv - suv * cnt;
      const double m02 = suv * sv - svv * su;
      const double m11 = suu * cnt - su * su;
      const double m12 = suv * su - suu * sv;
      const double m22 = suu * svv - suv * suv;
      const double det = suu * m00 + suv * m01 + su * m02;
      if (!(det > 1e-9 * cnt * cnt * cnt)) {
        continue;
      }
      const double ga = (m00 * suz + m01 * svz + m02 * sz) / det;
      const double gb = (m01 * suz + m11 * svz + m12 * sz) / det;
      const double z0 = (m02 * suz + m12 * svz + m22 * sz) / det;
      const double rss = s[kZZ] - (ga * suz + gb * svz + z0 * sz);
      const std::size_t i = static_cast<std::size_t>(r) * un + static_cast<std::size_t>(c);
      HazardCell& h = out->data[i];
      grad_[2 * i] = static_cast<float>(ga);
      grad_[2 * i + 1] = static_cast<float>(gb);
      plane_[i] = static_cast<float>(z0);
      has_plane_[i] = 1;
      // Coverage counts the cells the finest layer observed: coarse fills give a plane, not the
      // sampling density that small rocks need.
      h.coverage = static_cast<float>(s[kFine] / window_cells);
      h.slope = static_cast<float>(std::atan(std::sqrt(ga * ga + gb * gb) * tan_unit));
      // Roughness of the terrain: the residual less what the cell-mean noise explains, plus the
      // spread inside the cells.
      h.roughness = static_cast<float>(
          std::sqrt(std::max(0.0, (rss - s[kVar]) / cnt) + std::max(0.0, s[kSpread]) / cnt));
      h.sigma = static_cast<float>(std::sqrt(std::max(0.0, s[kVar]) / cnt));
      h.plane_z = static_cast<float>(z0 + z_ref);
      h.observed = h.coverage >= static_cast<float>(params_.min_coverage);
      const FusedCell& f = fused_[i];
      if (f.level >= 0) {
        const double z = f.mean - z_ref;
        const double at = z0 + ga * (f.dx / res) + gb * (f.dy / res);
        // The cell's mean height + k standard errors of that mean (not of its points: a cell of
        // 20 points with 3 cm noise knows its mean to 0.7 cm) + 2 x the in-cell spread noise
        // cannot explain (a rock narrower than the cell); the resolution margin is in
        // LsdParams::rock_test_limit. The k sigma is per cell, so the safe test adds none.
        const double e = params_.hazard_sigma_margin * f.mean_sigma + 2.0 * f.rock_spread;
        top_[i] = static_cast<float>(std::max(0.0, z + e - at));
        bottom_[i] = static_cast<float>(std::max(0.0, at - (z - e)));
      }
    }
  }

  // 3. Rocks and holes: the largest step of any cell in the footprint (max filter).
  rock_.assign(un * un, 0.0F);
  {
    cv::Mat top(n, n, CV_32F, top_.data());
    cv::Mat bottom(n, n, CV_32F, bottom_.data());
    cv::Mat rock(n, n, CV_32F, rock_.data());
    const cv::Mat kernel =
        cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * rad + 1, 2 * rad + 1));
    cv::Mat top_max;
    cv::Mat bottom_max;
    cv::dilate(top, top_max, kernel);
    cv::dilate(bottom, bottom_max, kernel);
    cv::max(top_max, bottom_max, rock);
  }

  // 4. Safe mask: every test at value + margin * sigma; the border ring (truncated windows) is
  // never safe.
  mask_.assign(un * un, 0);
  const double k = params_.hazard_sigma_margin;
  // Rocks are tested against the limit less the resolution margin (LsdParams::rock_test_limit).
  const double rock_limit = params_.rock_test_limit();
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * un + static_cast<std::size_t>(c);
      HazardCell& h = out->data[i];
      h.rock = rock_[i];
      if (!h.observed) {
        continue;
      }
      const double sig = h.sigma;
      // Cheapest tests first: the slope margin's atan only for cells that pass the others.
      const bool safe =
          sig <= params_.max_height_sigma && static_cast<double>(h.rock) <= rock_limit &&
          static_cast<double>(h.roughness) + k * sig <= params_.max_roughness &&
          static_cast<double>(h.slope) + std::atan(k * sig / params_.footprint_radius) <=
              params_.max_slope;
      const bool inner = r >= rad && c >= rad && r < n - rad && c < n - rad;
      h.safe_terrain = safe;
      h.safe = safe && inner;
      mask_[i] = h.safe ? 255 : 0;
    }
  }

  // 5. Clearance: OpenCV distance transform of the safe mask (distance to the nearest zero).
  distance_.assign(un * un, 0.0F);
  const float max_dist = static_cast<float>(n) * static_cast<float>(res);
  {
    cv::Mat mask(n, n, CV_8U, mask_.data());
    cv::Mat dist(n, n, CV_32F, distance_.data());
    cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_5, CV_32F);
    for (std::size_t i = 0; i < un * un; ++i) {
      out->data[i].clearance = std::min(max_dist, distance_[i] * static_cast<float>(res));
    }
  }
  for (HazardCell& h : out->data) {
    if (h.safe && static_cast<double>(h.clearance) >= params_.min_clearance) {
      h.confidence = confidence(h);
    }
  }
}

bool HazardSegmenter::mark_fit_cells(const ElevationMap& map, int rad, double window_cells) {
  const int n = map.cells();
  const auto un = static_cast<std::size_t>(n);
  const std::size_t stride = un + 1;
  fine_sat_.assign(stride * stride, 0);
  for (int r = 0; r < n; ++r) {
    int row = 0;
    for (int c = 0; c < n; ++c) {
      row += map.cell(0, c, r).count >= params_.min_cell_points ? 1 : 0;
      const std::size_t at =
          (static_cast<std::size_t>(r) + 1) * stride + static_cast<std::size_t>(c) + 1;
      fine_sat_[at] = fine_sat_[at - stride] + row;
    }
  }
  // Fewer finest-layer cells in the whole map than one window needs: no cell can qualify.
  const int total_fine = fine_sat_[un * stride + un];
  if (!everywhere_ && static_cast<float>(static_cast<double>(total_fine) / window_cells) <
                          static_cast<float>(params_.min_coverage)) {
    return false;
  }
  fit_.assign(un * un, 0);
  bool any = false;
  const auto min_cov = static_cast<float>(params_.min_coverage);
  for (int r = 0; r < n; ++r) {
    const auto r0 = static_cast<std::size_t>(std::max(0, r - rad));
    const auto r1 = static_cast<std::size_t>(std::min(n - 1, r + rad)) + 1;
    for (int c = 0; c < n; ++c) {
      const auto c0 = static_cast<std::size_t>(std::max(0, c - rad));
      const auto c1 = static_cast<std::size_t>(std::min(n - 1, c + rad)) + 1;
      const int fine = fine_sat_[r1 * stride + c1] - fine_sat_[r1 * stride + c0] -
                       fine_sat_[r0 * stride + c1] + fine_sat_[r0 * stride + c0];
      // The same float comparison as h.observed (coverage = fine / window cells).
      if (everywhere_ || static_cast<float>(static_cast<double>(fine) / window_cells) >= min_cov) {
        fit_[static_cast<std::size_t>(r) * un + static_cast<std::size_t>(c)] = 1;
        any = true;
      }
    }
  }
  if (!any) {
    return false;
  }
  cv::Mat mask(n, n, CV_8U, fit_.data());
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * rad + 1, 2 * rad + 1));
  cv::dilate(mask, mask, kernel);
  return true;
}

double HazardSegmenter::footprint_deviation(const Eigen::Vector2d& xy) const {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (cells_ == 0 || has_plane_.empty()) {
    return kNone;
  }
  const double fc = std::floor((xy.x() - origin_.x()) / resolution_);
  const double fr = std::floor((xy.y() - origin_.y()) / resolution_);
  if (!(fc >= 0.0 && fr >= 0.0 && fc < cells_ && fr < cells_)) {
    return kNone;
  }
  const int c0 = static_cast<int>(fc);
  const int r0 = static_cast<int>(fr);
  const auto un = static_cast<std::size_t>(cells_);
  const std::size_t j = static_cast<std::size_t>(r0) * un + static_cast<std::size_t>(c0);
  if (has_plane_[j] == 0) {
    return kNone;
  }
  const double ga = grad_[2 * j];
  const double gb = grad_[2 * j + 1];
  const double z0 = plane_[j];
  const double reach = params_.footprint_radius / resolution_ + 1.0;  // [cells]
  const int rad = static_cast<int>(std::ceil(reach));
  double worst = 0.0;
  for (int r = std::max(0, r0 - rad); r <= std::min(cells_ - 1, r0 + rad); ++r) {
    for (int c = std::max(0, c0 - rad); c <= std::min(cells_ - 1, c0 + rad); ++c) {
      const double u = c - c0;
      const double v = r - r0;
      if (u * u + v * v > reach * reach) {
        continue;
      }
      const FusedCell& f = fused_[static_cast<std::size_t>(r) * un + static_cast<std::size_t>(c)];
      if (f.level < 0) {
        continue;
      }
      const double at = z0 + ga * (u + f.dx / resolution_) + gb * (v + f.dy / resolution_);
      const double z = f.mean - z_ref_;
      const double e = params_.hazard_sigma_margin * f.mean_sigma + 2.0 * f.rock_spread;
      worst = std::max({worst, z + e - at, at - (z - e)});
    }
  }
  return worst;
}

std::vector<SiteCandidate> HazardSegmenter::candidates(const HazardGrid& grid) const {
  std::vector<SiteCandidate> out;
  const int n = grid.cells;
  if (n == 0 || grid.data.empty()) {
    return out;
  }
  const auto un = static_cast<std::size_t>(n);
  const int block =
      std::max(1, static_cast<int>(std::lround(params_.site_separation / grid.resolution)));
  // Best cell of each block (ties: lowest index), then a greedy spacing pass over the blocks'
  // bests in confidence order.
  struct Best {
    float conf;
    std::size_t index;
  };
  std::vector<Best> bests;
  for (int br = 0; br < n; br += block) {
    for (int bc = 0; bc < n; bc += block) {
      Best best{-1.0F, 0};
      for (int r = br; r < std::min(n, br + block); ++r) {
        for (int c = bc; c < std::min(n, bc + block); ++c) {
          const std::size_t i = static_cast<std::size_t>(r) * un + static_cast<std::size_t>(c);
          const HazardCell& h = grid.data[i];
          if (!h.safe || static_cast<double>(h.clearance) < params_.min_clearance ||
              static_cast<double>(h.confidence) < params_.min_confidence) {
            continue;
          }
          if (h.confidence > best.conf) {
            best = Best{h.confidence, i};
          }
        }
      }
      if (best.conf >= 0.0F) {
        bests.push_back(best);
      }
    }
  }
  std::sort(bests.begin(), bests.end(), [](const Best& a, const Best& b) {
    return a.conf != b.conf ? a.conf > b.conf : a.index < b.index;
  });
  const double sep2 = params_.site_separation * params_.site_separation;
  for (const Best& b : bests) {
    if (static_cast<int>(out.size()) >= params_.max_candidates_per_update) {
      break;
    }
    const int c = static_cast<int>(b.index % un);
    const int r = static_cast<int>(b.index / un);
    const Eigen::Vector2d xy = grid.centre(c, r);
    bool spaced = true;
    for (const SiteCandidate& o : out) {
      if ((o.p_W.head<2>() - xy).squaredNorm() < sep2) {
        spaced = false;
        break;
      }
    }
    const HazardCell& h = grid.data[b.index];
    if (spaced && footprint_deviation(xy) > params_.rock_test_limit()) {
      spaced = false;
    }
    if (spaced) {
      out.push_back(SiteCandidate{Eigen::Vector3d(xy.x(), xy.y(), h.plane_z), h});
    }
  }
  return out;
}

}  // namespace msh::autonomy::lsd
