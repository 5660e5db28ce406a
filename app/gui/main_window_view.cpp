// The View menu (camera views, overlays, docks) and what the user hides or sees through.
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>

#include "app/gui/main_window.h"
#include "widgets/viewport.h"

namespace glissade::gui {

namespace {
constexpr float kSeeThrough = 0.3f;
}

QMenu* MainWindow::buildViewMenu(std::vector<QAction*>& view_keys) {
  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("&Fit View", QKeySequence(Qt::Key_F), this, &MainWindow::fitView);
  // Keys as Blender's numpad: 1 front, 3 side, 7 top; 0 the default.
  for (const auto& [name, key] : {std::pair{"default", Qt::Key_0}, std::pair{"front", Qt::Key_1},
                                  std::pair{"side", Qt::Key_3}, std::pair{"top", Qt::Key_7}})
    view_keys.push_back(view->addAction(QString(name) + " view", QKeySequence(key), this,
                                        [this, name] { viewport_->setView(name, scene_box_); }));
  view->addSeparator();
  struct Toggle {
    const char* name;
    bool render::Overlays::*flag;
  };
  QMenu* over = view->addMenu("&Overlays");
  for (const Toggle& t : {Toggle{"CoM", &render::Overlays::com},
                          {"ZMP", &render::Overlays::zmp},
                          {"Footprints", &render::Overlays::footprints},
                          {"Support polygon", &render::Overlays::support},
                          {"Sliding path", &render::Overlays::path},
                          {"Ghosts", &render::Overlays::ghosts},
                          {"Goal", &render::Overlays::goal}}) {
    QAction* a = over->addAction(t.name);
    a->setCheckable(true);
    a->setChecked(overlays_.*t.flag);
    a->setObjectName(QString("overlay ") + t.name);
    connect(a, &QAction::toggled, this, [this, f = t.flag](bool on) {
      overlays_.*f = on;
      refreshView();
    });
  }
  view->addSeparator();
  view_keys.push_back(addObjectDisplayActions(*view));  // X: a single key
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  frame_log_action_ = view->addAction("Log Frame Times");
  frame_log_action_->setCheckable(true);
  connect(frame_log_action_, &QAction::toggled, this, [this](bool on) { frame_log_ = on; });

  return over;
}

QAction* MainWindow::addObjectDisplayActions(QMenu& view) {
  // X as Blender's X-ray; H alone is the Hand Target tool.
  QAction* see = view.addAction("See Through Selected Object", QKeySequence(Qt::Key_X), this,
                                [this] { toggleObjectAlpha(kSeeThrough); });
  see->setObjectName("view See Through");
  QAction* hide = view.addAction("Hide Selected Object", QKeySequence(Qt::CTRL | Qt::Key_H), this,
                                 [this] { toggleObjectAlpha(0); });
  hide->setObjectName("view Hide");
  QAction* all = view.addAction("Show All Objects", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_H),
                                this, [this] {
                                  object_alpha_.clear();
                                  note("All objects shown.");
                                  refreshView();
                                });
  all->setObjectName("view Show All");
  return see;
}

void MainWindow::toggleObjectAlpha(float alpha) {
  const auto& objects = doc_.scene().objects;
  if (!doc_.isOpen() || selected_ < 0 || selected_ >= static_cast<int>(objects.size())) {
    note("Select an object first (click it, or pick it in the Scene panel).");
    return;
  }
  const std::string& name = objects[selected_].name;
  const auto it = object_alpha_.find(name);
  const bool back = it != object_alpha_.end() && it->second == alpha;
  if (back)
    object_alpha_.erase(it);
  else
    object_alpha_[name] = alpha;
  const QString what = QString::fromStdString(name);
  note(back         ? what + " shown."
       : alpha <= 0 ? what + " hidden: View > Show All Objects (Ctrl+Shift+H) brings it back."
                    : what + " drawn see-through; clicks pass through it.");
  refreshView();
}

std::vector<float> MainWindow::objectAlpha() const {
  std::vector<float> alpha;
  if (object_alpha_.empty() || !doc_.isOpen()) return alpha;
  for (const auto& o : doc_.scene().objects) {
    const auto it = object_alpha_.find(o.name);
    alpha.push_back(it == object_alpha_.end() ? 1.f : it->second);
  }
  return alpha;
}

}  // namespace glissade::gui
