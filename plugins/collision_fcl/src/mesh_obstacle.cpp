#include "mesh_obstacle.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <Eigen/Geometry>  // cross(); Eigen/Core only declares it
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "rss_tree.h"

namespace narrowgap::collision_fcl {
namespace {

constexpr double kTouch_mm = 1e-9;  // bounding volumes this near a query are visited for crossings

// Ray directions for parity tests: irrational-looking so that axis-aligned
// CAD edges are rarely hit exactly.
const Vec3 kRayDirections[] = {
    Vec3(0.5773991, 0.5771803, 0.5774215).normalized(), Vec3(-0.2672612, 0.8017837, -0.5345225).normalized(),
    Vec3(0.8164966, -0.4082483, 0.4082483).normalized(), Vec3(-0.7071068, -0.0012345, 0.7071067).normalized(),
    Vec3(0.1240347, -0.9922779, -0.0012879).normalized()};

std::uint64_t edgeKey(int i, int j) {
  const auto lo = static_cast<std::uint64_t>(std::min(i, j));
  const auto hi = static_cast<std::uint64_t>(std::max(i, j));
  return (lo << 32) | hi;
}

double angleAt(const Vec3& p, const Vec3& q, const Vec3& r) {
  const Vec3 u = q - p;
  const Vec3 v = r - p;
  const double nu = u.norm();
  const double nv = v.norm();
  if (nu <= 0.0 || nv <= 0.0) return 0.0;
  return std::acos(std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0));
}

// A degenerate RSS holding the segment [a, b]: its rectangle is the segment.
fcl::RSSd segmentRss(const Vec3& a, const Vec3& b) {
  fcl::RSSd rss;
  const Vec3 d = b - a;
  const double length = d.norm();
  const Vec3 x = length > 0.0 ? Vec3(d / length) : Vec3(Vec3::UnitX());
  const Vec3 helper = std::abs(x.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 y = x.cross(helper).normalized();
  rss.axis.col(0) = x;
  rss.axis.col(1) = y;
  rss.axis.col(2) = x.cross(y);
  rss.To = a;
  rss.l[0] = length;
  rss.l[1] = 0.0;
  rss.r = 0.0;
  return rss;
}

// Distance from p to an RSS (rectangle in frame T, corner at To, swept by r).
double pointRssDistance(const Vec3& p, const fcl::RSSd& rss) {
  const Vec3 local = rss.axis.transpose() * (p - rss.To);
  const double dx = local.x() - std::clamp(local.x(), 0.0, rss.l[0]);
  const double dy = local.y() - std::clamp(local.y(), 0.0, rss.l[1]);
  return std::max(0.0, std::sqrt(dx * dx + dy * dy + local.z() * local.z()) - rss.r);
}

// A triangle's distance d (p_query on the query, p_surface on the triangle)
// kept when it is the nearest so far: below the limit, or at it for the first.
void keepNearer(double d, const Vec3& p_query, const Vec3& p_surface, int triangle, double& limit, bool& found,
                MeshNearest* out) {
  if (!(d < limit || (!found && d <= limit))) return;
  limit = d;
  found = true;
  out->distance = d;
  out->p_query = p_query;
  out->p_surface = p_surface;
  out->triangle = triangle;
}

}  // namespace

MeshObstacle::MeshObstacle(const TriangleMesh& mesh) : vertices_(mesh.vertices_mm), triangles_(mesh.triangles) {
  if (vertices_.empty() || triangles_.empty()) {
    throw std::invalid_argument("mesh " + mesh.source + " has no triangles");
  }
  const int nv = static_cast<int>(vertices_.size());
  for (const auto& t : triangles_) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= nv) throw std::invalid_argument("mesh " + mesh.source + ": vertex index out of range");
    }
  }
  box_min_ = box_max_ = vertices_[0];
  for (const auto& v : vertices_) {
    box_min_ = box_min_.cwiseMin(v);
    box_max_ = box_max_.cwiseMax(v);
  }

  tree_ = buildRssTree(vertices_, triangles_);

  // Topology: closed when every edge has two triangles, oriented when they
  // run along it in opposite directions. The edges' uses (triangle * 3 +
  // local edge) sorted by edge: a run of two per edge when closed.
  // Sorted by a counting sort on the edge's lower vertex, then each vertex's
  // few uses sorted: the order of one sort of every use, in linear time.
  std::vector<std::uint32_t> start(vertices_.size() + 1, 0);
  for (const auto& t : triangles_) {
    for (int k = 0; k < 3; ++k) ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
  }
  for (std::size_t v = 0; v < vertices_.size(); ++v) start[v + 1] += start[v];
  std::vector<std::pair<std::uint64_t, int>> edge_uses(triangles_.size() * 3);
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (int i = 0; i < triangleCount(); ++i) {
      for (int k = 0; k < 3; ++k) {
        const int u = triangles_[i][k];
        const int v = triangles_[i][(k + 1) % 3];
        edge_uses[next[std::min(u, v)]++] = {edgeKey(u, v), 3 * i + k};
      }
    }
  }
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    std::sort(edge_uses.begin() + start[v], edge_uses.begin() + start[v + 1]);
  }
  closed_ = edge_uses.size() % 2 == 0;
  for (std::size_t e = 0; closed_ && e < edge_uses.size(); e += 2) {
    closed_ = edge_uses[e].first == edge_uses[e + 1].first &&
              (e + 2 == edge_uses.size() || edge_uses[e + 2].first != edge_uses[e].first);
  }
  oriented_ = closed_;
  for (std::size_t e = 0; oriented_ && e < edge_uses.size(); e += 2) {
    const int u0 = edge_uses[e].second, u1 = edge_uses[e + 1].second;
    if (triangles_[u0 / 3][u0 % 3] == triangles_[u1 / 3][u1 % 3]) oriented_ = false;  // both run from the same vertex
  }

  face_normals_.resize(triangles_.size());
  double volume6 = 0.0;  // six times the signed volume
  for (int i = 0; i < triangleCount(); ++i) {
    const Vec3& a = vertices_[triangles_[i][0]];
    const Vec3& b = vertices_[triangles_[i][1]];
    const Vec3& c = vertices_[triangles_[i][2]];
    const Vec3 n = (b - a).cross(c - a);
    const double nn = n.norm();
    face_normals_[i] = nn > 0.0 ? Vec3(n / nn) : Vec3(Vec3::Zero());
    volume6 += a.dot(b.cross(c));
  }
  if (oriented_ && volume6 < 0.0) {
    for (auto& n : face_normals_) n = -n;  // wound inward: flip so normals point out
  }

  if (oriented_) {
    vertex_normals_.assign(vertices_.size(), Vec3::Zero());
    for (int i = 0; i < triangleCount(); ++i) {
      const auto& t = triangles_[i];
      for (int k = 0; k < 3; ++k) {
        const double angle = angleAt(vertices_[t[k]], vertices_[t[(k + 1) % 3]], vertices_[t[(k + 2) % 3]]);
        vertex_normals_[t[k]] += angle * face_normals_[i];
      }
    }
    neighbours_.resize(triangles_.size());
    for (std::size_t e = 0; e < edge_uses.size(); e += 2) {
      const int u0 = edge_uses[e].second, u1 = edge_uses[e + 1].second;
      neighbours_[u0 / 3][u0 % 3] = u1 / 3;
      neighbours_[u1 / 3][u1 % 3] = u0 / 3;
    }
  }
}

template <typename Bound, typename Visit>
void MeshObstacle::traverse(const Bound& bound, double& limit, const Visit& visit) const {
  thread_local std::vector<std::pair<int, double>> stack;
  stack.clear();
  const double root = bound(tree_.nodes[0].bv);
  if (root > limit) return;
  stack.emplace_back(0, root);
  while (!stack.empty()) {
    const auto [id, lower] = stack.back();
    stack.pop_back();
    if (lower > limit) continue;
    const RssNode& node = tree_.nodes[id];
    if (node.first_child < 0) {
      const unsigned* triangles = tree_.order.data() + node.first_primitive;
      for (int i = 0; i < node.num_primitives; ++i) {
        if (visit(static_cast<int>(triangles[i]), limit)) return;
      }
      continue;
    }
    const int left = id + 1;
    const int right = node.first_child;
    const double dl = bound(tree_.nodes[left].bv);
    const double dr = bound(tree_.nodes[right].bv);
    // Push the farther first so the nearer is searched first and tightens `limit`.
    if (dl <= dr) {
      if (dr <= limit) stack.emplace_back(right, dr);
      if (dl <= limit) stack.emplace_back(left, dl);
    } else {
      if (dl <= limit) stack.emplace_back(left, dl);
      if (dr <= limit) stack.emplace_back(right, dr);
    }
  }
}

template <typename Visit>
void MeshObstacle::traverse(const Vec3& a, const Vec3& b, double& limit, const Visit& visit) const {
  if (a == b) {
    traverse([&a](const fcl::RSSd& rss) { return pointRssDistance(a, rss); }, limit, visit);
  } else {
    const fcl::RSSd segment = segmentRss(a, b);
    traverse([&segment](const fcl::RSSd& rss) { return rss.distance(segment); }, limit, visit);
  }
}

bool MeshObstacle::nearest(const Vec3& a, const Vec3& b, double limit, MeshNearest* out) const {
  const bool is_point = a == b;
  double best = limit;
  bool found = false;
  traverse(a, b, best, [&](int tri, double& lim) {
    const Vec3& va = vertices_[triangles_[tri][0]];
    const Vec3& vb = vertices_[triangles_[tri][1]];
    const Vec3& vc = vertices_[triangles_[tri][2]];
    Vec3 ps;
    Vec3 pt;
    double d;
    if (is_point) {
      ps = a;
      pt = closestPointOnTriangle(a, va, vb, vc);
      d = (ps - pt).norm();
    } else {
      const SegmentTriangle st = closestSegmentTriangle(a, b, va, vb, vc);
      ps = st.p_segment;
      pt = st.p_triangle;
      d = std::sqrt(st.distance_sq);
    }
    keepNearer(d, ps, pt, tri, lim, found, out);
    return d <= 0.0;  // nothing is nearer than a crossing
  });
  return found;
}

bool MeshObstacle::boxNearest(const Vec3& half, const Eigen::Isometry3d& X_MB, double limit, MeshNearest* out,
                              bool* overlap) const {
  if (overlap) *overlap = false;
  // The box inside a swept rectangle: its two larger extents the rectangle,
  // its smallest half extent the radius (every box point is within it of the
  // mid-plane rectangle); axes (u, v, thin) a cyclic order, so right-handed.
  int thin = 0;
  for (int k = 1; k < 3; ++k) {
    if (half[k] < half[thin]) thin = k;
  }
  const int u = (thin + 1) % 3;
  const int v = (thin + 2) % 3;
  const Eigen::Matrix3d R = X_MB.linear();
  fcl::RSSd box_rss;
  box_rss.axis.col(0) = R.col(u);
  box_rss.axis.col(1) = R.col(v);
  box_rss.axis.col(2) = R.col(thin);
  box_rss.To = X_MB.translation() - half[u] * R.col(u) - half[v] * R.col(v);
  box_rss.l[0] = 2.0 * half[u];
  box_rss.l[1] = 2.0 * half[v];
  box_rss.r = half[thin];
  const fcl::Boxd box(2.0 * half);
  const fcl::Transform3d X(X_MB.matrix());
  fcl::detail::GJKSolver_libccd<double> gjk;  // FCL's distance request's defaults: 1e-6 mm, 1000 iterations
  double best = limit;
  bool found = false;
  bool touching = false;
  traverse([&box_rss](const fcl::RSSd& rss) { return rss.distance(box_rss); }, best,
           [&](int tri, double& lim) {
             const Eigen::Vector3i& t = triangles_[tri];
             double d = 0.0;
             Vec3 p_box;
             Vec3 p_triangle;
             if (!gjk.shapeTriangleDistance(box, X, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], &d, &p_box,
                                            &p_triangle) ||
                 !(d > 0.0)) {
               touching = true;
               return true;
             }
             keepNearer(d, p_box, p_triangle, tri, lim, found, out);
             return false;
           });
  if (touching) {
    if (overlap) *overlap = true;
    return false;
  }
  return found;
}

bool MeshObstacle::touches(const Vec3& a, const Vec3& b) const {
  MeshNearest n;
  return nearest(a, b, kTouch_mm, &n);
}

Vec3 MeshObstacle::pseudoNormal(int triangle, const Vec3& p) const {
  const auto& t = triangles_[triangle];
  TriangleFeature feature;
  closestPointOnTriangle(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], &feature);
  Vec3 n = face_normals_[triangle];
  if (oriented_) {
    switch (feature) {
      case TriangleFeature::kFace:
        break;
      case TriangleFeature::kVertexA:
        n = vertex_normals_[t[0]];
        break;
      case TriangleFeature::kVertexB:
        n = vertex_normals_[t[1]];
        break;
      case TriangleFeature::kVertexC:
        n = vertex_normals_[t[2]];
        break;
      case TriangleFeature::kEdgeAB:
        n += face_normals_[neighbours_[triangle][0]];
        break;
      case TriangleFeature::kEdgeBC:
        n += face_normals_[neighbours_[triangle][1]];
        break;
      case TriangleFeature::kEdgeCA:
        n += face_normals_[neighbours_[triangle][2]];
        break;
    }
  }
  const double norm = n.norm();
  return norm > 0.0 ? Vec3(n / norm) : Vec3(Vec3::UnitZ());
}

bool MeshObstacle::insideNear(const MeshNearest& nearest) const {
  if (!closed_) return false;
  if (!oriented_) return parityInside(nearest.p_query);
  return pseudoNormal(nearest.triangle, nearest.p_query).dot(nearest.p_query - nearest.p_surface) < 0.0;
}

bool MeshObstacle::contains(const Vec3& p) const {
  if (!closed_) return false;
  if ((p.array() < box_min_.array()).any() || (p.array() > box_max_.array()).any()) return false;
  return parityInside(p);
}

bool MeshObstacle::parityInside(const Vec3& p) const {
  const double reach = 2.0 * ((box_max_ - box_min_).norm() + (p - 0.5 * (box_min_ + box_max_)).norm()) + 1.0;
  int votes_inside = 0;
  int votes = 0;
  for (const Vec3& dir : kRayDirections) {
    const Vec3 end = p + reach * dir;
    int count = 0;
    bool ambiguous = false;
    double limit = kTouch_mm;
    traverse(p, end, limit, [&](int tri, double&) {
      const auto& t = triangles_[tri];
      double s;
      if (segmentCrossesTriangle(p, end, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], &s, &ambiguous)) ++count;
      return ambiguous;
    });
    if (!ambiguous) return count % 2 == 1;
    ++votes;
    if (count % 2 == 1) ++votes_inside;
  }
  return 2 * votes_inside > votes;  // every ray was ambiguous: the point is on the surface, either answer is fair
}

std::vector<double> MeshObstacle::crossings(const Vec3& a, const Vec3& b) const {
  std::vector<double> ts;
  double limit = kTouch_mm;
  traverse(a, b, limit, [&](int tri, double&) {
    const auto& t = triangles_[tri];
    double s;
    bool ambiguous = false;
    if (segmentCrossesTriangle(a, b, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], &s, &ambiguous)) {
      ts.push_back(s);
    }
    return false;
  });
  std::sort(ts.begin(), ts.end());
  // A crossing through a shared edge is found in both triangles.
  const double merge = 1e-9;
  ts.erase(std::unique(ts.begin(), ts.end(), [&](double x, double y) { return y - x <= merge; }), ts.end());
  return ts;
}

double MeshObstacle::depth(const Vec3& p, MeshNearest* nearest_out) const {
  nearest(p, p, std::numeric_limits<double>::infinity(), nearest_out);
  return nearest_out->distance;
}

void MeshObstacle::deepestInside(std::span<const Vec3> candidates, AxisDistance* out) const {
  double best = -1.0;
  MeshNearest best_near;
  for (const auto& p : candidates) {
    MeshNearest n;
    const double d = depth(p, &n);
    if (d > best) {
      best = d;
      best_near = n;
    }
  }
  out->phi = -best;
  out->p_axis = best_near.p_query;
  out->q = best_near.p_surface;
  out->n = best > 0.0 ? Vec3((out->q - out->p_axis) / best) : pseudoNormal(best_near.triangle, out->p_axis);
}

void MeshObstacle::touchingAt(const MeshNearest& near, AxisDistance* out) const {
  out->phi = 0.0;
  out->p_axis = near.p_query;
  out->q = near.p_surface;
  out->n = pseudoNormal(near.triangle, near.p_query);
}

bool MeshObstacle::axisDistance(const Vec3& a, const Vec3& b, double limit, bool solid, AxisDistance* out) const {
  const bool solid_here = solid && closed_;
  const Vec3 ends[2] = {a, b};
  MeshNearest near;
  const bool found = nearest(a, b, limit, &near);
  if (!found) {
    // Nothing within the limit; only a solid can still hold the axis inside.
    // An axis that crosses nothing is wholly on the side of its end a.
    if (!solid_here || !contains(a)) return false;
    deepestInside(ends, out);
    return true;
  }
  if (near.distance > 0.0) {
    if (solid_here && insideNear(near)) {
      deepestInside(ends, out);
      return true;
    }
    out->phi = near.distance;
    out->p_axis = near.p_query;
    out->q = near.p_surface;
    out->n = (near.p_query - near.p_surface) / near.distance;
    return true;
  }
  // The axis touches or crosses the surface.
  if (a == b) {
    touchingAt(near, out);
  } else {
    crossingDistance(a, b, near, solid_here, out);
  }
  return true;
}

void MeshObstacle::crossingDistance(const Vec3& a, const Vec3& b, const MeshNearest& near, bool solid,
                                    AxisDistance* out) const {
  const std::vector<double> ts = crossings(a, b);
  if (solid) {
    std::vector<Vec3> inside_points;
    std::vector<double> bounds = {0.0};
    bounds.insert(bounds.end(), ts.begin(), ts.end());
    bounds.push_back(1.0);
    for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
      if (bounds[i + 1] - bounds[i] <= 1e-9) continue;
      // Interior stretches are judged at their midpoints, end stretches at the ends.
      const double t = i == 0 ? 0.0 : (i + 2 == bounds.size() ? 1.0 : 0.5 * (bounds[i] + bounds[i + 1]));
      const Vec3 p = a + t * (b - a);
      if (contains(p)) inside_points.push_back(p);
    }
    if (inside_points.empty()) {
      touchingAt(near, out);
    } else {
      deepestInside(inside_points, out);
    }
    return;
  }
  // A surface: the stub past the crossing must be pulled back through it.
  const double length = (b - a).norm();
  double stub = -1.0;
  for (double t : ts) {
    const double s = std::min(t, 1.0 - t) * length;
    if (s > stub) {
      stub = s;
      out->q = a + t * (b - a);
      out->p_axis = t < 0.5 ? a : b;
    }
  }
  if (stub <= 0.0) {
    touchingAt(near, out);
    return;
  }
  out->phi = -stub;
  out->n = (out->q - out->p_axis) / stub;
}

}  // namespace narrowgap::collision_fcl
