# whirl_validate: time-domain validation of the TM flutter solution (issue 6, SPEC §8 rung 7): the free
# 2-DOF pylon in Simbody (whirl_sim) against identified TMs (whirl_identify) in the frequency-domain solver
# (whirl_flutter), the modal model read with whirl_inputs. The only library that links all three; the Simbody side
# stays behind pylon_sim.hpp.
add_library(whirl_validate src/pylon_validation.cpp src/pylon_structure.cpp)
target_include_directories(whirl_validate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(whirl_validate PUBLIC whirl_propeller whirl_sim whirl_identify whirl_inputs whirl_flutter whirl_common
  PRIVATE fmt::fmt spdlog::spdlog Threads::Threads)
