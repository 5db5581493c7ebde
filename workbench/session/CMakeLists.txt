# The workbench's work after every change, without Qt: the window runs it on
# its worker thread, and bifa-bench edit-loop drives the same calls.
bifa_add_library(workbench_session
  SOURCES src/edit_session.cpp src/gallery.cpp src/corpus_report.cpp src/labelling.cpp
  PUBLIC_DEPS bifa::pipeline bifa::validation bifa::inference bifa::corpus bifa::brush bifa::induction bifa::project)
