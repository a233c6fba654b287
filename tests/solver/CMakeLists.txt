# The solver library (solver/): model, integrators, scene files. No GL.
rfem_test(link_division_test)
rfem_test(joint_profile_test)
rfem_test(base_motion_test)
rfem_test(kinetic_terms_test)
rfem_test(elastic_terms_test)
rfem_test(rotation_vector_test)
rfem_test(unit_quaternion_test)
# the 40-RFE circle; the 3- and 10-RFE ones cover the code
rfem_test(exact_sde_test LONG "^Rfes/CircleClosure\\..*/n40_")
# the exact variant over long runs; its unit tests, the circles and the roll-up cover the code
rfem_test(exact_dynamics_test
          LONG "^(Measures/)?ExactDynamics\\.(AgreesWithTheNonlinear|ConservesEnergyOverOneHundred|RollUpScene)")
# the exact variant's order in n on WII: a few seconds, label "long" (`ctest -LE long` leaves it out)
rfem_test(exact_convergence_test LABELS long)
rfem_test(exact_spring_tangent_test)
rfem_test(exact_spring_pair_test)
rfem_test(exact_jacobian_test)
rfem_test(equations_of_motion_test)
rfem_test(statics_test)
rfem_test(static_variants_test)  # what Ω(q) does: axial force × rotation, no foreshortening
rfem_test(equilibrium_test)
rfem_test(default_method_test)
rfem_test(frequencies_test)
rfem_test(rotating_beam_test)
# the two 30-s maneuvers of RK4 against BDF (AgreementTest runs the same code on a shorter spin-up)
rfem_test(dynamics_test LONG "^PaperManeuvers/ManeuverTest\\.Rk4AndBdfAgree/")
rfem_test(newton_system_test)
rfem_test(split_complex_block_lu_test)
rfem_test(integrators_test)
# gauss6 and radau5 against RK4 at 0.1 ms over the whole spin-up (the other collocation tests
# cover the code)
rfem_test(integrator_collocation_test LONG "^(CollocationSpinUp|CollocationFailureLong)\\.")
rfem_test(real_complex_eigen_test)
# model.coordinates = "planar": the condition, the reduced view, equality with the full model
rfem_test(planar_coordinates_test)
# the exact variant's in-plane equations against the full exact model
rfem_test(planar_exact_test)
# the modal method with the dropped modes quasi-static, on WII (~2 s)
rfem_test(modal_stiffening_test)
rfem_test(scene_loader_test)
# toml++'s own tables, header-only as in the solver (solver/CMakeLists.txt): an executable of its own
rfem_test(toml_shield_test GROUP toml_shield_test DEFINITIONS TOML_HEADER_ONLY=1)
target_include_directories(toml_shield_test SYSTEM PRIVATE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)

# The solver in a shared object, as a Python module will link it: rfem_embed_check (MODULE)
# exports one C function that loads and integrates a scene; embed_check_test dlopens it. The
# libraries' own symbols stay inside the module (--exclude-libs), as another module linking them
# too needs.
add_library(rfem_embed_check MODULE embed_check.cpp)
target_link_libraries(rfem_embed_check PRIVATE rfem_solver rfem_warnings)
set_target_properties(rfem_embed_check PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(rfem_embed_check PRIVATE -Wl,--exclude-libs,ALL)
if(NOT RFEM_SANITIZE)  # the sanitizer runtimes come with the executable
  target_link_options(rfem_embed_check PRIVATE -Wl,-z,defs)  # every symbol resolved at link time
endif()
rfem_test(embed_check_test LIBS ${CMAKE_DL_LIBS} DEFINITIONS RFEM_EMBED_MODULE="$<TARGET_FILE:rfem_embed_check>"
          DEPENDS rfem_embed_check)

# The solver as a library: one validation, the registries, the analysis at rest, the stepping API.
rfem_test(validation_test)
rfem_test(method_registry_test)
rfem_test(analysis_test)
rfem_test(simulation_test)
