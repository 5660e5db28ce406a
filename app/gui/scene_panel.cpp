#include "app/gui/scene_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>

#include "core/model/lie.h"

namespace glissade::gui {

namespace {

constexpr double kDeg = M_PI / 180;

QString shapeName(const scene::ObjectSpec& o) {
  if (!o.urdf.empty()) return "URDF";
  switch (o.geometry.shape) {
    case model::Geometry::Shape::Box:
      return "box";
    case model::Geometry::Shape::Cylinder:
      return "cylinder";
    case model::Geometry::Shape::Sphere:
      return "sphere";
    case model::Geometry::Shape::Mesh:
      return "mesh";
  }
  return {};
}

// What the tree shows: file, robot, goal kind, seed, object names and kinds.
QString structureOf(const SceneDocument& doc) {
  if (!doc.isOpen()) return {};
  const scene::Scene& s = doc.scene();
  QString out = QString("%1|%2|%3|%4")
                    .arg(QString::fromStdString(s.path), QString::fromStdString(s.robot_profile))
                    .arg(static_cast<int>(s.goal.kind))
                    .arg(s.planner.seed);
  for (const auto& o : s.objects) out += "|" + QString::fromStdString(o.name) + shapeName(o);
  return out;
}

}  // namespace

ScenePanel::ScenePanel(SceneDocument& doc, std::function<void(const QString&)> report_error,
                       QWidget* parent)
    : QWidget(parent), doc_(doc), report_error_(std::move(report_error)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* split = new QSplitter(Qt::Vertical);
  tree_ = new QTreeWidget;
  tree_->setHeaderLabels({"Item", "Kind"});
  // Columns as wide as their names (the panel's minimum width follows), never elided.
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  tree_->header()->setStretchLastSection(true);
  split->addWidget(tree_);
  form_area_ = new QScrollArea;
  form_area_->setWidgetResizable(true);
  form_area_->setFrameShape(QFrame::NoFrame);
  split->addWidget(form_area_);
  split->setSizes({200, 320});  // the tree's rows and an object's ten property rows
  layout->addWidget(split);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this] {
    if (rebuilding_) return;
    rebuildForm();
    const int i = currentItem();
    emit objectSelected(i >= 0 ? i : -1);
  });
  connect(&doc_, &SceneDocument::changed, this, [this] {
    // A drag changes values only: the tree and the form stay, their numbers follow.
    if (structureOf(doc_) == structure_) return refreshForm();
    rebuildTree();
    rebuildForm();
  });
  rebuildTree();
  rebuildForm();
}

int ScenePanel::currentItem() const {
  const QTreeWidgetItem* it = tree_->currentItem();
  return it ? it->data(0, Qt::UserRole).toInt() : kObjects;
}

void ScenePanel::showObject(int index) {
  const QSignalBlocker block(tree_);
  QTreeWidgetItem* objects = tree_->topLevelItem(tree_->topLevelItemCount() - 1);
  if (index >= 0 && objects && index < objects->childCount())
    tree_->setCurrentItem(objects->child(index));
  else
    tree_->setCurrentItem(nullptr);
  rebuildForm();
}

void ScenePanel::rebuildTree() {
  const int current = currentItem();
  rebuilding_ = true;
  tree_->clear();
  structure_ = structureOf(doc_);
  if (doc_.isOpen()) {
    const scene::Scene& s = doc_.scene();
    auto top = [&](const QString& name, const QString& kind, int role) {
      auto* it = new QTreeWidgetItem(tree_, {name, kind});
      it->setData(0, Qt::UserRole, role);
      return it;
    };
    // The profile's file name; its whole path in the tooltip.
    const QString profile = QString::fromStdString(s.robot_profile);
    top("Robot " + QString::fromStdString(s.robot->name), QFileInfo(profile).fileName(), kRobot)
        ->setToolTip(1, profile);
    top("Start", "base pose", kStart);
    top("Goal", s.goal.kind == scene::Goal::Kind::kHand ? "hand target" : "base pose", kGoal);
    top("Planner", QString("seed %1").arg(s.planner.seed), kPlanner);
    QTreeWidgetItem* objects = top("Objects", QString::number(s.objects.size()), kObjects);
    for (size_t i = 0; i < s.objects.size(); ++i) {
      auto* it = new QTreeWidgetItem(
          objects, {QString::fromStdString(s.objects[i].name), shapeName(s.objects[i])});
      it->setData(0, Qt::UserRole, static_cast<int>(i));
      if (static_cast<int>(i) == current) tree_->setCurrentItem(it);
    }
    objects->setExpanded(true);
    for (int k = 0; k < tree_->topLevelItemCount(); ++k)
      if (tree_->topLevelItem(k)->data(0, Qt::UserRole).toInt() == current)
        tree_->setCurrentItem(tree_->topLevelItem(k));
  }
  rebuilding_ = false;
  updateGeometry();  // the minimum width follows the names
}

QSize ScenePanel::minimumSizeHint() const {
  // The columns' contents, not their current (stretched) sizes; 10 px of cell padding each.
  const QFontMetrics fm(tree_->font());
  int widest[2] = {0, 0};
  std::function<void(const QTreeWidgetItem*, int)> measure = [&](const QTreeWidgetItem* it,
                                                                 int depth) {
    for (int c = 0; c < 2; ++c)
      widest[c] = std::max(widest[c], fm.horizontalAdvance(it->text(c)) + 10 +
                                          (c == 0 ? depth * tree_->indentation() : 0));
    for (int k = 0; k < it->childCount(); ++k) measure(it->child(k), depth + 1);
  };
  for (int k = 0; k < tree_->topLevelItemCount(); ++k) measure(tree_->topLevelItem(k), 1);
  // The last, stretched, column keeps at least the header's default section size.
  const int names = widest[0] + std::max(widest[1], tree_->header()->defaultSectionSize()) +
                    2 * tree_->frameWidth() + tree_->verticalScrollBar()->sizeHint().width();
  return {std::max(QWidget::minimumSizeHint().width(), names), QWidget::minimumSizeHint().height()};
}

void ScenePanel::edit(const SceneState& s, const QString& text) {
  try {
    doc_.edit(s, text);
  } catch (const std::exception& e) {
    report_error_(QString::fromStdString(e.what()));
  }
}

void ScenePanel::addSpin(const QString& label, Get get, Set set, double lo, double hi, int decimals,
                         double step, const QString& text) {
  auto* spin = new QDoubleSpinBox;
  spin->setObjectName(label);
  spin->setRange(lo, hi);
  spin->setDecimals(decimals);
  spin->setSingleStep(step);
  spin->setValue(get(doc_.scene()));
  spin->setKeyboardTracking(false);  // one edit per value entered, not per keystroke
  connect(spin, &QDoubleSpinBox::valueChanged, this, [this, set, text](double v) {
    SceneState s = doc_.state();
    set(s, v);
    edit(s, text);
  });
  refreshers_.push_back([this, spin, get] {
    const QSignalBlocker block(spin);
    spin->setValue(get(doc_.scene()));
  });
  form_->addRow(label, spin);
}

void ScenePanel::refreshForm() {
  for (const auto& r : refreshers_) r();
}

void ScenePanel::rebuildForm() {
  // Replaced, not cleared: the form's own spin box may be the one whose signal got us here.
  // The old form leaves the window at once and is deleted once that signal is done.
  if (QWidget* old = form_area_->takeWidget()) {
    old->hide();
    old->deleteLater();
  }
  auto* fresh = new QWidget;
  form_ = new QFormLayout(fresh);
  refreshers_.clear();
  fillForm();
  form_area_->setWidget(fresh);  // shown with its rows
}

void ScenePanel::fillForm() {
  if (!doc_.isOpen()) return;
  const scene::Scene& s = doc_.scene();
  const int item = currentItem();
  if (item >= 0 && item < static_cast<int>(s.objects.size())) {
    const scene::ObjectSpec& o = s.objects[item];
    const QString name = QString::fromStdString(o.name);
    auto* name_edit = new QLineEdit(name);
    connect(name_edit, &QLineEdit::editingFinished, this, [this, item, name_edit] {
      SceneState st = doc_.state();
      if (st.objects[item].name == name_edit->text().toStdString()) return;
      st.objects[item].name = name_edit->text().toStdString();
      edit(st, "Rename object");
    });
    form_->addRow("name", name_edit);
    for (int k = 0; k < 3; ++k)
      addSpin(
          QString("xyz"[k]) + " (m)",
          [item, k](const scene::Scene& sc) { return sc.objects[item].pose.translation()[k]; },
          [item, k](SceneState& st, double v) { st.objects[item].pose.translation()[k] = v; }, -50,
          50, 3, 0.05, "Move " + name);
    const char* angles[] = {"roll (deg)", "pitch (deg)", "yaw (deg)"};
    for (int k = 0; k < 3; ++k)
      addSpin(
          angles[k],
          [item, k](const scene::Scene& sc) {
            return model::toRpy(sc.objects[item].pose.linear())[k] / kDeg;
          },
          [item, k](SceneState& st, double v) {
            Eigen::Isometry3d& p = st.objects[item].pose;
            Eigen::Vector3d rpy = model::toRpy(p.linear());
            rpy[k] = v * kDeg;
            p.linear() = model::fromRpy(rpy);
          },
          -180, 180, 1, 5, "Turn " + name);
    const model::Geometry& g = o.geometry;
    if (o.urdf.empty() && g.shape != model::Geometry::Shape::Mesh) {
      const int n = g.shape == model::Geometry::Shape::Box        ? 3
                    : g.shape == model::Geometry::Shape::Cylinder ? 2
                                                                  : 1;
      const QStringList labels = g.shape == model::Geometry::Shape::Box
                                     ? QStringList{"size x (m)", "size y (m)", "size z (m)"}
                                     : QStringList{"radius (m)", "length (m)"};
      for (int k = 0; k < n; ++k)
        addSpin(
            labels[k],
            [item, k](const scene::Scene& sc) { return sc.objects[item].geometry.size[k]; },
            [item, k](SceneState& st, double v) { st.objects[item].geometry.size[k] = v; }, 0.005,
            20, 3, 0.05, "Resize " + name);
    }
    if (!o.urdf.empty()) form_->addRow("urdf", new QLabel(QString::fromStdString(o.urdf)));
    if (g.shape == model::Geometry::Shape::Mesh && o.urdf.empty())
      form_->addRow("mesh", new QLabel(QString::fromStdString(g.uri)));
  } else if (item == kStart || (item == kGoal && s.goal.kind != scene::Goal::Kind::kHand)) {
    const bool goal = item == kGoal;
    const QString text = goal ? "Set goal" : "Set start";
    const char* labels[] = {"x (m)", "y (m)", "yaw (deg)"};
    for (int k = 0; k < 3; ++k)
      addSpin(
          labels[k],
          [goal, k](const scene::Scene& sc) {
            const scene::BasePose& b = goal ? sc.goal.base : sc.start.base;
            return k == 0 ? b.x : k == 1 ? b.y : b.yaw / kDeg;
          },
          [goal, k](SceneState& st, double v) {
            scene::Goal& g = goal ? st.goal : st.start;
            g.kind = scene::Goal::Kind::kBase;
            (k == 0 ? g.base.x : k == 1 ? g.base.y : g.base.yaw) = k == 2 ? v * kDeg : v;
          },
          k == 2 ? -180 : -50, k == 2 ? 180 : 50, k == 2 ? 1 : 3, k == 2 ? 5 : 0.05, text);
  } else if (item == kGoal) {
    auto* hand = new QComboBox;
    for (const auto& h : s.robot->hands) hand->addItem(QString::fromStdString(h.name));
    hand->setCurrentText(QString::fromStdString(s.goal.hand));
    connect(hand, &QComboBox::currentTextChanged, this, [this](const QString& h) {
      SceneState st = doc_.state();
      st.goal.hand = h.toStdString();
      edit(st, "Set hand");
    });
    form_->addRow("hand", hand);
    for (int k = 0; k < 3; ++k)
      addSpin(
          QString("target ") + "xyz"[k] + " (m)",
          [k](const scene::Scene& sc) { return sc.goal.position[k]; },
          [k](SceneState& st, double v) { st.goal.position[k] = v; }, -50, 50, 3, 0.02,
          "Move hand target");
  } else if (item == kPlanner) {
    addSpin(
        "seed", [](const scene::Scene& sc) { return sc.planner.seed; },
        [](SceneState& st, double v) { st.planner.seed = static_cast<unsigned>(v); }, 0, 1e9, 0, 1,
        "Set seed");
    addSpin(
        "timeout (s)", [](const scene::Scene& sc) { return sc.planner.timeout; },
        [](SceneState& st, double v) { st.planner.timeout = v; }, 1, 3600, 0, 5, "Set timeout");
    addSpin(
        "clearance (m)", [](const scene::Scene& sc) { return sc.planner.clearance; },
        [](SceneState& st, double v) { st.planner.clearance = v; }, 0, 0.1, 4, 0.001,
        "Set clearance");
    // Where stage 1 draws its bases: drawn on the floor as a dashed rectangle.
    const char* bound[] = {"bounds x min (m)", "bounds y min (m)", "bounds x max (m)",
                           "bounds y max (m)"};
    for (int k = 0; k < 4; ++k)
      addSpin(
          bound[k],
          [k](const scene::Scene& sc) {
            return k < 2 ? sc.planner.bounds_lo[k] : sc.planner.bounds_hi[k - 2];
          },
          [k](SceneState& st, double v) {
            (k < 2 ? st.planner.bounds_lo[k] : st.planner.bounds_hi[k - 2]) = v;
          },
          -1000, 1000, 2, 0.1, "Set bounds");
  } else if (item == kRobot) {
    form_->addRow("profile", new QLabel(QString::fromStdString(s.robot_profile)));
    form_->addRow("dofs", new QLabel(QString::number(s.robot->nv)));
  }
}

}  // namespace glissade::gui
