msh_test(autonomy_healthguard_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/healthguard_test.cpp
         ${CMAKE_CURRENT_SOURCE_DIR}/energy_model_test.cpp LIBS msh_autonomy)
