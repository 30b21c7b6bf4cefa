#include "center_of_mass.h"

namespace narrowgap::ik_gradient {

CenterOfMass::CenterOfMass(const ManikinModel& model)
    : subtree_mass_kg_(model.links.size(), 0.0), subtree_moment_W_(model.links.size(), Eigen::Vector3d::Zero()) {
  for (int i = model.dof() - 1; i >= 0; --i) {
    subtree_mass_kg_[i] += model.links[i].mass_kg;
    total_mass_kg_ += model.links[i].mass_kg;
    if (model.links[i].parent >= 0) subtree_mass_kg_[model.links[i].parent] += subtree_mass_kg_[i];
  }
}

Eigen::Vector3d CenterOfMass::update(const ManikinModel& model, const KinematicsData& data) {
  // Children come after parents, so a backward sweep accumulates subtrees.
  for (int i = 0; i < model.dof(); ++i) {
    subtree_moment_W_[i] = model.links[i].mass_kg * (data.X_WL[i] * model.links[i].com_L);
  }
  for (int i = model.dof() - 1; i >= 0; --i) {
    const int parent = model.links[i].parent;
    if (parent >= 0) subtree_moment_W_[parent] += subtree_moment_W_[i];
  }
  if (total_mass_kg_ <= 0.0) return Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < model.dof(); ++i) {
    if (model.links[i].parent < 0) moment += subtree_moment_W_[i];
  }
  return moment / total_mass_kg_;
}

void CenterOfMass::jacobian(const ManikinModel& model, const KinematicsData& data, std::span<const int> free_joints,
                            Eigen::Ref<Eigen::MatrixXd> J) const {
  if (total_mass_kg_ <= 0.0) {
    J.setZero();
    return;
  }
  for (std::size_t c = 0; c < free_joints.size(); ++c) {
    const int j = free_joints[c];
    const Eigen::Vector3d& a = data.axis_W[j];
    // Joint j moves its subtree rigidly: the subtree's COM velocity weighted
    // by its share of the mass.
    if (model.links[j].type == JointType::kRevolute) {
      J.col(static_cast<Eigen::Index>(c)) =
          a.cross(subtree_moment_W_[j] - subtree_mass_kg_[j] * data.p_WJ[j]) / total_mass_kg_;
    } else {
      J.col(static_cast<Eigen::Index>(c)) = a * (subtree_mass_kg_[j] / total_mass_kg_);
    }
  }
}

}  // namespace narrowgap::ik_gradient
