#include "sim/nav/global_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>

#include "base/check.h"
#include "base/random.h"

namespace faultbench::sim::nav {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Any fixed value: it only fixes OMPL's process-wide seed sequence, and every RNG this file uses
// is re-seeded locally from the plan's seed anyway.
constexpr std::uint_fast32_t kOmplProcessSeed = 0x5eedf417u;

struct Point2 {
  double x = 0.0;  // m, map frame
  double y = 0.0;  // m, map frame
};

// Silences OMPL and fixes its seed sequence, once per process, before the first OMPL object.
void prepare_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::noOutputHandler();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(kOmplProcessSeed);
  });
}

// OMPL's RNG takes a 32-bit seed; a named child stream keeps the sampler and the tree apart.
std::uint_fast32_t ompl_seed(std::uint64_t seed, const char* stream_name) {
  return static_cast<std::uint_fast32_t>(base::Rng(seed).child(stream_name).next_u64() &
                                         0xffffffffu);
}

// The default uniform sampler, but on a local seed rather than the next one of the process.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// RRT-Connect with its own RNG on a local seed.
class SeededRrtConnect final : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

Point2 point_of(const ob::State* state) {
  const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

// OMPL motion checks through the planner's certified segment test, so the tree, the shortcut
// pass and the straight-line test agree exactly.
class SegmentValidator final : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const GlobalPlanner& planner)
      : ob::MotionValidator(si), planner_(planner) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Point2 a = point_of(s1), b = point_of(s2);
    const bool free = planner_.segment_is_free(a.x, a.y, b.x, b.y);
    ++(free ? valid_ : invalid_);
    return free;
  }

  // The last valid state is the start of the first blocked piece of validity_resolution length.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const Point2 a = point_of(s1), b = point_of(s2);
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const int n =
        std::max(1, static_cast<int>(std::ceil(length / planner_.config().validity_resolution)));
    int k = 0;
    for (; k < n; ++k) {
      const double t0 = static_cast<double>(k) / n, t1 = static_cast<double>(k + 1) / n;
      if (!planner_.segment_is_free(a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y),
                                    a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y))) {
        break;
      }
    }
    last_valid.second = static_cast<double>(k) / n;
    if (last_valid.first != nullptr) {
      si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    }
    return false;
  }

 private:
  const GlobalPlanner& planner_;
};

// Drops repeated vertices, which would give zero-length segments without a direction.
std::vector<Point2> without_repeats(const std::vector<Point2>& vertices) {
  std::vector<Point2> out;
  for (const Point2& p : vertices) {
    if (out.empty() || out.back().x != p.x || out.back().y != p.y) out.push_back(p);
  }
  return out;
}

// The RRT-Connect path from start to goal (map frame), every RNG seeded from seed; empty when
// none is found within max_iterations.
std::vector<Point2> rrt_connect(const GlobalPlanner& planner, const KnownMap& map, Point2 start,
                                Point2 goal, std::uint64_t seed) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, map.min_x);
  bounds.setHigh(0, map.max_x);
  bounds.setLow(1, map.min_y);
  bounds.setHigh(1, map.max_y);
  space->setBounds(bounds);
  const std::uint_fast32_t sampler_seed = ompl_seed(seed, "planner_sampler");
  space->setStateSamplerAllocator([sampler_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, sampler_seed);
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&planner](const ob::State* state) {
    const Point2 p = point_of(state);
    return planner.point_is_free(p.x, p.y);
  });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, planner));
  si->setup();

  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start_state(space), goal_state(space);
  start_state[0] = start.x;
  start_state[1] = start.y;
  goal_state[0] = goal.x;
  goal_state[1] = goal.y;
  problem->setStartAndGoalStates(start_state, goal_state);

  auto rrt = std::make_shared<SeededRrtConnect>(si, ompl_seed(seed, "planner_tree"));
  rrt->setRange(planner.config().extend_distance);
  rrt->setProblemDefinition(problem);
  // Linear search is exact and draws no random numbers; GNAT picks pivots with an RNG that
  // cannot be seeded locally. Also runs the planner's setup.
  rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();

  ob::IterationTerminationCondition iterations(
      static_cast<unsigned>(planner.config().max_iterations));
  const ob::PlannerTerminationCondition stop = iterations;
  rrt->solve(stop);
  if (!problem->hasExactSolution()) return {};

  const auto* solution = problem->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Point2> path;
  for (std::size_t i = 0; i < solution->getStateCount(); ++i) {
    path.push_back(point_of(solution->getState(static_cast<unsigned>(i))));
  }
  return without_repeats(path);
}

// Deterministic shortcut: from each kept vertex, jump to the furthest one still in sight. The
// tree's own edges are free, so the scan always reaches at least the next vertex.
std::vector<Point2> shortcut(const GlobalPlanner& planner, const std::vector<Point2>& path) {
  std::vector<Point2> out = {path.front()};
  for (std::size_t i = 0; i + 1 < path.size();) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !planner.segment_is_free(path[i].x, path[i].y, path[j].x, path[j].y)) {
      --j;
    }
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

GlobalPlanner::GlobalPlanner(const KnownMap& map, const PlannerConfig& config)
    : map_(map), config_(config) {
  FB_CHECK(map_.max_x > map_.min_x && map_.max_y > map_.min_y);
  FB_CHECK(config_.inflation_radius >= 0.0);
  FB_CHECK(config_.max_iterations > 0);
  FB_CHECK(config_.validity_resolution > 0.0);
  FB_CHECK(config_.extend_distance > 0.0);
  prepare_ompl_once();
}

bool GlobalPlanner::point_is_free(double x, double y) const {
  const bool inside = x >= map_.min_x && x <= map_.max_x && y >= map_.min_y && y <= map_.max_y;
  return inside && map_.distance_to_nearest_box(x, y) >= config_.inflation_radius;
}

bool GlobalPlanner::segment_is_free(double x0, double y0, double x1, double y1) const {
  // Sample in one canonical direction, so a segment and its reverse get the same answer.
  if (std::tie(x1, y1) < std::tie(x0, y0)) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  // The bounds are convex: both ends inside keeps the whole segment inside (and finite).
  if (!point_is_free(x0, y0) || !point_is_free(x1, y1)) return false;
  const double r = config_.inflation_radius;
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(length / config_.validity_resolution)));
  const double step = length / n;
  double previous = map_.distance_to_nearest_box(x0, y0);
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const double c = k == n ? map_.distance_to_nearest_box(x1, y1)
                            : map_.distance_to_nearest_box(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
    // Clearance is 1-Lipschitz, so a point between samples a and b (step apart) has clearance
    // of at least (c(a) + c(b) - step) / 2; requiring that to be >= r certifies the piece.
    if (!(c >= r) || !(previous + c >= 2.0 * r + step)) return false;
    previous = c;
  }
  return true;
}

PlannedPath GlobalPlanner::plan(const Pose2& start, const Pose2& goal, std::uint64_t seed) const {
  PlannedPath out;
  if (!point_is_free(start.x, start.y)) {
    out.status = PlanStatus::kStartInCollision;
    return out;
  }
  if (!point_is_free(goal.x, goal.y)) {
    out.status = PlanStatus::kGoalInCollision;
    return out;
  }

  std::vector<Point2> vertices;
  if (segment_is_free(start.x, start.y, goal.x, goal.y)) {
    vertices = {{start.x, start.y}, {goal.x, goal.y}};
    out.status = PlanStatus::kStraightLine;
  } else {
    const std::vector<Point2> tree_path =
        rrt_connect(*this, map_, {start.x, start.y}, {goal.x, goal.y}, seed);
    if (tree_path.empty()) {
      out.status = PlanStatus::kNoPathFound;
      return out;
    }
    vertices = shortcut(*this, tree_path);
    out.status = PlanStatus::kSampled;
  }

  vertices = without_repeats(vertices);
  out.found = true;
  out.poses.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    double yaw = wrap_angle(goal.yaw);
    if (i + 1 < vertices.size()) {
      const double dx = vertices[i + 1].x - vertices[i].x, dy = vertices[i + 1].y - vertices[i].y;
      yaw = std::atan2(dy, dx);
      out.length += std::hypot(dx, dy);
    }
    out.poses.push_back({vertices[i].x, vertices[i].y, yaw});
  }
  return out;
}

}  // namespace faultbench::sim::nav
