#include "checked_backends.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <utility>

#include "narrowgap/plugin/plugin_error.h"

namespace narrowgap::detail {

namespace {

// What the wrappers of one plugin share: its name, for the messages.
class Guard {
 public:
  explicit Guard(std::string plugin) : plugin_(std::move(plugin)) {}
  const std::string& plugin() const { return plugin_; }

  // Calls f(); an exception escaping the plugin becomes PluginError.
  template <typename F>
  decltype(auto) call(const char* method, F&& f) const {
    try {
      return f();
    } catch (const PluginError&) {
      throw;  // another wrapped backend this one called failed first
    } catch (const std::exception& e) {
      throw PluginError(plugin_, std::string(method) + " threw: " + e.what());
    } catch (...) {
      throw PluginError(plugin_, std::string(method) + " threw an exception that is not a std::exception");
    }
  }

  [[noreturn]] void fail(const char* method, const std::string& what) const {
    throw PluginError(plugin_, std::string(method) + " " + what);
  }

 private:
  std::string plugin_;
};

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+infinity" : "-infinity";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// NaN is never a distance; -infinity neither; +infinity means "none in range".
bool badDistance(double d) { return std::isnan(d) || d == -INFINITY; }

class CheckedCollisionWorld final : public CollisionWorld {
 public:
  CheckedCollisionWorld(std::unique_ptr<CollisionWorld> inner, std::shared_ptr<const Guard> guard, int shapes,
                        int obstacles)
      : inner_(std::move(inner)), guard_(std::move(guard)), shapes_(shapes), obstacles_(obstacles) {}

  CollisionCapabilities capabilities() const override {
    return guard_->call("capabilities", [&] { return inner_->capabilities(); });
  }
  std::unique_ptr<CollisionWorld> clone() const override {
    std::unique_ptr<CollisionWorld> copy = guard_->call("clone", [&] { return inner_->clone(); });
    if (!copy) guard_->fail("clone", "returned no instance");
    return std::make_unique<CheckedCollisionWorld>(std::move(copy), guard_, shapes_, obstacles_);
  }
  void setBodyPoses(std::span<const Eigen::Isometry3d> X_WS) override {
    guard_->call("setBodyPoses", [&] { inner_->setBodyPoses(X_WS); });
  }
  void bodyDistances(const DistanceQuery& query, std::vector<ShapeDistance>& out) override {
    guard_->call("bodyDistances", [&] { inner_->bodyDistances(query, out); });
    for (const ShapeDistance& d : out) check("bodyDistances", d, obstacles_);
  }
  ShapeDistance minBodyDistance(const DistanceQuery& query) override {
    ShapeDistance d = guard_->call("minBodyDistance", [&] { return inner_->minBodyDistance(query); });
    check("minBodyDistance", d, obstacles_);
    return d;
  }
  void selfDistances(double max_distance_mm, std::vector<ShapeDistance>& out) override {
    guard_->call("selfDistances", [&] { inner_->selfDistances(max_distance_mm, out); });
    for (const ShapeDistance& d : out) check("selfDistances", d, shapes_);
  }
  bool segmentHits(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) override {
    return guard_->call("segmentHits", [&] { return inner_->segmentHits(a_W, b_W); });
  }
  double sphereDistance(const Eigen::Vector3d& center_W, double radius_mm, int* obstacle) override {
    const double d =
        guard_->call("sphereDistance", [&] { return inner_->sphereDistance(center_W, radius_mm, obstacle); });
    if (badDistance(d)) guard_->fail("sphereDistance", "returned " + number(d));
    return d;
  }
  bool sphereFree(const Eigen::Vector3d& center_W, double radius_mm) override {
    return guard_->call("sphereFree", [&] { return inner_->sphereFree(center_W, radius_mm); });
  }

 private:
  // `others`: how many things `obstacle` may index (obstacles, or shapes for self pairs).
  void check(const char* method, const ShapeDistance& d, int others) const {
    if (badDistance(d.distance_mm)) guard_->fail(method, "returned a distance of " + number(d.distance_mm));
    if (std::isinf(d.distance_mm)) return;  // nothing within range: the rest is unset
    if (d.shape < 0 || d.shape >= shapes_) {
      guard_->fail(method, "returned body shape " + std::to_string(d.shape) + ", out of range [0, " +
                               std::to_string(shapes_) + ")");
    }
    if (d.obstacle < 0 || d.obstacle >= others) {
      guard_->fail(method, "returned obstacle " + std::to_string(d.obstacle) + ", out of range [0, " +
                               std::to_string(others) + ")");
    }
    if (!d.p_W_shape.allFinite() || !d.p_W_obstacle.allFinite() || !d.normal_W.allFinite()) {
      guard_->fail(method, "returned a non-finite witness point or normal at distance " + number(d.distance_mm) +
                               " mm (body shape " + std::to_string(d.shape) + ")");
    }
  }

  std::unique_ptr<CollisionWorld> inner_;
  std::shared_ptr<const Guard> guard_;
  int shapes_;
  int obstacles_;
};

class CheckedIkSolver final : public IkSolver {
 public:
  CheckedIkSolver(std::unique_ptr<IkSolver> inner, std::shared_ptr<const Guard> guard)
      : inner_(std::move(inner)), guard_(std::move(guard)) {}

  IkCapabilities capabilities() const override {
    return guard_->call("capabilities", [&] { return inner_->capabilities(); });
  }
  std::unique_ptr<IkSolver> clone() const override {
    std::unique_ptr<IkSolver> copy = guard_->call("clone", [&] { return inner_->clone(); });
    if (!copy) guard_->fail("clone", "returned no instance");
    return std::make_unique<CheckedIkSolver>(std::move(copy), guard_);
  }
  IkResult solve(const IkProblem& problem, Eigen::VectorXd& q) override {
    const Eigen::Index size = q.size();
    const bool finite_start = q.allFinite();
    IkResult result = guard_->call("solve", [&] { return inner_->solve(problem, q); });
    if (q.size() != size) {
      guard_->fail("solve", "changed the size of q from " + std::to_string(size) + " to " + std::to_string(q.size()));
    }
    if (finite_start && !q.allFinite()) {
      guard_->fail("solve",
                   std::string("returned non-finite joint values (status ") + ikStatusName(result.status) + ")");
    }
    switch (result.status) {
      case IkStatus::kConverged:
      case IkStatus::kMaxIterations:
      case IkStatus::kStalled:
        if (std::isnan(result.position_error_mm) || std::isnan(result.orientation_error_rad)) {
          guard_->fail("solve", std::string("returned a NaN error with status ") + ikStatusName(result.status));
        }
        break;
      case IkStatus::kFailed:
        break;
      default:
        guard_->fail("solve", "returned unknown status " + std::to_string(static_cast<int>(result.status)));
    }
    return result;
  }

 private:
  std::unique_ptr<IkSolver> inner_;
  std::shared_ptr<const Guard> guard_;
};

class CheckedPathPlanner final : public PathPlanner {
 public:
  CheckedPathPlanner(std::unique_ptr<PathPlanner> inner, std::shared_ptr<const Guard> guard)
      : inner_(std::move(inner)), guard_(std::move(guard)) {}

  PlannerCapabilities capabilities() const override {
    return guard_->call("capabilities", [&] { return inner_->capabilities(); });
  }
  std::unique_ptr<PathPlanner> clone() const override {
    std::unique_ptr<PathPlanner> copy = guard_->call("clone", [&] { return inner_->clone(); });
    if (!copy) guard_->fail("clone", "returned no instance");
    return std::make_unique<CheckedPathPlanner>(std::move(copy), guard_);
  }
  PathResult plan(const PathRequest& request, CollisionWorld& world) override {
    PathResult result = guard_->call("plan", [&] { return inner_->plan(request, world); });
    switch (result.status) {
      case PathStatus::kSolved:
        if (result.waypoints_W.size() < 2) {
          guard_->fail("plan", "returned a solved path of " + std::to_string(result.waypoints_W.size()) +
                                   " waypoint(s); a path has at least two");
        }
        for (std::size_t i = 0; i < result.waypoints_W.size(); ++i) {
          if (!result.waypoints_W[i].allFinite()) {
            guard_->fail("plan", "returned a non-finite waypoint (number " + std::to_string(i) + ")");
          }
        }
        if (!std::isfinite(result.length_mm))
          guard_->fail("plan", "returned a path length of " + number(result.length_mm));
        if (std::isnan(result.min_clearance_mm)) guard_->fail("plan", "returned a NaN clearance");
        break;
      case PathStatus::kNoPath:
      case PathStatus::kInvalidStart:
      case PathStatus::kInvalidGoal:
      case PathStatus::kFailed:
      case PathStatus::kTimeLimit:
        break;
      default:
        guard_->fail("plan", "returned unknown status " + std::to_string(static_cast<int>(result.status)));
    }
    return result;
  }

 private:
  std::unique_ptr<PathPlanner> inner_;
  std::shared_ptr<const Guard> guard_;
};

}  // namespace

std::unique_ptr<CollisionWorld> checkedCollision(std::unique_ptr<CollisionWorld> inner, std::string plugin,
                                                 const CollisionSetup& setup) {
  const int shapes = setup.body ? static_cast<int>(setup.body->shapes.size()) : 0;
  const int obstacles = setup.scene ? static_cast<int>(setup.scene->obstacles.size()) : 0;
  return std::make_unique<CheckedCollisionWorld>(std::move(inner), std::make_shared<const Guard>(std::move(plugin)),
                                                 shapes, obstacles);
}

std::unique_ptr<IkSolver> checkedIk(std::unique_ptr<IkSolver> inner, std::string plugin) {
  return std::make_unique<CheckedIkSolver>(std::move(inner), std::make_shared<const Guard>(std::move(plugin)));
}

std::unique_ptr<PathPlanner> checkedPlanner(std::unique_ptr<PathPlanner> inner, std::string plugin) {
  return std::make_unique<CheckedPathPlanner>(std::move(inner), std::make_shared<const Guard>(std::move(plugin)));
}

}  // namespace narrowgap::detail
