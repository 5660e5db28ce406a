// glissade-cli setup-robot: proposes a robot profile from a URDF alone (in the spirit of
// MoveIt's Setup Assistant).
#include <filesystem>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/io/atomic_file.h"
#include "core/io/format.h"
#include "core/setup/robot_setup.h"

namespace glissade::cli {

namespace {

struct Args {
  std::string urdf, srdf, out;
  bool force = false;
  setup::SetupOptions options;
};

int run(const Args& a) {
  if (std::error_code ec; std::filesystem::exists(a.out, ec) && !a.force)
    throw std::runtime_error(a.out + " exists: pass --force to overwrite it");
  const double t0 = now();
  const setup::RobotProposal p = setup::proposeProfile(a.urdf, a.srdf, a.options);
  io::writeFileAtomic(a.out, setup::profileYaml(p, a.out));
  const char* sides[2] = {"left", "right"};
  std::cout << "robot " << p.name << "\n";
  for (int s = 0; s < 2; ++s)
    std::cout << sides[s] << " foot " << p.feet[s].link << ": sole "
              << io::fmt(p.feet[s].sole_size.x()) << " x " << io::fmt(p.feet[s].sole_size.y())
              << " m at (" << io::fmt(p.feet[s].sole_center.x()) << ", "
              << io::fmt(p.feet[s].sole_center.y()) << ", " << io::fmt(p.feet[s].sole_center.z())
              << ")\n";
  for (const auto& h : p.hands) std::cout << h.name << " hand " << h.link << "\n";
  std::cout << "locked joints: " << p.locked_joints.size() << "\n"
            << "half-sitting: " << p.half_sitting_source << "\n"
            << "pairs disabled: " << p.adjacent.size() << " adjacent, " << p.in_contact.size()
            << " in contact in half-sitting, " << p.never.size() << " never in collision over "
            << p.samples << " random configurations; " << p.pairs_left << " left to check\n"
            << "wrote " << a.out << " in " << io::fmt(now() - t0) << " s: review it, then run "
            << "glissade-cli check-robot " << a.out << "\n";
  return 0;
}

}  // namespace

Command addSetupRobot(CLI::App& app) {
  auto* sub = app.add_subcommand("setup-robot", "Propose a robot profile from a URDF");
  auto a = std::make_shared<Args>();
  sub->add_option("urdf", a->urdf, "Robot description (URDF)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--srdf", a->srdf, "SRDF with the half-sitting group state and disabled pairs")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "Profile to write (YAML)")->required();
  sub->add_flag("--force", a->force, "Overwrite --out if it exists");
  sub->add_option("--samples", a->options.samples,
                  "Random configurations for the never-in-collision pairs (default 10000)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--seed", a->options.seed, "Random seed (default 1)");
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
