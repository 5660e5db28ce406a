#pragma once
#include <string>

#include "core/planning/face_travel.h"
#include "core/planning/manifold.h"
#include "core/planning/passages.h"
#include "core/planning/raise_clearance.h"
#include "core/planning/yaw_profile.h"

namespace glissade::planning {

/// Where stage 1 searches: Glissade's manifold (projecting sampler, walked and certified local
/// paths, shortcuts) or one of OMPL's constrained spaces on the same constraints, as baselines
/// (their paths are checked after the search; no shortcuts).
enum class Search { kGlissade, kOmplProjected, kOmplAtlas, kOmplTangentBundle };
/// "glissade", "ompl-projected", "ompl-atlas", "ompl-tangent".
const char* searchName(Search s);
/// The Search named so; false if none is.
bool searchFromName(const std::string& name, Search& out);

struct SlidingOptions {
  Search search = Search::kGlissade;
  ManifoldOptions manifold;  ///< margins are taken from the scene's planner parameters
  double range = 0.6;        ///< RRTConnect's longest extension (configuration distance)
  /// Random shortcuts tried on the solution: a count, not a time, so that a seed gives one path
  /// on any machine. 60 left the legs between passages wandering in a room of boxes and bars:
  /// with 600, and shortcut_room kept, its seeds 1-48 walk in 1781 s instead of 2029 s.
  int shortcut_attempts = 600;
  int limb_shortcut_attempts = 60;  ///< then partial shortcuts of one limb at a time (a count)
  int base_shortcut_attempts = 60;  ///< then partial shortcuts of the base alone (a count)
  /// A shortcut, a moved base or limb keeps min(this, its clearance before) from the obstacles.
  double shortcut_room = 0.08;
  FaceTravelOptions face;           ///< after the shortcuts: the base turned toward its way
  YawProfileOptions yaw_profile;    ///< then the yaws chosen for the least walk time
  RaiseClearanceOptions clearance;  ///< last: the base shifted away from obstacles it passes near
  /// Between those: crossings of what the feet step over made square, the base straight from
  /// this far before the obstacle to as far past it (m): both soles, a length each, clear of it.
  double crossing_approach = 0.35;
  int hand_goals = 4;  ///< goal configurations generated for a hand target
  int hand_goal_attempts = 400;
  double joint_spread = 0.5;  ///< sampler: upper-body joints around the start (half-range share)
  /// Share of samples whose base yaw is drawn around the way from the start to the goals (normal,
  /// sigma rad) rather than uniformly: the robot walks 0.2 m a step facing its way and 5 cm
  /// sideways, so the path should face its way where the obstacles allow it.
  double heading_share = 0.8;
  double heading_sigma = 0.3;
  /// First try for the walk's sway (m): stage 1 keeps this from the obstacles where it can find
  /// such a path within room_samples samples, else it keeps the scene's clearance.
  double room = 0.04;
  long room_samples = 1000;
  bool search_beside = true;  ///< meanwhile plan another search on another core
  /// Samples each leg of the search to or through a passage may take; 0: no passages, one
  /// search from start to goal.
  long passage_samples = 400;
  /// m around a passage leg's two roots its bases are drawn in; its upper bodies are drawn
  /// around a point between the roots' postures
  double passage_pad = 0.5;
  /// The sample budget of the search for the walk's room rooted in passages (planScene runs it
  /// beside the plain one and takes it where that finds nothing).
  long passage_room_samples = 2000;
  PassageOptions passage;
};

struct SlidingStats {
  ManifoldStats work;
  int start_tree = 0, goal_tree = 0;  ///< RRTConnect tree sizes
  int waypoints = 0;                  ///< states of the raw RRT solution
  int shortcuts = 0;                  ///< shortcuts accepted
  int limb_shortcuts = 0;             ///< partial shortcuts of one limb accepted (straightenLimbs)
  int base_shortcuts = 0;             ///< partial shortcuts of the base accepted
  int turned = 0;                     ///< configurations turned (faceTravel, then profileYaws)
  int squared = 0;          ///< crossings of what the feet step over made square (squareCrossings)
  int passages_found = 0;   ///< passages of the straight way given a posture (findPassages)
  int passages_joined = 0;  ///< of them, those the path goes through
  int cleared = 0;          ///< configurations shifted away from obstacles (raiseClearance)
  int goals = 0;            ///< goal configurations planned to
  double rrt_seconds = 0, shortcut_seconds = 0, limb_shortcut_seconds = 0,
         base_shortcut_seconds = 0, turn_seconds = 0, clearance_seconds = 0;
};

}  // namespace glissade::planning
