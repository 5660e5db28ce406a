#pragma once
#include <string>
#include <vector>

namespace glissade::walk {

/// Section IV of Dalibard et al. (2011): walking in place with the CoM within epsilon of the
/// midline. Cart-table p_y = y - y''/w0^2, w0 = sqrt(g / zc). With y = f(t) eps sin(w t) and
/// w = w0 sqrt(L / eps - 1), the ZMP swings between the feet centres -L and L while |y| <= eps;
/// the degree-4 transient f = 6u^2 - 8u^3 + 3u^4 (u = t / T: f(0) = f'(0) = 0, f(T) = 1,
/// f'(T) = f''(T) = 0) ramps it up, with T long enough that the extra ZMP terms
/// (eps / w0^2)(|f''| + 2 w |f'|) stay below a quarter of the foot width.
/// The transient f(u) = 6u^2 - 8u^3 + 3u^4 above, u in [0, 1].
inline double transient(double u) {
  return u * u * (6 - 8 * u + 3 * u * u);
}

struct WalkInPlaceParameters {
  double epsilon = 0.01;  ///< CoM bound (m)
  double L = 0.095;       ///< half the distance between the feet centres (m)
  double foot_width = 0.14;
  double zc = 0.81;
  double g = 9.81;
  double dt = 0.005;
  int periods = 4;  ///< steady periods after the transient
};

struct WalkInPlace {
  double w0 = 0, w = 0, T = 0;
  std::vector<double> t, y, zmp;
  std::vector<int> support;  ///< 0 double, 1 left foot only, 2 right foot only
  double max_abs_y = 0;      ///< <= epsilon
  double min_margin = 0;     ///< of the ZMP inside the support polygon at every sample (m)
  double single_support_share = 0;
};

/// Builds the trajectory. A foot is lifted (single support on the other) only while the ZMP
/// lies within the other foot by a quarter of its width; the support polygon is then that foot,
/// otherwise both. Throws std::invalid_argument unless 0 < epsilon < L.
WalkInPlace walkInPlace(const WalkInPlaceParameters& p);

/// Lateral CoM amplitude of preview-controlled walking in place (ZMP reference alternating
/// between the feet, 20 % double support) at a given step frequency: the paper's remark that
/// the amplitude falls as the frequency rises.
double previewComAmplitude(double step_frequency, const WalkInPlaceParameters& p);

}  // namespace glissade::walk
