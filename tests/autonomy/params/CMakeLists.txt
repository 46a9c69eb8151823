msh_test(autonomy_params_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/params_test.cpp LIBS msh_autonomy)
