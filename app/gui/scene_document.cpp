#include "app/gui/scene_document.h"

#include <QUndoCommand>
#include <filesystem>
#include <optional>

#include "core/scene/scene_writer.h"

namespace glissade::gui {

namespace {

void applyTo(scene::Scene& s, const SceneState& st) {
  s.robot_profile = st.robot_profile;
  s.robot = st.robot;
  s.objects = st.objects;
  s.start = st.start;
  s.goal = st.goal;
  s.planner = st.planner;
  s.walk = st.walk;
  scene::rebuildEnvironment(s);
  scene::updateStart(s);
}

class EditCommand : public QUndoCommand {
 public:
  EditCommand(SceneDocument& doc, SceneState before, SceneState after, scene::Scene built,
              const QString& text, int id)
      : QUndoCommand(text),
        doc_(doc),
        before_(std::move(before)),
        after_(std::move(after)),
        built_(std::move(built)),
        id_(id) {}
  void undo() override { doc_.setState(before_); }
  void redo() override {
    // The first redo (the push) takes the scene edit() already built; later ones rebuild.
    if (built_) {
      doc_.setScene(std::move(*built_));
      built_.reset();
    } else {
      doc_.setState(after_);
    }
  }
  int id() const override { return id_; }
  bool mergeWith(const QUndoCommand* other) override {
    if (other->id() != id_) return false;
    after_ = static_cast<const EditCommand*>(other)->after_;
    return true;
  }

 private:
  SceneDocument& doc_;
  SceneState before_, after_;
  std::optional<scene::Scene> built_;
  int id_;
};

}  // namespace

SceneDocument::SceneDocument(QObject* parent) : QObject(parent) {}

SceneState SceneDocument::state() const {
  return {scene_.robot_profile, scene_.robot,   scene_.objects, scene_.start,
          scene_.goal,          scene_.planner, scene_.walk};
}

void SceneDocument::load(const QString& path) {
  scene::Scene s = scene::loadScene(path.toStdString());
  scene_ = std::move(s);
  undo_.clear();
  emit fileChanged();
  emit changed();
}

void SceneDocument::save(const QString& path) {
  const std::string target = path.toStdString();
  scene::saveScene(scene_, target);
  namespace fs = std::filesystem;
  if (fs::absolute(fs::path(target).parent_path()) !=
      fs::absolute(fs::path(scene_.path).parent_path())) {
    // Paths in a scene are relative to its folder: read them back as written for the new one.
    // The history's states hold paths for the old folder, so it starts afresh.
    scene_ = scene::loadScene(target);
    undo_.clear();
    emit changed();
  }
  scene_.path = target;
  undo_.setClean();
  emit fileChanged();
}

void SceneDocument::edit(const SceneState& after, const QString& text, int merge_id) {
  scene::Scene built = scene_;
  applyTo(built, after);  // throws before anything is pushed
  undo_.push(new EditCommand(*this, state(), after, std::move(built), text, merge_id));
}

void SceneDocument::setState(const SceneState& s) {
  applyTo(scene_, s);
  emit changed();
}

void SceneDocument::setScene(scene::Scene s) {
  scene_ = std::move(s);
  emit changed();
}

}  // namespace glissade::gui
