// glissade-cli preview-gains: the ZMP preview controller's gains for given parameters.
#include <cstdio>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/walk/preview_control.h"

namespace glissade::cli {

Command addPreviewGains(CLI::App& app) {
  auto* sub = app.add_subcommand("preview-gains", "Gains of Kajita's ZMP preview controller");
  auto p = std::make_shared<walk::PreviewParameters>();
  p->zc = 0.814;  // jrl-walkgen's HRP-2 figure (../shared/FACTS.md), the paper's robot
  auto json = std::make_shared<bool>(false);
  sub->add_option("--zc", p->zc, "CoM height (m, default 0.814)")->check(CLI::PositiveNumber);
  sub->add_option("--dt", p->dt, "Control period (s, default 0.005)")->check(CLI::PositiveNumber);
  sub->add_option("--preview", p->preview, "Preview window (s, default 1.6)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--q", p->q, "ZMP error weight (default 1)")->check(CLI::PositiveNumber);
  sub->add_option("--r", p->r, "Jerk weight (default 1e-6)")->check(CLI::PositiveNumber);
  sub->add_flag("--json", *json, "Print JSON");
  return {sub, [=] {
            const walk::PreviewGains g = walk::computePreviewGains(*p);
            if (*json) {
              printJson({{"Ks", g.Ks},
                         {"Kx", {g.Kx[0], g.Kx[1], g.Kx[2]}},
                         {"preview_gains", g.Gp.size()},
                         {"riccati_residual", g.riccatiResidual()},
                         {"riccati_iterations", g.riccati_iterations}});
            } else {
              std::printf(
                  "Ks %.6g\nKx %.6g %.6g %.6g\npreview gains %zu (Gp(1) %.6g, Gp(N) %.6g)\n", g.Ks,
                  g.Kx[0], g.Kx[1], g.Kx[2], g.Gp.size(), g.Gp.front(), g.Gp.back());
            }
            return 0;
          }};
}

}  // namespace glissade::cli
