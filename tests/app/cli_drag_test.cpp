// glissade-cli drag: a chair dragged in steps, the walk replanned after each and verified in
// the edited scene, every step rendered and laid out on a contact sheet.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "cli_run.h"
#include "test_util.h"

namespace {

std::string bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Cli, DragReplansAfterEveryStepAndRendersIt) {
  const std::string out = glissade::test::tempDir("drag");
  const CliRun r = run("drag " + glissade::test::sourcePath("scenes/chairs.yaml") +
                       " --object chairs --by 0.08,0.04 --steps 2 --size 160x100 --camera top"
                       " --out " +
                       out + kByWork);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // Each step: a new plan, sound in the scene as edited.
  EXPECT_NE(r.out.find("step 1: chairs at (0.04, 0.02): path"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step 2: chairs at (0.08, 0.04): path"), std::string::npos) << r.out;
  size_t ok = 0;
  for (size_t p = r.out.find("verify ok"); p != std::string::npos;
       p = r.out.find("verify ok", p + 1))
    ++ok;
  EXPECT_EQ(ok, 2u) << r.out;
  // The frames: before the drag and after each step; the chairs moved between them.
  const std::string first = bytes(out + "/drag_00.png"), last = bytes(out + "/drag_02.png");
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(last.empty());
  EXPECT_NE(first, last);
  EXPECT_FALSE(bytes(out + "/drag.png").empty());
}

TEST(Cli, DragNamesTheObjectsWhenItHasNoSuchOne) {
  const CliRun r = run("drag " + glissade::test::sourcePath("scenes/chairs.yaml") +
                       " --object sofa --by 0.1,0 --out " + glissade::test::tempDir("drag_no"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no object named 'sofa' (it has: chairs)"), std::string::npos) << r.err;
}

}  // namespace
