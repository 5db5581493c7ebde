bifa_add_test(brush_test
  SOURCES profile_test.cpp context_test.cpp stroke_test.cpp output_test.cpp copybook_test.cpp fuzz_replay_test.cpp
          layout_helpers_test.cpp gif_test.cpp sweep_stages_test.cpp
  DEPS bifa::brush bifa::json)
# fuzz_replay_test.cpp replays profiles_fuzz's and image_fuzz's inputs (brush/fuzz, docs/fuzzing.md).
target_include_directories(brush_test PRIVATE ${PROJECT_SOURCE_DIR}/brush/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)
# sweep_stages_test.cpp tests the sweep's internal stages (brush/src/sweep_stages_p.h).
target_include_directories(brush_test PRIVATE ${PROJECT_SOURCE_DIR}/brush/src)
