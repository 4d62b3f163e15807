# The built-in analytic fields (the tornado, ABC, ...): plain data over core/ alone, so the stage
# benchmark and the CUDA tests build without the rest of the master.
add_library(fc_fields STATIC analytic_fields.cpp)
target_link_libraries(fc_fields PUBLIC fc_core)
