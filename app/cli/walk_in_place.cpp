// glissade-cli walk-in-place: the section-IV construction, written as a trajectory CSV.
#include <filesystem>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "app/cli/plots.h"
#include "core/io/csv.h"
#include "core/walk/walk_in_place.h"
#include "widgets/walk_charts.h"

namespace glissade::cli {

namespace {

int run(const walk::WalkInPlaceParameters& p, const std::string& out, bool json) {
  const walk::WalkInPlace w = walk::walkInPlace(p);
  std::filesystem::create_directories(out);
  std::string csv = "t,com_y,zmp_y,support\n";
  const char* names[] = {"double", "left", "right"};
  for (size_t i = 0; i < w.t.size(); ++i)
    csv += io::csvRow({w.t[i], w.y[i], w.zmp[i]}) + "," + names[w.support[i]] + "\n";
  writeFileAtomic(out + "/walk_in_place.csv", csv);
  nlohmann::json amplitude = nlohmann::json::array();
  for (double f : {0.5, 1.0, 1.5, 2.0, 3.0})
    amplitude.push_back(
        {{"step_frequency", f}, {"com_amplitude", walk::previewComAmplitude(f, p)}});
  const nlohmann::json j{{"epsilon", p.epsilon},
                         {"w0", w.w0},
                         {"w", w.w},
                         {"transient_seconds", w.T},
                         {"max_abs_com_y", w.max_abs_y},
                         {"min_zmp_margin", w.min_margin},
                         {"single_support_share", w.single_support_share},
                         {"preview_com_amplitude", amplitude}};
  writeFileAtomic(out + "/walk_in_place.json", j.dump(2) + "\n");
  // Figure 4's plot beside the data.
  ensureOffscreenQt();
  const QString base = QString::fromStdString(out) + "/walk_in_place";
  widgets::writeChart(*widgets::walkInPlaceChart(w.t, w.y, w.zmp, p.epsilon, p.L), base + ".png",
                      base + ".svg", 1200, 600);
  if (json) {
    printJson(j);
  } else {
    std::cout << "epsilon " << p.epsilon << " m: w = " << w.w << " rad/s, transient " << w.T
              << " s, max |com_y| " << w.max_abs_y << " m, min ZMP margin " << w.min_margin
              << " m; wrote " << out << "/walk_in_place.{csv,json,png,svg}\n";
  }
  return 0;
}

}  // namespace

Command addWalkInPlace(CLI::App& app) {
  auto* sub = app.add_subcommand("walk-in-place", "Walking in place with the CoM within epsilon");
  auto p = std::make_shared<walk::WalkInPlaceParameters>();
  auto out = std::make_shared<std::string>("out/walk_in_place");
  auto json = std::make_shared<bool>(false);
  sub->add_option("--epsilon", p->epsilon, "CoM bound (m, default 0.01)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--half-width", p->L, "Half the distance between the feet centres (m)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--foot-width", p->foot_width, "Sole width (m)")->check(CLI::PositiveNumber);
  sub->add_option("--zc", p->zc, "CoM height (m)")->check(CLI::PositiveNumber);
  sub->add_option("--out", *out, "Output folder (default out/walk_in_place)")
      ->check(outputFolder());
  sub->add_flag("--json", *json, "Print JSON");
  return {sub, [=] { return run(*p, *out, *json); }};
}

}  // namespace glissade::cli
