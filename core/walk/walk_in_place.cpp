#include "core/walk/walk_in_place.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/walk/preview_control.h"

namespace glissade::walk {

WalkInPlace walkInPlace(const WalkInPlaceParameters& p) {
  if (!(p.epsilon > 0 && p.epsilon < p.L))
    throw std::invalid_argument("walk in place: expected 0 < epsilon < L = " + std::to_string(p.L));
  WalkInPlace out;
  out.w0 = std::sqrt(p.g / p.zc);
  out.w = out.w0 * std::sqrt(p.L / p.epsilon - 1);
  // (eps / w0^2)(max|f''| + 2 w max|f'|) <= W / 4 with max|f'| = (16/9)/T, max|f''| = 12/T^2:
  // a quadratic in x = 1/T.
  const double k = p.epsilon / (out.w0 * out.w0), a = 12 * k, b = 2 * out.w * (16.0 / 9) * k;
  const double c = -p.foot_width / 4;
  const double x = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  out.T = 1 / x;
  const double total = out.T + p.periods * 2 * M_PI / out.w;
  const int n = static_cast<int>(std::ceil(total / p.dt)) + 1;
  out.min_margin = std::numeric_limits<double>::infinity();
  int single = 0;
  const double half_w = 0.5 * p.foot_width;
  for (int i = 0; i < n; ++i) {
    const double t = i * p.dt, u = std::min(t / out.T, 1.0);
    const double f = transient(u);
    const double df = t < out.T ? 12 * u * (1 - u) * (1 - u) / out.T : 0;
    const double ddf = t < out.T ? (12 - 48 * u + 36 * u * u) / (out.T * out.T) : 0;
    const double s = std::sin(out.w * t), co = std::cos(out.w * t);
    const double y = f * p.epsilon * s;
    const double ddy = p.epsilon * (ddf * s + 2 * df * out.w * co - f * out.w * out.w * s);
    const double zmp = y - ddy / (out.w0 * out.w0);
    // Lift a foot only while the ZMP is well inside the other one.
    int support = 0;
    if (std::abs(zmp - p.L) < 0.25 * p.foot_width)
      support = 1;  // on the left foot
    else if (std::abs(zmp + p.L) < 0.25 * p.foot_width)
      support = 2;  // on the right foot
    const double margin = support == 1   ? half_w - std::abs(zmp - p.L)
                          : support == 2 ? half_w - std::abs(zmp + p.L)
                                         : p.L + half_w - std::abs(zmp);
    out.t.push_back(t);
    out.y.push_back(y);
    out.zmp.push_back(zmp);
    out.support.push_back(support);
    out.max_abs_y = std::max(out.max_abs_y, std::abs(y));
    out.min_margin = std::min(out.min_margin, margin);
    single += support != 0;
  }
  out.single_support_share = static_cast<double>(single) / n;
  return out;
}

double previewComAmplitude(double step_frequency, const WalkInPlaceParameters& p) {
  PreviewParameters pp;
  pp.zc = p.zc;
  pp.dt = p.dt;
  const PreviewGains g = computePreviewGains(pp);
  // One step per foot per period 1 / f: 80 % on a foot, 20 % moving the ZMP across.
  const double period = 1 / step_frequency;
  const int n = static_cast<int>((2.0 + 10 * period) / p.dt);
  std::vector<double> ref(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const double t = i * p.dt - 2.0;  // 2 s standing first
    if (t < 0) continue;
    const double ph = std::fmod(t, 2 * period) / period;  // [0, 2)
    const double side = ph < 1 ? 1 : -1, local = ph < 1 ? ph : ph - 1;
    ref[i] = local < 0.2 ? -side * p.L + side * 2 * p.L * local / 0.2 : side * p.L;
    if (t < period && local < 0.2) ref[i] = side * p.L * local / 0.2;  // first shift from 0
  }
  const AxisTrajectory tr = previewTrack(g, ref, 0);
  double amp = 0;
  for (int i = static_cast<int>((2.0 + 4 * period) / p.dt); i < n; ++i)
    amp = std::max(amp, std::abs(tr.c[i]));
  return amp;
}

}  // namespace glissade::walk
