# bifa::pipeline — trajectories -> phase 1 -> phase 2 -> brush (seed 000
# Figure 4.1, §5). Qt-free; sits on engine, inference, brush and shapes (the
# sample brush, issue 17).
bifa_add_library(pipeline
  SOURCES src/pipeline.cpp src/fidelity.cpp src/fit.cpp src/fit_input.cpp
  PUBLIC_DEPS bifa::engine bifa::inference bifa::brush bifa::shapes bifa::geometry
)
