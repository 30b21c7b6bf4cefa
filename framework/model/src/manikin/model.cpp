#include "narrowgap/manikin/model.h"

#include <cmath>
#include <sstream>

namespace narrowgap {
namespace {

template <typename T, typename Get>
int indexOf(const std::vector<T>& items, const std::string& name, Get get) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (get(items[i]) == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

int ManikinModel::linkIndex(const std::string& name) const {
  return indexOf(links, name, [](const Link& l) -> const std::string& { return l.name; });
}

int ManikinModel::jointIndex(const std::string& joint_name) const {
  return indexOf(links, joint_name, [](const Link& l) -> const std::string& { return l.joint_name; });
}

int ManikinModel::frameIndex(const std::string& name) const {
  return indexOf(frames, name, [](const Frame& f) -> const std::string& { return f.name; });
}

Eigen::VectorXd ManikinModel::neutralConfiguration() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = links[i].neutral;
  return q;
}

Eigen::VectorXd ManikinModel::lowerLimits() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = links[i].lower;
  return q;
}

Eigen::VectorXd ManikinModel::upperLimits() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = links[i].upper;
  return q;
}

double ManikinModel::totalMass() const {
  double m = 0.0;
  for (const auto& l : links) m += l.mass_kg;
  return m;
}

std::vector<int> ManikinModel::chain(int link) const {
  std::vector<int> out;
  for (int i = link; i >= 0; i = links[i].parent) out.push_back(i);
  return {out.rbegin(), out.rend()};
}

bool ManikinModel::isAncestor(int ancestor, int link) const {
  for (int i = link; i >= 0; i = links[i].parent) {
    if (i == ancestor) return true;
  }
  return false;
}

bool ManikinModel::isValid(std::string* why) const {
  std::ostringstream msg;
  const auto fail = [&](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  for (int i = 0; i < dof(); ++i) {
    const Link& l = links[i];
    if (l.parent >= i || l.parent < -1) return fail("link " + l.name + ": parent must come before it");
    if (std::abs(l.axis_J.norm() - 1.0) > 1e-9) return fail("link " + l.name + ": joint axis is not a unit vector");
    if (!(l.lower <= l.upper)) return fail("joint " + l.joint_name + ": lower limit above upper limit");
    if (l.neutral < l.lower || l.neutral > l.upper) return fail("joint " + l.joint_name + ": neutral outside limits");
    if (l.mass_kg < 0.0) return fail("link " + l.name + ": negative mass");
  }
  for (const auto& f : frames) {
    if (f.link < 0 || f.link >= dof()) return fail("frame " + f.name + ": link index out of range");
  }
  for (const auto& s : body.shapes) {
    if (s.link < 0 || s.link >= dof()) return fail("shape on " + s.link_name + ": link index out of range");
  }
  const auto frame_ok = [&](int f) { return f >= 0 && f < static_cast<int>(frames.size()); };
  for (const HandInfo* h : {&right_hand, &left_hand}) {
    if (!frame_ok(h->end_effector) || !frame_ok(h->index_tip) || !frame_ok(h->ring_tip)) {
      return fail("hand: fingertip frames missing");
    }
    if (h->wrist_rotation < 0 || h->wrist_rotation >= dof()) return fail("hand: wrist rotation joint missing");
  }
  for (const FootInfo* f : {&right_foot, &left_foot}) {
    if (!frame_ok(f->sole)) return fail("foot: sole frame missing");
  }
  return true;
}

}  // namespace narrowgap
