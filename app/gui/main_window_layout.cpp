// The window's docks and how their widths survive a narrower window and a restart.
#include <QDockWidget>
#include <QEvent>
#include <QPlainTextEdit>
#include <QSettings>
#include <QVBoxLayout>

#include "app/gui/main_window.h"
#include "app/gui/scene_panel.h"
#include "widgets/timeline.h"
#include "widgets/walk_plot.h"

namespace glissade::gui {

void MainWindow::buildDocks() {
  auto dock = [this](const QString& title, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(title);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  panel_ = new ScenePanel(doc_, [this](const QString& e) { reportError(e); });
  connect(panel_, &ScenePanel::objectSelected, this, [this](int i) {
    selected_ = i;
    refreshView();
  });
  QDockWidget* scene_dock = dock("Scene", panel_, Qt::LeftDockWidgetArea);
  auto* plots = new QWidget;
  auto* col = new QVBoxLayout(plots);
  col->setContentsMargins(0, 0, 0, 0);
  for (int a = 0; a < 2; ++a) {
    plots_[a] = new widgets::WalkPlot(a);
    col->addWidget(plots_[a]);
    // A click on a plot goes to that instant of the walk.
    connect(plots_[a], &widgets::WalkPlot::seekRequested, this, [this](double t) {
      if (!outcome_ || !outcome_->walk) return;
      if (source_ != Source::kWalk) setSource(Source::kWalk);
      timeline_->pause();
      timeline_->setTime(t - outcome_->walk->trajectory.samples.front().t);
    });
  }
  QDockWidget* plot_dock = dock("Plots", plots, Qt::RightDockWidgetArea);
  side_docks_[0] = scene_dock;
  side_docks_[1] = plot_dock;
  resizeDocks({scene_dock, plot_dock}, {dock_widths_[0], dock_widths_[1]}, Qt::Horizontal);
  installEventFilter(this);  // a drag of a dock's separator ends in a release on the window
  log_ = new QPlainTextEdit;
  log_->setReadOnly(true);
  log_->setLineWrapMode(QPlainTextEdit::NoWrap);  // one line a message; scroll for the rest
  log_->setMaximumBlockCount(5000);
  // Below the scene panel: the viewport keeps the window's full height.
  QDockWidget* log_dock = dock("Log", log_, Qt::LeftDockWidgetArea);
  resizeDocks({scene_dock, log_dock}, {560, 140}, Qt::Vertical);
}

void MainWindow::restoreLayout() {
  const QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  const QVariantList docks = settings.value("window/docks").toList();
  if (docks.size() == 2)
    for (int k = 0; k < 2; ++k) dock_widths_[k] = std::max(100, docks[k].toInt());
}

void MainWindow::saveLayout() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  settings.setValue("window/docks", QVariantList{dock_widths_[0], dock_widths_[1]});
}

bool MainWindow::eventFilter(QObject* o, QEvent* e) {
  if (o == this && side_docks_[0] &&
      (e->type() == QEvent::MouseButtonPress || e->type() == QEvent::MouseButtonRelease)) {
    // A release after the docks' widths changed ends a drag of a separator: the user's widths.
    for (int k = 0; k < 2; ++k) {
      const int w = side_docks_[k]->width();
      if (e->type() == QEvent::MouseButtonPress)
        dock_widths_at_press_[k] = w;
      else if (w != dock_widths_at_press_[k] && side_docks_[k]->isVisible())
        dock_widths_[k] = w;
    }
  }
  return QMainWindow::eventFilter(o, e);
}

void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  fitDocks();
}

void MainWindow::fitDocks() {
  if (!side_docks_[0]) return;  // before the docks are built
  // The view keeps 40 % of the width; the docks share the rest in the user's proportions.
  const int room = width() - std::max(centralWidget()->minimumSizeHint().width(), width() * 2 / 5);
  QList<QDockWidget*> docks;
  QList<int> want;
  int total = 0;
  for (int k = 0; k < 2; ++k)
    if (side_docks_[k]->isVisible() && !side_docks_[k]->isFloating()) {
      docks.append(side_docks_[k]);
      want.append(dock_widths_[k]);
      total += dock_widths_[k];
    }
  if (docks.isEmpty() || total <= 0) return;
  if (total > room)
    for (int& w : want) w = std::max(1, w * room / total);
  resizeDocks(docks, want, Qt::Horizontal);
}

}  // namespace glissade::gui
