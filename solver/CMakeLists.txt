# Scene files alone (loader, writer, the names they use, joint profiles): what the fuzzer
# needs, without the model and the integrators.
add_library(rfem_scene STATIC
  src/scene_loader.cpp
  src/toml_shield.cpp
  src/scene_writer.cpp
  src/scene_names.cpp
  src/method_registry.cpp
  src/validation.cpp
  src/joint_profile.cpp
)
target_include_directories(rfem_scene PUBLIC include PRIVATE src)
target_link_libraries(rfem_scene PUBLIC Eigen3::Eigen PRIVATE rfem_warnings)
# toml++ compiled in (header-only mode): no shared library for the static rfem executable
target_include_directories(rfem_scene SYSTEM PRIVATE
                           $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
set_source_files_properties(src/scene_loader.cpp PROPERTIES COMPILE_DEFINITIONS TOML_HEADER_ONLY=1)

# The solver library: model, base motion, integrators, and the scenes above. No GL, no UI.
add_library(rfem_solver STATIC
  src/link_division.cpp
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
  src/integrator_collocation.cpp
  src/real_complex_eigen.cpp
  src/integrator_cvode.cpp
  src/newton_system.cpp
  src/structured_linear_solver.cpp
  src/integrator_arkode.cpp
  src/integrator_modal.cpp
  src/analysis.cpp
  src/simulation.cpp
  src/integrate.cpp
  src/machine_facts.cpp
  src/preflight.cpp
)
target_include_directories(rfem_solver PUBLIC include PRIVATE src)
# SUNDIALS from its archives: the solver needs no shared library, so that the rfem executable
# can be static and start without the dynamic loader (app/CMakeLists.txt).
target_link_libraries(rfem_solver
  PUBLIC rfem_scene Eigen3::Eigen
  PRIVATE rfem_warnings SUNDIALS::cvode_static SUNDIALS::arkode_static SUNDIALS::nvecserial_static
          SUNDIALS::sunmatrixband_static
          # by file: Debian's imported target drags in the shared libsundials_sunmatrixband
          $<TARGET_FILE:SUNDIALS::sunlinsolband_static>)
