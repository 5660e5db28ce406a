#include "core/walk/preview_control.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace glissade::walk {

namespace {

struct Augmented {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
  Eigen::Matrix4d Q;
  double R;
};

// Augmented state (sum of ZMP errors' increment, dx): A~ = [1 CA; 0 A], B~ = [CB; B].
Augmented augment(const PreviewGains& g) {
  Augmented a;
  a.A.setZero();
  a.A(0, 0) = 1;
  a.A.block<1, 3>(0, 1) = g.C * g.A;
  a.A.block<3, 3>(1, 1) = g.A;
  a.B << g.C.dot(g.B.transpose()), g.B;
  a.Q.setZero();
  a.Q(0, 0) = g.params.q;
  a.R = g.params.r;
  return a;
}

Eigen::Matrix4d riccatiStep(const Augmented& a, const Eigen::Matrix4d& P) {
  const double s = a.R + a.B.dot(P * a.B);
  const Eigen::RowVector4d k = a.B.transpose() * P * a.A / s;
  return a.A.transpose() * P * a.A - (a.A.transpose() * P * a.B) * k + a.Q;
}

}  // namespace

double PreviewGains::riccatiResidual() const {
  const Augmented a = augment(*this);
  return (riccatiStep(a, P) - P).norm() / P.norm();
}

PreviewGains computePreviewGains(const PreviewParameters& p) {
  if (!(p.zc > 0 && p.dt > 0 && p.preview >= p.dt && p.q > 0 && p.r > 0 && p.g > 0))
    throw std::invalid_argument(
        "preview control: expected zc, dt, q, r > 0 and a preview of at least one period");
  PreviewGains g;
  g.params = p;
  const double dt = p.dt;
  g.A << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  g.B << dt * dt * dt / 6, dt * dt / 2, dt;
  g.C << 1, 0, -p.zc / p.g;
  const Augmented a = augment(g);
  Eigen::Matrix4d P = a.Q;
  // The recursion converges linearly at the closed loop's spectral radius squared; its fixed
  // point is the DARE solution.
  for (g.riccati_iterations = 0; g.riccati_iterations < 200000; ++g.riccati_iterations) {
    const Eigen::Matrix4d next = riccatiStep(a, P);
    const double change = (next - P).norm();
    P = next;
    if (change <= 1e-14 * P.norm()) break;
  }
  g.P = P;
  const double s = a.R + a.B.dot(P * a.B);
  const Eigen::RowVector4d K = a.B.transpose() * P * a.A / s;
  g.Ks = K[0];
  g.Kx = K.tail<3>();
  // Preview gains (Katayama): X_1 = -Ac^T P I, Gp(j) = B~^T X_j / s, X_{j+1} = Ac^T X_j.
  const Eigen::Matrix4d Ac = a.A - a.B * K;
  Eigen::Vector4d X = -Ac.transpose() * P * Eigen::Vector4d::UnitX();
  const int n = static_cast<int>(std::round(p.preview / dt));
  g.Gp.resize(n);
  g.Gp[0] = -g.Ks;
  for (int j = 1; j < n; ++j) {
    g.Gp[j] = a.B.dot(X) / s;
    X = Ac.transpose() * X;
  }
  return g;
}

AxisTrajectory previewTrack(const PreviewGains& g, const std::vector<double>& ref, double c0) {
  AxisTrajectory out;
  const size_t n = ref.size();
  if (n == 0) return out;
  const size_t np = g.Gp.size();
  out.c.reserve(n);
  // Relative to the first reference: a truncated preview window makes sum(Gp) differ from -Kx[0]
  // (by 0.4 % at 1.6 s), which the integrator would otherwise unwind as a transient
  // proportional to the absolute position.
  const double o = ref.front();
  Eigen::Vector3d x(c0 - o, 0, 0);
  double err_sum = 0;
  auto at = [&](size_t k) { return (k < n ? ref[k] : ref.back()) - o; };
  for (size_t k = 0; k < n; ++k) {
    const double p = g.C.dot(x.transpose());
    out.c.push_back(x[0] + o);
    out.dc.push_back(x[1]);
    out.ddc.push_back(x[2]);
    out.zmp.push_back(p + o);
    err_sum += p - at(k);
    // u_k = -Ks sum e - Kx x_k - sum_{j=1..N} Gp(j) p_ref(k + j)   (Kajita 2003, eq. 7);
    // Gp[j - 1] holds Gp(j).
    double u = -g.Ks * err_sum - g.Kx.dot(x.transpose());
    for (size_t j = 0; j < np; ++j) u -= g.Gp[j] * at(k + 1 + j);
    x = g.A * x + g.B * u;
  }
  return out;
}

namespace {

// Samples [k0, k1] of t on the quintic from t's state at k0 to (c1, 0, 0) at k1 when `to_rest`,
// else from (c1, 0, 0) at k0 to t's state at k1; the cart's ZMP with them.
void blend(AxisTrajectory& t, size_t k0, size_t k1, double c1, bool to_rest, double dt,
           double zc_g) {
  if (k1 <= k0) return;
  const double T = static_cast<double>(k1 - k0) * dt;
  const size_t at = to_rest ? k0 : k1;
  const Eigen::Vector3d on(t.c[at], t.dc[at], t.ddc[at]), rest(c1, 0, 0);
  const Eigen::Vector3d& a = to_rest ? on : rest;
  const Eigen::Vector3d& b = to_rest ? rest : on;
  const double h = b[0] - a[0];
  const double c3 =
      (20 * h - (8 * b[1] + 12 * a[1]) * T - (3 * a[2] - b[2]) * T * T) / (2 * std::pow(T, 3));
  const double c4 = (-30 * h + (14 * b[1] + 16 * a[1]) * T + (3 * a[2] - 2 * b[2]) * T * T) /
                    (2 * std::pow(T, 4));
  const double c5 = (12 * h - 6 * (b[1] + a[1]) * T + (b[2] - a[2]) * T * T) / (2 * std::pow(T, 5));
  for (size_t k = k0; k <= k1; ++k) {
    const double s = static_cast<double>(k - k0) * dt;
    t.c[k] = a[0] + s * (a[1] + s * (a[2] / 2 + s * (c3 + s * (c4 + s * c5))));
    t.dc[k] = a[1] + s * (a[2] + s * (3 * c3 + s * (4 * c4 + s * 5 * c5)));
    t.ddc[k] = a[2] + s * (6 * c3 + s * (12 * c4 + s * 20 * c5));
    t.zmp[k] = t.c[k] - zc_g * t.ddc[k];
  }
}

}  // namespace

AxisTrajectory previewTrackAtRest(const PreviewGains& g, const std::vector<double>& ref, double c0,
                                  const RestingEnds& e) {
  if (ref.empty()) return {};
  std::vector<double> led(e.lead, ref.front());
  led.insert(led.end(), ref.begin(), ref.end());
  AxisTrajectory t = previewTrack(g, led, c0);
  for (std::vector<double>* v : {&t.c, &t.dc, &t.ddc, &t.zmp})
    v->erase(v->begin(), v->begin() + static_cast<long>(e.lead));
  const size_t n = ref.size();
  const double dt = g.params.dt, zc_g = g.params.zc / g.params.g;
  const size_t head = std::min(e.head, n - 1), tail = std::min(e.tail, n - 1 - head);
  blend(t, 0, head, c0, false, dt, zc_g);
  blend(t, n - 1 - tail, n - 1, ref.back(), true, dt, zc_g);
  return t;
}

}  // namespace glissade::walk
