#pragma once
// What the GUI tests do to the window as a user would: open a shipped scene, drag in the view,
// plan and wait.
#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest/QtTest>

#include "app/gui/main_window.h"

namespace gui_test {

// A window as the tests drive it: non-interactive (no dialogs), 1280 x 800, shown and exposed.
inline std::unique_ptr<glissade::gui::MainWindow> shownWindow() {
  auto w = std::make_unique<glissade::gui::MainWindow>();
  w->setInteractive(false);
  w->resize(1280, 800);
  w->show();
  return QTest::qWaitForWindowExposed(w.get()) ? std::move(w) : nullptr;
}

inline QString scenePath(const char* name) {
  return QString(GLISSADE_SOURCE_DIR) + "/scenes/" + name + ".yaml";
}

inline QPoint pixelOf(glissade::gui::MainWindow& w, const Eigen::Vector3d& p) {
  return w.viewport().project(p).toPoint();
}

// Plans here are bounded by work, not by the scene's timeout, so that a sanitized build, ten
// times slower, reaches the same verdicts; set as a user would, then taken as saved.
inline bool open(glissade::gui::MainWindow& w, const char* name) {
  if (!w.openScene(scenePath(name))) return false;
  glissade::gui::SceneState st = w.document().state();
  st.planner.timeout = 1e6;
  st.planner.max_samples = 50000;
  st.planner.seed = 2;  // a quick seed on every shipped scene
  w.document().edit(st, "test: plan by work");
  w.document().undoStack()->setClean();
  QCoreApplication::processEvents();
  return true;
}

// Drags with the left button from a to b in the viewport, holding `mods`.
inline void drag(glissade::gui::MainWindow& w, const QPoint& a, const QPoint& b,
                 Qt::KeyboardModifiers mods = {}) {
  QWidget* v = &w.viewport();
  QTest::mousePress(v, Qt::LeftButton, mods, a);
  for (int k = 1; k <= 5; ++k) QTest::mouseMove(v, a + (b - a) * k / 5);
  QTest::mouseRelease(v, Qt::LeftButton, mods, b);
}

inline bool planAndWait(glissade::gui::MainWindow& w) {
  QSignalSpy done(&w, &glissade::gui::MainWindow::planFinished);
  w.plan();
  if (!done.wait(1800000)) return false;  // a hang detector; plans are bounded by samples
  return done.takeFirst().at(0).toBool();
}

}  // namespace gui_test
