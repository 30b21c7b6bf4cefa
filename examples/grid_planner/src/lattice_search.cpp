#include "lattice_search.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>

namespace narrowgap::planner_grid {

namespace {

using Clock = std::chrono::steady_clock;
using Index = std::uint32_t;
constexpr Index kNone = std::numeric_limits<Index>::max();
constexpr Index kStart = 0;
constexpr Index kGoal = 1;
// Lattice coordinates are packed into 21 bits each.
constexpr std::int64_t kCoordLimit = (std::int64_t{1} << 20) - 1;

struct Direction {
  Eigen::Vector3i step;
  double length;  // |step| in units: 1, sqrt 2 or sqrt 3
};

const std::array<Direction, 26>& directions() {
  static const std::array<Direction, 26> kDirections = [] {
    std::array<Direction, 26> d{};
    std::size_t n = 0;
    for (int x = -1; x <= 1; ++x) {
      for (int y = -1; y <= 1; ++y) {
        for (int z = -1; z <= 1; ++z) {
          if (x == 0 && y == 0 && z == 0) continue;
          d[n++] = {Eigen::Vector3i(x, y, z), std::sqrt(static_cast<double>(x * x + y * y + z * z))};
        }
      }
    }
    return d;
  }();
  return kDirections;
}

struct Node {
  Eigen::Vector3i cell = Eigen::Vector3i::Zero();  // lattice coordinates from the start
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double clearance = 0.0;
  double g = std::numeric_limits<double>::infinity();  // cost from the start
  Index parent = kNone;
  bool closed = false;
};

std::uint64_t pack(const Eigen::Vector3i& c) {
  const auto part = [](int v) { return static_cast<std::uint64_t>(v + kCoordLimit + 1) & 0x1FFFFF; };
  return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
}

class Search {
 public:
  Search(const SearchInputs& in, const Options& options, const ClearanceFn& clearance)
      : in_(in), req_(*in.request), options_(options), clearance_(clearance) {}

  SearchResult run() {
    SearchResult result;
    if (!latticeBounds(result)) return result;
    const double max_units = std::max(1.0, std::floor(options_.max_step_mm / options_.step_mm));
    max_level_ = std::min(20, static_cast<int>(std::floor(std::log2(max_units))));
    // Room for a typical search up front: rehashing a large index is slow.
    const std::size_t expected = std::min<std::size_t>(in_.max_nodes + 2, std::size_t{1} << 18);
    nodes_.reserve(expected);
    index_.reserve(expected);
    nodes_.push_back(makeNode(Eigen::Vector3i::Zero(), req_.start_W, in_.start_clearance_mm));
    nodes_.push_back(makeNode(Eigen::Vector3i::Zero(), req_.goal_W, in_.goal_clearance_mm));
    index_.emplace(pack(Eigen::Vector3i::Zero()), kStart);
    nodes_[kStart].g = 0.0;
    open_.push({heuristic(req_.start_W), kStart});

    std::size_t pops = 0;
    while (!open_.empty()) {
      const Index n = open_.top().second;
      open_.pop();
      if (nodes_[n].closed) continue;
      nodes_[n].closed = true;
      if (n == kGoal) return found(result);
      if (++pops % 64 == 0 && Clock::now() > in_.deadline) {
        return stop(result, SearchOutcome::kTimeLimit, "time limit reached");
      }
      if (!expand(n)) return stop(result, SearchOutcome::kNodeLimit, "the node budget reached");
    }
    return stop(result, SearchOutcome::kExhausted, "every lattice node reachable from the start was searched");
  }

 private:
  // The lattice coordinates of the request's bounds; false when they do not fit.
  bool latticeBounds(SearchResult& result) {
    const double u = options_.step_mm;
    for (int a = 0; a < 3; ++a) {
      const double lo = std::ceil((req_.bounds.min_mm[a] - req_.start_W[a]) / u);
      const double hi = std::floor((req_.bounds.max_mm[a] - req_.start_W[a]) / u);
      if (-lo > static_cast<double>(kCoordLimit) || hi > static_cast<double>(kCoordLimit)) {
        result.outcome = SearchOutcome::kTooLarge;
        result.message = "the bounds span more than " + std::to_string(kCoordLimit) + " lattice steps of " +
                         std::to_string(u) + " mm along an axis: raise the step option";
        return false;
      }
      lo_[a] = static_cast<int>(lo);
      hi_[a] = static_cast<int>(hi);
    }
    return true;
  }

  Node makeNode(const Eigen::Vector3i& cell, const Eigen::Vector3d& p_W, double clearance) const {
    Node node;
    node.cell = cell;
    node.p_W = p_W;
    node.clearance = clearance;
    return node;
  }

  double heuristic(const Eigen::Vector3d& p_W) const { return in_.heuristic_weight * (p_W - req_.goal_W).norm(); }

  bool inTube(const Eigen::Vector3d& p_W) const {
    if (in_.tube_W == nullptr) return true;
    const auto& tube = *in_.tube_W;
    const double r2 = in_.tube_radius_mm * in_.tube_radius_mm;
    for (std::size_t i = 0; i + 1 < tube.size(); ++i) {
      const Eigen::Vector3d ab = tube[i + 1] - tube[i];
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((p_W - tube[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((tube[i] + t * ab - p_W).squaredNorm() <= r2) return true;
    }
    return false;
  }

  double deficit(double clearance) const {
    if (req_.preferred_clearance_mm <= 0.0) return 0.0;
    return std::max(0.0, 1.0 - clearance / req_.preferred_clearance_mm);
  }

  double edgeCost(double length, double c_a, double c_b) const {
    const double d_a = deficit(c_a);
    const double d_b = deficit(c_b);
    return length * (1.0 + in_.clearance_weight * 0.5 * (d_a * d_a + d_b * d_b));
  }

  void relax(Index from, Index to, double length) {
    const double g = nodes_[from].g + edgeCost(length, nodes_[from].clearance, nodes_[to].clearance);
    if (g >= nodes_[to].g || nodes_[to].closed) return;
    nodes_[to].g = g;
    nodes_[to].parent = from;
    open_.push({g + heuristic(nodes_[to].p_W), to});
  }

  // The node at `cell`, evaluated on first sight; kNone past max_nodes.
  Index nodeAt(const Eigen::Vector3i& cell) {
    const auto [it, inserted] = index_.try_emplace(pack(cell), static_cast<Index>(nodes_.size()));
    if (!inserted) return it->second;
    if (nodes_.size() >= in_.max_nodes + 2) {
      index_.erase(it);
      return kNone;
    }
    const Eigen::Vector3d p_W = req_.start_W + options_.step_mm * cell.cast<double>();
    // Outside the tube: a node that is never entered, without a clearance query.
    nodes_.push_back(makeNode(cell, p_W, inTube(p_W) ? clearance_(p_W) : -1.0));
    return it->second;
  }

  // The coarsest level whose grid holds the cell: every coordinate a multiple of 2^level.
  int alignment(const Eigen::Vector3i& cell) const {
    const auto bits = static_cast<unsigned>(cell.x() | cell.y() | cell.z());
    return bits == 0 ? max_level_ : std::min(std::countr_zero(bits), max_level_);
  }

  bool inside(const Eigen::Vector3i& cell) const {
    for (int a = 0; a < 3; ++a) {
      if (cell[a] < lo_[a] || cell[a] > hi_[a]) return false;
    }
    return true;
  }

  // Relaxes the moves out of n; false when the node budget ran out. A move is
  // 2^j units with j at most the cell's alignment, so that it lands on the
  // level-j grid: coarse cells are shared by every path through them, as in
  // an octree, and open space holds few nodes.
  bool expand(Index n) {
    const double c = nodes_[n].clearance;
    const Eigen::Vector3d p_W = nodes_[n].p_W;
    const Eigen::Vector3i cell = nodes_[n].cell;
    const double to_goal = (req_.goal_W - p_W).norm();
    if (to_goal < c + in_.goal_clearance_mm) relax(n, kGoal, to_goal);
    const int aligned_units = 1 << alignment(cell);
    for (const Direction& d : directions()) {
      const double unit_length = options_.step_mm * d.length;
      const double certified_units = std::floor(c / unit_length);
      int units = aligned_units;
      while (units > 1 && units > certified_units) units >>= 1;
      while (units > 0 && !inside(cell + units * d.step)) units >>= 1;
      if (units == 0) continue;
      const Index m = nodeAt(cell + units * d.step);
      if (m == kNone) return false;
      const double length = units * unit_length;
      if (nodes_[m].clearance <= 0.0 || c + nodes_[m].clearance <= length) continue;
      relax(n, m, length);
    }
    return true;
  }

  SearchResult& found(SearchResult& result) {
    std::vector<Index> chain;
    for (Index i = kGoal; i != kNone; i = nodes_[i].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    for (Index i : chain) {
      result.path.points_W.push_back(nodes_[i].p_W);
      result.path.clearances_mm.push_back(nodes_[i].clearance);
    }
    result.outcome = SearchOutcome::kFound;
    result.nodes = nodes_.size() - 2;
    result.message = std::to_string(result.nodes) + " lattice nodes, " + std::to_string(chain.size()) + " on the path";
    return result;
  }

  SearchResult& stop(SearchResult& result, SearchOutcome outcome, const std::string& why) {
    result.outcome = outcome;
    result.nodes = nodes_.size() - 2;
    result.message = why + " after " + std::to_string(result.nodes) + " lattice nodes of " +
                     std::to_string(options_.step_mm) + " mm";
    return result;
  }

  using Entry = std::pair<double, Index>;  // f = g + h, node

  const SearchInputs& in_;
  const narrowgap::PathRequest& req_;
  const Options& options_;
  const ClearanceFn& clearance_;
  std::array<int, 3> lo_{};
  std::array<int, 3> hi_{};
  int max_level_ = 0;  // the longest move is 2^max_level_ units
  std::vector<Node> nodes_;
  std::unordered_map<std::uint64_t, Index> index_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
};

}  // namespace

SearchResult searchLattice(const SearchInputs& inputs, const Options& options, const ClearanceFn& clearance) {
  return Search(inputs, options, clearance).run();
}

}  // namespace narrowgap::planner_grid
