# msh_config: what every reader of outside input shares (std only): the InputError family.
msh_library(msh_config config SOURCES input_error.cpp)
