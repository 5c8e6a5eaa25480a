#include "tsd/sim/push_env.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "footprint.hpp"
#include "tsd/core/error.hpp"
#include "tsd/sim/wall_rays.hpp"

namespace tsd::sim {
namespace {

/// Uniform double in [lo, hi) from the generator's raw bits: the same on every platform.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

constexpr double kPi = 3.14159265358979323846;
/// Farther than this from a wall counts as far; bounds the wall-gap queries, m.
constexpr double kWallSearch = 0.5;
/// Placement attempts before an arena is declared too small.
constexpr int kPlacementTries = 10000;
/// On a course: attempts per drawn leg, and legs drawn before giving up.
constexpr int kCourseTries = 200;
constexpr int kCourseDraws = 100;

geometry::Box bounds_of(const std::vector<Ring>& walls) {
  geometry::Map m;
  m.parts.push_back({walls.front(), {}});
  return geometry::bounding_box(m);
}

/// Uniform index in [0, n), n ≥ 1.
std::size_t uniform_index(std::mt19937_64& rng, std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(uniform(rng, 0.0, static_cast<double>(n))));
}

}  // namespace

void validate_goal_headings(double fraction, double spread_rad) {
  if (!(fraction >= 0 && fraction <= 1)) {
    throw Error(ErrorKind::kUsage, "goal_heading_fraction",
                fmt::format("must be in [0, 1], got {}", fraction));
  }
  if (!(spread_rad >= 0 && spread_rad <= kPi / 2 + 1e-3)) {
    throw Error(ErrorKind::kUsage, "goal_heading_spread_rad",
                fmt::format("must be in [0, π/2], got {}", spread_rad));
  }
}

PushEnv::PushEnv(const EnvConfig& config, std::vector<Ring> walls, Vec2 goal, bool random_pallet,
                 Vec2 pallet_start)
    : config_(config),
      walls_(std::move(walls)),
      goal_(goal),
      first_goal_(goal),
      random_pallet_(random_pallet),
      pallet_start_(pallet_start) {
  config_.sim.validate();
  config_.mdp.validate();
  validate_goal_headings(config_.goal_heading_fraction, config_.goal_heading_spread_rad);
  if (config_.goal_chain < 1) {
    throw Error(ErrorKind::kUsage, "goal_chain",
                fmt::format("must be ≥ 1, got {}", config_.goal_chain));
  }
  if (!(config_.chain_leg_min_m > config_.mdp.eps_success_m) ||
      !(config_.chain_leg_max_m >= config_.chain_leg_min_m)) {
    throw Error(ErrorKind::kUsage, "chain_leg_min_m",
                fmt::format("legs must run from more than ε_success to at least their least "
                            "length, got {} to {} m",
                            config_.chain_leg_min_m, config_.chain_leg_max_m));
  }
  if (config_.course_chain < 0) {
    throw Error(ErrorKind::kUsage, "course_chain",
                fmt::format("must be ≥ 0, got {}", config_.course_chain));
  }
  if (!(config_.course_fraction >= 0 && config_.course_fraction <= 1)) {
    throw Error(ErrorKind::kUsage, "course_fraction",
                fmt::format("must be in [0, 1], got {}", config_.course_fraction));
  }
  if (!std::isfinite(config_.course_pallet_wall_gap_m) || config_.course_pallet_wall_gap_m < 0) {
    throw Error(ErrorKind::kUsage, "course_pallet_wall_gap_m",
                fmt::format("must be ≥ 0 m, got {}", config_.course_pallet_wall_gap_m));
  }
  bounds_ = bounds_of(walls_);
  arena_walls_ = walls_;
  arena_bounds_ = bounds_;
  if (config_.goal_chain > 1) {
    // A leg of the least length must fit from the first goal inside the inset.
    const double inset = config_.pallet_wall_gap_m +
                         0.5 * std::hypot(config_.sim.pallet_length_m, config_.sim.pallet_width_m);
    const double room = std::min({goal_.x - bounds_.min.x, bounds_.max.x - goal_.x,
                                  goal_.y - bounds_.min.y, bounds_.max.y - goal_.y}) -
                        inset;
    if (room < config_.chain_leg_min_m) {
      throw Error(ErrorKind::kUsage, "goal_chain",
                  fmt::format("a chain needs {:.2f} m of room round the first goal for its legs, "
                              "the pallet and its wall gap; this arena leaves {:.2f} m",
                              config_.chain_leg_min_m + inset, room + inset));
    }
  }
}

PushEnv::~PushEnv() = default;

std::unique_ptr<PushEnv> PushEnv::sle(double side_m, const EnvConfig& config) {
  if (!(side_m >= 3.0) || !std::isfinite(side_m)) {
    throw Error(ErrorKind::kUsage, "--sle",
                fmt::format("the SLE side must be ≥ 3 m, got {}", side_m));
  }
  const double h = side_m / 2;
  EnvConfig c = config;
  if (std::isnan(c.mdp.sle_side_m)) c.mdp.sle_side_m = side_m;
  return std::unique_ptr<PushEnv>(
      new PushEnv(c, {{{-h, -h}, {h, -h}, {h, h}, {-h, h}}}, {0, 0}, true, {0, 0}));
}

std::unique_ptr<PushEnv> PushEnv::on_map(const geometry::PolygonData& polygon, Vec2 pallet_start,
                                         Vec2 goal, const EnvConfig& config) {
  std::vector<Ring> walls{polygon.outer};
  walls.insert(walls.end(), polygon.holes.begin(), polygon.holes.end());
  return std::unique_ptr<PushEnv>(new PushEnv(config, std::move(walls), goal, false, pallet_start));
}

std::unique_ptr<PushEnv> PushEnv::fresh() const {
  // A chain's episodes start at its first goal, wherever this one's chain has got to.
  const Vec2 goal = config_.goal_chain > 1 || course_ != nullptr ? first_goal_ : goal_;
  std::unique_ptr<PushEnv> e(
      new PushEnv(config_, arena_walls_, goal, random_pallet_, pallet_start_));
  e->courses_ = courses_;
  return e;
}

void PushEnv::set_courses(std::shared_ptr<const std::vector<Course>> courses) {
  if (courses && !courses->empty()) {
    if (config_.mdp.wall_test != WallTest::kFootprint) {
      throw Error(ErrorKind::kUsage, "courses",
                  "the paper's wall tests are the SLE's; courses need the footprint test");
    }
    for (std::size_t i = 0; i < courses->size(); ++i) {
      const Course& c = (*courses)[i];
      if (c.walls.empty() || c.walls.front().size() < 3 || c.route.size() < 2) {
        throw Error(ErrorKind::kUsage, fmt::format("course {}", i),
                    fmt::format("needs an outer ring and at least two route points, got {} "
                                "rings and {} points",
                                c.walls.size(), c.route.size()));
      }
      if (!c.headings.empty() && c.headings.size() != c.route.size()) {
        throw Error(ErrorKind::kUsage, fmt::format("course {}", i),
                    fmt::format("needs no headings or one per route point, got {} for {}",
                                c.headings.size(), c.route.size()));
      }
    }
  } else {
    courses.reset();
  }
  courses_ = std::move(courses);
}

std::size_t PushEnv::observation_size() const {
  return frame_size(config_.mdp) * static_cast<std::size_t>(config_.mdp.frames);
}

std::optional<EpisodeStart> PushEnv::sample_start(std::mt19937_64& rng, int tries,
                                                  bool random_pallet, Vec2 pallet_at,
                                                  double pallet_gap, bool robot_behind) {
  const SimConfig& s = config_.sim;
  const double gap = config_.place_gap_m;
  for (int attempt = 0; attempt < tries; ++attempt) {
    Pose pallet{pallet_at, uniform(rng, -kPi, kPi)};
    if (random_pallet) {
      pallet.p = {uniform(rng, bounds_.min.x, bounds_.max.x),
                  uniform(rng, bounds_.min.y, bounds_.max.y)};
    }
    Pose robot{
        {uniform(rng, bounds_.min.x, bounds_.max.x), uniform(rng, bounds_.min.y, bounds_.max.y)},
        uniform(rng, -kPi, kPi)};
    if (!random_pallet) {
      // Near the pallet: within 1.5 m of its edge.
      const double r = uniform(rng, 0.0, 1.5) + s.pallet_length_m / 2 + s.robot_length_m;
      const double a = uniform(rng, -kPi, kPi);
      robot.p = pallet.p + r * heading(a);
    }
    if (distance(pallet.p, goal_) < 2 * config_.mdp.eps_success_m) continue;  // already there
    if (!detail::inside(walls_, robot.p) || !detail::inside(walls_, pallet.p)) continue;
    if (detail::overlap(robot, s.robot_length_m, s.robot_width_m, pallet, s.pallet_length_m,
                        s.pallet_width_m, gap)) {
      continue;
    }
    // The robot must fit behind the pallet, on the side away from the goal.
    const Vec2 u = (1.0 / distance(goal_, pallet.p)) * (goal_ - pallet.p);
    const double behind =
        detail::extent_along(pallet.theta, s.pallet_length_m, s.pallet_width_m, u) +
        s.robot_length_m / 2 + config_.room_behind_m;
    if (robot_behind && dot(robot.p - pallet.p, u) > -behind + 0.1) continue;
    const Pose pusher{pallet.p - behind * u, std::atan2(u.y, u.x)};
    world_->place(pusher, pallet);
    if (world_->robot_wall_gap(kWallSearch) < gap ||
        world_->pallet_wall_gap(std::max(kWallSearch, pallet_gap + 0.01)) < pallet_gap) {
      continue;
    }
    world_->place(robot, pallet);
    if (world_->robot_wall_gap(kWallSearch) < gap) continue;
    return EpisodeStart{robot, pallet};
  }
  return std::nullopt;
}

EpisodeStart PushEnv::start_on_course(std::mt19937_64& rng) {
  const double pallet_gap = std::max(config_.place_gap_m, config_.course_pallet_wall_gap_m);
  for (int draw = 0; draw < kCourseDraws; ++draw) {
    const Course& c = (*courses_)[uniform_index(rng, courses_->size())];
    const std::size_t j = uniform_index(rng, c.route.size() - 1);
    walls_ = c.walls;
    bounds_ = bounds_of(walls_);
    course_ = std::shared_ptr<const Course>(courses_, &c);
    course_goal_ = j + 1;
    goal_ = c.route[course_goal_];
    world_ = std::make_unique<PushWorld>(config_.sim, walls_, Pose{bounds_.min, 0},
                                         Pose{bounds_.max, 0});
    if (auto start = sample_start(rng, kCourseTries, false, c.route[j], pallet_gap)) return *start;
    // A route planned for the pallet's rectangle runs where it cannot keep that gap (a corridor
    // about as wide as it): there, as on a map, it keeps place_gap_m with the robot behind it.
    if (c.headings.empty()) continue;
    if (auto start =
            sample_start(rng, kCourseTries, false, c.route[j], config_.place_gap_m, true)) {
      return *start;
    }
  }
  throw Error(ErrorKind::kUsage, "courses",
              fmt::format("no room to place the robot and the pallet on {} legs drawn from the "
                          "courses",
                          kCourseDraws));
}

std::vector<float> PushEnv::reset(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  // The coin has a generator of its own: an episode in the arena is the paper's episode of the
  // same seed, with or without courses.
  std::mt19937_64 coin(seed ^ 0xC0'1D'C0'1DULL);
  // Goals' headings have a generator of their own: the episodes are the same with or without.
  heading_rng_.seed(seed ^ 0x4EAD'1E6ULL);
  // A course's route ahead is not the next episode's.
  forget_course_ahead();
  if (courses_ && uniform(coin, 0.0, 1.0) < config_.course_fraction) {
    const EpisodeStart start = start_on_course(rng);
    if (!course_->headings.empty()) {
      show_course_ahead();
    } else if (config_.goal_heading_fraction > 0) {
      goal_heading_ = draw_heading(start.pallet.p, goal_);
    }
    return begin(start);
  }
  use_arena();
  // A fresh world per episode: Box2D's state (contacts, warm starts) never leaks across seeds.
  world_ =
      std::make_unique<PushWorld>(config_.sim, walls_, Pose{bounds_.min, 0}, Pose{bounds_.max, 0});
  if (config_.goal_chain > 1) goal_ = first_goal_;  // a chain moved it; placement needs it
  std::optional<EpisodeStart> start =
      sample_start(rng, kPlacementTries, random_pallet_, pallet_start_,
                   std::max(config_.place_gap_m, config_.pallet_wall_gap_m), config_.robot_behind);
  if (!start && !random_pallet_) {
    // A start in a narrow place (a corridor about as wide as the pallet): the pallet only
    // place_gap_m from the walls, and the robot behind it, for it could not get round.
    start = sample_start(rng, kPlacementTries, false, pallet_start_, config_.place_gap_m, true);
  }
  if (!start) {
    throw Error(ErrorKind::kUsage, "", "no room to place the robot and the pallet in this arena");
  }
  if (config_.goal_heading_fraction > 0) {
    goal_heading_ = draw_heading(start->pallet.p, goal_);
  }
  std::vector<float> obs = reset_to(*start);
  chain_rng_.seed(seed ^ 0xC4A1'4C4A'1ULL);
  return obs;
}

void PushEnv::use_arena() {
  if (course_ == nullptr) return;
  goal_ = first_goal_;  // the course moved it, and its walls
  walls_ = arena_walls_;
  bounds_ = arena_bounds_;
  course_.reset();
}

void PushEnv::forget_course_ahead() {
  if (!route_told_) return;
  goal_heading_ = NAN;
  goal_after_.reset();
  turn_ahead_.reset();
  route_told_ = false;
}

void PushEnv::show_course_ahead() {
  const RouteAhead ahead = route_ahead(course_->route, course_->headings, course_goal_);
  // (Only a model of headings is shown them: a demonstrator is told what the model sees.)
  goal_heading_ = config_.mdp.observe_heading ? ahead.heading : NAN;
  route_told_ = true;
  goal_after_ = ahead.after;
  turn_ahead_ = ahead.turn;
}

Vec2 PushEnv::next_goal(Vec2 from) {
  const SimConfig& s = config_.sim;
  const double inset =
      config_.pallet_wall_gap_m + 0.5 * std::hypot(s.pallet_length_m, s.pallet_width_m);
  const Vec2 d = goal_ - from;
  const double last = norm(d) > 1e-9 ? std::atan2(d.y, d.x) : 0.0;
  Vec2 g = goal_;
  for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
    // After a hundred tries the turn may be any (a leg that ends near a wall).
    const double turn = attempt < 100 ? config_.chain_turn_rad : kPi;
    const double a = last + uniform(chain_rng_, -turn, turn);
    const double r = uniform(chain_rng_, config_.chain_leg_min_m, config_.chain_leg_max_m);
    g = goal_ + r * heading(a);
    if (g.x > bounds_.min.x + inset && g.x < bounds_.max.x - inset && g.y > bounds_.min.y + inset &&
        g.y < bounds_.max.y - inset && detail::inside(walls_, g)) {
      if (config_.goal_heading_fraction > 0) goal_heading_ = draw_heading(goal_, g);
      return g;
    }
  }
  // An arena too small for any leg: back to the start's goal.
  if (config_.goal_heading_fraction > 0) goal_heading_ = draw_heading(goal_, first_goal_);
  return first_goal_;
}

double PushEnv::draw_heading(Vec2 from, Vec2 goal) {
  const double coin = uniform(heading_rng_, 0.0, 1.0);
  const double spread = config_.goal_heading_spread_rad;
  const double turn = uniform(heading_rng_, -spread, spread);
  if (!(coin < config_.goal_heading_fraction)) return NAN;
  const Vec2 d = goal - from;
  const double along = norm(d) > 1e-9 ? std::atan2(d.y, d.x) : 0.0;
  return wrap_angle(2 * (along + turn)) / 2;  // modulo π, in [−π/2, π/2]
}

PushEnv::Frame PushEnv::frame_of(Pose robot, Pose pallet, Vec2 goal, double goal_heading) const {
  Frame out{};
  const auto f = frame_observation(robot, pallet.p, goal);
  std::copy(f.begin(), f.end(), out.begin());
  if (config_.mdp.observe_heading) {
    const auto h =
        heading_features(robot, pallet.theta, goal_heading, config_.mdp.observe_axis_always);
    std::copy(h.begin(), h.end(), out.begin() + f.size());
  }
  if (config_.mdp.observe_route) {
    const auto r =
        route_features(robot, pallet.theta, goal_after_, turn_ahead_, config_.mdp.route_range_m);
    auto at = std::copy(r.begin(), r.end(), out.begin() + 11);
    for (double d : wall_ranges(walls_, pallet.p, robot.theta, config_.mdp.wall_rays,
                                config_.mdp.wall_range_m)) {
      *at++ = static_cast<float>(d);
    }
  }
  return out;
}

double PushEnv::observed_heading() const {
  return config_.mdp.observe_heading ? goal_heading_ : NAN;
}

double PushEnv::heading_to_reach() const {
  return config_.mdp.observe_route && goal_after_ ? NAN : observed_heading();
}

void PushEnv::refresh_frames() {
  frames_.clear();
  for (const auto& [robot, pallet] : history_) {
    frames_.push_back(frame_of(robot, pallet, goal_, goal_heading_));
  }
}

std::vector<float> PushEnv::set_goal_heading(double heading_rad) {
  goal_heading_ = heading_rad;
  if (world_ == nullptr) return {};
  if (config_.mdp.observe_heading) refresh_frames();
  return stacked();
}

std::vector<float> PushEnv::reset_to(const EpisodeStart& start) {
  use_arena();
  if (config_.goal_chain > 1) goal_ = first_goal_;
  return begin(start);
}

std::vector<float> PushEnv::begin(const EpisodeStart& start) {
  world_ = std::make_unique<PushWorld>(config_.sim, walls_, start.robot, start.pallet);
  steps_ = 0;
  const int course_chain = config_.course_chain > 0 ? config_.course_chain : config_.goal_chain;
  goals_left_ = course_ != nullptr
                    ? std::min(course_chain, static_cast<int>(course_->route.size() - course_goal_))
                    : config_.goal_chain;
  leg_from_ = start.pallet.p;
  chain_rng_.seed(0xC4A1'4C4A'1ULL);
  object_near_ = false;
  robot_near_ = false;
  object_travel_ = 0.0;
  robot_travel_ = 0.0;
  // Eq. (3): identical frames at reset.
  history_.assign(static_cast<std::size_t>(config_.mdp.frames),
                  {world_->robot(), world_->pallet()});
  refresh_frames();
  return stacked();
}

std::vector<float> PushEnv::set_goal(Vec2 goal) {
  goal_ = goal;
  // Every stacked frame refers to the new goal (the poses are remembered, not just the frames).
  refresh_frames();
  return stacked();
}

std::vector<float> PushEnv::stacked() const {
  std::vector<float> out;
  out.reserve(observation_size());
  const auto n = static_cast<std::ptrdiff_t>(frame_size(config_.mdp));
  for (const Frame& f : frames_) out.insert(out.end(), f.begin(), f.begin() + n);
  return out;
}

bool PushEnv::near_wall(double gap, Vec2 centre) const {
  const MdpConfig& m = config_.mdp;
  const double limit = m.sle_side_m / 2 - m.eps_margin_m;
  switch (m.wall_test) {
    case WallTest::kFootprint:
      return gap < m.eps_margin_m;
    case WallTest::kPaperL1:
      return std::abs(centre.x - first_goal_.x) + std::abs(centre.y - first_goal_.y) > limit;
    case WallTest::kPaperLinf:
      return std::max(std::abs(centre.x - first_goal_.x), std::abs(centre.y - first_goal_.y)) >
             limit;
  }
  return false;
}

StepOutcome PushEnv::step(std::size_t action) {
  const MdpConfig& m = config_.mdp;
  const Pose r0 = world_->robot();
  const Pose o0 = world_->pallet();
  const Command cmd = command_of(action, m);
  world_->step(cmd.v, cmd.omega);
  ++steps_;
  const Pose r1 = world_->robot();
  const Pose o1 = world_->pallet();
  object_travel_ += distance(o0.p, o1.p);
  robot_travel_ += distance(r0.p, r1.p);

  frames_.pop_front();
  frames_.push_back(frame_of(r1, o1, goal_, goal_heading_));
  history_.pop_front();
  history_.emplace_back(r1, o1);

  StepOutcome out;
  const bool object_near = near_wall(
      m.wall_test == WallTest::kFootprint ? world_->pallet_wall_gap(kWallSearch) : 0.0, o1.p);
  const bool robot_near = near_wall(
      m.wall_test == WallTest::kFootprint ? world_->robot_wall_gap(kWallSearch) : 0.0, r1.p);
  object_near_ = object_near;
  robot_near_ = robot_near;
  const double h = heading_to_reach();
  const StepReward r = step_reward(r0.p, o0.p, r1.p, o1.p, goal_, object_near, robot_near, m,
                                   axis_error(o0.theta, h), axis_error(o1.theta, h));
  out.reward = r.reward;
  bool next_leg = false;
  if (r.reached) {
    if (--goals_left_ > 0) {
      next_leg = true;  // the chain goes on: the next goal, and no end
    } else {
      out.terminated = true;
      out.ending = Ending::kSuccess;
    }
  }
  if (!out.terminated && m.terminate_on_collision && (object_near || robot_near)) {
    out.terminated = true;
    out.ending = Ending::kCollision;
  }
  if (!out.terminated && steps_ >= m.max_steps) {
    out.truncated = true;
    out.ending = Ending::kStepLimit;
  }
  if (next_leg) {
    const Vec2 from = leg_from_;
    leg_from_ = o1.p;
    if (course_ == nullptr) {
      out.observation = set_goal(next_goal(from));
      return out;
    }
    const Vec2 next = course_->route[++course_goal_];
    if (!course_->headings.empty()) {
      show_course_ahead();
    } else if (config_.goal_heading_fraction > 0) {
      goal_heading_ = draw_heading(goal_, next);
    }
    out.observation = set_goal(next);
    return out;
  }
  out.observation = stacked();
  return out;
}

std::vector<double> PushEnv::state() const {
  const Pose r = world_->robot();
  const Pose o = world_->pallet();
  return {r.p.x,
          r.p.y,
          r.theta,
          o.p.x,
          o.p.y,
          object_near_ ? 1.0 : 0.0,
          robot_near_ ? 1.0 : 0.0,
          o.theta,
          observed_heading()};
}

namespace {

Pose robot_of(const std::vector<double>& s) {
  return {{s[0], s[1]}, s[2]};
}
Vec2 pallet_of(const std::vector<double>& s) {
  return {s[3], s[4]};
}
Vec2 goal_of(std::span<const double> g) {
  return {g[0], g[1]};
}
/// A goal's heading, NaN for none.
double heading_of(std::span<const double> g) {
  return g.size() > 2 ? g[2] : NAN;
}

}  // namespace

std::vector<double> PushEnv::achieved_goal(std::span<const double> state) const {
  return {state[3], state[4], std::isfinite(state[8]) ? state[7] : NAN};
}

bool PushEnv::reached(std::span<const double> state, std::span<const double> goal) const {
  const double e = config_.mdp.observe_heading ? axis_error(state[7], heading_of(goal)) : NAN;
  return distance(Vec2{state[3], state[4]}, goal_of(goal)) < config_.mdp.eps_success_m &&
         !(e >= config_.mdp.eps_heading_rad);
}

std::vector<float> PushEnv::observe(std::span<const std::vector<double>> states, std::size_t t,
                                    std::span<const double> goal) const {
  const auto frames = static_cast<std::size_t>(config_.mdp.frames);
  std::vector<float> out;
  out.reserve(observation_size());
  for (std::size_t k = 0; k < frames; ++k) {
    const std::size_t i = t + k + 1 >= frames ? t + k + 1 - frames : 0;
    const Frame f = frame_of(robot_of(states[i]), {pallet_of(states[i]), states[i][7]},
                             goal_of(goal), heading_of(goal));
    out.insert(out.end(), f.begin(),
               f.begin() + static_cast<std::ptrdiff_t>(frame_size(config_.mdp)));
  }
  return out;
}

std::vector<float> PushEnv::observe_start(std::span<const std::vector<double>> states,
                                          std::span<const double> goal) const {
  return observe(states, 0, goal);
}

Relabelled PushEnv::relabel(std::span<const std::vector<double>> states, std::size_t t,
                            std::span<const double> goal) const {
  const MdpConfig& m = config_.mdp;
  const Vec2 g = goal_of(goal);
  const std::vector<double>& before = states[t - 1];
  const std::vector<double>& after = states[t];
  const bool object_near = after[5] != 0.0;
  const bool robot_near = after[6] != 0.0;
  Relabelled out;
  out.observation = observe(states, t, goal);
  const double h = m.observe_heading ? heading_of(goal) : NAN;
  const StepReward r =
      step_reward(robot_of(before).p, pallet_of(before), robot_of(after).p, pallet_of(after), g,
                  object_near, robot_near, m, axis_error(before[7], h), axis_error(after[7], h));
  out.reward = r.reward;
  out.terminated = r.reached;
  if (m.terminate_on_collision && (object_near || robot_near)) out.terminated = true;
  return out;
}

}  // namespace tsd::sim
