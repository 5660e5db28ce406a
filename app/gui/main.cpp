// glissade: the desktop app. `glissade [SCENE.yaml]`; `--screenshot FILE.png [--plan]` grabs the
// window once loaded (and planned) and exits; `--play SECONDS` plays the walk and logs frame
// times; `--soak N` plans and plays N times and reports resident memory.
#include <QApplication>
#include <QCommandLineParser>
#include <QSaveFile>
#include <QTimer>
#include <iostream>

#include "app/gui/main_window.h"
#include "app/gui/soak.h"
#include "widgets/timeline.h"
#include "widgets/viewport.h"

namespace {

// Grabs the whole window into a PNG (temporary name, then renamed).
bool grabWindow(glissade::gui::MainWindow& w, const QString& png) {
  w.viewport().smoothNextFrame();
  QSaveFile file(png);
  return file.open(QIODevice::WriteOnly) && w.grab().save(&file, "PNG") && file.commit();
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("glissade");
  QApplication::setOrganizationName("Glissade");
  QApplication::setApplicationVersion(GLISSADE_VERSION " (" GLISSADE_COMMIT ")");
  QCommandLineParser p;
  p.setApplicationDescription("Glissade: whole-body walking motions for humanoid robots");
  p.addHelpOption();
  p.addVersionOption();
  p.addPositionalArgument("scene", "Scene file (YAML) to open");
  const QCommandLineOption screenshot("screenshot", "Grab the window into FILE.png and exit.",
                                      "FILE.png");
  const QCommandLineOption plan("plan",
                                "Plan once the scene is open (with --screenshot: before "
                                "grabbing, the walk shown half-way).");
  const QCommandLineOption play("play", "Plan, play the walk for SECONDS, log frame times, exit.",
                                "SECONDS");
  const QCommandLineOption size("size", "Window size WxH (default 1280x800).", "WxH", "1280x800");
  const QCommandLineOption frame_log("frame-log", "Log frame times while playing.");
  const QCommandLineOption soak("soak", "Plan and play N times in a row, report memory, exit.",
                                "N");
  p.addOptions({screenshot, plan, play, size, frame_log, soak});
  p.process(app);

  glissade::gui::MainWindow w;
  const bool batch = p.isSet(screenshot) || p.isSet(play) || p.isSet(soak);
  const QStringList wh = p.value(size).split('x');
  if (p.isSet(size) || batch) {
    // Batch runs keep the default layout, so their screenshots and timings compare.
    if (wh.size() == 2) w.resize(wh[0].toInt(), wh[1].toInt());
  } else {
    w.restoreLayout();
  }
  w.setInteractive(!batch);
  w.setFrameLog(p.isSet(frame_log) || p.isSet(play));
  w.show();
  if (!p.positionalArguments().isEmpty() && !w.openScene(p.positionalArguments().first()) && batch)
    return 1;
  if (!batch) {
    if (p.isSet(plan)) w.plan();
    return app.exec();
  }

  int code = 0;
  if (p.isSet(soak)) {
    const int runs = p.value(soak).toInt();
    if (runs < 1) {
      std::cerr << "glissade: --soak: expected a positive number of runs, got '"
                << p.value(soak).toStdString() << "'\n";
      return 1;
    }
    QTimer::singleShot(0, &w, [&] {
      glissade::gui::startSoak(w, runs, [&](bool ok) {
        code = ok ? 0 : 1;
        app.quit();
      });
    });
    app.exec();
    return code;
  }
  auto finish = [&] {
    if (p.isSet(screenshot)) {
      if (grabWindow(w, p.value(screenshot))) {
        std::cout << "wrote " << p.value(screenshot).toStdString() << "\n";
      } else {
        std::cerr << "glissade: cannot write " << p.value(screenshot).toStdString() << "\n";
        code = 1;
      }
    }
    app.quit();
  };
  QObject::connect(&w, &glissade::gui::MainWindow::planFinished, &app, [&](bool ok) {
    if (!ok) code = 1;
    if (p.isSet(play) && ok) {
      w.viewport().resetFrameStats();
      w.timeline()->play();
      QTimer::singleShot(static_cast<int>(p.value(play).toDouble() * 1000), &app, [&] {
        const glissade::widgets::FrameStats f = w.viewport().frameStats();
        std::cout << "playback: " << f.frames << " frames, median interval " << f.median_interval_ms
                  << " ms (" << f.fps() << " fps), median paint " << f.median_paint_ms
                  << " ms, viewport " << w.viewport().width() << "x" << w.viewport().height()
                  << "\n";
        finish();
      });
      return;
    }
    // The walk half-way, with its overlays.
    w.timeline()->setTime(0.5 * w.timeline()->duration());
    QTimer::singleShot(300, &app, finish);
  });
  if (p.isSet(plan) || p.isSet(play))
    QTimer::singleShot(0, &w, [&] { w.plan(); });
  else
    QTimer::singleShot(500, &app, finish);
  app.exec();
  return code;
}
