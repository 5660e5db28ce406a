#pragma once
#include <QObject>
#include <QString>
#include <QUndoStack>

#include "core/scene/scene.h"

namespace glissade::gui {

/// What the user edits in a scene (everything else is derived from it).
struct SceneState {
  std::string robot_profile;
  model::RobotModelPtr robot;
  std::vector<scene::ObjectSpec> objects;
  scene::Goal start, goal;
  scene::PlannerParameters planner;
  scene::WalkParameters walk;
};

/// The open scene, its file and its edit history. Every change goes through edit(), one undo
/// step each (or one per drag, merged by id).
class SceneDocument : public QObject {
  Q_OBJECT
 public:
  explicit SceneDocument(QObject* parent = nullptr);

  bool isOpen() const { return static_cast<bool>(scene_.robot); }
  const scene::Scene& scene() const { return scene_; }
  SceneState state() const;
  QString file() const { return QString::fromStdString(scene_.path); }
  QUndoStack* undoStack() { return &undo_; }
  bool modified() const { return !undo_.isClean(); }

  /// Loads a scene file (history cleared). Throws LoadError naming the file; then nothing
  /// changes.
  void load(const QString& path);
  /// Writes the scene atomically to path, which becomes its file. Throws on failure. Saving
  /// into another folder rewrites relative paths and starts a new history.
  void save(const QString& path);
  /// Applies an edit as one undo step. Throws (and changes nothing) when the edited scene
  /// cannot be built, e.g. a mesh file that does not load. Edits with the same merge id in a
  /// row (a drag) make one step.
  void edit(const SceneState& after, const QString& text, int merge_id = -1);
  /// A merge id no edit has used yet: one per drag.
  int newMergeId() { return ++merge_serial_; }

  /// Sets the state, or a scene already built from one, without history (the undo command's
  /// use).
  void setState(const SceneState& s);
  void setScene(scene::Scene s);

 signals:
  /// The scene changed (edit, undo, redo or load).
  void changed();
  void fileChanged();

 private:
  scene::Scene scene_;
  QUndoStack undo_;
  int merge_serial_ = 0;
};

}  // namespace glissade::gui
