#pragma once
// Internals of induction: one INPUT code's examples as feature vectors, and
// the CART tree over them (tree.cpp).
#include "bifa/induction/induce.h"

#include "features_p.h"

#include <string>
#include <vector>

namespace bifa::induction::detail {

struct GroupData {
  engine::SegmentCode input = engine::SegmentCode::A1;
  std::vector<FeatureVector> x;
  std::vector<int> y;                     // index into classes
  std::vector<std::string> classes;       // distinct styles, sorted
  std::vector<std::size_t> exampleIndex;  // x[i] is examples[exampleIndex[i]]
};

// One GroupData per INPUT code that has examples (code order), honouring
// options.input.
std::vector<GroupData> groupExamples(const std::vector<Example>& examples, const InductionOptions& options);

// Grows and prunes the tree of one group (leaves' `row` left -1);
// `totalExamples` (all groups) scales the pruning cost.
DecisionTree growTree(const GroupData& group, const InductionOptions& options, std::size_t totalExamples);

// The node index of the leaf that `x` falls in.
int walk(const DecisionTree& tree, const FeatureVector& x);

// A threshold t with a < t <= b (so `< t` keeps a and `>= t` keeps b): the
// roundest number there, nearest the midpoint; without `snap`, the midpoint.
double chooseThreshold(double a, double b, bool snap);

}  // namespace bifa::induction::detail
