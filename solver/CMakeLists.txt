# The solver library: model, base motion, integrators, scenes. No GL, no UI.
add_library(rfem_solver STATIC
  src/link_division.cpp
  src/joint_profile.cpp
  src/base_motion.cpp
  src/kinetic_terms.cpp
  src/elastic_terms.cpp
  src/equations_of_motion.cpp
  src/rotation_vector.cpp
  src/exact_sde.cpp
  src/exact_dynamics.cpp
  src/integrator_rk4.cpp
  src/integrator_dopri5.cpp
  src/integrator_newmark.cpp
  src/integrator_cvode.cpp
  src/newton_system.cpp
  src/structured_linear_solver.cpp
  src/integrator_arkode.cpp
  src/integrator_modal.cpp
  src/integrate.cpp
  src/scene_loader.cpp
  src/scene_writer.cpp
)
target_include_directories(rfem_solver PUBLIC include PRIVATE src)
target_link_libraries(rfem_solver
  PUBLIC Eigen3::Eigen
  PRIVATE rfem_warnings SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared tomlplusplus::tomlplusplus)
