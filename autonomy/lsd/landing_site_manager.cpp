#include "autonomy/lsd/landing_site_manager.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "autonomy/lsd/cloud_processor.hpp"
#include "autonomy/lsd/elevation_map.hpp"

namespace msh::autonomy::lsd {
namespace {

bool ranks_before(const LandingSite& a, const LandingSite& b) {
  return a.confidence != b.confidence ? a.confidence > b.confidence : a.id < b.id;
}

double xy_distance2(const Eigen::Vector3d& a, const Eigen::Vector2d& b) {
  return (a.head<2>() - b).squaredNorm();
}

/// Fraction of the footprint's rock-sized cells that hold at least one raw point. The cells are
/// as wide as the smallest hazardous rock (max_rock_height / rock_aspect, 0.2 m by default) and
/// count when their centre lies in the footprint: a rock at the clearance height can only hide
/// in an empty one (safety margin of the final check, docs/lsd.md).
double sampled_fraction_of(const LsdParams& p, const std::vector<HeightSample>& points,
                           const Eigen::Vector2d& xy) {
  const double side = p.max_rock_height / p.rock_aspect;
  const int half = static_cast<int>(std::ceil(p.footprint_radius / side));
  const int width = 2 * half + 1;
  std::vector<unsigned char> hit(static_cast<std::size_t>(width * width), 0);
  for (const HeightSample& s : points) {
    const int c = static_cast<int>(std::lround((static_cast<double>(s.p_W.x()) - xy.x()) / side));
    const int r = static_cast<int>(std::lround((static_cast<double>(s.p_W.y()) - xy.y()) / side));
    if (std::abs(c) <= half && std::abs(r) <= half) {
      hit[static_cast<std::size_t>((r + half) * width + (c + half))] = 1;
    }
  }
  int inside = 0;
  int sampled = 0;
  const double r2 = p.footprint_radius * p.footprint_radius;
  for (int r = -half; r <= half; ++r) {
    for (int c = -half; c <= half; ++c) {
      if ((c * c + r * r) * side * side > r2) {
        continue;
      }
      ++inside;
      sampled += hit[static_cast<std::size_t>((r + half) * width + (c + half))];
    }
  }
  return inside > 0 ? static_cast<double>(sampled) / inside : 0.0;
}

/// Appends the points horizontally closer to xy than sqrt(keep2), in order.
void append_within(const std::vector<HeightSample>& points, const Eigen::Vector2d& xy, double keep2,
                   std::vector<HeightSample>* out) {
  for (const HeightSample& p : points) {
    if (xy_distance2(p.p_W.cast<double>(), xy) < keep2) {
      out->push_back(p);
    }
  }
}

/// A site first detected now at the candidate.
LandingSite new_site(const SiteCandidate& c, int id, TimeNs now) {
  LandingSite s;
  s.id = id;
  s.position = c.p_W;
  s.clearance = c.hazard.clearance;
  s.slope = c.hazard.slope;
  s.roughness = c.hazard.roughness;
  s.rock_height = c.hazard.rock;
  s.sigma = c.hazard.sigma;
  s.confidence = c.hazard.confidence;
  s.first_seen = now;
  s.last_seen = now;
  s.detections = 1;
  return s;
}
}  // namespace

struct LandingSiteManager::Impl {
  explicit Impl(const LsdParams& p) : map(p), segmenter(p), clouds(p) {}

  ElevationMap map;
  HazardSegmenter segmenter;
  CloudProcessor clouds;
  HazardGrid grid;
  std::vector<HeightSample> samples;
  std::deque<std::vector<HeightSample>> recent;          // raw points of the latest frames
  std::map<int, std::vector<HeightSample>> site_points;  // by site id (ordered)
  std::set<int> rejected_ids;
  std::vector<Eigen::Vector2d> rejected_xy;
  std::vector<Event> events;
  int next_id = 1;
  bool searching = false;
  TimeNs search_started = 0;
};

LandingSiteManager::LandingSiteManager(const LsdParams& params)
    : params_((params.validate(), params)), impl_(std::make_unique<Impl>(params_)) {}

LandingSiteManager::~LandingSiteManager() = default;
LandingSiteManager::LandingSiteManager(LandingSiteManager&&) noexcept = default;
LandingSiteManager& LandingSiteManager::operator=(LandingSiteManager&&) noexcept = default;

const HazardGrid& LandingSiteManager::hazards() const {
  return impl_->grid;
}

std::optional<double> LandingSiteManager::ground_height(const Eigen::Vector2d& xy,
                                                        int min_points) const {
  const ElevationMap& map = impl_->map;
  for (int l = 0; l < map.levels(); ++l) {
    int c = 0;
    int r = 0;
    if (!map.locate(l, xy.x(), xy.y(), &c, &r)) continue;
    const ElevationCell& e = map.cell(l, c, r);
    if (e.count >= min_points) return e.mean;
  }
  return std::nullopt;
}

Eigen::Vector2d LandingSiteManager::map_centre() const {
  return impl_->map.centre();
}

void LandingSiteManager::update(const DepthFrame& frame) {
  Impl& m = *impl_;
  const TimeNs now = frame.stamp;

  // 1. Mapping: cloud -> rolling multi-resolution elevation map -> hazards.
  m.clouds.process(frame, &m.samples);
  m.map.follow(frame.p_WC.head<2>());
  m.map.insert(m.samples);
  m.segmenter.segment(m.map, &m.grid);

  // 2. Re-assess the known sites the map covers; evict those that now show a hazard. 3. Ageing.
  reassess_sites(now);
  // 4. New candidates, merged with known and rejected sites.
  add_candidates(now);
  // 5. Raw points of this frame around every site, newest kept when over the bound.
  keep_frame_points();

  // 6. Rank, bound.
  std::sort(sites_.begin(), sites_.end(), ranks_before);
  while (sites_.size() > static_cast<std::size_t>(params_.max_sites)) {
    m.site_points.erase(sites_.back().id);
    sites_.pop_back();
  }
}

void LandingSiteManager::reassess_sites(TimeNs now) {
  Impl& m = *impl_;
  const double res = m.grid.resolution;
  const int rad = static_cast<int>(std::ceil(params_.footprint_radius / res - 1e-9));
  const double inner_half = (0.5 * m.grid.cells - rad - 1) * res;
  const Eigen::Vector2d centre = m.map.centre();
  std::vector<LandingSite> kept;
  kept.reserve(sites_.size());
  for (LandingSite s : sites_) {
    const Eigen::Vector2d d = s.position.head<2>() - centre;
    const HazardCell* h = m.grid.at(s.position.x(), s.position.y());
    const bool assessable =
        h != nullptr && h->observed && std::abs(d.x()) < inner_half && std::abs(d.y()) < inner_half;
    // Evicted when the map now shows a hazard there, or when not confirmed for too long.
    if ((assessable && !reassess(*h, now, &s)) || now - s.last_seen > params_.max_site_age_ns) {
      m.site_points.erase(s.id);
      continue;
    }
    kept.push_back(s);
  }
  sites_.swap(kept);
}

bool LandingSiteManager::reassess(const HazardCell& h, TimeNs now, LandingSite* s) const {
  const Impl& m = *impl_;
  const double hazard_clearance =
      m.grid.hazard_distance(s->position.head<2>(), std::max(params_.full_clearance, s->clearance));
  const double deviation = m.segmenter.footprint_deviation(s->position.head<2>());
  if (!h.safe || hazard_clearance < params_.min_clearance ||
      deviation > params_.rock_test_limit()) {
    return false;
  }
  HazardCell now_cell = h;
  now_cell.clearance =
      std::max(h.clearance, static_cast<float>(std::min(s->clearance, hazard_clearance)));
  const double conf = m.segmenter.confidence(now_cell);
  if (conf < params_.min_confidence) {
    return false;
  }
  s->position.z() = h.plane_z;
  s->clearance = now_cell.clearance;
  s->slope = h.slope;
  s->roughness = h.roughness;
  s->rock_height = h.rock;
  s->sigma = h.sigma;
  s->confidence = conf;
  s->last_seen = now;
  ++s->detections;
  return true;
}

void LandingSiteManager::add_candidates(TimeNs now) {
  Impl& m = *impl_;
  const double merge2 = params_.merge_radius * params_.merge_radius;
  const double keep2 = params_.site_points_radius * params_.site_points_radius;
  for (const SiteCandidate& c : m.segmenter.candidates(m.grid)) {
    const Eigen::Vector2d xy = c.p_W.head<2>();
    const bool near_rejected =
        std::any_of(m.rejected_xy.begin(), m.rejected_xy.end(),
                    [&](const Eigen::Vector2d& r) { return (r - xy).squaredNorm() < merge2; });
    const bool duplicate = std::any_of(sites_.begin(), sites_.end(), [&](const LandingSite& s) {
      return xy_distance2(s.position, xy) < merge2;
    });
    if (near_rejected || duplicate) {
      continue;
    }
    const LandingSite s = new_site(c, m.next_id++, now);
    // Raw points of the recent frames that saw it, for the final check.
    auto& pts = m.site_points[s.id];
    for (const auto& frame_points : m.recent) {
      append_within(frame_points, xy, keep2, &pts);
    }
    sites_.push_back(s);
  }
}

void LandingSiteManager::keep_frame_points() {
  Impl& m = *impl_;
  const double keep2 = params_.site_points_radius * params_.site_points_radius;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const HeightSample& p : m.samples) {
    lo = lo.cwiseMin(p.p_W.head<2>().cast<double>());
    hi = hi.cwiseMax(p.p_W.head<2>().cast<double>());
  }
  for (const LandingSite& s : sites_) {
    const Eigen::Vector2d xy = s.position.head<2>();
    const double reach = params_.site_points_radius;
    if (xy.x() + reach < lo.x() || xy.x() - reach > hi.x() || xy.y() + reach < lo.y() ||
        xy.y() - reach > hi.y()) {
      continue;  // this frame saw nothing around the site
    }
    auto& pts = m.site_points[s.id];
    append_within(m.samples, xy, keep2, &pts);
    const auto cap = static_cast<std::size_t>(params_.max_site_points);
    if (pts.size() > cap) {
      pts.erase(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(pts.size() - cap));
    }
  }
  if (params_.recent_frames > 0) {
    m.recent.push_back(m.samples);
    while (m.recent.size() > static_cast<std::size_t>(params_.recent_frames)) {
      m.recent.pop_front();
    }
  }
}

std::optional<LandingSite> LandingSiteManager::closest_safe(const Eigen::Vector3d& p_W) const {
  std::optional<LandingSite> best;
  double best_d2 = 0.0;
  for (const LandingSite& s : sites_) {
    const double d2 = xy_distance2(s.position, p_W.head<2>());
    if (!best || d2 < best_d2 || (d2 == best_d2 && s.id < best->id)) {
      best = s;
      best_d2 = d2;
    }
  }
  return best;
}

std::optional<LandingSite> LandingSiteManager::most_confident() const {
  if (sites_.empty()) {
    return std::nullopt;
  }
  return sites_.front();  // sites_ is kept ranked
}

std::optional<LandingSite> LandingSiteManager::site(int id) const {
  for (const LandingSite& s : sites_) {
    if (s.id == id) {
      return s;
    }
  }
  return std::nullopt;
}

bool LandingSiteManager::is_rejected(int id) const {
  return impl_->rejected_ids.count(id) > 0;
}

FinalCheckResult LandingSiteManager::final_check(int id, TimeNs now, Event* event) {
  Impl& m = *impl_;
  FinalCheckResult result;
  const auto it =
      std::find_if(sites_.begin(), sites_.end(), [id](const LandingSite& s) { return s.id == id; });
  if (it == sites_.end()) {
    result.reason = is_rejected(id) ? "site " + std::to_string(id) + " was rejected before"
                                    : "no landing site with id " + std::to_string(id);
    return result;
  }
  const Eigen::Vector2d xy = it->position.head<2>();
  std::vector<HeightSample> footprint;
  // The footprint grown by one voxel: a rock touching the footprint's edge counts.
  const double reach = params_.footprint_radius + params_.voxel_leaf;
  const double r2 = reach * reach;
  for (const HeightSample& p : m.site_points[id]) {
    if (xy_distance2(p.p_W.cast<double>(), xy) <= r2) {
      footprint.push_back(p);
    }
  }
  result.points = static_cast<int>(footprint.size());
  const double sampled = sampled_fraction_of(params_, footprint, xy);
  std::ostringstream why;
  double measurement = 0.0;
  if (result.points < params_.final_check_min_points) {
    why << "too few raw points in the footprint (" << result.points << " < "
        << params_.final_check_min_points << ")";
    measurement = result.points;
  } else if (sampled < params_.min_coverage) {
    why << "raw points sample " << sampled << " of the footprint's rock-sized cells < "
        << params_.min_coverage;
    measurement = sampled;
  } else {
    const PlaneFit fit = m.clouds.fit_plane(footprint);
    result.slope = fit.slope;
    result.inlier_fraction = fit.inlier_fraction;
    result.rock_points = fit.rock_points;
    if (!fit.ok) {
      why << "RANSAC found no plane";
    } else if (fit.slope > params_.max_slope) {
      why << "slope " << fit.slope * 180.0 / M_PI << " deg > " << params_.max_slope * 180.0 / M_PI
          << " deg";
      measurement = fit.slope;
    } else if (fit.inlier_fraction < params_.final_check_min_inliers) {
      why << "plane inliers " << fit.inlier_fraction << " < " << params_.final_check_min_inliers;
      measurement = fit.inlier_fraction;
    } else if (fit.rock_cells > 0) {
      why << fit.rock_cells << " rock-sized cells whose mean height above the plane + "
          << params_.hazard_sigma_margin << " sigma exceeds " << params_.rock_test_limit()
          << " m (max " << fit.max_cell_height << " m)";
      measurement = fit.max_cell_height;
    } else if (fit.rock_points > params_.final_check_max_rock_points) {
      why << fit.rock_points << " points above the plane by more than "
          << 0.5 * params_.max_rock_height << " m + 2 sigma";
      measurement = fit.rock_points;
    }
  }
  result.reason = why.str();
  result.ok = result.reason.empty();
  if (result.ok) {
    return result;
  }
  // Rejected for good: never offered again, nor anything detected on top of it.
  m.rejected_ids.insert(id);
  m.rejected_xy.push_back(xy);
  m.site_points.erase(id);
  sites_.erase(it);
  Event e;
  e.name = events::kLandingSiteCheckFailed;
  e.source = EventSource::kLandingSiteManager;
  e.stamp = now;
  e.measurement = measurement;
  e.detail = "landing site " + std::to_string(id) + ": " + result.reason;
  if (event != nullptr) {
    *event = e;
  }
  m.events.push_back(std::move(e));
  return result;
}

void LandingSiteManager::begin_search(TimeNs now) {
  impl_->searching = true;
  impl_->search_started = now;
}

bool LandingSiteManager::end_search(TimeNs now, Event* event) {
  Impl& m = *impl_;
  m.searching = false;
  if (!sites_.empty()) {
    return true;
  }
  Event e;
  e.name = events::kNoLandingSitesFound;
  e.source = EventSource::kLandingSiteManager;
  e.stamp = now;
  e.measurement = static_cast<double>(now - m.search_started) * 1e-9;
  e.detail = "landing site search ended without a safe site";
  if (event != nullptr) {
    *event = e;
  }
  m.events.push_back(std::move(e));
  return false;
}

void LandingSiteManager::clear_map() {
  Impl& m = *impl_;
  m.map.clear();
  m.segmenter.segment(m.map, &m.grid);  // an empty hazard layer, consistent with the map
  m.recent.clear();
  m.site_points.clear();
  m.rejected_xy.clear();
  sites_.clear();
}

std::vector<Event> LandingSiteManager::take_events() {
  std::vector<Event> out;
  out.swap(impl_->events);
  return out;
}

}  // namespace msh::autonomy::lsd
