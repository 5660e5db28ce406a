#include "core/model/robot_model.h"

#include <cmath>
#include <stdexcept>

namespace glissade::model {

double Geometry::boundingRadius() const {
  const Eigen::AlignedBox3d box = localBox();
  double r = 0;
  for (int c = 0; c < 8; ++c)
    r = std::max(r, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).norm());
  if (shape == Shape::Sphere) return size[0];
  return r;
}

Eigen::AlignedBox3d Geometry::localBox() const {
  switch (shape) {
    case Shape::Box:
      return {-size / 2, size / 2};
    case Shape::Cylinder: {
      const Eigen::Vector3d h(size[0], size[0], size[1] / 2);
      return {-h, h};
    }
    case Shape::Sphere:
      return {-Eigen::Vector3d::Constant(size[0]), Eigen::Vector3d::Constant(size[0])};
    case Shape::Mesh: {
      if (!mesh) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      const Eigen::Vector3d a = mesh->lower().cast<double>().cwiseProduct(scale);
      const Eigen::Vector3d b = mesh->upper().cast<double>().cwiseProduct(scale);
      return {a.cwiseMin(b), a.cwiseMax(b)};
    }
  }
  return {};
}

std::vector<Eigen::Vector3d> Geometry::points() const {
  std::vector<Eigen::Vector3d> out;
  switch (shape) {
    case Shape::Mesh:
      if (mesh)
        for (const auto& p : mesh->positions) out.push_back(p.cast<double>().cwiseProduct(scale));
      break;
    case Shape::Box:
      for (int c = 0; c < 8; ++c)
        out.push_back(localBox().corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
      break;
    case Shape::Cylinder:
    case Shape::Sphere: {
      const double r = size[0], h = shape == Shape::Cylinder ? size[1] / 2 : 0;
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * M_PI * k / 24;
        for (double z : {-h, h}) out.emplace_back(r * std::cos(a), r * std::sin(a), z);
      }
      if (shape == Shape::Sphere) out.insert(out.end(), {{0, 0, -r}, {0, 0, r}});
      break;
    }
  }
  for (auto& p : out) p = origin * p;
  return out;
}

namespace {

template <typename T, typename Pred>
int indexWhere(const std::vector<T>& items, Pred pred) {
  for (size_t i = 0; i < items.size(); ++i)
    if (pred(items[i])) return static_cast<int>(i);
  return -1;
}

}  // namespace

int RobotModel::linkIndex(const std::string& n) const {
  return indexWhere(links, [&](const Link& l) { return l.name == n; });
}

int RobotModel::jointLink(const std::string& n) const {
  return indexWhere(links, [&](const Link& l) { return l.joint_name == n; });
}

int RobotModel::frameIndex(const std::string& n) const {
  return indexWhere(frames, [&](const Frame& f) { return f.name == n; });
}

int RobotModel::handIndex(const std::string& n) const {
  return indexWhere(hands, [&](const Hand& h) { return h.name == n; });
}

double RobotModel::totalMass() const {
  double m = 0;
  for (const auto& l : links) m += l.mass;
  return m;
}

std::vector<bool> RobotModel::onFootChains() const {
  std::vector<bool> on(links.size(), false);
  for (const Foot& foot : feet)
    for (int l = foot.link; l >= 0; l = links[l].parent) on[l] = true;
  return on;
}

int RobotModel::actuatedJoints() const {
  int n = 0;
  for (const auto& l : links)
    if (l.idx_v >= 0 && l.joint_type != JointType::FreeFlyer) ++n;
  return n;
}

double RobotModel::jointValue(int l, const Eigen::VectorXd& q) const {
  const Link& link = links[l];
  if (link.mimic >= 0) return link.multiplier * q[links[link.mimic].idx_q] + link.offset;
  return link.idx_q >= 0 ? q[link.idx_q] : 0.0;
}

std::pair<double, double> RobotModel::jointRange(int l) const {
  const Link& link = links[l];
  if (link.mimic < 0)
    return link.idx_q >= 0 ? std::pair{lower[link.idx_q], upper[link.idx_q]} : std::pair{0.0, 0.0};
  if (link.multiplier == 0) return {link.offset, link.offset};
  const int iq = links[link.mimic].idx_q;
  const double a = link.multiplier * lower[iq] + link.offset;
  const double b = link.multiplier * upper[iq] + link.offset;
  return {std::min(a, b), std::max(a, b)};
}

std::pair<int, double> RobotModel::jointDriver(int l) const {
  const Link& link = links[l];
  if (link.mimic >= 0) return {links[link.mimic].idx_v, link.multiplier};
  return {link.idx_v, link.idx_v >= 0 ? 1.0 : 0.0};
}

void RobotModel::checkConfiguration(const Eigen::VectorXd& q) const {
  if (q.size() != nq)
    throw std::invalid_argument("expected nq=" + std::to_string(nq) + ", got " +
                                std::to_string(q.size()));
}

Eigen::VectorXd RobotModel::halfSittingAt(double x, double y, double yaw) const {
  Eigen::VectorXd q = half_sitting;
  if (!free_flyer) return q;
  q[0] = x;
  q[1] = y;
  const Eigen::Quaterniond r(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  q.segment<4>(3) = r.coeffs();
  return q;
}

}  // namespace glissade::model
