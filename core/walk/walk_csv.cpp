#include "core/walk/walk_csv.h"

#include "core/io/csv.h"
#include "core/model/errors.h"
#include "core/planning/sliding_path.h"

namespace glissade::walk {

namespace {

const char* kVectorColumns[] = {"com_x",      "com_y",      "com_z", "zmp_ref_x", "zmp_ref_y",
                                "zmp_cart_x", "zmp_cart_y", "zmp_x", "zmp_y"};

}  // namespace

std::string walkCsv(const model::RobotModel& m, const WalkTrajectory& traj) {
  std::string out = "t";
  for (const auto& n : m.q_names) out += "," + n;
  for (const char* c : kVectorColumns) out += std::string(",") + c;
  out += ",support\n";
  std::vector<double> row;
  for (const auto& s : traj.samples) {
    row.assign(1, s.t);
    row.insert(row.end(), s.q.data(), s.q.data() + s.q.size());
    row.insert(row.end(), {s.com.x(), s.com.y(), s.com.z(), s.zmp_ref.x(), s.zmp_ref.y(),
                           s.zmp_cart.x(), s.zmp_cart.y(), s.zmp.x(), s.zmp.y()});
    out += io::csvRow(row) + "," + supportName(s.support) + "\n";
  }
  return out;
}

std::string footstepsCsv(const WalkTrajectory& traj) {
  std::string out = "step,foot,x,y,yaw,s,t_lift,t_land,height,rise\n";
  for (size_t i = 0; i < traj.steps.size(); ++i) {
    const Step& st = traj.steps[i];
    std::string row = io::csvRow(
        {st.to.x, st.to.y, st.to.yaw, st.to.s, st.t_lift, st.t_land, st.height, st.rise});
    out += std::to_string(i + 1) + "," + (st.to.side == model::kLeft ? "left," : "right,") + row +
           "\n";
  }
  return out;
}

WalkTrajectory readWalkCsv(const model::RobotModel& m, const std::string& file) {
  const io::CsvTable t = io::CsvTable::read(file);
  const int ct = t.column("t"), cs = t.column("support");
  if (ct < 0) throw LoadError(file + ": header: missing column 't'");
  if (cs < 0) throw LoadError(file + ": header: missing column 'support'");
  std::vector<Eigen::VectorXd> qs = planning::configurationsFromCsv(m, t);
  if (qs.size() < 2)
    throw LoadError(file + ": " + std::to_string(qs.size()) +
                    " rows, expected a walk of at least 2 samples");
  std::vector<int> vc;
  for (const char* c : kVectorColumns) vc.push_back(t.column(c));
  WalkTrajectory traj;
  traj.samples.resize(qs.size());
  for (size_t r = 0; r < qs.size(); ++r) {
    WalkSample& s = traj.samples[r];
    s.t = t.number(r, ct);
    s.q = std::move(qs[r]);
    double v[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (int i = 0; i < 9; ++i)
      if (vc[i] >= 0) v[i] = t.number(r, vc[i]);
    s.com << v[0], v[1], v[2];
    s.zmp_ref << v[3], v[4];
    s.zmp_cart << v[5], v[6];
    s.zmp << v[7], v[8];
    const std::string& sup = t.text(r, cs);
    if (sup == "double")
      s.support = Support::kDouble;
    else if (sup == "left")
      s.support = Support::kLeft;
    else if (sup == "right")
      s.support = Support::kRight;
    else
      throw LoadError(file + ":" + std::to_string(t.line(r)) + ": column 'support': '" + sup +
                      "', expected double, left or right");
  }
  traj.dt = traj.samples[1].t - traj.samples[0].t;
  for (size_t r = 1; r < qs.size(); ++r)
    if (!(traj.samples[r].t > traj.samples[r - 1].t))
      throw LoadError(file + ":" + std::to_string(t.line(r)) + ": column 't': times must " +
                      "increase, got " + std::to_string(traj.samples[r].t) + " after " +
                      std::to_string(traj.samples[r - 1].t));
  return traj;
}

}  // namespace glissade::walk
