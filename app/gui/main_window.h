#pragma once
#include <QMainWindow>
#include <QMessageBox>
#include <QTimer>
#include <functional>
#include <map>
#include <memory>

#include "app/gui/failure_view.h"
#include "app/gui/plan_runner.h"
#include "app/gui/scene_document.h"
#include "app/gui/sim_runner.h"
#include "app/gui/viewport_tools.h"
#include "render/draw_list.h"

class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QActionGroup;

namespace glissade::widgets {
class Timeline;
class WalkPlot;
}  // namespace glissade::widgets

namespace glissade::gui {

class ScenePanel;

/// Glissade's main window: the viewport with its tools, the scene tree and properties, the
/// timeline, the plots and the log; planning on a worker thread; files and exports.
class MainWindow : public QMainWindow, public ToolHost {
  Q_OBJECT
 public:
  enum class Tool { kSelect, kStart, kGoal, kHand };
  /// What the viewport and the timeline show.
  enum class Source { kStart, kPath, kWalk };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Files. Each reports its errors (log panel and a dialog) and returns false on one.
  bool openScene(const QString& path);
  bool saveScene(const QString& path);
  bool openRobotProfile(const QString& path);

  // Editing (all undoable).
  void addPrimitive(model::Geometry::Shape shape);
  bool addMesh(const QString& path);
  void duplicateSelected();
  void deleteSelected();
  void setTool(Tool t);

  // Planning.
  void plan();
  void cancelPlan();
  bool planning() const { return runner_.running() || live_timer_.isActive() || plan_queued_; }
  /// Plan > Live: once a plan is on screen, every edit replans it (repairing what it broke).
  bool live() const;
  /// Edits made to the document since the window opened; a plan carries the one it is for.
  int editCount() const { return edit_; }
  /// The plan on screen is for an earlier edit (live, while its replan runs).
  bool stale() const { return stale_; }
  std::shared_ptr<const PlanOutcome> outcome() const { return outcome_; }
  /// Replays the walk in MuJoCo off the GUI thread (Plan > Simulate): its robot is drawn over
  /// the walk, its measured CoP joins the plots, its verdict goes to the log.
  void simulate();
  bool simulating() const { return sim_runner_.running(); }
  std::shared_ptr<const SimOutcome> simulation() const { return simulation_; }

  // Playback.
  void setSource(Source s);
  Source source() const { return source_; }
  widgets::Timeline* timeline() const { return timeline_; }
  widgets::WalkPlot* plot(int axis) const { return plots_[axis]; }
  render::Overlays& overlays() { return overlays_; }
  void refreshView();

  // Exports. Files are written under a temporary name and renamed.
  bool exportWalkCsv(const QString& path);
  bool exportReport(const QString& path);
  bool exportScreenshot(const QString& path);
  /// Starts writing the walk's video on a worker thread (a progress dialog can cancel it).
  bool exportVideo(const QString& path);

  QString logText() const;
  void log(const QString& line);
  /// Dialogs off (tests, --screenshot): errors go to the log only, unsaved changes are kept
  /// without asking.
  void setInteractive(bool on) { interactive_ = on; }
  /// The window's size and dock layout as the user left them last time.
  void restoreLayout();
  /// Keeps the window's size and its docks' for restoreLayout.
  void saveLayout() const;
  /// Logs the viewport's frame rate every second (--frame-log).
  void setFrameLog(bool on);
  /// Asks what to do with unsaved changes; replaceable for tests.
  std::function<QMessageBox::StandardButton()> ask_unsaved;

  // ToolHost.
  widgets::Viewport& viewport() override { return *viewport_; }
  SceneDocument& document() override { return doc_; }
  int selectedObject() const override { return selected_; }
  void selectObject(int index) override;
  std::optional<render::Gizmo> gizmo() const override;
  void setActiveHandle(render::GizmoHandle h) override;
  void reportError(const QString& what) override;
  void note(const QString& what) override;
  void toolUsed(Qt::KeyboardModifiers modifiers) override;
  /// Every action's shortcut and name, one a line (Help > Keyboard Shortcuts).
  QString shortcutsText() const;
  /// What the status bar says of the plan on screen.
  QString statusText() const;
  Tool tool() const { return tool_; }

 signals:
  void planFinished(bool ok);
  /// ok: the simulated robot stayed up and touched nothing.
  void simulationFinished(bool ok);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  bool eventFilter(QObject* o, QEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void buildMenus();
  void buildFileMenu();
  void buildEditMenu();
  /// Returns the Overlays submenu (its toggles go on the toolbar too).
  QMenu* buildViewMenu(std::vector<QAction*>& view_keys);
  void buildPlanMenu(std::vector<QAction*>& view_keys, QMenu* overlays);
  void addTimelineKeys(std::vector<QAction*>& view_keys);
  void buildHelpMenu();
  /// Returns the see-through action (its key is a single letter).
  QAction* addObjectDisplayActions(QMenu& view);
  /// The selected object see-through (alpha > 0) or hidden (0), or back as it is when it was.
  void toggleObjectAlpha(float alpha);
  /// render::SceneContent::object_alpha for the scene on screen.
  std::vector<float> objectAlpha() const;
  void buildDocks();
  /// False when the user cancels; saves or discards otherwise.
  bool maybeSave();
  void addRecent(const QString& path);
  void updateTitle();
  void sceneChanged();
  void planDone(std::shared_ptr<const PlanOutcome> out);
  void replanLive();
  void simulationDone(std::shared_ptr<const SimOutcome> out);
  /// Drops the simulation (a new plan, an edit): it belongs to the walk it replayed.
  void clearSimulation();
  void timeChanged(double t);
  void fitView();
  void drawScene();
  Eigen::VectorXd currentConfiguration() const;
  void editScene(const SceneState& s, const QString& text);
  /// A floor point near `near` where an object of that bounding radius, its centre that high,
  /// touches nothing.
  Eigen::Vector3d freeFloorSpot(const Eigen::Vector3d& near, double radius, double centre) const;

  SceneDocument doc_;
  PlanRunner runner_;
  std::shared_ptr<const PlanOutcome> outcome_;
  SimRunner sim_runner_;
  std::shared_ptr<const SimOutcome> simulation_;
  std::unique_ptr<render::Replay> replay_;  // simulation_'s, as drawn
  widgets::Viewport* viewport_;
  widgets::Timeline* timeline_;
  widgets::WalkPlot* plots_[2];
  ScenePanel* panel_;
  QPlainTextEdit* log_;
  // The side docks (scene, plots) and the widths the user gave them: a window narrowed and
  // widened again gives them back (QMainWindow gives the room to the view).
  QDockWidget* side_docks_[2] = {nullptr, nullptr};
  int dock_widths_[2] = {250, 340};
  int dock_widths_at_press_[2] = {0, 0};
  void fitDocks();
  QLabel* status_;
  QLabel* fps_;
  QProgressBar* progress_;
  QAction* plan_action_;
  QAction* cancel_action_;
  QAction* simulate_action_;
  QAction* live_action_ = nullptr;
  QTimer live_timer_;
  /// The last plan that succeeded since the scene was opened: what live replans repair.
  std::shared_ptr<const PlanOutcome> base_;
  int edit_ = 0;
  bool stale_ = false, loading_ = false, plan_queued_ = false;
  /// Export items that need a plan are enabled only with one.
  void updateExports();
  QString lastFolder() const;  ///< where file dialogs start: the last folder chosen
  void rememberFolder(const QString& file);
  QAction* export_walk_ = nullptr;
  QAction* export_report_ = nullptr;
  QAction* export_video_ = nullptr;
  QAction* frame_log_action_;
  QActionGroup* tools_;
  QMenu* recent_menu_;
  SelectTool select_tool_{*this};
  PoseTool start_tool_{*this, false};
  PoseTool goal_tool_{*this, true};
  HandTargetTool hand_tool_{*this};
  Tool tool_ = Tool::kSelect;
  Source source_ = Source::kStart;
  render::Overlays overlays_;
  render::GizmoHandle active_handle_ = render::GizmoHandle::kNone;
  Eigen::AlignedBox3d scene_box_;
  int selected_ = -1;
  // See-through or hidden objects, by name: a view's state, not the scene's, so it outlives
  // edits, undo and replans, and is not saved.
  std::map<std::string, float> object_alpha_;
  // The last plan's failure as the view shows it, until the next plan or edit.
  FailureView failure_;
  QLabel* banner_;
  void showFailure(FailureView f);
  bool interactive_ = true, frame_log_ = false, fit_pending_ = true;
  qint64 last_plot_update_ = 0;
  QString draw_error_;
  nlohmann::json last_report_;                     // of the last plan, failed or not
  std::shared_ptr<std::atomic<bool>> video_stop_;  // the video being written, if any
};

}  // namespace glissade::gui
