// glissade-cli plot: the paper's CoM/ZMP figures of a planned walk, offscreen (Qt Charts).
#include <QApplication>
#include <filesystem>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "app/cli/plots.h"
#include "widgets/walk_charts.h"

namespace glissade::cli {

void ensureOffscreenQt() {
  // Qt Charts draws through a QApplication; the offscreen platform needs no display.
  if (QApplication::instance()) return;
  static int argc = 1;
  static char name[] = "glissade-cli";
  static char* argv[] = {name, nullptr};
  qputenv("QT_QPA_PLATFORM", "offscreen");
  static QApplication app(argc, argv);
}

void writePlots(const std::string& dir, const std::string& out) {
  ensureOffscreenQt();
  const widgets::WalkSeries w = widgets::readWalkSeries(dir);
  std::filesystem::create_directories(out);
  const QString base = QString::fromStdString(out) + "/";
  auto write = [&](QChart& chart, const char* name) {
    widgets::writeChart(chart, base + name + ".png", base + name + ".svg", 1200, 600);
  };
  write(*widgets::comZmpChart(w, 0), "com_zmp_x");
  write(*widgets::comZmpChart(w, 1), "com_zmp_y");
  write(*widgets::topViewChart(w), "top_view");
}

namespace {

struct PlotArgs {
  std::string dir, out;
};

int run(const PlotArgs& a) {
  const std::string out = a.out.empty() ? a.dir + "/plots" : a.out;
  writePlots(a.dir, out);
  std::cout << "wrote " << out << "/{com_zmp_x,com_zmp_y,top_view}.{png,svg}\n";
  return 0;
}

}  // namespace

Command addPlot(CLI::App& app) {
  auto* sub = app.add_subcommand("plot", "Plot CoM and ZMP of a planned walk (PNG and SVG)");
  auto a = std::make_shared<PlotArgs>();
  sub->add_option("dir", a->dir, "Folder holding walk.csv (and footsteps.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", a->out, "Output folder (default DIR/plots)")->check(outputFolder());
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
