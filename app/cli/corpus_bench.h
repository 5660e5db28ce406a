#pragma once
// bench --corpus and --merge: both stages over a generated corpus of scenes
// (scripts/make_corpus.py), one JSON line per trial, and the table those lines make.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/planning/sliding_planner.h"

namespace glissade::cli {

struct CorpusArgs {
  std::string corpus;              ///< folder holding corpus.json and the scenes
  std::string half = "all";        ///< dev, held or all
  int shard = 1, shards = 1;       ///< run the shard-th of `shards` parts (1-based)
  std::string jsonl;               ///< write the trials' lines here (empty: nowhere)
  std::vector<std::string> merge;  ///< instead: read these lines files and print their table
  int trials = 1;                  ///< seeds 1..trials per scene
  std::optional<double> timeout;
  std::optional<long> max_samples;
  planning::SlidingOptions options;
  bool json = false;
};

/// "K/N" into shard and shards; throws naming what was expected.
void parseShard(const std::string& text, CorpusArgs& a);

/// Plans and verifies the selected scenes, writes their lines, prints the table.
int runCorpus(const CorpusArgs& a);
/// Reads the lines of earlier runs (shards) and prints the table they make.
int runMerge(const CorpusArgs& a);

/// The table of a set of trial lines, as JSON: per group (feasible, infeasible, each kind and
/// robot among the feasible) the trials, successes, pace (also along the base path, and of the
/// same ends in an empty room), sideways share, stops and planning time percentiles. Printed by
/// printCorpusTable.
nlohmann::json corpusSummary(const std::vector<nlohmann::json>& trials);
void printCorpusTable(const nlohmann::json& summary);

}  // namespace glissade::cli
