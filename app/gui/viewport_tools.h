#pragma once
#include <optional>

#include "app/gui/scene_document.h"
#include "render/gizmo.h"
#include "widgets/viewport.h"

namespace glissade::gui {

/// What the tools need from the window.
class ToolHost {
 public:
  virtual ~ToolHost() = default;
  virtual widgets::Viewport& viewport() = 0;
  virtual SceneDocument& document() = 0;
  virtual int selectedObject() const = 0;  ///< -1: none
  virtual void selectObject(int index) = 0;
  /// The gizmo of the selected object as drawn now, if any.
  virtual std::optional<render::Gizmo> gizmo() const = 0;
  virtual void setActiveHandle(render::GizmoHandle h) = 0;
  virtual void reportError(const QString& what) = 0;
  /// Tells the user what an edit did beyond what they did (the log and the status bar).
  virtual void note(const QString& what) = 0;
  /// A tool's edit is done (the button released): the window goes back to Select, unless the
  /// press held Shift.
  virtual void toolUsed(Qt::KeyboardModifiers modifiers) = 0;
};

/// Left click selects the object under the cursor; dragging the selection's gizmo moves it
/// along x, y, z or turns it about z (one undo step per drag).
class SelectTool : public widgets::ViewportTool {
 public:
  explicit SelectTool(ToolHost& host) : host_(host) {}
  bool press(const QPointF& pos, Qt::KeyboardModifiers modifiers) override;
  void drag(const QPointF& pos) override;
  void release(const QPointF& pos) override;

 private:
  ToolHost& host_;
  render::GizmoHandle handle_ = render::GizmoHandle::kNone;
  render::Gizmo gizmo_;
  Eigen::Isometry3d start_pose_;
  QPointF from_;
  int merge_ = -1;
};

/// Sets the start or the goal base pose: press on the floor for the position, drag for the
/// direction the robot faces.
class PoseTool : public widgets::ViewportTool {
 public:
  PoseTool(ToolHost& host, bool goal) : host_(host), goal_(goal) {}
  bool press(const QPointF& pos, Qt::KeyboardModifiers modifiers) override;
  void drag(const QPointF& pos) override;
  void release(const QPointF&) override { host_.toolUsed(modifiers_); }

 private:
  void set(const QPointF& pos, bool turn);
  ToolHost& host_;
  bool goal_;
  Qt::KeyboardModifiers modifiers_;
  Eigen::Vector3d anchor_ = Eigen::Vector3d::Zero();
  int merge_ = -1;
};

/// Places the hand target where a click meets a surface (an object or the floor); pressing on
/// the target drags it in the plane facing the camera.
class HandTargetTool : public widgets::ViewportTool {
 public:
  explicit HandTargetTool(ToolHost& host) : host_(host) {}
  bool press(const QPointF& pos, Qt::KeyboardModifiers modifiers) override;
  void drag(const QPointF& pos) override;
  void release(const QPointF&) override { host_.toolUsed(modifiers_); }

 private:
  void setTarget(const Eigen::Vector3d& p);
  ToolHost& host_;
  Qt::KeyboardModifiers modifiers_;
  Eigen::Vector3d plane_point_, plane_normal_;
  int merge_ = -1;
};

}  // namespace glissade::gui
