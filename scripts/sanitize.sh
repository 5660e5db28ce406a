#!/usr/bin/env bash
# Sanitized builds and test runs (CMake presets asan and tsan, build-asan/ and build-tsan/).
#
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer, a unity build
#                              (CMake's batches of 8 sources), the test suite but fifteen
#                              long runs, the fuzz regression inputs among it (.ci/run runs this)
#   scripts/sanitize.sh tsan   ThreadSanitizer, the tests that run planning on one thread and
#                              cancel it from another (Termination, Progress), stage 1's two
#                              searches side by side (planScene) to the end, then the app's
#                              functions that start our threads: the planning worker with its
#                              progress and Cancel, live replans while a drag goes on, and the
#                              video writer. The rest of the Qt
#                              suite is left out: Debian's Qt, glib and Mesa are not
#                              instrumented (tsan.supp names the handovers inside them).
#
# The first report stops the test that made it (halt_on_error), so a clean run means none.
# Suppressions, each with its reason: tests/sanitizers/.
set -euo pipefail
cd "$(dirname "$0")/.."

kind=${1:-}
case "$kind" in
  # Long runs that only add size run in the release suite alone: a 122-link building, stage 1
  # planned three times, two whole plans of the apartment (under ASan the first two took three
  # minutes), the two bench runs, which loop over the plans Cli.PlanThenVerify* make there
  # (three minutes of the sanitized suite), and two whole Kestrel walks planned to compare their
  # lengths (115 s; every Kestrel plan of the suite runs the same torque check), the drag of
  # the chairs replanned twice and a cold stage 2 on the cluttered room to compare with a warm
  # one; the corpus's generator and bench runs (Python writing scenes, then the same plans
  # three times over: five minutes of the sanitized suite); and five more that repeat what
  # others run under it (290 s of it): twelve passage draws where two other tests draw theirs,
  # a replan that keeps the walk, stage 1 with the scene's clearance (ThreadSanitizer runs it),
  # the CLI's plan then verify of a walk, and the window's layout at several sizes; and the
  # scene planner's search rooted in passages (the SearchRooted tests run it) and the CLI's
  # verify against published efforts (the simulation tests run the torques): 91 s more of it;
  # and the relax's window against halves alone (the cut chairs walk relaxes under it).
  # The same planners, replans and widgets run in the other tests.
  asan) tests=(-E "WalksThroughAGeneratedBuildingOfOverAHundredLinks|PlansStageOneAgainWithMoreRoom|KeepsRoomForTheWalk|Cli.Bench|StageTwoSlowsTheWalk|Cli.DragReplans|WalkedWithTheStridesOfTheWalkBefore|Corpus.ShardsMerged|Corpus.Generator|Corpus.FloorScenes|EachSlidesThroughWholeAsTheSearchTakesIt|AWalkStillCertifiedAfterTheEditIsKept|PlansWithTheScenesClearanceWhereNoRoomyPathIsFound|Cli.PlanThenVerifyAWalk|gui_layout_tests|TakesTheSearchRootedInPassages|CliTorques.VerifyHoldsAWalkToPublishedEffortLimits|ShortenedStridesComeBackOutsideAWindow") ;;
  tsan) tests=(-R "CancelFromAnotherThread|TimeoutAndCancel|NoRoomyPathIsFound") ;;
  *)
    echo "usage: scripts/sanitize.sh asan|tsan" >&2
    exit 2
    ;;
esac

bash scripts/setup.sh
cmake --preset "$kind" >/dev/null
cmake --build "build-$kind" --parallel "$(nproc)"

supp="$PWD/tests/sanitizers"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
ctest --test-dir "build-$kind" --output-on-failure --parallel "$(nproc)" --no-tests=error \
  --timeout 1500 "${tests[@]}"
if [ "$kind" = tsan ]; then
  QTEST_FUNCTION_TIMEOUT=1800000 xvfb-run -a -s "-screen 0 1920x1080x24" \
    build-tsan/tests/gui_tests plansScrubsAndTheRobotMoves goalInCollisionNamesThePairAndCancelStops
  # Live mode: drags, replans and cancels from the UI thread while the worker plans.
  QTEST_FUNCTION_TIMEOUT=1800000 xvfb-run -a -s "-screen 0 1920x1080x24" \
    build-tsan/tests/gui_live_tests
fi
