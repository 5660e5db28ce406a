#pragma once
#include <QWidget>
#include <functional>

#include "app/gui/scene_document.h"

class QFormLayout;
class QScrollArea;
class QTreeWidget;
class QTreeWidgetItem;

namespace glissade::gui {

/// The scene tree (robot, start, goal, planner, objects) and a property form for the selected
/// item: spin boxes for poses and sizes, the goal's kind, the planner's seed and timeout.
class ScenePanel : public QWidget {
  Q_OBJECT
 public:
  ScenePanel(SceneDocument& doc, std::function<void(const QString&)> report_error,
             QWidget* parent = nullptr);

  /// Selects an object (-1: none) without announcing it.
  void showObject(int index);
  QTreeWidget* tree() const { return tree_; }
  /// Wide enough for every name in the tree.
  QSize minimumSizeHint() const override;

 signals:
  void objectSelected(int index);

 private:
  enum Item { kRobot = -10, kStart, kGoal, kPlanner, kObjects };
  void rebuildTree();
  void rebuildForm();
  void fillForm();
  int currentItem() const;
  void edit(const SceneState& s, const QString& text);
  using Get = std::function<double(const scene::Scene&)>;
  using Set = std::function<void(SceneState&, double)>;
  void addSpin(const QString& label, Get get, Set set, double lo, double hi, int decimals,
               double step, const QString& text);
  /// Shows the document's values in the form without rebuilding it (the form's own edits).
  void refreshForm();

  SceneDocument& doc_;
  std::function<void(const QString&)> report_error_;
  QTreeWidget* tree_;
  QScrollArea* form_area_;
  QFormLayout* form_ = nullptr;
  std::vector<std::function<void()>> refreshers_;
  QString structure_;  // structureOf the scene the tree shows: rebuilt when it changes
  bool rebuilding_ = false;
};

}  // namespace glissade::gui
