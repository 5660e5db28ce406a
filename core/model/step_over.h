#pragma once
#include <vector>

#include "core/model/robot_model.h"

namespace glissade::model {

/// What the legs can step over, measured on the robot's own kinematics (joint limits included):
/// a crossing is one long step of each foot, the CoM sunk by `drop` (bent knees reach farther)
/// and over the stance sole's toe while the leading foot swings, its heel while the trailing foot
/// does, both soles flat.
struct StepOver {
  double lift = 0;  ///< highest the swing sole rises, flat, from half-sitting (m)
  /// Tallest obstacle a foot steps over: 0.6 lift, or lower where a crossing over it would
  /// reach less than a centimetre deep.
  double height = 0;
  double clearance = 0.03;  ///< a crossing swing passes this far over the top (walks keep 2 cm)
  double margin = 0.025;    ///< footprints keep this far from what is stepped over (m)
  double drop = 0;          ///< m: 10 % of the leg's length
  /// m: half of the sole's half length less the gait's zmp_edge (the ZMP then keeps room for
  /// the swing leg's own dynamics, which the cart-table model leaves out)
  double lean = 0;
  /// Longest crossing step, sole centre to sole centre (m), for a swing sole lifted to
  /// lifts[i]: the least of the leading foot landing that far ahead of the stance and the
  /// trailing foot lifting from that far behind; kept at 97 %.
  std::vector<double> lifts, reaches;
  /// The crossing step the legs reach with the swing sole lifted to `lift` (0 past the table).
  double reach(double lift) const;
  /// The crossing step over an obstacle of this top: reach(top + clearance).
  double reachOver(double top) const { return reach(top + clearance); }
  /// The deepest obstacle of this top the feet cross: reachOver(top) less a sole's length and
  /// two margins.
  double depth(double top) const;
  double sole_length = 0;
};

/// Measures the lift and the crossing reaches by inverse kinematics on the legs, the base held
/// at its half-sitting pose or moved as a crossing moves it.
StepOver measureStepOver(const RobotModel& m);

/// Per link: the foot's links and those of the two joints above it (ankle and knee: the shin),
/// with the fixed links hanging off them.
std::vector<bool> lowerLeg(const RobotModel& m, Side side);

}  // namespace glissade::model
