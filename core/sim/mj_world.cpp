#include "core/sim/mj_world.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace glissade::sim {

namespace {

// MuJoCo's default error handler ends the process; ours lets the caller report it and go on.
// Its warnings (a full contact list, a diverging step) are counted in mjData instead.
[[noreturn]] void throwError(const char* message) {
  throw std::runtime_error(std::string("simulate: MuJoCo: ") + message);
}
void ignoreWarning(const char*) {}

}  // namespace

MjWorld::MjWorld(const model::RobotModel& r, const std::vector<collision::Obstacle>& obstacles,
                 const WorldOptions& options)
    : robot(r) {
  mju_user_error = throwError;
  mju_user_warning = ignoreWarning;
  const std::string xml = buildMjcf(r, obstacles, options);
  // mjVFS holds 2000 names of 1000 characters: too large for the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "glissade.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("simulate: MuJoCo's virtual file system is full");
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[vfs->nfile - 1]));
  char error[1000] = "";
  m = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m)
    throw std::runtime_error("simulate: MuJoCo rejected the model of " + r.name + ": " + error);
  d = mj_makeData(m);

  link_of_body.assign(m->nbody, -1);
  for (size_t l = 0; l < r.links.size(); ++l) {
    const int b = mj_name2id(m, mjOBJ_BODY, r.links[l].name.c_str());
    if (b >= 0) link_of_body[b] = static_cast<int>(l);
  }
  obstacle_of_geom.assign(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g)
    obstacle_of_geom[g] = obstacleOfGeom(mj_id2name(m, mjOBJ_GEOM, g));
  floor_geom = mj_name2id(m, mjOBJ_GEOM, "floor");
  qpos_of_link.assign(r.links.size(), -1);
  dof_of_link.assign(r.links.size(), -1);
  for (size_t l = 0; l < r.links.size(); ++l) {
    if (r.links[l].joint_type == model::JointType::Fixed) continue;
    const int j = mj_name2id(m, mjOBJ_JOINT, r.links[l].joint_name.c_str());
    if (j < 0) continue;
    qpos_of_link[l] = m->jnt_qposadr[j];
    dof_of_link[l] = m->jnt_dofadr[j];
  }
  for (int s : {0, 1})
    if (r.feet[s].link >= 0)
      foot_body[s] = mj_name2id(m, mjOBJ_BODY, r.links[r.feet[s].link].name.c_str());
}

MjWorld::~MjWorld() {
  mj_deleteData(d);
  mj_deleteModel(m);
}

void MjWorld::toQpos(const Eigen::VectorXd& q, mjtNum* qpos) const {
  for (size_t l = 0; l < robot.links.size(); ++l) {
    const model::Link& link = robot.links[l];
    const int a = qpos_of_link[l];
    if (a < 0) continue;
    if (link.joint_type == model::JointType::FreeFlyer) {
      const int i = link.idx_q;
      for (int k = 0; k < 3; ++k) qpos[a + k] = q[i + k];
      qpos[a + 3] = q[i + 6];
      for (int k = 0; k < 3; ++k) qpos[a + 4 + k] = q[i + 3 + k];
    } else {
      qpos[a] = robot.jointValue(static_cast<int>(l), q);
    }
  }
}

Eigen::VectorXd MjWorld::fromQpos(const mjtNum* qpos) const {
  Eigen::VectorXd q =
      robot.half_sitting.size() == robot.nq ? robot.half_sitting : Eigen::VectorXd::Zero(robot.nq);
  for (size_t l = 0; l < robot.links.size(); ++l) {
    const model::Link& link = robot.links[l];
    const int a = qpos_of_link[l];
    if (a < 0 || link.idx_q < 0) continue;
    if (link.joint_type == model::JointType::FreeFlyer) {
      const int i = link.idx_q;
      for (int k = 0; k < 3; ++k) q[i + k] = qpos[a + k];
      q[i + 6] = qpos[a + 3];
      for (int k = 0; k < 3; ++k) q[i + 3 + k] = qpos[a + 4 + k];
    } else {
      q[link.idx_q] = qpos[a];
    }
  }
  return q;
}

Eigen::Vector3d MjWorld::soleCenter(const mjData* data, int side) const {
  const int b = foot_body[side];
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(data->xmat + 9 * b);
  const Eigen::Map<const Eigen::Vector3d> p(data->xpos + 3 * b);
  return p + R * robot.feet[side].sole_center;
}

}  // namespace glissade::sim
