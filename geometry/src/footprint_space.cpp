#include "tsd/geometry/footprint_space.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geos_context.hpp"
#include "geos_convert.hpp"
#include "tsd/core/error.hpp"

namespace tsd::geometry {

struct FootprintSpace::Impl {
  detail::GeosContext ctx;
  detail::GeomPtr polygon{nullptr, {nullptr}};
  detail::PreparedPtr prepared{nullptr, {nullptr}};
};

FootprintSpace::FootprintSpace(const PolygonData& polygon, double length_m, double width_m,
                               double margin_m)
    : length_m_(length_m), width_m_(width_m), margin_m_(margin_m), impl_(std::make_unique<Impl>()) {
  if (!(length_m > 0) || !(width_m > 0) || !(margin_m >= 0) || !std::isfinite(length_m) ||
      !std::isfinite(width_m) || !std::isfinite(margin_m)) {
    throw Error(ErrorKind::kUsage, "footprint",
                fmt::format("length {} and width {} must be > 0 and the margin {} ≥ 0, m", length_m,
                            width_m, margin_m));
  }
  GEOSContextHandle_t ctx = impl_->ctx.get();
  impl_->polygon = detail::make_geos_polygon(ctx, polygon);
  impl_->prepared = detail::PreparedPtr(GEOSPrepare_r(ctx, impl_->polygon.get()), {ctx});
}

FootprintSpace::~FootprintSpace() = default;

double FootprintSpace::radius_m() const {
  return 0.5 * std::hypot(length_m_ + 2 * margin_m_, width_m_ + 2 * margin_m_);
}

std::array<Vec2, 4> FootprintSpace::corners(const Pose& pose, double extra_m) const {
  const double hl = 0.5 * length_m_ + margin_m_ + extra_m;
  const double hw = 0.5 * width_m_ + margin_m_ + extra_m;
  const Vec2 f = heading(pose.theta);  // forward
  const Vec2 l{-f.y, f.x};             // left
  return {pose.p - hl * f - hw * l, pose.p + hl * f - hw * l, pose.p + hl * f + hw * l,
          pose.p - hl * f + hw * l};
}

bool FootprintSpace::pose_free(const Pose& pose, double extra_m) const {
  const std::array<Vec2, 4> c = corners(pose, extra_m);
  GEOSContextHandle_t ctx = impl_->ctx.get();
  const detail::GeomPtr rect =
      detail::make_geos_polygon(ctx, PolygonData{Ring(c.begin(), c.end()), {}});
  return GEOSPreparedContainsProperly_r(ctx, impl_->prepared.get(), rect.get()) == 1;
}

bool FootprintSpace::motion_free(const Pose& a, const Pose& b, double step_m) const {
  return motion_free(a, b, step_m, 0.5 * step_m);
}

bool FootprintSpace::motion_free(const Pose& a, const Pose& b, double step_m, double grow_m) const {
  if (!(step_m > 0) || !(grow_m >= 0.5 * step_m)) {
    throw Error(ErrorKind::kUsage, "footprint",
                fmt::format("step {} m must be > 0 and the growth {} m at least half of it", step_m,
                            grow_m));
  }
  const Vec2 dp = b.p - a.p;
  const double dtheta = wrap_angle(b.theta - a.theta);
  // No point of the rectangle moves farther than this over the whole motion.
  const double sweep = norm(dp) + radius_m() * std::abs(dtheta);
  const auto steps = static_cast<long>(std::ceil(sweep / step_m));
  for (long i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(i) / static_cast<double>(steps);
    if (!pose_free({a.p + t * dp, a.theta + t * dtheta}, grow_m)) return false;
  }
  return true;
}

}  // namespace tsd::geometry
