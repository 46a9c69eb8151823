msh_test(mavlink_codec_tests
  SOURCES mavlink_definitions_test.cpp
  LIBS msh_mavlink)
