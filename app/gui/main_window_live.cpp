// MainWindow's live mode (issue 38): every edit replans the plan on screen, repairing it.
#include "app/gui/main_window.h"

#include <QLabel>
#include <QProgressBar>

#include "widgets/viewport.h"
#include "widgets/walk_plot.h"

namespace glissade::gui {

void MainWindow::sceneChanged() {
  ++edit_;
  showFailure({});  // it was the scene before the edit that failed
  if (live() && base_ && !loading_) {
    // Live: the plan on screen stays, faded, until the replan for this edit arrives.
    clearSimulation();
    stale_ = outcome_ != nullptr;
    status_->setText("Replanning for the edit...");
    if (runner_.running()) runner_.cancel();
    live_timer_.start();
  } else {
    base_.reset();
    // A result belongs to the scene it was planned on.
    if (outcome_) {
      clearSimulation();
      outcome_.reset();
      for (auto* p : plots_) p->clear();
      log("scene changed: the plan was cleared");
      status_->setText(
          "The scene changed: the plan was cleared. Press Plan (Ctrl+R) for a new one.");
      last_report_ = nlohmann::json();
      updateExports();
    }
    setSource(Source::kStart);
  }
  if (selected_ >= static_cast<int>(doc_.scene().objects.size())) selected_ = -1;
  refreshView();
  updateTitle();
}

void MainWindow::showFailure(FailureView f) {
  failure_ = std::move(f);
  banner_->setVisible(!failure_.banner.isEmpty());
  if (failure_.banner.isEmpty()) return;
  banner_->setText(failure_.banner);
  const int w = std::max(100, viewport_->width() - 16);
  banner_->setGeometry(8, 8, w, banner_->heightForWidth(w));
  banner_->raise();
}

bool MainWindow::live() const {
  return live_action_ && live_action_->isChecked();
}

void MainWindow::replanLive() {
  if (!doc_.isOpen() || !base_) return;
  if (runner_.running()) {  // the stale replan is still stopping
    live_timer_.start();
    return;
  }
  runner_.start(doc_.scene(), edit_, base_);
  cancel_action_->setEnabled(true);
  progress_->show();
}

}  // namespace glissade::gui
