// Brute-force references and test geometry for the collision conformance
// suite: closed-form point and segment distances to triangles and boxes,
// closed triangle meshes built in code, and a 40-shape test body. Written
// independently of any backend so that a backend is never checked against
// its own code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <vector>

#include "narrowgap/geometry.h"

namespace narrowgap::conformance {

// Closed box mesh of the given full sizes centred on the origin, each face
// split into n x n squares (two triangles each), wound outward.
std::shared_ptr<TriangleMesh> makeBoxMesh(const Eigen::Vector3d& size_mm, int n = 1);
// Closed UV sphere mesh (convex), `slices` around z and `stacks` from pole to pole.
std::shared_ptr<TriangleMesh> makeSphereMesh(double radius_mm, int slices, int stacks);
// Closed torus mesh around z: tube radius `minor` at distance `major` from the axis.
std::shared_ptr<TriangleMesh> makeTorusMesh(double major_mm, double minor_mm, int segments, int sides);

// Distances, mm, all in one frame.
double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);
double segmentSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                              const Eigen::Vector3d& b1);
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c);
double segmentTriangleDistance(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c);
// Unsigned distance from a segment (a point when s0 == s1) to a mesh surface placed at X_WM.
double segmentMeshDistance(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1, const TriangleMesh& mesh,
                           const Eigen::Isometry3d& X_WM);
// Inside test for a convex closed mesh: inside every face plane.
bool insideConvexMesh(const Eigen::Vector3d& p_W, const TriangleMesh& mesh, const Eigen::Isometry3d& X_WM);
// Unsigned distance from a segment to a solid box (0 when they meet).
double segmentBoxDistance(const Eigen::Vector3d& s0_W, const Eigen::Vector3d& s1_W, const Eigen::Vector3d& size_mm,
                          const Eigen::Isometry3d& X_WB);
// Distance from a point to a box surface, unsigned.
double pointBoxSurfaceDistance(const Eigen::Vector3d& p_W, const Eigen::Vector3d& size_mm,
                               const Eigen::Isometry3d& X_WB);

// A body's shape in world coordinates, for references: the axis ends of a
// capsule (the centre twice for a sphere) and the radius.
struct WorldAxis {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius_mm = 0.0;
};
WorldAxis worldAxis(const Shape& shape, const Eigen::Isometry3d& X_WS);

// Reference signed distance from a sphere or capsule to a convex obstacle or
// mesh: exact when separated. `overlap` is set when the shapes meet (or, for
// a convex closed mesh treated as solid, the axis is inside it); the value is
// then only an upper bound (the surface distance minus the radius).
double referenceDistance(const WorldAxis& axis, const Obstacle& obstacle, bool solid_meshes, bool* overlap);

// A 40-shape test body (capsules and spheres, arm-like chains), for random
// poses: the shapes and self pairs; poses come from randomPoses().
std::shared_ptr<BodyGeometry> makeTestBody();
std::vector<Eigen::Isometry3d> randomPoses(const BodyGeometry& body, const Aabb& region, std::mt19937& rng);
// The mesh and primitive scene of the whole-body test (about `triangles` mesh
// triangles in all, convex closed meshes, primitives around them).
std::shared_ptr<SceneGeometry> makeTestScene(int triangles);

}  // namespace narrowgap::conformance
