#include "core/sim/sim_report.h"

#include <sstream>

#include "core/io/csv.h"
#include "core/model/errors.h"
#include "core/planning/sliding_path.h"

namespace glissade::sim {

std::string simulationCsv(const model::RobotModel& m, const SimResult& r) {
  std::ostringstream s;
  s << "t";
  for (const auto& n : m.q_names) s << ',' << n;
  s << ",cop_x,cop_y,zmp_x,zmp_y,force_left,force_right\n";
  for (const auto& x : r.samples) {
    std::vector<double> row{x.t};
    row.insert(row.end(), x.q.data(), x.q.data() + x.q.size());
    row.insert(row.end(), {x.cop.x(), x.cop.y(), x.zmp.x(), x.zmp.y(), x.force[0], x.force[1]});
    s << io::csvRow(row) << '\n';
  }
  return s.str();
}

nlohmann::json simulationJson(const SimResult& r, const SimOptions& o) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : r.contacts)
    contacts.push_back(
        {{"t", c.t}, {"link", c.link}, {"obstacle", c.obstacle}, {"depth", c.depth}});
  nlohmann::json torques = nlohmann::json::array(), over = nlohmann::json::array();
  for (const auto& t : r.torques) {
    if (t.peak > t.limit) over.push_back(t.joint);
    nlohmann::json j{{"joint", t.joint}, {"peak", t.peak}};
    j["limit"] = std::isfinite(t.limit) ? nlohmann::json(t.limit) : nlohmann::json();
    j["ratio"] = std::isfinite(t.limit) ? nlohmann::json(t.peak / t.limit) : nlohmann::json();
    j["saturated_seconds"] = t.saturated;
    torques.push_back(j);
  }
  const auto [ratio, joint] = r.maxTorqueRatio();
  nlohmann::json j{{"ok", r.ok()},
                   {"fell", r.fell},
                   {"diverged", r.diverged},
                   {"dropped_contacts", r.dropped_contacts},
                   {"simulated_seconds", r.duration},
                   {"wall_seconds", r.wall_seconds},
                   {"realtime_factor", r.wall_seconds > 0 ? r.duration / r.wall_seconds : 0.0},
                   {"max_base_position_error", r.max_base_position_error},
                   {"max_base_orientation_error", r.max_base_orientation_error},
                   {"max_slip", r.max_slip},
                   {"cop_zmp_rms", r.cop_zmp_rms},
                   {"cop_zmp_max", r.cop_zmp_max},
                   {"obstacle_contacts", contacts},
                   {"max_torque_ratio", ratio},
                   {"max_torque_joint", joint},
                   {"over_limit", over},
                   {"clamped", r.clamped},
                   {"torques", torques},
                   {"options",
                    {{"friction", o.friction},
                     {"timestep", o.timestep},
                     {"armature", o.armature},
                     {"servo_hz", o.servo_hz},
                     {"damping_ratio", o.damping_ratio},
                     {"feedforward", o.feedforward},
                     {"limits", o.limits},
                     {"saturate", o.saturate},
                     {"spike", o.spike},
                     {"hold", o.hold},
                     {"fall_height", o.fall_height},
                     {"fall_tilt", o.fall_tilt}}}};
  j["fell_at"] = r.fell ? nlohmann::json(r.fell_at) : nlohmann::json();
  if (const JointTorque* t = r.saturation())
    j["saturation"] = {{"joint", t->joint},
                       {"seconds", t->saturated},
                       {"at", t->saturated_at},
                       {"limit", t->limit}};
  return j;
}

std::vector<SimSample> readSimulationCsv(const model::RobotModel& m, const std::string& file) {
  const io::CsvTable t = io::CsvTable::read(file);
  const int ct = t.column("t");
  if (ct < 0) throw LoadError(file + ": header: missing column 't'");
  std::vector<Eigen::VectorXd> qs = planning::configurationsFromCsv(m, t);
  const int cx = t.column("cop_x"), cy = t.column("cop_y");
  std::vector<SimSample> out(qs.size());
  for (size_t r = 0; r < qs.size(); ++r) {
    out[r].t = t.number(r, ct);
    out[r].q = std::move(qs[r]);
    if (cx >= 0 && cy >= 0) out[r].cop = {t.number(r, cx), t.number(r, cy)};
  }
  return out;
}

std::string simulationSummary(const nlohmann::json& j) {
  std::ostringstream s;
  s.precision(3);
  if (j["fell"].get<bool>())
    s << "fell at t = " << j["fell_at"].get<double>() << " s\n";
  else
    s << "stayed up for " << j["simulated_seconds"].get<double>() << " s\n";
  s << "  base error " << j["max_base_position_error"].get<double>() * 100 << " cm, "
    << j["max_base_orientation_error"].get<double>() << " rad; sole slip "
    << j["max_slip"].get<double>() * 1000 << " mm\n"
    << "  CoP - planned ZMP: rms " << j["cop_zmp_rms"].get<double>() * 100 << " cm, largest "
    << j["cop_zmp_max"].get<double>() * 100 << " cm\n"
    << "  peak torque " << j["max_torque_ratio"].get<double>() * 100 << " % of its limit ("
    << j["max_torque_joint"].get<std::string>() << ")";
  if (!j["over_limit"].empty()) s << "; over the limit: " << j["over_limit"].size() << " joints";
  s << (j.value("clamped", false) ? ", clamped at the limits" : ", not clamped") << "\n";
  if (j.contains("saturation"))
    s << "  saturated: " << j["saturation"]["joint"].get<std::string>() << " held at its "
      << j["saturation"]["limit"].get<double>() << " N m for "
      << j["saturation"]["seconds"].get<double>() * 1000
      << " ms from t = " << j["saturation"]["at"].get<double>() << " s, longer than a "
      << j["options"]["spike"].get<double>() * 1000 << " ms spike\n";
  for (const auto& c : j["obstacle_contacts"])
    s << "  touched " << c["obstacle"].get<std::string>() << " with "
      << c["link"].get<std::string>() << " at t = " << c["t"].get<double>() << " s\n";
  s << "  " << j["simulated_seconds"].get<double>() << " s simulated in "
    << j["wall_seconds"].get<double>() << " s (" << j["realtime_factor"].get<double>()
    << "x real time)\n";
  return s.str();
}

std::string simulationFailure(const nlohmann::json& j) {
  if (j["fell"].get<bool>()) return "the robot fell";
  if (j.contains("saturation"))
    return j["saturation"]["joint"].get<std::string>() + " stayed at its effort limit for " +
           std::to_string(static_cast<int>(1000 * j["saturation"]["seconds"].get<double>())) +
           " ms";
  return "the robot touched an obstacle";
}

}  // namespace glissade::sim
