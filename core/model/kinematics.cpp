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
        m.linear() = m.linear() * Eigen::AngleAxisd(q[l.idx_q], l.axis).toRotationMatrix();
        break;
      case JointType::Prismatic:
        m.translation() += m.linear() * (l.axis * q[l.idx_q]);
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

// Linear and angular columns of joint `j` for a world point p.
template <typename Lin, typename Ang>
void jointColumns(const RobotModel& model, const RobotData& data, int j, const Eigen::Vector3d& p,
                  Lin&& lin, Ang&& ang) {
  const Link& l = model.links[j];
  const Eigen::Vector3d o = data.oMl[j].translation();
  switch (l.joint_type) {
    case JointType::FreeFlyer: {
      const Eigen::Matrix3d& r = data.oMl[j].linear();
      lin.template leftCols<3>() = r;
      lin.template rightCols<3>() = -skew(p - o) * r;
      ang.template leftCols<3>().setZero();
      ang.template rightCols<3>() = r;
      break;
    }
    case JointType::Revolute:
    case JointType::Continuous:
      lin.col(0) = data.axis[j].cross(p - o);
      ang.col(0) = data.axis[j];
      break;
    case JointType::Prismatic:
      lin.col(0) = data.axis[j];
      ang.col(0).setZero();
      break;
    case JointType::Fixed:
      break;
  }
}

}  // namespace

void frameJacobian(const RobotModel& model, const RobotData& data, int frame, ReferenceFrame rf,
                   Matrix6Xd& J) {
  J.setZero(6, model.nv);
  const int link = model.frames[frame].link;
  const Eigen::Vector3d p = data.oMf[frame].translation();
  for (int j : model.supports[link]) {
    const int nv = model.links[j].nv();
    const int iv = model.links[j].idx_v;
    jointColumns(model, data, j, p, J.block(0, iv, 3, nv), J.block(3, iv, 3, nv));
  }
  if (rf == ReferenceFrame::kLocal) {
    const Eigen::Matrix3d rt = data.oMf[frame].linear().transpose();
    J.topRows<3>() = rt * J.topRows<3>();
    J.bottomRows<3>() = rt * J.bottomRows<3>();
  }
}

void pointJacobian(const RobotModel& model, const RobotData& data, int link,
                   const Eigen::Vector3d& point, Eigen::Matrix3Xd& J) {
  J.setZero(3, model.nv);
  Eigen::Matrix<double, 3, 6> unused;
  for (int j : model.supports[link]) {
    const int nv = model.links[j].nv();
    jointColumns(model, data, j, point, J.block(0, model.links[j].idx_v, 3, nv),
                 unused.leftCols(nv));
  }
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
  Eigen::Matrix<double, 3, 6> unused;
  for (size_t j = 0; j < model.links.size(); ++j) {
    const Link& l = model.links[j];
    if (l.idx_v < 0 || data.subtree_mass[j] <= 0) continue;
    // A joint moves its subtree rigidly: the subtree com moves like a point of link j.
    const double w = data.subtree_mass[j] / data.mass;
    const Eigen::Vector3d c = data.subtree_mc[j] / data.subtree_mass[j];
    auto lin = J.block(0, l.idx_v, 3, l.nv());
    jointColumns(model, data, static_cast<int>(j), c, lin, unused.leftCols(l.nv()));
    lin *= w;
  }
}

}  // namespace glissade::model
