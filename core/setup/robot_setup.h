#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace glissade::setup {

/// How setup-robot samples and poses the robot.
struct SetupOptions {
  int samples = 10000;  ///< random configurations for the never-in-collision pairs
  uint64_t seed = 1;
  /// Without an SRDF posture: the CoM lowered by this share of the leg length from standing
  /// straight (HRP-2's half-sitting: 0.08).
  double crouch = 0.08;
};

struct FootProposal {
  std::string link;
  Eigen::Vector3d sole_center = Eigen::Vector3d::Zero();  ///< link frame
  Eigen::Vector2d sole_size = Eigen::Vector2d::Zero();
};

struct HandProposal {
  std::string name;                                 ///< "left" or "right"
  std::string link;                                 ///< the wrist
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< centre of the hand and fingers, link frame
};

using LinkPair = std::pair<std::string, std::string>;

/// A robot profile proposed from a URDF alone (see docs/robots.md).
struct RobotProposal {
  std::string name;
  std::string urdf_path;
  std::string srdf_path;             ///< empty without one
  std::array<FootProposal, 2> feet;  ///< model::kLeft, model::kRight
  std::vector<HandProposal> hands;
  std::vector<std::string> locked_joints;  ///< independent joints beyond the wrists
  std::vector<std::pair<std::string, double>> half_sitting;  ///< non-zero independent joints
  std::string half_sitting_source;   ///< "SRDF group state 'X'" or how it was solved
  std::vector<LinkPair> adjacent;    ///< joined directly or through links without geometry
  std::vector<LinkPair> in_contact;  ///< touching in half-sitting
  std::vector<LinkPair> never;       ///< never in collision over the samples
  int samples = 0;
  size_t pairs_left = 0;  ///< link pairs still checked
};

/// Proposes a profile: feet (the two lowest leg ends with collision geometry, soles from their
/// bottom faces), hands (the wrists of the chains that leave the midline above the hips, where
/// the fingers fork off or after six joints), fingers locked, a half-sitting (the SRDF's, else
/// knees bent with soles flat and the CoM over their centre) and the self-collision pairs to
/// disable. Throws LoadError naming the file and what could not be found.
RobotProposal proposeProfile(const std::string& urdf_path, const std::string& srdf_path,
                             const SetupOptions& options = {});

/// The profile as commented YAML, paths relative to the folder of `profile_path`.
std::string profileYaml(const RobotProposal& proposal, const std::string& profile_path);

}  // namespace glissade::setup
