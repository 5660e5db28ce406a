#pragma once
#include <Eigen/Core>
#include <vector>

namespace glissade::walk {

struct PreviewParameters {
  double zc = 0;         ///< CoM height of the cart-table model (m): the robot's, to be set
  double dt = 0.005;     ///< control period (s)
  double preview = 1.6;  ///< preview window (s)
  double q = 1.0;        ///< weight of the ZMP tracking error
  double r = 1e-6;       ///< weight of the jerk
  double g = 9.81;
};

/// Gains of Kajita's ZMP preview controller (Kajita et al., ICRA 2003) on the cart-table model
/// x = (c, c', c''), jerk input, ZMP p = c - (zc/g) c''. Integral action by the augmented
/// system of Katayama et al. (1985); gains from its discrete algebraic Riccati equation.
struct PreviewGains {
  PreviewParameters params;
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;
  Eigen::Matrix4d P;  ///< DARE solution of the augmented system
  double Ks = 0;      ///< integral gain on the summed ZMP error
  Eigen::RowVector3d Kx;
  std::vector<double> Gp;  ///< preview gains on p_ref(k + j), j = 1..N
  int riccati_iterations = 0;
  /// Relative residual |P - F(P)| / |P| of the Riccati equation.
  double riccatiResidual() const;
};

/// Solves the DARE by iterating the Riccati recursion to a fixed point (it converges for this
/// stabilisable, detectable system). Throws std::invalid_argument on bad parameters.
PreviewGains computePreviewGains(const PreviewParameters& p);

/// One axis of cart-table CoM motion.
struct AxisTrajectory {
  std::vector<double> c, dc, ddc;  ///< CoM position, velocity, acceleration at each sample
  std::vector<double> zmp;         ///< cart-table ZMP C x
};

/// Runs the controller over a ZMP reference (one value per sample; the reference is held at
/// its last value past the end for the preview), starting at rest at c0. Runs in coordinates
/// relative to the first reference value.
AxisTrajectory previewTrack(const PreviewGains& gains, const std::vector<double>& zmp_ref,
                            double c0);

/// Where a walk starts and stops standing (samples).
struct RestingEnds {
  size_t lead = 0;  ///< the preview runs this long on the first reference before the walk
  size_t head = 0;  ///< the CoM blends from rest at c0 into the preview's over the first samples
  size_t tail = 0;  ///< and from the preview's to rest on the last reference over the last ones
};

/// previewTrack with both ends at rest. The preview's CoM moves as soon as the reference ahead
/// does, within its window, and after the reference stops it settles only with the closed
/// loop's time constant (0.29 s at zc 0.8 m): standing that long at each end is most of the
/// time a short walk takes. Here the preview starts `lead` samples before the walk and the
/// ends are quintics, continuous in position, velocity and acceleration (hence the cart's
/// ZMP), from rest at c0 and to rest on the last reference.
AxisTrajectory previewTrackAtRest(const PreviewGains& gains, const std::vector<double>& zmp_ref,
                                  double c0, const RestingEnds& ends);

}  // namespace glissade::walk
