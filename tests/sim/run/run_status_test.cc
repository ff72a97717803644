// Tests the one outcome type: every status round-trips through its name, names are
// distinct, each maps to the exit code tools/cli/README.md documents, and the severity order of
// several scenarios' codes.
#include "sim/run/run_status.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace wmr {
namespace {

constexpr RunStatus kAll[] = {
    RunStatus::kOk,          RunStatus::kThresholdMissed, RunStatus::kDiverged,
    RunStatus::kLostPath,    RunStatus::kInterrupted,     RunStatus::kBadInput,
    RunStatus::kOutputError, RunStatus::kControllerError, RunStatus::kInternalError,
    RunStatus::kError,       RunStatus::kCrashed};

TEST(RunStatus, EveryStatusRoundTripsThroughItsDistinctName) {
  std::set<std::string> names;
  for (const RunStatus status : kAll) {
    EXPECT_EQ(facts_of(status).status, status);
    EXPECT_EQ(parse_run_status(to_string(status)), status) << to_string(status);
    EXPECT_TRUE(names.insert(to_string(status)).second) << to_string(status);
  }
  EXPECT_EQ(parse_run_status("OK"), std::nullopt);  // names are exact
  EXPECT_EQ(parse_run_status(""), std::nullopt);
  EXPECT_EQ(parse_run_status("regression"), std::nullopt);  // a check verdict, not a status
}

TEST(RunStatus, ExitCodesAndVerdictsAreTheDocumentedOnes) {
  EXPECT_EQ(exit_code_for(RunStatus::kOk), 0);
  EXPECT_EQ(exit_code_for(RunStatus::kThresholdMissed), 1);
  EXPECT_EQ(exit_code_for(RunStatus::kBadInput), 2);
  EXPECT_EQ(exit_code_for(RunStatus::kDiverged), 3);
  EXPECT_EQ(exit_code_for(RunStatus::kLostPath), 3);
  EXPECT_EQ(exit_code_for(RunStatus::kControllerError), 4);
  EXPECT_EQ(exit_code_for(RunStatus::kInternalError), 4);
  EXPECT_EQ(exit_code_for(RunStatus::kOutputError), 5);
  EXPECT_EQ(exit_code_for(RunStatus::kInterrupted), 130);
  EXPECT_STREQ(facts_of(RunStatus::kOk).verdict, "pass");
  EXPECT_STREQ(facts_of(RunStatus::kThresholdMissed).verdict, "FAIL");
  EXPECT_STREQ(facts_of(RunStatus::kDiverged).verdict, "DIVERGED");
  EXPECT_STREQ(facts_of(RunStatus::kLostPath).verdict, "FAIL");  // tracking failed
  EXPECT_EQ(facts_of(RunStatus::kLostPath).junit, JunitKind::kFailure);
  EXPECT_EQ(facts_of(RunStatus::kDiverged).junit, JunitKind::kError);
  EXPECT_STREQ(facts_of(RunStatus::kBadInput).verdict, "ERROR");
  // Only runs that reached their end carry metrics for the whole run.
  for (const RunStatus status : kAll) {
    EXPECT_EQ(facts_of(status).finished, status == RunStatus::kOk ||
                                             status == RunStatus::kThresholdMissed ||
                                             status == RunStatus::kLostPath);
  }
}

TEST(ExitCodes, MostSevereWinsInDocumentedOrder) {
  // 0 < 1 (missed) < 3 (diverged) < 2 (bad input) < 5 (output) < 4 (internal) < 130.
  EXPECT_EQ(worse_exit_code(kExitOk, kExitThresholdMissed), kExitThresholdMissed);
  EXPECT_EQ(worse_exit_code(kExitThresholdMissed, kExitDiverged), kExitDiverged);
  EXPECT_EQ(worse_exit_code(kExitDiverged, kExitThresholdMissed), kExitDiverged);
  EXPECT_EQ(worse_exit_code(kExitDiverged, kExitBadInput), kExitBadInput);
  EXPECT_EQ(worse_exit_code(kExitBadInput, kExitDiverged), kExitBadInput);
  EXPECT_EQ(worse_exit_code(kExitBadInput, kExitOutputFailed), kExitOutputFailed);
  EXPECT_EQ(worse_exit_code(kExitOutputFailed, kExitInternalError), kExitInternalError);
  EXPECT_EQ(worse_exit_code(kExitInternalError, kExitInterrupted), kExitInterrupted);
  EXPECT_EQ(worse_exit_code(kExitOk, 77), 77);  // an unknown code ranks as internal
}

}  // namespace
}  // namespace wmr
