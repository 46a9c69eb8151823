msh_test(autonomy_mission_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mission_test.cpp
         LIBS msh_autonomy)
