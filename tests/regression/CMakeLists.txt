# Every tutorial runs (Allrun in a scratch copy) and is compared with its gold files. A tutorial
# without gold files is a configuration error: every tutorial must be covered.
file(GLOB tutorial_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tutorials/*)
foreach(dir IN LISTS tutorial_dirs)
    if(NOT IS_DIRECTORY ${dir})
        continue()
    endif()
    get_filename_component(name ${dir} NAME)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gold/${name})
        message(FATAL_ERROR "tutorial '${name}' has no gold files in tests/regression/gold/${name}: "
                            "run tests/regression/regenerate-gold.sh and commit them")
    endif()
    add_test(NAME tutorial_${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.sh ${dir} ${CMAKE_CURRENT_BINARY_DIR}/${name} $<TARGET_FILE:froude>)
    set_tests_properties(tutorial_${name} PROPERTIES LABELS "regression" TIMEOUT 600)
endforeach()

# With ParaView installed (scripts/install-deps --paraview), open each tutorial's XDMF in
# ParaView's own reader and check what it sees.
find_program(PVPYTHON pvpython)
if(PVPYTHON)
    foreach(name cavity damBreak)
        add_test(NAME paraview_opens_${name}
            COMMAND ${PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_open.py
                    ${CMAKE_CURRENT_BINARY_DIR}/${name}/tutorials/${name}/${name}.xdmf)
        set_tests_properties(paraview_opens_${name} PROPERTIES LABELS "regression;paraview"
                             DEPENDS tutorial_${name} TIMEOUT 300)
    endforeach()
endif()

add_test(NAME install_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(install_tree PROPERTIES LABELS "regression" TIMEOUT 300)

# With OpenFOAM installed (scripts/install-deps --openfoam), OpenFOAM must read Froude's output.
find_program(OPENFOAM_SETFIELDS setFields PATHS /usr/bin NO_DEFAULT_PATH)
if(OPENFOAM_SETFIELDS AND EXISTS /usr/share/openfoam/etc/bashrc)
    add_test(NAME openfoam_reads_froude
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoam_reads_froude.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/openfoam)
    set_tests_properties(openfoam_reads_froude PROPERTIES LABELS "regression;openfoam" TIMEOUT 300)
endif()

add_test(NAME readme_tutorial_command
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_tutorial_command.sh $<TARGET_FILE_DIR:froude> ${CMAKE_CURRENT_BINARY_DIR}/readme)
set_tests_properties(readme_tutorial_command PROPERTIES LABELS "regression" TIMEOUT 300)

# Exact restart (startFrom latestTime) and SIGTERM handling of the flow solver.
add_test(NAME flow_restart_and_signals
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(flow_restart_and_signals PROPERTIES LABELS "regression" TIMEOUT 600)

# A diverging run stops with an error naming field/cell/time and keeps the written times intact.
add_test(NAME flow_divergence_stops
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/divergence.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/divergence)
set_tests_properties(flow_divergence_stops PROPERTIES LABELS "regression" TIMEOUT 300)

# Exact restart on a moving overset mesh (points from the motion, Uf and old levels from the h5 file).
add_test(NAME flow_restart_moving_overset
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_moving.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/restart-moving)
set_tests_properties(flow_restart_moving_overset PROPERTIES LABELS "regression" TIMEOUT 600)
# vof with a body moving its overset grid: a restart equals the uninterrupted run to the last bit.
add_test(NAME vof_restart_moving_overset
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_moving_vof.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/restart-moving-vof)
set_tests_properties(vof_restart_moving_overset PROPERTIES LABELS "regression" TIMEOUT 600)

# Exact restart and SIGTERM handling of the two-phase solver (adjustable steps and write times).
add_test(NAME vof_restart_and_signals
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_vof.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/restart-vof)
set_tests_properties(vof_restart_and_signals PROPERTIES LABELS "regression" TIMEOUT 600)

# Bad turbulence input (unknown model, missing field file, negative coefficient, wall function off a
# wall): clear errors naming the file and key, before the first step.
add_test(NAME flow_turbulence_input_errors
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/turbulence_errors.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/turbulence-errors)
set_tests_properties(flow_turbulence_input_errors PROPERTIES LABELS "regression" TIMEOUT 300)

# refineMesh's patchLocal coordinate system on a quarter annulus (OpenFOAM's counts), and its bad input.
add_test(NAME refine_mesh_patch_local
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/refine_mesh_patch_local.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/refine-mesh-patch-local)
set_tests_properties(refine_mesh_patch_local PROPERTIES LABELS "regression" TIMEOUT 120)

# Exact restart of turbulent SIMPLE runs (pitzDaily, kEpsilon and kOmegaSST).
add_test(NAME flow_restart_turbulence
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_turbulence.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/restart-turbulence)
set_tests_properties(flow_restart_turbulence PROPERTIES LABELS "regression" TIMEOUT 300)

# lib6dof depends on Eigen only.
add_test(NAME sixdof_depends_on_eigen_only
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sixdof_boundary.sh $<TARGET_FILE:froude_sixdof> ${PROJECT_SOURCE_DIR})
set_tests_properties(sixdof_depends_on_eigen_only PROPERTIES LABELS "regression" TIMEOUT 60)

# froude bodyTree on OpenFOAM's boatAndPropeller and DTCHullMoving descriptions.
add_test(NAME body_tree_openfoam_descriptions
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/body_tree.sh $<TARGET_FILE:froude> ${PROJECT_SOURCE_DIR}/tests/data/openfoam-rigidBody)
set_tests_properties(body_tree_openfoam_descriptions PROPERTIES LABELS "regression" TIMEOUT 60)
