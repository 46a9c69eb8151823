# msh_config: what every reader of outside input shares: the InputError family, and the one YAML
# reader (config/reader.hpp; std + yaml-cpp, which stays private: no public header includes it),
# the one quoting of strings written as JSON / YAML (config/quote.hpp), and the one joining of
# an error's lines (config/join_lines.hpp).
find_package(yaml-cpp REQUIRED)
msh_library(msh_config config
  SOURCES input_error.cpp join_lines.cpp quote.cpp reader.cpp
  PRIVATE_DEPS yaml-cpp)
