#include "core/model/urdf_loader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>

#include "core/model/errors.h"

namespace glissade::model {

namespace {

// urdfdom reports parse errors through console_bridge: collect them for our message.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      text_ += (text_.empty() ? "" : "; ") + text;
  }
  std::string text_;
};

// Largest joint limit taken (rad or m): beyond it the sampler's ranges overflow.
constexpr double kLimitBound = 1e6;

template <typename Derived>
void requireFinite(const Eigen::MatrixBase<Derived>& v, const std::string& where,
                   const std::string& what) {
  if (!v.allFinite()) throw LoadError(where + ": " + what + ": expected finite numbers");
}

// Principal moments of inertia are non-negative: a body cannot have less than none.
void checkInertia(const Eigen::Matrix3d& I, const std::string& where) {
  requireFinite(I, where, "<inertia>");
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (moments.minCoeff() < -1e-9 * std::max(1.0, I.trace()))
    throw LoadError(where +
                    ": <inertia>: expected a positive semi-definite matrix (its principal "
                    "moments are " +
                    std::to_string(moments[0]) + ", " + std::to_string(moments[1]) + ", " +
                    std::to_string(moments[2]) + ")");
}

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  m.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  return m;
}

Geometry toGeometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                    const ResourceLocator& locator, const std::string& where) {
  if (!g) throw LoadError(where + ": expected a <geometry> element");
  Geometry out;
  out.origin = toIsometry(origin);
  requireFinite(out.origin.matrix(), where, "<origin>");
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      out.shape = Geometry::Shape::Box;
      out.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      out.shape = Geometry::Shape::Cylinder;
      out.size = Eigen::Vector3d(c.radius, c.length, 0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      out.shape = Geometry::Shape::Sphere;
      out.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*g).radius, 0, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      out.shape = Geometry::Shape::Mesh;
      out.uri = m.filename;
      out.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      requireFinite(out.scale, where, "<mesh scale>");
      if (out.scale.cwiseAbs().minCoeff() == 0)
        throw LoadError(where + ": <mesh scale>: expected non-zero factors");
      try {
        out.mesh = loadMeshCached(locator.resolve(m.filename));
      } catch (const LoadError& e) {
        throw LoadError(where + ": mesh " + e.what());
      }
      break;
    }
  }
  const int dims = out.shape == Geometry::Shape::Box        ? 3
                   : out.shape == Geometry::Shape::Cylinder ? 2
                   : out.shape == Geometry::Shape::Sphere   ? 1
                                                            : 0;
  if (dims && !(out.size.head(dims).allFinite() && out.size.head(dims).minCoeff() > 0))
    throw LoadError(where + ": <geometry>: expected positive, finite dimensions");
  return out;
}

struct Limits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
};

Limits readLimits(const urdf::Joint& uj, const Link& l, const std::string& source) {
  const std::string jwhere = source + ": joint '" + l.joint_name + "'";
  Limits out;
  if (uj.limits) {
    if (std::isnan(uj.limits->velocity))
      throw LoadError(jwhere + ": <limit velocity>: expected a number");
    if (uj.limits->velocity > 0) out.velocity = uj.limits->velocity;
    if (std::isnan(uj.limits->effort))
      throw LoadError(jwhere + ": <limit effort>: expected a number");
    if (uj.limits->effort > 0) out.effort = uj.limits->effort;
    if (l.joint_type != JointType::Continuous) {
      out.lower = uj.limits->lower;
      out.upper = uj.limits->upper;
      if (!(std::abs(out.lower) <= kLimitBound && std::abs(out.upper) <= kLimitBound))
        throw LoadError(jwhere + ": <limit>: expected finite lower and upper within +-1e6");
      if (out.lower > out.upper) throw LoadError(jwhere + ": <limit> lower must not exceed upper");
    }
  } else if (l.joint_type != JointType::Continuous) {
    throw LoadError(jwhere + ": expected a <limit> element");
  }
  return out;
}

// Links each <mimic> joint to its master: an independent, movable joint of the same model.
void resolveMimics(RobotModel& model,
                   const std::vector<std::pair<int, urdf::JointMimicSharedPtr>>& mimics,
                   const std::string& source) {
  for (const auto& [index, mimic] : mimics) {
    Link& l = model.links[index];
    const std::string jwhere =
        source + ": joint '" + l.joint_name + "': <mimic joint=\"" + mimic->joint_name + "\">";
    if (l.joint_type == JointType::Fixed) throw LoadError(jwhere + ": a fixed joint cannot mimic");
    const int master = model.jointLink(mimic->joint_name);
    // The root's free-flyer is Glissade's, not a URDF joint, whatever its name.
    if (master <= 0) throw LoadError(jwhere + ": expected the name of a joint of the URDF");
    if (master == index) throw LoadError(jwhere + ": a joint cannot mimic itself");
    if (model.links[master].joint_type == JointType::Fixed)
      throw LoadError(jwhere + ": expected a movable joint, '" + mimic->joint_name + "' is fixed");
    if (!(std::isfinite(mimic->multiplier) && std::isfinite(mimic->offset)))
      throw LoadError(jwhere + ": expected finite multiplier and offset");
    l.mimic = master;
    l.multiplier = mimic->multiplier;
    l.offset = mimic->offset;
  }
  for (const auto& [index, mimic] : mimics)
    if (model.links[model.links[index].mimic].mimic >= 0)
      throw LoadError(source + ": joint '" + model.links[index].joint_name + "': mimics '" +
                      mimic->joint_name + "', itself a mimic: expected an independent joint");
}

}  // namespace

void finalizeModel(RobotModel& model) {
  const int n = static_cast<int>(model.links.size());
  model.nq = model.nv = 0;
  model.q_names.clear();
  // Configuration helpers assume the free-flyer, if any, comes first (it is the root's joint).
  model.free_flyer = !model.links.empty() && model.links[0].joint_type == JointType::FreeFlyer;
  std::vector<double> lo, hi, vel;
  for (auto& l : model.links) {
    if (l.joint_type == JointType::FreeFlyer) {
      l.idx_q = model.nq;
      l.idx_v = model.nv;
      model.nq += 7;
      model.nv += 6;
      for (const char* c :
           {"root_x", "root_y", "root_z", "root_qx", "root_qy", "root_qz", "root_qw"})
        model.q_names.emplace_back(c);
      const double inf = std::numeric_limits<double>::infinity();
      lo.insert(lo.end(), {-inf, -inf, -inf, -1, -1, -1, -1});
      hi.insert(hi.end(), {inf, inf, inf, 1, 1, 1, 1});
      vel.insert(vel.end(), 6, inf);
    } else if (l.joint_type != JointType::Fixed && l.mimic < 0) {
      l.idx_q = model.nq++;
      l.idx_v = model.nv++;
      model.q_names.push_back(l.joint_name);
    }
  }
  model.lower.resize(model.nq);
  model.upper.resize(model.nq);
  model.velocity_limit.resize(model.nv);
  for (size_t i = 0; i < lo.size(); ++i) {
    model.lower[i] = lo[i];
    model.upper[i] = hi[i];
  }
  for (size_t i = 0; i < vel.size(); ++i) model.velocity_limit[i] = vel[i];
  model.effort_limit = Eigen::VectorXd::Constant(model.nv, std::numeric_limits<double>::infinity());
  model.supports.assign(n, {});
  model.subtree.assign(n, {});
  for (int i = 0; i < n; ++i) {
    const int p = model.links[i].parent;
    if (p >= 0) model.supports[i] = model.supports[p];
    if (model.links[i].idx_v >= 0 || model.links[i].mimic >= 0) model.supports[i].push_back(i);
    for (int a = i; a >= 0; a = model.links[a].parent) model.subtree[a].push_back(i);
  }
  if (model.frames.size() < model.links.size()) {
    std::vector<Frame> extra(model.frames.begin(), model.frames.end());
    model.frames.clear();
    for (int i = 0; i < n; ++i)
      model.frames.push_back({model.links[i].name, i, Eigen::Isometry3d::Identity()});
    for (auto& f : extra) model.frames.push_back(f);
  }
}

RobotModel parseUrdf(const std::string& xml, const std::string& source,
                     const ResourceLocator& locator, bool free_flyer) {
  urdf::ModelInterfaceSharedPtr urdf;
  std::string parse_errors;
  {
    static std::mutex mutex;  // console_bridge's handler is global
    std::lock_guard<std::mutex> lock(mutex);
    CollectingHandler handler;
    console_bridge::useOutputHandler(&handler);
    urdf = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
    parse_errors = handler.text_;
  }
  if (!urdf)
    throw LoadError(source + ": not a valid URDF" +
                    (parse_errors.empty() ? std::string(" (expected a <robot> element)")
                                          : ": " + parse_errors));
  RobotModel model;
  model.name = urdf->getName();
  model.urdf_path = source;
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw LoadError(source + ": URDF has no root link");

  std::vector<std::pair<int, urdf::JointMimicSharedPtr>> mimics;  // link, its <mimic>
  // Depth-first from the root, so parents precede children.
  std::function<void(const urdf::LinkConstSharedPtr&, int, const urdf::JointConstSharedPtr&)> add =
      [&](const urdf::LinkConstSharedPtr& ul, int parent, const urdf::JointConstSharedPtr& uj) {
        Link l;
        l.name = ul->name;
        l.parent = parent;
        const std::string where = source + ": link '" + l.name + "'";
        if (!uj) {
          l.joint_name = "root";
          l.joint_type = free_flyer ? JointType::FreeFlyer : JointType::Fixed;
        } else {
          l.joint_name = uj->name;
          l.placement = toIsometry(uj->parent_to_joint_origin_transform);
          l.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
          const std::string jwhere = source + ": joint '" + uj->name + "'";
          requireFinite(l.placement.matrix(), jwhere, "<origin>");
          requireFinite(l.axis, jwhere, "<axis>");
          switch (uj->type) {
            case urdf::Joint::REVOLUTE:
              l.joint_type = JointType::Revolute;
              break;
            case urdf::Joint::CONTINUOUS:
              l.joint_type = JointType::Continuous;
              break;
            case urdf::Joint::PRISMATIC:
              l.joint_type = JointType::Prismatic;
              break;
            case urdf::Joint::FIXED:
              l.joint_type = JointType::Fixed;
              break;
            default:
              throw LoadError(jwhere + ": type must be revolute, continuous, prismatic or fixed");
          }
          if (l.joint_type != JointType::Fixed) {
            if (l.axis.norm() < 1e-9) throw LoadError(jwhere + ": <axis> must not be zero");
            l.axis.normalize();
          }
        }
        if (const auto& in = ul->inertial) {
          l.mass = in->mass;
          if (!(l.mass >= 0 && std::isfinite(l.mass)))
            throw LoadError(where + ": <mass>: expected a finite value >= 0");
          const Eigen::Isometry3d o = toIsometry(in->origin);
          requireFinite(o.matrix(), where, "<inertial> <origin>");
          l.com = o.translation();
          Eigen::Matrix3d I;
          I << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
          checkInertia(I, where);
          l.inertia = o.linear() * I * o.linear().transpose();
        }
        for (size_t k = 0; k < ul->collision_array.size(); ++k) {
          const auto& c = ul->collision_array[k];
          l.collisions.push_back(toGeometry(c->geometry, c->origin, locator,
                                            where + " <collision> " + std::to_string(k)));
        }
        for (size_t k = 0; k < ul->visual_array.size(); ++k) {
          const auto& v = ul->visual_array[k];
          Geometry g =
              toGeometry(v->geometry, v->origin, locator, where + " <visual> " + std::to_string(k));
          if (v->material) {
            const auto& c = v->material->color;
            g.color = Eigen::Vector4f(c.r, c.g, c.b, c.a);
            if (!(g.color.allFinite() && g.color.minCoeff() >= 0 && g.color.maxCoeff() <= 1))
              throw LoadError(where + " <visual> " + std::to_string(k) +
                              ": <color rgba>: expected four values in [0, 1]");
          }
          l.visuals.push_back(std::move(g));
        }
        const int index = static_cast<int>(model.links.size());
        if (uj && uj->mimic) mimics.emplace_back(index, uj->mimic);
        model.links.push_back(std::move(l));
        for (const auto& cj : ul->child_joints) {
          auto child = urdf->getLink(cj->child_link_name);
          add(child, index, cj);
        }
      };
  add(root, -1, nullptr);

  resolveMimics(model, mimics, source);
  finalizeModel(model);
  // Joint limits come from the URDF joints, in the order finalizeModel assigned.
  for (const auto& l : model.links) {
    if (l.idx_q < 0 || l.joint_type == JointType::FreeFlyer) continue;
    const Limits j = readLimits(*urdf->getJoint(l.joint_name), l, source);
    model.lower[l.idx_q] = j.lower;
    model.upper[l.idx_q] = j.upper;
    model.velocity_limit[l.idx_v] = j.velocity;
    model.effort_limit[l.idx_v] = j.effort;
  }
  // A master's range and speed are cut so that each of its mimics stays within its own.
  for (const auto& [index, mimic] : mimics) {
    const Link& l = model.links[index];
    const Link& master = model.links[l.mimic];
    const Limits j = readLimits(*urdf->getJoint(l.joint_name), l, source);
    double& lo = model.lower[master.idx_q];
    double& hi = model.upper[master.idx_q];
    if (l.multiplier == 0) {
      if (l.offset < j.lower || l.offset > j.upper)
        throw LoadError(source + ": joint '" + l.joint_name + "': <mimic offset> " +
                        std::to_string(l.offset) + " is outside its <limit>");
      continue;
    }
    double a = (j.lower - l.offset) / l.multiplier, b = (j.upper - l.offset) / l.multiplier;
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
    if (lo > hi)
      throw LoadError(source + ": joint '" + l.joint_name + "': no value of its master '" +
                      master.joint_name + "' keeps it within its <limit>");
    double& vel = model.velocity_limit[master.idx_v];
    vel = std::min(vel, j.velocity / std::abs(l.multiplier));
  }
  return model;
}

RobotModel loadUrdf(const std::string& path, const ResourceLocator& locator, bool free_flyer) {
  std::ifstream in(path);
  if (!in) throw LoadError(path + ": cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseUrdf(ss.str(), path, locator, free_flyer);
}

}  // namespace glissade::model
