#include "core/model/kinematics.h"

#include "core/model/lie.h"

namespace glissade::model {

RobotData::RobotData(const RobotModel& model)
    : oMl(model.links.size(), Eigen::Isometry3d::Identity()),
      axis(model.links.size(), Eigen::Vector3d::UnitZ()),
      oMf(model.frames.size(), Eigen::Isometry3d::Identity()),
      subtree_mass(model.links.size(), 0.0),
      subtree_mc(model.links.size(), Eigen::Vector3d::Zero()) {}

void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  model.checkConfiguration(q);
  const size_t n = model.links.size();
  for (size_t i = 0; i < n; ++i) {
    const Link& l = model.links[i];
    Eigen::Isometry3d m = l.parent < 0 ? l.placement : data.oMl[l.parent] * l.placement;
    switch (l.joint_type) {
      case JointType::FreeFlyer: {
        Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
        b.translation() = q.segment<3>(l.idx_q);
        b.linear() =
            Eigen::Quaterniond(q[l.idx_q + 6], q[l.idx_q + 3], q[l.idx_q + 4], q[l.idx_q + 5])
                .normalized()
                .toRotationMatrix();
        m = m * b;
        break;
      }
      case JointType::Revolute:
      case JointType::Continuous:
        m.linear() =
            m.linear() *
            Eigen::AngleAxisd(model.jointValue(static_cast<int>(i), q), l.axis).toRotationMatrix();
        break;
      case JointType::Prismatic:
        m.translation() += m.linear() * (l.axis * model.jointValue(static_cast<int>(i), q));
        break;
      case JointType::Fixed:
        break;
    }
    data.oMl[i] = m;
    data.axis[i] = m.linear() * l.axis;
  }
  for (size_t f = 0; f < model.frames.size(); ++f)
    data.oMf[f] = data.oMl[model.frames[f].link] * model.frames[f].placement;
}

namespace {

using Cols = Eigen::Ref<Eigen::Matrix3Xd, 0, Eigen::OuterStride<>>;

// Adds s times joint j's linear (and, given, angular) columns for a world point p to the columns
// of the velocity that drives it: a mimic joint's motion lands in its master's column.
void addJointColumns(const RobotModel& model, const RobotData& data, int j,
                     const Eigen::Vector3d& p, double s, Cols lin, Cols* ang) {
  const Link& l = model.links[j];
  const Eigen::Vector3d o = data.oMl[j].translation();
  if (l.joint_type == JointType::FreeFlyer) {
    const Eigen::Matrix3d& r = data.oMl[j].linear();
    lin.middleCols<3>(l.idx_v) += s * r;
    lin.middleCols<3>(l.idx_v + 3) -= s * skew(p - o) * r;
    if (ang) ang->middleCols<3>(l.idx_v + 3) += s * r;
    return;
  }
  const auto [iv, ds] = model.jointDriver(j);
  if (iv < 0) return;
  if (l.joint_type == JointType::Prismatic) {
    lin.col(iv) += s * ds * data.axis[j];
    return;
  }
  lin.col(iv) += s * ds * data.axis[j].cross(p - o);
  if (ang) ang->col(iv) += s * ds * data.axis[j];
}

}  // namespace

void frameJacobian(const RobotModel& model, const RobotData& data, int frame, ReferenceFrame rf,
                   Matrix6Xd& J) {
  J.setZero(6, model.nv);
  const int link = model.frames[frame].link;
  const Eigen::Vector3d p = data.oMf[frame].translation();
  Cols ang = J.bottomRows<3>();
  for (int j : model.supports[link]) addJointColumns(model, data, j, p, 1.0, J.topRows<3>(), &ang);
  if (rf == ReferenceFrame::kLocal) {
    const Eigen::Matrix3d rt = data.oMf[frame].linear().transpose();
    J.topRows<3>() = rt * J.topRows<3>();
    J.bottomRows<3>() = rt * J.bottomRows<3>();
  }
}

void pointJacobian(const RobotModel& model, const RobotData& data, int link,
                   const Eigen::Vector3d& point, Eigen::Matrix3Xd& J) {
  J.setZero(3, model.nv);
  for (int j : model.supports[link]) addJointColumns(model, data, j, point, 1.0, J, nullptr);
}

const Eigen::Vector3d& centerOfMass(const RobotModel& model, RobotData& data) {
  const int n = static_cast<int>(model.links.size());
  for (int i = 0; i < n; ++i) {
    data.subtree_mass[i] = model.links[i].mass;
    data.subtree_mc[i] = model.links[i].mass * (data.oMl[i] * model.links[i].com);
  }
  // Children come after parents: one backward sweep accumulates subtrees.
  for (int i = n - 1; i > 0; --i) {
    const int p = model.links[i].parent;
    if (p < 0) continue;
    data.subtree_mass[p] += data.subtree_mass[i];
    data.subtree_mc[p] += data.subtree_mc[i];
  }
  data.mass = 0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    if (model.links[i].parent >= 0) continue;
    data.mass += data.subtree_mass[i];
    mc += data.subtree_mc[i];
  }
  data.com = data.mass > 0 ? Eigen::Vector3d(mc / data.mass) : Eigen::Vector3d::Zero();
  return data.com;
}

void comJacobian(const RobotModel& model, const RobotData& data, Eigen::Matrix3Xd& J) {
  J.setZero(3, model.nv);
  if (data.mass <= 0) return;
  for (size_t j = 0; j < model.links.size(); ++j) {
    if (data.subtree_mass[j] <= 0) continue;
    // A joint moves its subtree rigidly: the subtree com moves like a point of link j.
    const double w = data.subtree_mass[j] / data.mass;
    const Eigen::Vector3d c = data.subtree_mc[j] / data.subtree_mass[j];
    addJointColumns(model, data, static_cast<int>(j), c, w, J, nullptr);
  }
}

double largestPointMove(const RobotModel& model, const Eigen::VectorXd& q0,
                        const Eigen::VectorXd& q1) {
  RobotData d0(model), d1(model);
  forwardKinematics(model, d0, q0);
  forwardKinematics(model, d1, q1);
  return largestPointMove(model, d0, d1);
}

double largestPointMove(const RobotModel& model, const RobotData& d0, const RobotData& d1) {
  double most = 0;
  for (size_t l = 0; l < model.links.size(); ++l) {
    const Eigen::Isometry3d delta = d1.oMl[l] * d0.oMl[l].inverse();  // world motion of link l
    auto moved = [&](const Eigen::Vector3d& p) { return (delta * p - p).norm(); };
    most = std::max(most, moved(d0.oMl[l].translation()));
    for (const auto* shapes : {&model.links[l].collisions, &model.links[l].visuals})
      for (const Geometry& g : *shapes) {
        const Eigen::AlignedBox3d box = g.localBox();
        for (int c = 0; c < 8; ++c)
          most = std::max(most, moved(d0.oMl[l] * g.origin *
                                      box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c))));
      }
  }
  return most;
}

}  // namespace glissade::model
