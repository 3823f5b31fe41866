# whirl_sim: the blade's discretisation (beam elements, aerodynamic strips) of the reference description of
# whirl_propeller, Timoshenko FE and modal analysis (Eigen); the Simbody propeller (issue 3) joins here in
# separate translation units (Eigen and SimTK do not mix, SPEC §9).
add_library(whirl_sim
  src/blade_mesh.cpp
  src/beam_fe.cpp
  src/modal_blade.cpp
  src/aero.cpp
  src/nonlinear_solve.cpp
  src/sim_settings.cpp
  src/hub_motion.cpp
  src/blade_force.cpp
  src/propeller_assembly.cpp
  src/propeller_system.cpp
  src/momentum_inflow.cpp
  src/steady_state.cpp
  src/cvode_run.cpp
  src/stepping.cpp
  src/simulate.cpp
  src/linearize.cpp
  src/propeller_sim.cpp
  src/trim.cpp
  src/chain_data.cpp
  src/chain_blade.cpp
  src/modal_fit.cpp
  src/pylon_sim.cpp)
target_include_directories(whirl_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(whirl_sim PUBLIC whirl_propeller whirl_common Eigen3::Eigen
  # SUNDIALS before Simbody: libSimTKmath exports an old, incompatible copy of SUNDIALS' N_Vector
  # functions (N_VNew_Serial, ...); the library loaded first wins the dynamic symbol lookup.
  PRIVATE SUNDIALS::kinsol_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared ${Simbody_LIBRARIES} Threads::Threads)
target_include_directories(whirl_sim PRIVATE ${Simbody_INCLUDE_DIR})
