# Validation cases: Froude against published data or OpenFOAM on the same case, each with a
# stated tolerance. Label `validation` runs in CI; `validation-full` (fine meshes) on demand.
add_test(NAME validation_cavity_icoFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cavity/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/cavity)
set_tests_properties(validation_cavity_icoFoam PROPERTIES LABELS "validation" TIMEOUT 300)
