#include "app/gui/viewport_tools.h"

#include <cmath>

#include "core/planning/reach.h"

namespace glissade::gui {

namespace {

// Runs an edit; a failure is reported, never thrown into Qt's event loop.
void tryEdit(ToolHost& host, const SceneState& s, const QString& text, int merge) {
  try {
    host.document().edit(s, text, merge);
  } catch (const std::exception& e) {
    host.reportError(QString::fromStdString(e.what()));
  }
}

// A base pose outside planner.bounds or planner.yaw grows them to hold it, 0.3 m and 0.1 rad
// beyond: the user has said where the robot goes, and a plan refusing it would only say so.
// Returns what grew ("" when nothing did).
QString growBounds(scene::PlannerParameters& p, const scene::BasePose& b) {
  constexpr double kRoom = 0.3, kTurn = 0.1;
  const Eigen::Vector2d at(b.x, b.y);
  QString grew;
  if ((at.array() < p.bounds_lo.array()).any() || (at.array() > p.bounds_hi.array()).any()) {
    p.bounds_lo = p.bounds_lo.cwiseMin(at - Eigen::Vector2d::Constant(kRoom));
    p.bounds_hi = p.bounds_hi.cwiseMax(at + Eigen::Vector2d::Constant(kRoom));
    grew = QString("the planner's bounds grow to [%1, %2, %3, %4]")
               .arg(p.bounds_lo.x(), 0, 'f', 2)
               .arg(p.bounds_lo.y(), 0, 'f', 2)
               .arg(p.bounds_hi.x(), 0, 'f', 2)
               .arg(p.bounds_hi.y(), 0, 'f', 2);
  }
  if (b.yaw < p.yaw_lo || b.yaw > p.yaw_hi) {
    p.yaw_lo = std::max(-M_PI, std::min(p.yaw_lo, b.yaw - kTurn));
    p.yaw_hi = std::min(M_PI, std::max(p.yaw_hi, b.yaw + kTurn));
    grew += QString(grew.isEmpty() ? "" : "; ") + QString("its yaw range grows to [%1, %2]")
                                                      .arg(p.yaw_lo, 0, 'f', 2)
                                                      .arg(p.yaw_hi, 0, 'f', 2);
  }
  return grew;
}

}  // namespace

bool SelectTool::press(const QPointF& pos, Qt::KeyboardModifiers) {
  widgets::Viewport& v = host_.viewport();
  if (const auto g = host_.gizmo()) {
    handle_ = render::gizmoHandleAt(*g, v.camera(), pos.x(), pos.y(), v.width(), v.height());
    if (handle_ != render::GizmoHandle::kNone) {
      gizmo_ = *g;
      start_pose_ = host_.document().scene().objects[host_.selectedObject()].pose;
      from_ = pos;
      merge_ = host_.document().newMergeId();
      host_.setActiveHandle(handle_);
      return true;
    }
  }
  const auto hit = v.pickAt(pos);
  host_.selectObject(hit && hit->pick >= 0 ? hit->pick : -1);
  return false;  // a drag from here orbits
}

void SelectTool::drag(const QPointF& pos) {
  const int i = host_.selectedObject();
  if (i < 0) return;
  widgets::Viewport& v = host_.viewport();
  SceneState s = host_.document().state();
  s.objects[i].pose =
      render::dragGizmo(handle_, gizmo_, start_pose_, v.camera(), {from_.x(), from_.y()},
                        {pos.x(), pos.y()}, v.width(), v.height());
  tryEdit(host_, s,
          (handle_ == render::GizmoHandle::kYaw ? "Turn " : "Move ") +
              QString::fromStdString(s.objects[i].name),
          merge_);
}

void SelectTool::release(const QPointF&) {
  handle_ = render::GizmoHandle::kNone;
  host_.setActiveHandle(handle_);
}

bool PoseTool::press(const QPointF& pos, Qt::KeyboardModifiers modifiers) {
  if (!render::hitPlane(host_.viewport().rayAt(pos), 0, anchor_)) return false;
  modifiers_ = modifiers;
  merge_ = host_.document().newMergeId();
  set(pos, false);
  return true;
}

void PoseTool::drag(const QPointF& pos) {
  set(pos, true);
}

void PoseTool::set(const QPointF& pos, bool turn) {
  SceneState s = host_.document().state();
  scene::Goal& g = goal_ ? s.goal : s.start;
  g.kind = scene::Goal::Kind::kBase;
  g.base.x = anchor_.x();
  g.base.y = anchor_.y();
  Eigen::Vector3d p;
  if (turn && render::hitPlane(host_.viewport().rayAt(pos), 0, p) &&
      (p - anchor_).head<2>().norm() > 0.05)
    g.base.yaw = std::atan2(p.y() - anchor_.y(), p.x() - anchor_.x());
  const QString grew = growBounds(s.planner, g.base);
  tryEdit(host_, s, goal_ ? "Set goal" : "Set start", merge_);
  if (!grew.isEmpty())
    host_.note(QString(goal_ ? "The goal" : "The start") +
               " lies outside the planner's bounds: " + grew + " (one undo step with it)");
}

bool HandTargetTool::press(const QPointF& pos, Qt::KeyboardModifiers modifiers) {
  modifiers_ = modifiers;
  widgets::Viewport& v = host_.viewport();
  const render::Ray ray = v.rayAt(pos);
  merge_ = host_.document().newMergeId();
  plane_normal_ = -ray.direction;
  const auto hit = v.pickAt(pos);
  if (hit && hit->pick == render::kPickHandTarget) {
    plane_point_ = host_.document().scene().goal.position;
    return true;
  }
  Eigen::Vector3d p, normal = Eigen::Vector3d::UnitZ();
  QString surface = "the floor";
  const bool on_object = hit && hit->pick != render::kPickRobot;
  if (on_object) {
    p = hit->point;
    normal = hit->normal.dot(ray.direction) > 0 ? -hit->normal : hit->normal;
    const auto& objects = host_.document().scene().objects;
    if (hit->pick >= 0 && hit->pick < static_cast<int>(objects.size()))
      surface = "'" + QString::fromStdString(objects[hit->pick].name) + "'";
  } else if (!render::hitPlane(ray, 0, p)) {
    return false;
  }
  // On the surface itself the hand would have to sink into it: the target stands off it by how
  // far the hand's geometry reaches from its point.
  const scene::Scene& sc = host_.document().scene();
  const int hand = sc.goal.kind == scene::Goal::Kind::kHand ? sc.robot->handIndex(sc.goal.hand)
                   : sc.robot->hands.empty()                ? -1
                                             : static_cast<int>(sc.robot->hands.size()) - 1;
  const double off = hand >= 0 ? planning::handExtent(*sc.robot, hand) : 0;
  p += off * normal;
  plane_point_ = p;
  setTarget(p);
  if (hand >= 0)
    host_.note(QString("Hand target %1 m off %2 (as far as the hand reaches from its point), at "
                       "z = %3 m")
                   .arg(off, 0, 'f', 3)
                   .arg(surface)
                   .arg(p.z(), 0, 'f', 3));
  return true;
}

void HandTargetTool::drag(const QPointF& pos) {
  const render::Ray r = host_.viewport().rayAt(pos);
  const double den = r.direction.dot(plane_normal_);
  if (std::abs(den) < 1e-9) return;
  const double s = (plane_point_ - r.origin).dot(plane_normal_) / den;
  if (s > 0) setTarget(r.origin + s * r.direction);
}

void HandTargetTool::setTarget(const Eigen::Vector3d& p) {
  SceneState s = host_.document().state();
  if (s.goal.kind != scene::Goal::Kind::kHand) {
    s.goal.kind = scene::Goal::Kind::kHand;
    if (s.robot->hands.empty()) {
      host_.reportError("robot '" + QString::fromStdString(s.robot->name) +
                        "' has no hand in its profile: no hand target");
      return;
    }
    s.goal.hand = s.robot->hands.back().name;
  }
  s.goal.position = p;
  tryEdit(host_, s, "Set hand target", merge_);
}

}  // namespace glissade::gui
