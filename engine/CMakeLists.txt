msh_library(msh_engine engine
  SOURCES rng.cpp scheduler.cpp trace.cpp
  DEPS Eigen3::Eigen)
