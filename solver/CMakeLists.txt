# Three static libraries, each linking only those below it, and no library implements a header
# of one above it:
#   rfem_core    what the scene files and the solver both need: the registries of variants and
#                methods and how a method uses dt (model.hpp, methods.hpp), the one validation
#                (validation.hpp, with the planar condition, which samples the base motion),
#                the joint profiles and the base chain (base_motion.hpp)
#   rfem_scene   scene files: loader, writer (needs core; what the fuzzer builds)
#   rfem_solver  model, base motion, integrators, and the scenes above. No GL, no UI.
# Users see rfem_solver (rfem::solver when installed); all three share include/rfem/.

add_library(rfem_core STATIC
  src/scene_names.cpp
  src/method_registry.cpp
  src/validation.cpp
  src/joint_profile.cpp
  src/base_motion.cpp
  src/planar_condition.cpp
)
target_include_directories(rfem_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                     PRIVATE src)
# rfem_warnings is this build's own: not part of what an installed rfem asks of its users
target_link_libraries(rfem_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:rfem_warnings>)

add_library(rfem_scene STATIC
  src/scene_loader.cpp
  src/toml_shield.cpp
  src/scene_writer.cpp
)
target_include_directories(rfem_scene PRIVATE src)
target_link_libraries(rfem_scene PUBLIC rfem_core PRIVATE $<BUILD_INTERFACE:rfem_warnings>)
# toml++ compiled in (header-only mode), its headers private: no shared library for the static
# rfem executable, and nothing of toml++ asked of an installed rfem's users
target_include_directories(rfem_scene SYSTEM PRIVATE
                           $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
set_source_files_properties(src/scene_loader.cpp PROPERTIES COMPILE_DEFINITIONS TOML_HEADER_ONLY=1)

add_library(rfem_solver STATIC
  src/link_division.cpp
  src/kinetic_terms.cpp
  src/elastic_terms.cpp
  src/equations_of_motion.cpp
  src/planar_energies.cpp
  src/planar_exact.cpp
  src/planar_reduction.cpp
  src/rotation_vector.cpp
  src/exact_sde.cpp
  src/exact_dynamics.cpp
  src/exact_sde_jacobian.cpp
  src/exact_spring_tangent.cpp
  src/exact_spring_pair.cpp
  src/integrator_rk4.cpp
  src/integrator_dopri5.cpp
  src/integrator_newmark.cpp
  src/integrator_collocation.cpp
  src/real_complex_eigen.cpp
  src/integrator_cvode.cpp
  src/newton_system.cpp
  src/in_plane_newton_system.cpp
  src/split_complex_block_lu.cpp
  src/structured_linear_solver.cpp
  src/integrator_arkode.cpp
  src/integrator_modal.cpp
  src/dense_spectrum.cpp
  src/analysis.cpp
  src/equilibrium_solve.cpp
  src/simulation.cpp
  src/integrate.cpp
  src/machine_facts.cpp
  src/preflight.cpp
  src/adequacy.cpp
)
target_include_directories(rfem_solver PRIVATE src)
# SUNDIALS from its archives: the solver needs no shared library, so that the rfem executable
# can be static and start without the dynamic loader (app/CMakeLists.txt). (Private, but a
# static library's users link them: an installed rfem finds SUNDIALS for them, rfemConfig.cmake.)
target_link_libraries(rfem_solver
  PUBLIC rfem_core rfem_scene
  PRIVATE $<BUILD_INTERFACE:rfem_warnings>
          SUNDIALS::cvode_static SUNDIALS::arkode_static SUNDIALS::nvecserial_static
          SUNDIALS::sunmatrixband_static
          # by file: Debian's imported target drags in the shared libsundials_sunmatrixband
          $<TARGET_FILE:SUNDIALS::sunlinsolband_static>)

# The names an installed rfem gives them (rfem::core, …), and the same names in this build tree
# for a project that adds rfem with add_subdirectory
foreach(_lib core scene solver)
  set_target_properties(rfem_${_lib} PROPERTIES EXPORT_NAME ${_lib})
  add_library(rfem::${_lib} ALIAS rfem_${_lib})
endforeach()
