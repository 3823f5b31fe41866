# whirl_propeller: the propeller and blade reference description (stations, section properties, hub, aero and
# operating settings), its model files (schema and reading), mass properties, input plausibility checks and the
# Houbolt-Reed inputs of a propeller file. No Simbody: any library may link it. The discretisation of the blade
# for the simulation (beam elements, aerodynamic strips) is whirl_sim's.
add_library(whirl_propeller
  src/description.cpp
  src/eigen.cpp
  src/section_frame.cpp
  src/mass_properties.cpp
  src/model_schema.cpp
  src/model_file.cpp
  src/plausibility.cpp
  src/hr_inputs.cpp)
target_include_directories(whirl_propeller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Eigen: the public whirl/propeller/eigen.hpp (the description's arrays as Eigen matrices, used by whirl_sim)
target_link_libraries(whirl_propeller PUBLIC whirl_common Eigen3::Eigen PRIVATE fmt::fmt)
