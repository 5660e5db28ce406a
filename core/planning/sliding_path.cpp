#include "core/planning/sliding_path.h"

#include <algorithm>
#include <cmath>

#include "core/io/csv.h"
#include "core/model/configuration.h"
#include "core/model/errors.h"

namespace glissade::planning {

Eigen::VectorXd SlidingPath::at(const model::RobotModel& m, double t) const {
  if (configurations.empty()) return {};
  if (t <= s.front()) return configurations.front();
  if (t >= s.back()) return configurations.back();
  const size_t i = std::upper_bound(s.begin(), s.end(), t) - s.begin() - 1;
  const double span = s[i + 1] - s[i];
  return model::interpolate(m, configurations[i], configurations[i + 1],
                            span > 0 ? (t - s[i]) / span : 0.0);
}

void computeParameter(const model::RobotModel& m, SlidingPath& path) {
  path.s.assign(path.configurations.size(), 0.0);
  for (size_t i = 1; i < path.configurations.size(); ++i)
    path.s[i] =
        path.s[i - 1] + model::distance(m, path.configurations[i - 1], path.configurations[i]);
}

std::string slidingPathCsv(const model::RobotModel& m, const SlidingPath& path) {
  std::string out = "s";
  for (const auto& n : m.q_names) out += "," + n;
  out += "\n";
  for (size_t i = 0; i < path.size(); ++i) {
    std::vector<double> row{path.s[i]};
    row.insert(row.end(), path.configurations[i].data(),
               path.configurations[i].data() + path.configurations[i].size());
    out += io::csvRow(row) + "\n";
  }
  return out;
}

std::vector<Eigen::VectorXd> configurationsFromCsv(const model::RobotModel& m,
                                                   const io::CsvTable& t) {
  const std::string& file = t.path();
  std::vector<int> cols;
  for (const auto& n : m.q_names) {
    const int c = t.column(n);
    if (c < 0) throw LoadError(file + ": header: missing configuration column '" + n + "'");
    cols.push_back(c);
  }
  std::vector<Eigen::VectorXd> qs;
  qs.reserve(t.rows());
  for (size_t r = 0; r < t.rows(); ++r) {
    Eigen::VectorXd q(m.nq);
    for (int i = 0; i < m.nq; ++i) {
      q[i] = t.number(r, cols[i]);
      // Positions within 1 km and angles within 1000 rad: path lengths stay finite.
      if (std::abs(q[i]) > 1e3)
        throw LoadError(file + ":" + std::to_string(t.line(r)) + ": column '" + m.q_names[i] +
                        "': expected a value within +-1000, got " + std::to_string(q[i]));
    }
    if (m.free_flyer) {
      const double n = q.segment<4>(3).norm();
      if (!(n > 0.5 && n < 1.5))
        throw LoadError(file + ":" + std::to_string(t.line(r)) + ": base quaternion has norm " +
                        std::to_string(n) + ", expected 1");
      q.segment<4>(3) /= n;
    }
    qs.push_back(q);
  }
  return qs;
}

SlidingPath readSlidingPathCsv(const model::RobotModel& m, const std::string& file) {
  SlidingPath path;
  path.configurations = configurationsFromCsv(m, io::CsvTable::read(file));
  if (path.configurations.empty()) throw LoadError(file + ": no rows, expected a path");
  computeParameter(m, path);
  path.residuals.assign(path.size(), 0.0);
  return path;
}

}  // namespace glissade::planning
