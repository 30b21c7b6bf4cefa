#include "rss_fitter.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace narrowgap::collision_fcl {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr int kAxisSample = 64;  // triangles whose vertices set a big node's axes
constexpr int kDrawInMax = 256;  // nodes of up to this many triangles get their rectangle drawn in

// A right-handed orthonormal frame whose first axis is x (unit).
Mat3 frameAlong(const Vec3& x, const Vec3& z_hint) {
  Vec3 z = z_hint - z_hint.dot(x) * x;
  if (!(z.norm() > 1e-12)) z = x.unitOrthogonal();
  z.normalize();
  Mat3 axes;
  axes.col(0) = x;
  axes.col(1) = z.cross(x);
  axes.col(2) = z;
  return axes;
}

}  // namespace

void RssFitter::set(fcl::Vector3d* vertices, fcl::Triangle* triangles, fcl::BVHModelType type) {
  if (type != fcl::BVH_MODEL_TRIANGLES) throw std::logic_error("RssFitter fits triangle meshes only");
  vertices_ = vertices;
  triangles_ = triangles;
}

void RssFitter::set(fcl::Vector3d* vertices, fcl::Vector3d* /*previous*/, fcl::Triangle* triangles,
                    fcl::BVHModelType type) {
  set(vertices, triangles, type);
}

void RssFitter::clear() {
  vertices_ = nullptr;
  triangles_ = nullptr;
}

fcl::RSSd RssFitter::fit(unsigned int* primitives, int count) {
  auto corner = [this, primitives](int i, int k) -> const Vec3& { return vertices_[triangles_[primitives[i]][k]]; };
  Mat3 axes = Mat3::Identity();
  if (count == 1) {
    // The longest edge and the face normal.
    const Vec3 e[3] = {corner(0, 1) - corner(0, 0), corner(0, 2) - corner(0, 1), corner(0, 0) - corner(0, 2)};
    int longest = 0;
    for (int k = 1; k < 3; ++k) {
      if (e[k].squaredNorm() > e[longest].squaredNorm()) longest = k;
    }
    const double length = e[longest].norm();
    if (length > 0.0) axes = frameAlong(e[longest] / length, e[0].cross(e[1]));
  } else {
    // The principal axes of the vertices, about the first (for rounding);
    // of big nodes, of an even sample of kAxisSample triangles (the axes
    // only shape the volume; the extents below take every vertex).
    const Vec3& origin = corner(0, 0);
    Vec3 sum = Vec3::Zero();
    Mat3 moment = Mat3::Zero();
    const int stride = std::max(1, count / kAxisSample);
    int used = 0;
    for (int i = 0; i < count; i += stride, ++used) {
      for (int k = 0; k < 3; ++k) {
        const Vec3 q = corner(i, k) - origin;
        sum += q;
        moment.noalias() += q * q.transpose();
      }
    }
    const double n = 3.0 * used;
    const Mat3 covariance = moment / n - (sum / n) * (sum / n).transpose();
    Eigen::SelfAdjointEigenSolver<Mat3> solver;
    solver.computeDirect(covariance);  // eigenvalues ascending
    const Vec3 x = solver.eigenvectors().col(2);
    if (solver.info() == Eigen::Success && x.allFinite() && x.norm() > 0.5) {
      axes = frameAlong(x.normalized(), solver.eigenvectors().col(0));
    }
  }
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  double scale = 1.0;
  double sum_x = 0.0;
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = axes.transpose() * corner(i, k);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      sum_x += p.x();
      scale = std::max(scale, corner(i, k).cwiseAbs().maxCoeff());
    }
  }
  last_mean_ = sum_x / (3.0 * count);
  const double r = 0.5 * (hi.z() - lo.z());
  const double mid = 0.5 * (lo.z() + hi.z());
  if (count > 1 && count <= kDrawInMax && r > 0.0) {
    // The rectangle drawn in: a vertex at height dz from it may lie outside
    // it by s = sqrt(r^2 - dz^2) in the plane, so s / sqrt(2) along each
    // axis. Where the bounds cross, every vertex is that near their middle.
    Vec3 in_lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 in_hi = -in_lo;
    for (int i = 0; i < count; ++i) {
      for (int k = 0; k < 3; ++k) {
        const Vec3 p = axes.transpose() * corner(i, k);
        const double dz = p.z() - mid;
        const double slack = std::sqrt(std::max(0.0, r * r - dz * dz)) * M_SQRT1_2;
        in_lo = in_lo.cwiseMin((p.array() + slack).matrix());
        in_hi = in_hi.cwiseMax((p.array() - slack).matrix());
      }
    }
    for (int d = 0; d < 2; ++d) {
      if (in_lo[d] > in_hi[d]) in_lo[d] = in_hi[d] = 0.5 * (in_lo[d] + in_hi[d]);
      lo[d] = in_lo[d];
      hi[d] = in_hi[d];
    }
  }
  fcl::RSSd rss;
  rss.axis = axes;
  rss.l[0] = hi.x() - lo.x();
  rss.l[1] = hi.y() - lo.y();
  // The projections carry rounding of about 1e-16 of the coordinates: the
  // radius is padded by more, so that every vertex stays inside.
  rss.r = r + 1e-12 * scale;
  rss.To = axes * Vec3(lo.x(), lo.y(), mid);
  return rss;
}

}  // namespace narrowgap::collision_fcl
