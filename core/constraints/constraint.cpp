#include "core/constraints/constraint.h"

#include <algorithm>

#include "core/model/kinematics.h"
#include "core/model/lie.h"

namespace glissade::constraints {

using model::Matrix6Xd;
using model::ReferenceFrame;
using model::skew;

Eigen::Matrix3d inverseRightJacobianSO3(const Eigen::Vector3d& w) {
  const double t = w.norm();
  const Eigen::Matrix3d s = skew(w);
  if (t < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * s + s * s / 12.0;
  return Eigen::Matrix3d::Identity() + 0.5 * s +
         (1 / (t * t) - (1 + std::cos(t)) / (2 * t * std::sin(t))) * s * s;
}

namespace {

Matrix6Xd jacobian(const model::RobotModel& m, const model::RobotData& d, int frame) {
  Matrix6Xd J;
  model::frameJacobian(m, d, frame, ReferenceFrame::kWorldAligned, J);
  return J;
}

// Rows x, y of z' = w x z for the frame's z axis: the roll/pitch residual's Jacobian.
void verticalRows(const model::RobotModel& m, const model::RobotData& d, int frame,
                  Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) {
  const Eigen::Vector3d z = d.oMf[frame].linear().col(2);
  e << z.x(), z.y();
  J = (-skew(z) * jacobian(m, d, frame).bottomRows<3>()).topRows<2>();
}

class SoleOnFloor : public Constraint {
 public:
  SoleOnFloor(int frame, double height) : frame_(frame), height_(height) {}
  int dim() const override { return 3; }
  std::string name() const override { return "sole on floor"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    e[0] = d.oMf[frame_].translation().z() - height_;
    J.row(0) = jacobian(m, d, frame_).row(2);
    verticalRows(m, d, frame_, e.tail<2>(), J.bottomRows(2));
  }

 private:
  int frame_;
  double height_;
};

class FrameVertical : public Constraint {
 public:
  FrameVertical(int frame, std::string label) : frame_(frame), label_(std::move(label)) {}
  int dim() const override { return 2; }
  std::string name() const override { return label_ + " vertical"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    verticalRows(m, d, frame_, e, J);
  }

 private:
  int frame_;
  std::string label_;
};

class RelativePose : public Constraint {
 public:
  RelativePose(int a, int b, const Eigen::Isometry3d& rel) : a_(a), b_(b), rel_(rel) {}
  int dim() const override { return 6; }
  std::string name() const override { return "relative foot pose"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    const Eigen::Isometry3d& A = d.oMf[a_];
    const Eigen::Isometry3d& B = d.oMf[b_];
    const Matrix6Xd Ja = jacobian(m, d, a_), Jb = jacobian(m, d, b_);
    const Eigen::Matrix3d Rat = A.linear().transpose();
    const Eigen::Vector3d dp = B.translation() - A.translation();
    // p = Ra^T (pb - pa): dp/dt = Ra^T (vb - va - wa x (pb - pa)).
    e.head<3>() = Rat * dp - rel_.translation();
    J.topRows(3) = Rat * (Jb.topRows<3>() - Ja.topRows<3>() + skew(dp) * Ja.bottomRows<3>());
    // R_err = Rrel^T Ra^T Rb, body rate Rb^T (wb - wa).
    const Eigen::Matrix3d err = rel_.linear().transpose() * Rat * B.linear();
    const Eigen::Vector3d w = model::logSO3(err);
    e.tail<3>() = w;
    J.bottomRows(3) = inverseRightJacobianSO3(w) * B.linear().transpose() *
                      (Jb.bottomRows<3>() - Ja.bottomRows<3>());
  }

 private:
  int a_, b_;
  Eigen::Isometry3d rel_;
};

class ComOverMidpoint : public Constraint {
 public:
  ComOverMidpoint(int a, int b) : a_(a), b_(b) {}
  int dim() const override { return 2; }
  std::string name() const override { return "CoM over support centre"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    const Eigen::Vector3d mid = 0.5 * (d.oMf[a_].translation() + d.oMf[b_].translation());
    e = (d.com - mid).head<2>();
    Eigen::Matrix3Xd Jc;
    model::comJacobian(m, d, Jc);
    J = Jc.topRows<2>() - 0.5 * (jacobian(m, d, a_).topRows<2>() + jacobian(m, d, b_).topRows<2>());
  }

 private:
  int a_, b_;
};

// Within a band [lo, hi], the residual its distance from it: zero inside, where the
// Jacobian is zero too (nothing to correct).
class ComHeight : public Constraint {
 public:
  ComHeight(double lo, double hi) : lo_(lo), hi_(hi) {}
  int dim() const override { return 1; }
  std::string name() const override { return "CoM height"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    const double z = d.com.z();
    e[0] = z - std::clamp(z, lo_, hi_);
    if (lo_ < hi_ && e[0] == 0) {
      J.setZero();
      return;
    }
    Eigen::Matrix3Xd Jc;
    model::comJacobian(m, d, Jc);
    J = Jc.row(2);
  }
  double lo() const { return lo_; }
  double hi() const { return hi_; }

 private:
  double lo_, hi_;
};

class FramePosition : public Constraint {
 public:
  FramePosition(int f, const Eigen::Vector3d& t, std::string label)
      : f_(f), t_(t), label_(std::move(label)) {}
  int dim() const override { return 3; }
  std::string name() const override { return label_ + " position"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    e = d.oMf[f_].translation() - t_;
    J = jacobian(m, d, f_).topRows<3>();
  }

 private:
  int f_;
  Eigen::Vector3d t_;
  std::string label_;
};

class FrameOrientation : public Constraint {
 public:
  FrameOrientation(int f, const Eigen::Matrix3d& t, std::string label)
      : f_(f), t_(t), label_(std::move(label)) {}
  int dim() const override { return 3; }
  std::string name() const override { return label_ + " orientation"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    const Eigen::Matrix3d& R = d.oMf[f_].linear();
    const Eigen::Vector3d w = model::logSO3(t_.transpose() * R);
    e = w;
    J = inverseRightJacobianSO3(w) * R.transpose() * jacobian(m, d, f_).bottomRows<3>();
  }

 private:
  int f_;
  Eigen::Matrix3d t_;
  std::string label_;
};

class ComXY : public Constraint {
 public:
  explicit ComXY(const Eigen::Vector2d& target) : target_(target) {}
  int dim() const override { return 2; }
  std::string name() const override { return "CoM x-y"; }
  void compute(const model::RobotModel& m, const model::RobotData& d, const Eigen::VectorXd&,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    e = d.com.head<2>() - target_;
    Eigen::Matrix3Xd Jc;
    model::comJacobian(m, d, Jc);
    J = Jc.topRows<2>();
  }

 private:
  Eigen::Vector2d target_;
};

class LockedJoints : public Constraint {
 public:
  LockedJoints(const model::RobotModel& m, const std::vector<int>& links,
               const Eigen::VectorXd& ref, std::string label)
      : label_(std::move(label)) {
    for (int l : links) {
      iq_.push_back(m.links[l].idx_q);
      iv_.push_back(m.links[l].idx_v);
      value_.push_back(ref[m.links[l].idx_q]);
    }
  }
  int dim() const override { return static_cast<int>(iq_.size()); }
  std::string name() const override { return label_; }
  void compute(const model::RobotModel&, const model::RobotData&, const Eigen::VectorXd& q,
               Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> J) const override {
    J.setZero();
    for (size_t i = 0; i < iq_.size(); ++i) {
      e[i] = q[iq_[i]] - value_[i];
      J(i, iv_[i]) = 1;
    }
  }

 private:
  std::string label_;
  std::vector<int> iq_, iv_;
  std::vector<double> value_;
};

}  // namespace

ConstraintPtr soleOnFloor(int frame, double height) {
  return std::make_shared<SoleOnFloor>(frame, height);
}
ConstraintPtr frameVertical(int frame, const std::string& label) {
  return std::make_shared<FrameVertical>(frame, label);
}
ConstraintPtr relativePose(int a, int b, const Eigen::Isometry3d& rel) {
  return std::make_shared<RelativePose>(a, b, rel);
}
ConstraintPtr comOverMidpoint(int a, int b) {
  return std::make_shared<ComOverMidpoint>(a, b);
}
ConstraintPtr comHeight(double h) {
  return std::make_shared<ComHeight>(h, h);
}
ConstraintPtr comHeight(double lo, double hi) {
  return std::make_shared<ComHeight>(lo, hi);
}
bool comHeightBand(const Constraint& c, double& lo, double& hi) {
  const auto* h = dynamic_cast<const ComHeight*>(&c);
  if (!h) return false;
  lo = h->lo();
  hi = h->hi();
  return true;
}
ConstraintPtr framePosition(int f, const Eigen::Vector3d& t, const std::string& label) {
  return std::make_shared<FramePosition>(f, t, label);
}
ConstraintPtr frameOrientation(int f, const Eigen::Matrix3d& t, const std::string& label) {
  return std::make_shared<FrameOrientation>(f, t, label);
}
ConstraintPtr lockedJoints(const model::RobotModel& m, const std::vector<int>& links,
                           const Eigen::VectorXd& ref, const std::string& label) {
  return std::make_shared<LockedJoints>(m, links, ref, label);
}
ConstraintPtr comXY(const Eigen::Vector2d& target) {
  return std::make_shared<ComXY>(target);
}

}  // namespace glissade::constraints
