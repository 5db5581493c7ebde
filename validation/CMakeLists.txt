# bifa::validation: exact overlap / gap / subsumption analysis of repertory
# grids (issue 5; seed 000 §2.3), corpus ranking, boundary sensitivity, fix
# proposals, and witness drawings (bifa::brush, PRIVATE: the public headers
# expose only geometry and grid types). Qt-free.
bifa_add_library(validation
  SOURCES src/table_analysis.cpp src/grid_table.cpp src/validate.cpp src/fixes.cpp src/witness_drawing.cpp src/report_json.cpp src/conclusion_diff.cpp
  PUBLIC_DEPS bifa::grids
  PRIVATE_DEPS bifa::brush)
