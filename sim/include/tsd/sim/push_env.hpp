#pragma once
// The pushing task as an Environment: the paper's SLE, or any map with any goal.

#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <random>

#include "tsd/core/environment.hpp"
#include "tsd/geometry/map.hpp"
#include "tsd/sim/mdp.hpp"
#include "tsd/sim/push_world.hpp"
#include "tsd/sim/turn_ahead.hpp"

namespace tsd::sim {

/// Everything that defines an environment besides its walls.
struct EnvConfig {
  SimConfig sim;
  MdpConfig mdp;
  double place_gap_m = 0.05;  ///< m, least gap between bodies, and to walls, at the start
  /// m, the pallet is placed only where the robot fits behind it on the side away from the goal
  /// (a pallet flush against a wall cannot be pushed off it by a robot that only pushes).
  double room_behind_m = 0.2;
  /// m, least gap between the pallet's footprint and every wall at the start: the robot's width
  /// and twice ε_margin, so it can drive all the way round the pallet (the paper does not say
  /// how it placed the object; docs/paper-mapping.md). place_gap_m allows every start.
  double pallet_wall_gap_m = 0.506;
  /// Where the robot starts (ours; the paper does not say for transport): false, anywhere free
  /// near the pallet (within 1.5 m on a map, anywhere in the SLE), on any side of it; true, only
  /// on its side away from the goal, behind its back face along the line to the goal by at
  /// least the robot's half length less 0.1 m plus room_behind_m (a robot set down at its load
  /// to push it). Not on a training course (PushEnv::set_courses), whose robot is always near.
  bool robot_behind = false;
  /// Goals per SLE episode (ours, to learn to carry the pallet on through a turn as transport
  /// does at a sub-goal): when the pallet reaches one (the reward r_success, the episode going
  /// on), the next is drawn chain_leg_min_m to chain_leg_max_m on from it, turned from the last
  /// leg's direction by up to chain_turn_rad either way, and at least pallet_wall_gap_m plus
  /// the pallet's half diagonal inside the walls; the episode succeeds at the last. 1: the
  /// paper's one goal.
  int goal_chain = 1;
  double chain_leg_min_m = 1.0;    ///< m
  double chain_leg_max_m = 2.0;    ///< m, transport's legs when chains were made
  double chain_turn_rad = 1.5708;  ///< rad, 90°
  /// Ours, with MdpConfig::observe_heading: the share of goals (each SLE episode's first, and
  /// each of a chain's) given a heading; the others have none. 0: the goals keep the heading
  /// set_goal_heading gave (transport's).
  double goal_heading_fraction = 0.0;
  /// rad: a goal's heading is its leg's direction (from where the pallet began the leg) turned
  /// by up to this either way, uniformly; π/2: any heading.
  double goal_heading_spread_rad = 1.5708;
  /// With courses (PushEnv::set_courses; ours): the share of episodes run on a course rather
  /// than in the arena.
  double course_fraction = 0.5;
  /// Goals per episode on a course (ours): the route's next sub-goals up to this many, the
  /// episode succeeding at the last; 0: goal_chain.
  int course_chain = 0;
  /// m, least gap between the pallet's footprint and every wall at a course's start (a
  /// sub-goal keeps the pallet's centre only the planner's clearance from the walls).
  double course_pallet_wall_gap_m = 0.2;
};

/// A training course (ours): a corridor's walls and the route a planner laid through it, so
/// that the skill meets the turns and the walls transport meets. Plain points: the sim knows
/// no planner.
struct Course {
  std::vector<Ring> walls;  ///< the outer ring, then any holes, m
  std::vector<Vec2> route;  ///< the start, then every sub-goal, m (at least two points)
  /// rad, the pallet's heading at each route point (NaN where none; the start's is not used),
  /// as a route planned for its rectangle gives them; empty for none. With them, an episode's
  /// goals carry their headings and the route ahead is told (route_ahead), as transport does.
  std::vector<double> headings;
};

/// Throws Error(kUsage) naming the field unless the share of goals with a heading is in [0, 1]
/// and their spread in [0, π/2] rad (EnvConfig::goal_heading_fraction, goal_heading_spread_rad).
void validate_goal_headings(double fraction, double spread_rad);

/// An episode's start: the robot's and the pallet's poses.
struct EpisodeStart {
  Pose robot;
  Pose pallet;
};

/// The pushing MDP in a Box2D world. reset(seed) rebuilds the world, so the same seed gives
/// the same episode bit for bit. Not thread-safe; use one per thread.
class PushEnv : public Environment, public GoalEnvironment {
 public:
  /// The standard learning environment: an L × L square centred on the goal at the origin;
  /// robot and pallet placed uniformly at random, not overlapping, inside it.
  static std::unique_ptr<PushEnv> sle(double side_m, const EnvConfig& config);
  /// A map part: its outer ring and holes are the walls; each episode the pallet starts at
  /// `pallet_start` with a random heading and the robot at a random free pose within 1.5 m of it
  /// (behind it with EnvConfig::robot_behind).
  /// Where the pallet cannot keep pallet_wall_gap_m from the walls there (a narrow corridor), it
  /// keeps place_gap_m and the robot starts on its side away from the goal.
  static std::unique_ptr<PushEnv> on_map(const geometry::PolygonData& polygon, Vec2 pallet_start,
                                         Vec2 goal, const EnvConfig& config);
  ~PushEnv() override;
  /// Another environment with the same walls, goal and configuration (for another thread); it
  /// starts no episode.
  std::unique_ptr<PushEnv> fresh() const;
  /// Ours: from the next reset, a share (EnvConfig::course_fraction) of the episodes run on
  /// one of `courses` instead: a course and a leg of its route drawn at random, the pallet at
  /// the leg's start with a random heading and the robot within 1.5 m of it, the goals the
  /// route's next sub-goals (up to course_chain of them, or goal_chain's; the episode
  /// succeeding at the last).
  /// Throws Error(kUsage) for a course with fewer than two route points or no walls, or for
  /// the paper's wall tests (they are the SLE's). No courses: the episodes are unchanged.
  void set_courses(std::shared_ptr<const std::vector<Course>> courses);
  /// Whether the episode under way is on a course.
  bool on_course() const { return course_ != nullptr; }

  std::size_t observation_size() const override;
  std::size_t action_count() const override { return kActionCount; }
  std::vector<float> reset(std::uint64_t seed) override;
  StepOutcome step(std::size_t action) override;

  // GoalEnvironment: a state is [robot x, y, θ, pallet x, y, pallet at a wall, robot at a wall,
  // pallet θ, the goal's heading] (m, rad, 0/1, rad, rad or NaN), a goal the pallet's position
  // and, when the state's goal had a heading, its long axis' heading (else NaN). The wall flags
  // are those the step found: the walls do not move with the goal.
  std::vector<double> state() const override;
  std::vector<double> achieved_goal(std::span<const double> state) const override;
  bool reached(std::span<const double> state, std::span<const double> goal) const override;
  Relabelled relabel(std::span<const std::vector<double>> states, std::size_t t,
                     std::span<const double> goal) const override;
  std::vector<float> observe_start(std::span<const std::vector<double>> states,
                                   std::span<const double> goal) const override;

  /// Starts an episode from given poses instead of random ones.
  std::vector<float> reset_to(const EpisodeStart& start);
  /// Changes the goal mid-episode (sub-goals) and returns the observation relative to it: every
  /// stacked frame is recomputed from the remembered poses. The step count carries on.
  std::vector<float> set_goal(Vec2 goal);
  /// Ours (routes planned for the pallet's rectangle): the heading its long axis should have at
  /// the goal, rad, modulo π; NaN for none. Only a policy that reads it uses it (the scripted
  /// pusher, or a model with MdpConfig::observe_heading: the observation holds it); kept until
  /// set again (set_goal and reset leave it, unless goal_heading_fraction draws headings).
  /// Returns the observation with it.
  std::vector<float> set_goal_heading(double heading_rad);
  double goal_heading() const { return goal_heading_; }
  /// rad: the heading the pallet's axis must reach at the goal for it to count reached (the
  /// success term of eq. 5, and transport's sub-goal), NaN for none: the goal's heading for a
  /// model that observes headings, except that one that also observes the route is judged at a
  /// sub-goal with one after it by its position alone, as the scripted pusher is (at a turn too
  /// narrow to make at the goal it is handed over on the way).
  double heading_to_reach() const;
  /// Ours, with goal headings: the sub-goal after this one and its heading (rad, NaN for none),
  /// for a policy that prepares a turn it cannot make at the goal; none at the last. Kept until
  /// set again (or an episode on a course tells its own). A model that observes the route
  /// (MdpConfig::observe_route) sees it and set_turn_ahead's from the next set_goal, reset or
  /// step.
  void set_goal_after(std::optional<Pose> next) { goal_after_ = next; }
  std::optional<Pose> goal_after() const { return goal_after_; }
  /// Ours, with goal headings: the route's next turn from here on; none on a straight way.
  void set_turn_ahead(std::optional<TurnAhead> turn) { turn_ahead_ = turn; }
  std::optional<TurnAhead> turn_ahead() const { return turn_ahead_; }

  Vec2 goal() const { return goal_; }
  const PushWorld& world() const { return *world_; }
  const EnvConfig& config() const { return config_; }
  int steps() const { return steps_; }
  double object_travel_m() const { return object_travel_; }
  double robot_travel_m() const { return robot_travel_; }
  /// The walls, as given.
  const std::vector<Ring>& walls() const { return walls_; }

 private:
  PushEnv(const EnvConfig& config, std::vector<Ring> walls, Vec2 goal, bool random_pallet,
          Vec2 pallet_start);
  /// A random start for the current walls and goal; nullopt after `tries` failed attempts.
  /// `robot_behind`: the robot only on the side of the pallet away from the goal.
  std::optional<EpisodeStart> sample_start(std::mt19937_64& rng, int tries, bool random_pallet,
                                           Vec2 pallet_at, double pallet_gap,
                                           bool robot_behind = false);
  /// Back to the walls the environment was made with (after a course).
  void use_arena();
  /// Draws a course, a leg and a start; makes the world. Throws when no course has room.
  EpisodeStart start_on_course(std::mt19937_64& rng);
  /// Makes the world at `start` and begins the episode (the goal already set).
  std::vector<float> begin(const EpisodeStart& start);
  bool near_wall(double gap, Vec2 centre) const;
  /// The chain's next goal after goal_ (the last leg ran from `from`).
  Vec2 next_goal(Vec2 from);
  /// On a course with headings: the heading of the goal in force, the route after it and its
  /// next turn, from the course's route (route_ahead).
  void show_course_ahead();
  /// Forgets what show_course_ahead told (at each episode's start).
  void forget_course_ahead();
  /// A heading for a training goal at `goal` on a leg from `from` (goal_heading_fraction of
  /// them), or NaN; from heading_rng_.
  double draw_heading(Vec2 from, Vec2 goal);
  /// One frame of the observation: eq. (2), heading_features after it with observe_heading,
  /// then route_features and the wall readings with observe_route (its first frame_size values).
  using Frame = std::array<float, 11 + 12 + 64>;
  Frame frame_of(Pose robot, Pose pallet, Vec2 goal, double goal_heading) const;
  /// The goal's heading as the MDP sees it: NaN unless it observes headings.
  double observed_heading() const;
  /// Recomputes every stacked frame from the remembered poses (after the goal changed).
  void refresh_frames();
  std::vector<float> stacked() const;
  /// Eqs. (2)–(3) at step t of `states` with `goal` (a GoalEnvironment goal; frames before the
  /// reset repeat it).
  std::vector<float> observe(std::span<const std::vector<double>> states, std::size_t t,
                             std::span<const double> goal) const;

  EnvConfig config_;
  std::vector<Ring> walls_;  ///< this episode's walls
  geometry::Box bounds_;
  std::vector<Ring> arena_walls_;  ///< the walls the environment was made with
  geometry::Box arena_bounds_;
  std::shared_ptr<const std::vector<Course>> courses_;
  /// The episode's course, or none; it keeps its vector alive (set_courses may replace it).
  std::shared_ptr<const Course> course_;
  std::size_t course_goal_ = 0;  ///< the index in its route of the goal in force
  Vec2 goal_;
  double goal_heading_ = NAN;            ///< rad, none when NaN
  std::optional<Pose> goal_after_;       ///< the sub-goal after goal_, with its heading
  std::optional<TurnAhead> turn_ahead_;  ///< the route's next turn
  bool route_told_ = false;              ///< the three above told by a course
  Vec2 first_goal_;                      ///< the goal every episode starts with
  int goals_left_ = 1;                   ///< of the chain, this one included
  Vec2 leg_from_;                        ///< where the pallet was when this leg began
  std::mt19937_64 chain_rng_;            ///< the chain's goals, seeded by the episode
  std::mt19937_64 heading_rng_;          ///< the goals' headings, seeded by the episode
  bool random_pallet_;
  Vec2 pallet_start_;
  std::unique_ptr<PushWorld> world_;
  std::deque<Frame> frames_;
  std::deque<std::pair<Pose, Pose>> history_;  ///< robot and pallet pose of each frame
  int steps_ = 0;
  bool object_near_ = false;  ///< the last step's wall terms
  bool robot_near_ = false;
  double object_travel_ = 0.0;
  double robot_travel_ = 0.0;
};

}  // namespace tsd::sim
