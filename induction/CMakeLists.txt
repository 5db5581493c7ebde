# bifa::induction: knowledge acquisition from examples (issue 19; seed 000
# §2.3 and the Appendix: the repertory grid, here proposed from labelled
# segments instead of elicited row by row). Labelled-example CSV
# (bifa-labels), a decision tree per INPUT code whose leaves become grid
# rows, explanations, merging with an expert grid, active learning, and the
# recovery experiment of `bifa eval induce`. Qt-free; never prints.
bifa_add_library(induction
  SOURCES src/labels.cpp src/features.cpp src/tree.cpp src/rows.cpp src/ask.cpp src/merge.cpp src/evaluation.cpp
  PUBLIC_DEPS bifa::grids bifa::validation
  PRIVATE_DEPS bifa::json)
