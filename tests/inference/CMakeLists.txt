bifa_add_test(inference_test
  SOURCES style_pack_test.cpp inferencer_test.cpp golden_test.cpp differential_test.cpp
  DEPS bifa::inference bifa::corpus bifa::json)
