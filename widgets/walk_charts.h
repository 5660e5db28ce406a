#pragma once
#include <QString>
#include <QtCharts/QChart>
#include <QtCharts/QValueAxis>
#include <memory>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::widgets {

/// A walk as plotted: read from walk.csv and footsteps.csv by column name, no robot needed.
struct WalkSeries {
  std::vector<double> t, com_x, com_y, ref_x, ref_y, cart_x, cart_y, zmp_x, zmp_y, waist_x, waist_y;
  std::vector<walk::Footprint> footprints;
  std::vector<double> cop_t, cop_x, cop_y;             ///< measured CoP of a simulation, or empty
  Eigen::Vector2d sole = Eigen::Vector2d(0.24, 0.14);  ///< sole rectangle (length, width)
};

/// A walk in memory as plotted.
WalkSeries walkSeries(const walk::WalkTrajectory& walk, const model::RobotModel& robot);

/// Reads DIR/walk.csv and, where present, DIR/footsteps.csv and the measured CoP of
/// DIR/simulation.csv. Throws LoadError naming the file.
WalkSeries readWalkSeries(const std::string& dir);

/// The paper's figures: CoM and the three ZMPs against time for one axis (0 = x, 1 = y), with
/// axis titles, units and a legend (with a simulation's measured CoP where there is one); and
/// the top view of the CoM and waist paths over the
/// footprints.
std::unique_ptr<QChart> comZmpChart(const WalkSeries& w, int axis);
std::unique_ptr<QChart> topViewChart(const WalkSeries& w);

/// Section IV's walk in place (figure 4): CoM y within +-epsilon, the ZMP swinging between the
/// feet centres +-L.
std::unique_ptr<QChart> walkInPlaceChart(const std::vector<double>& t,
                                         const std::vector<double>& com_y,
                                         const std::vector<double>& zmp_y, double epsilon,
                                         double half_width);

/// The step of 1, 2 or 5 times a power of ten nearest to giving `target` ticks over `span`.
double niceTickStep(double span, int target);
/// The axis over [lo, hi] with ticks and labels at whole multiples of niceTickStep.
void setNiceRange(QValueAxis& axis, double lo, double hi, int target_ticks);
/// Ticks and labels at whole multiples of step.
void setTickStep(QValueAxis& axis, double step);
/// The smallest step of 1, 2 or 5 times a power of ten that is at least `least`.
double niceStepAtLeast(double least);
/// Spaces every value axis's ticks so that its labels fit between them at the chart's size
/// (a narrow dock had elided the time axis to "8 ... ...").
void fitTicks(QChart& chart);
/// Widens the x or y range so that a unit is as long on both axes in the chart's plot area
/// (the top view: a map, not a graph). Needs the chart at its final size.
void equalizeScales(QChart& chart);
/// Charts made with this property true get equalizeScales in writeChart.
inline constexpr const char* kEqualScales = "glissadeEqualScales";

/// Writes the chart as PNG and SVG (temporary names, then renamed) at width x height pixels.
void writeChart(QChart& chart, const QString& png, const QString& svg, int width, int height);

}  // namespace glissade::widgets
