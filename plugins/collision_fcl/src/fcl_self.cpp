// Self pairs: the sweep and prune over the body shapes' boxes that picks the
// pairs to compute, and the distance of one pair.
#include <algorithm>
#include <limits>

#include "axis_distances.h"
#include "fcl_world.h"

namespace narrowgap::collision_fcl {

bool FclWorld::selfPairDistance(int pair, double max_distance_mm, ShapeDistance* out) {
  const auto [i, j] = model_->self_pairs[pair];
  const BodyShapeModel& mi = model_->shapes[i];
  const BodyShapeModel& mj = model_->shapes[j];
  const BodyState& si = body_[i];
  const BodyState& sj = body_[j];
  const bool box_i = mi.type == ShapeType::kBox;
  const bool box_j = mj.type == ShapeType::kBox;
  ShapeDistance d;
  if (!box_i && !box_j) {
    d = axisVsAxis(si.p_W_a, si.p_W_b, mi.radius_mm, sj.p_W_a, sj.p_W_b, mj.radius_mm);
  } else if (!box_i) {
    d = axisVsBox(si.p_W_a, si.p_W_b, mi.radius_mm, sj.X_WS, mj.half_mm);
  } else if (!box_j) {
    d = flipped(axisVsBox(sj.p_W_a, sj.p_W_b, mj.radius_mm, si.X_WS, mi.half_mm));
  } else {
    fclConvexPair(bodyObject(i), bodyObject(j), &d);
  }
  if (d.distance_mm > max_distance_mm) return false;
  *out = d;
  return true;
}

void FclWorld::selfPairCandidates(double max_distance_mm, std::vector<int>& near_pairs) {
  // Boxes apart by more than the bound hold no pair within it; a negative
  // bound keeps only pairs whose boxes overlap.
  const double reach = std::max(max_distance_mm, 0.0);
  near_pairs.clear();
  if (body_boxes_finite_) {
    // Sweep and prune along the axis the shapes spread most along (z for a
    // standing manikin): the shapes by their boxes' least coordinate
    // (insertion sort from the last call's order, nearly sorted already),
    // each against those that start before its box ends plus the bound. A
    // manikin has hundreds of self pairs, of which a few percent come near.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 hi = -lo;
    for (const BodyState& s : body_) {
      lo = lo.cwiseMin(s.box_W.min_mm);
      hi = hi.cwiseMax(s.box_W.max_mm);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const auto start = [&](int s) { return body_[s].box_W.min_mm[axis]; };
    for (std::size_t a = 1; a < sweep_order_.size(); ++a) {
      const int s = sweep_order_[a];
      std::size_t b = a;
      for (; b > 0 && start(sweep_order_[b - 1]) > start(s); --b) sweep_order_[b] = sweep_order_[b - 1];
      sweep_order_[b] = s;
    }
    const std::size_t n = sweep_order_.size();
    for (std::size_t a = 0; a < n; ++a) {
      const int sa = sweep_order_[a];
      const double end = body_[sa].box_W.max_mm[axis] + reach;
      for (std::size_t b = a + 1; b < n && start(sweep_order_[b]) <= end; ++b) {
        const int sb = sweep_order_[b];
        const std::size_t key = shapePairKey(sa, sb, n);
        const int first = model_->pair_begin[key];
        const int last = model_->pair_begin[key + 1];
        if (first == last || aabbDistanceSq(body_[sa].box_W, body_[sb].box_W) > reach * reach) continue;
        near_pairs.insert(near_pairs.end(), model_->self_pair_ids.begin() + first,
                          model_->self_pair_ids.begin() + last);
      }
    }
    // In the order of self_pairs, as documented.
    std::sort(near_pairs.begin(), near_pairs.end());
  } else {
    // A non-finite pose, which cannot be sorted: every pair by its boxes.
    for (int p = 0; p < static_cast<int>(model_->self_pairs.size()); ++p) {
      const auto [i, j] = model_->self_pairs[p];
      if (!(aabbDistanceSq(body_[i].box_W, body_[j].box_W) > reach * reach)) near_pairs.push_back(p);
    }
  }
}

}  // namespace narrowgap::collision_fcl
