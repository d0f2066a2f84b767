# Validation cases: Froude against published data or OpenFOAM on the same case, each with a
# stated tolerance. Label `validation` runs in CI; `validation-full` (fine meshes) on demand.
add_test(NAME validation_cavity_icoFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cavity/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/cavity)
set_tests_properties(validation_cavity_icoFoam PROPERTIES LABELS "validation" TIMEOUT 300)

# Plane Poiseuille flow: hexahedra in CI; triangular prisms on demand (the 0.1% target is not met
# on prisms yet: see docs/VALIDATION.md).
add_test(NAME validation_poiseuille_hex
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poiseuille/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/poiseuille-hex hex)
set_tests_properties(validation_poiseuille_hex PROPERTIES LABELS "validation" TIMEOUT 300)
add_test(NAME validation_poiseuille_cyclic
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poiseuille/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/poiseuille-cyclic cyclic)
set_tests_properties(validation_poiseuille_cyclic PROPERTIES LABELS "validation" TIMEOUT 300)
add_test(NAME validation_poiseuille_meanVelocityForce
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poiseuille/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/poiseuille-mvf meanVelocityForce)
set_tests_properties(validation_poiseuille_meanVelocityForce PROPERTIES LABELS "validation" TIMEOUT 300)
add_test(NAME validation_poiseuille_prism
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poiseuille/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/poiseuille-prism prism)
set_tests_properties(validation_poiseuille_prism PROPERTIES LABELS "validation-full" TIMEOUT 1800)

# The overset cylinder at Re = 100 (tutorials/oversetCylinder): St and mean Cd against the literature,
# 5% on the coarse grids in CI, 2% on the tutorial's grids on demand.
add_test(NAME validation_overset_cylinder_coarse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetCylinder/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-cylinder-coarse coarse)
set_tests_properties(validation_overset_cylinder_coarse PROPERTIES LABELS "validation" TIMEOUT 1200)
add_test(NAME validation_overset_cylinder_full
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetCylinder/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-cylinder-full full)
set_tests_properties(validation_overset_cylinder_full PROPERTIES LABELS "validation-full" TIMEOUT 7200)
# Overset against one conforming mesh of the same resolution (conforming_mesh.py): St and Cd within 2 % of each other.
add_test(NAME validation_overset_vs_conforming_coarse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetCylinder/compare_conforming.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-vs-conforming-coarse coarse)
set_tests_properties(validation_overset_vs_conforming_coarse PROPERTIES LABELS "validation-full" TIMEOUT 3600)
add_test(NAME validation_overset_vs_conforming_full
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetCylinder/compare_conforming.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-vs-conforming-full full)
set_tests_properties(validation_overset_vs_conforming_full PROPERTIES LABELS "validation-full" TIMEOUT 14400)

# Moving overset grids: a cylinder translating through fluid at rest against the fixed cylinder in a stream (Galilean check).
add_test(NAME validation_overset_galilean
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetGalilean/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-galilean)
set_tests_properties(validation_overset_galilean PROPERTIES LABELS "validation" TIMEOUT 900)

# Galilean invariance of moving meshes: the cavity translating as a whole against the cavity at rest.
add_test(NAME validation_moving_cavity_galilean
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/movingCavity/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/moving-cavity)
set_tests_properties(validation_moving_cavity_galilean PROPERTIES LABELS "validation" TIMEOUT 300)

# The fringe mass correction on the rotor in a closed box (with it and without it).
add_test(NAME validation_overset_mass
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetMass/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-mass)
set_tests_properties(validation_overset_mass PROPERTIES LABELS "validation" TIMEOUT 600)

# forces and forceCoeffs against OpenFOAM v1912's files on the developing channel flow.
add_test(NAME validation_forces_simpleFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/forces/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/forces)
set_tests_properties(validation_forces_simpleFoam PROPERTIES LABELS "validation" TIMEOUT 300)

# Overset (issue 8): plane Poiseuille flow through a rotated component grid in mid-channel, every
# non-hole cell within 0.5% of the exact parabola (least-squares weights).
add_test(NAME validation_overset_poiseuille
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetPoiseuille/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-poiseuille leastSquares 5e-3)
set_tests_properties(validation_overset_poiseuille PROPERTIES LABELS "validation" TIMEOUT 300)

# Turbulence on a moving mesh: the transient pitzDaily translating, against the mesh at rest (kEpsilon, kOmegaSST).
add_test(NAME validation_moving_pitzDaily_galilean
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/movingPitzDaily/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/moving-pitzDaily)
set_tests_properties(validation_moving_pitzDaily_galilean PROPERTIES LABELS "validation" TIMEOUT 600)

# A body moved by the flow: tutorials/springCylinder (lib6dof's rigidBodyMotion on an overset grid), the
# added mass against Stokes's oscillating cylinder.
add_test(NAME validation_spring_cylinder
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/springCylinder/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/spring-cylinder)
set_tests_properties(validation_spring_cylinder PROPERTIES LABELS "validation" TIMEOUT 900)

# The fully developed turbulent channel (tutorials/channel395): log law, Dean's friction and simpleFoam.
add_test(NAME validation_turbulent_channel
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/turbulentChannel/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/turbulent-channel)
set_tests_properties(validation_turbulent_channel PROPERTIES LABELS "validation" TIMEOUT 300)

# The channel against OpenFOAM's simpleFoam, on hexahedra and on non-orthogonal prisms.
add_test(NAME validation_channel_simpleFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/channel/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/channel)
set_tests_properties(validation_channel_simpleFoam PROPERTIES LABELS "validation" TIMEOUT 600)

# Lid-driven cavity, Re = 100, against Ghia et al. (1982): 65 x 65 in CI, 129 x 129 on demand.
add_test(NAME validation_ghia_re100_65
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ghia/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/ghia65 65 100)
set_tests_properties(validation_ghia_re100_65 PROPERTIES LABELS "validation" TIMEOUT 600)
add_test(NAME validation_ghia_re100_129
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ghia/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/ghia129 129 100)
set_tests_properties(validation_ghia_re100_129 PROPERTIES LABELS "validation-full" TIMEOUT 3600)
# Re = 400 and 1000 at 129 x 129 (issue 3's target), on demand.
foreach(re 400 1000)
    add_test(NAME validation_ghia_re${re}_129
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ghia/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/ghia129-re${re} 129 ${re})
    set_tests_properties(validation_ghia_re${re}_129 PROPERTIES LABELS "validation-full" TIMEOUT 7200)
endforeach()

# PIMPLE with inflow/outflow conditions against OpenFOAM's pimpleFoam.
add_test(NAME validation_pimple_pimpleFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pimple/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/pimple)
set_tests_properties(validation_pimple_pimpleFoam PROPERTIES LABELS "validation" TIMEOUT 300)

# The convection schemes (limitedLinear, limitedLinearV, vanLeer, vanLeerV, linearUpwind, upwind)
# against icoFoam on the cavity.
add_test(NAME validation_cavity_schemes
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/schemes/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/cavity-schemes)
set_tests_properties(validation_cavity_schemes PROPERTIES LABELS "validation" TIMEOUT 300)

# CrankNicolson 0.9 against pimpleFoam on the PIMPLE case (CrankNicolsonVariant OpenFOAM-v1912; 2 s).
add_test(NAME validation_pimple_crank_nicolson
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pimple/crank_nicolson.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/pimple-cn)
set_tests_properties(validation_pimple_crank_nicolson PROPERTIES LABELS "validation" TIMEOUT 300)

# probes and fieldMinMax against OpenFOAM's on the cavity.
add_test(NAME validation_cavity_function_objects
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cavity/functions.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/cavity-functions)
set_tests_properties(validation_cavity_function_objects PROPERTIES LABELS "validation" TIMEOUT 300)

# Taylor-Green vortex: observed order in space (CI: uniform, smoothly distorted and randomly
# perturbed meshes) and in time with backward (on demand; N = 64, the random mesh N = 128, where
# the Rhie-Chow cross term no longer hides the order: see taylor_green.cpp).
add_executable(validation_taylor_green taylor_green/taylor_green.cpp)
target_link_libraries(validation_taylor_green PRIVATE froude::core froude_warnings)
foreach(kind uniform smooth random)
    if(kind STREQUAL "random")
        set(time_mesh 128)
    else()
        set(time_mesh 64)
    endif()
    add_test(NAME validation_taylor_green_space_${kind}
        COMMAND validation_taylor_green ${CMAKE_CURRENT_BINARY_DIR}/taylor-green-space-${kind} ${kind} space)
    set_tests_properties(validation_taylor_green_space_${kind} PROPERTIES LABELS "validation" TIMEOUT 900)
    add_test(NAME validation_taylor_green_time_${kind}
        COMMAND validation_taylor_green ${CMAKE_CURRENT_BINARY_DIR}/taylor-green-time-${kind} ${kind} time ${time_mesh})
    set_tests_properties(validation_taylor_green_time_${kind} PROPERTIES LABELS "validation-full" TIMEOUT 3600)
endforeach()

# decomposePar / reconstructPar on the cavity: processor meshes against OpenFOAM v1912's, and the
# field round trip.
add_test(NAME validation_decompose_cavity
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/decompose/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/decompose)
set_tests_properties(validation_decompose_cavity PROPERTIES LABELS "validation" TIMEOUT 300)

# flow -parallel on 2, 3 and 4 ranks against the serial cavity (1e-8), parallel restart, bad input.
add_test(NAME validation_parallel_cavity
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/parallel)
# Up to 4 MPI ranks on the machine: alone, or oversubscribed ranks beside other tests crawl (OpenMPI polls).
set_tests_properties(validation_parallel_cavity PROPERTIES LABELS "validation" TIMEOUT 600 RUN_SERIAL TRUE)

# The VOF solver on OpenFOAM's damBreak tutorial against interFoam v1912 (front, height, bounds).
add_test(NAME validation_damBreak_interFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreak/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/damBreak)
set_tests_properties(validation_damBreak_interFoam PROPERTIES LABELS "validation" TIMEOUT 300)

# Collapsing columns in a closed tank: fronts against interFoam, Koshizuka & Oka (1996) and
# Martin & Moyce (1952); boundedness and volume conservation. 20 cells per column width in CI,
# 40 on demand (where the Martin & Moyce 10 % target is enforced: not met yet, see VALIDATION.md).
foreach(kind mm2 square)
    add_test(NAME validation_damBreak_column_${kind}_20
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreakColumn/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/column-${kind}-20 ${kind} 20)
    set_tests_properties(validation_damBreak_column_${kind}_20 PROPERTIES LABELS "validation" TIMEOUT 300)
endforeach()
add_test(NAME validation_damBreak_box3d
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreakColumn/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/column-box3d box3d 8)
set_tests_properties(validation_damBreak_box3d PROPERTIES LABELS "validation" TIMEOUT 300)
add_test(NAME validation_damBreak_obstacle3d
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreakColumn/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/column-obstacle3d obstacle3d 12)
set_tests_properties(validation_damBreak_obstacle3d PROPERTIES LABELS "validation" TIMEOUT 300)
add_test(NAME validation_damBreak_martin_moyce_40
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreakColumn/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/column-mm2-40 mm2 40 experiment)
set_tests_properties(validation_damBreak_martin_moyce_40 PROPERTIES LABELS "validation-full" TIMEOUT 1800)
add_test(NAME validation_damBreak_koshizuka_oka_40
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreakColumn/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/column-square-40 square 40)
set_tests_properties(validation_damBreak_koshizuka_oka_40 PROPERTIES LABELS "validation-full" TIMEOUT 1800)

# Capillary rise (OpenFOAM's capillaryRise tutorial: contact angle, sub-cycled alpha) against
# interFoam v1912: the first 0.03 s in CI, the whole 0.5 s (two oscillations) on demand.
add_test(NAME validation_capillaryRise_interFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/capillaryRise/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/capillaryRise 0.03)
set_tests_properties(validation_capillaryRise_interFoam PROPERTIES LABELS "validation" TIMEOUT 600)
add_test(NAME validation_capillaryRise_interFoam_full
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/capillaryRise/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/capillaryRise-full 0.5)
set_tests_properties(validation_capillaryRise_interFoam_full PROPERTIES LABELS "validation-full" TIMEOUT 5400)

# Uniform flow in an open channel with a free level (flow-rate inlet, phase-mean outlet, open top):
# level and velocity after two flow-throughs; 2 ranks against serial.
add_test(NAME validation_free_level_channel
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/freeLevelChannel/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/freeLevelChannel)
set_tests_properties(validation_free_level_channel PROPERTIES LABELS "validation" TIMEOUT 300)

# Still water in a closed tank for 10 s: exact cut-cell volume from setFields, velocities at rest.
add_test(NAME validation_hydrostatic_tank
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hydrostaticTank/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/hydrostaticTank)
set_tests_properties(validation_hydrostatic_tank PROPERTIES LABELS "validation" TIMEOUT 300)

# pitzDaily (OpenFOAM's simpleFoam tutorial, unmodified: wall functions, SIMPLEC) with kEpsilon and
# with kOmegaSST against simpleFoam v1912: U, k and the reattachment length within 2 % (about 10 s
# each, so in CI in full).
foreach(model kEpsilon kOmegaSST)
    add_test(NAME validation_pitzDaily_${model}_simpleFoam
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pitzDaily/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/pitzDaily-${model} ${model})
    set_tests_properties(validation_pitzDaily_${model}_simpleFoam PROPERTIES LABELS "validation" TIMEOUT 600)
endforeach()

# Zero-pressure-gradient flat plate (tutorials/flatPlate, kOmegaSST, Re_L = 1e7) on a
# sublayer-resolving and on a wall-function mesh: local skin friction within 5 % of Schoenherr's
# line for Re_x in [1e6, 1e7] (about 50 s and 15 s).
foreach(variant lowRe wallFunction)
    add_test(NAME validation_flatPlate_${variant}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flatPlate/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/flatPlate-${variant} ${variant})
    set_tests_properties(validation_flatPlate_${variant} PROPERTIES LABELS "validation" TIMEOUT 900)
endforeach()

# kOmegaSST inside vof: the open channel with a no-slip bottom (wall functions) runs to a steady
# state with bounded k and omega, the level kept (about 1 s).
add_test(NAME validation_free_level_channel_sst
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/freeLevelChannel/run_sst.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/freeLevelChannel-sst)
set_tests_properties(validation_free_level_channel_sst PROPERTIES LABELS "validation" TIMEOUT 300)

# Transient PIMPLE with kEpsilon (OpenFOAM's pimpleFoam RAS pitzDaily, 50 steps, solvers to 1e-12)
# against pimpleFoam v1912: U, p, k, epsilon within 1e-5 of their maxima (about 4 s).
add_test(NAME validation_pitzDaily_pimpleFoam
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pitzDailyPimple/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/pitzDailyPimple)
set_tests_properties(validation_pitzDaily_pimpleFoam PROPERTIES LABELS "validation" TIMEOUT 300)

# Numerical wave tank (tutorials/waveTank2D, StokesI, H/lambda = 0.02, 20 periods). Against interFoam v1912
# on the same tank with the shallowWaterAbsorption outlet: at 1 to 5 wavelengths the elevation at every sample
# and the mean heights within 5 % of H of interFoam's (issue 6's agreement), volume within 0.1 % (coarse: 40
# cells per wavelength, about 1.5 min, in CI; full: 80, on demand). With the tutorial's sponge layer, and with
# a relaxation zone in its place, against the theory: reflection < 5 % (coarse, in CI), and issue 6's targets at
# full resolution (heights within 3 %, phase within 5 % of a period, reflection < 5 %; on demand).
foreach(resolution coarse full)
    if(resolution STREQUAL "coarse")
        set(label validation)
    else()
        set(label validation-full)
    endif()
    add_test(NAME validation_waveTank_interFoam_${resolution}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/waveTank/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/waveTank-interFoam-${resolution} ${resolution})
    set_tests_properties(validation_waveTank_interFoam_${resolution} PROPERTIES LABELS "${label}" TIMEOUT 3600)
    foreach(absorber sponge relaxation)
        add_test(NAME validation_waveTank_${absorber}_${resolution}
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/waveTank/absorption.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/waveTank-${absorber}-${resolution} ${resolution} ${absorber})
        set_tests_properties(validation_waveTank_${absorber}_${resolution} PROPERTIES LABELS "${label}" TIMEOUT 3600)
    endforeach()
endforeach()

# OpenFOAM's waves tutorials, unmodified (interfaceHeight gauges added at their sample lines), against interFoam
# v1912's gauges on the same cases: every sample within 5 % of H once the waves are established. stokesI
# (about 3.5 min) in CI; stokesII and stokesV on demand.
foreach(tutorial stokesI stokesII stokesV)
    if(tutorial STREQUAL "stokesI")
        set(label validation)
    else()
        set(label validation-full)
    endif()
    add_test(NAME validation_${tutorial}_interFoam
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoamWaves/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/${tutorial} ${tutorial})
    set_tests_properties(validation_${tutorial}_interFoam PROPERTIES LABELS "${label}" TIMEOUT 2400)
endforeach()

# Still water with an overset component grid (vof on overset meshes): at rest to the hydrostatic tank's
# criteria with coincident grids and with the free surface above a rotated grid; with the free surface
# across the rotated grid's fringes the water volume is the figure (validation-full; see VALIDATION.md).
foreach(kind coincident submerged moving)
    add_test(NAME validation_overset_tank_${kind}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetTank/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-tank-${kind} ${kind})
    set_tests_properties(validation_overset_tank_${kind} PROPERTIES LABELS "validation" TIMEOUT 600)
endforeach()
foreach(kind crossing overlap box)
    add_test(NAME validation_overset_tank_${kind}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oversetTank/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/overset-tank-${kind} ${kind})
    set_tests_properties(validation_overset_tank_${kind} PROPERTIES LABELS "validation-full" TIMEOUT 1200)
endforeach()

# A body moving its overset grid in vof: the spring-mounted cylinder in water under gravity (buoyancy and added mass).
add_test(NAME validation_spring_cylinder_vof
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/springCylinderVof/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/spring-cylinder-vof)
set_tests_properties(validation_spring_cylinder_vof PROPERTIES LABELS "validation" TIMEOUT 900)

# Hull meshing (issue 10): the DTCHull tutorial's blockMesh + six topoSet/refineMesh passes, unmodified,
# against OpenFOAM v1912's counts and quality after every pass (968,112 cells at the end).
add_test(NAME validation_dtcHull_refineMesh
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dtcHullMesh/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/dtcHull-refineMesh)
set_tests_properties(validation_dtcHull_refineMesh PROPERTIES LABELS "validation" TIMEOUT 600)

# surfaceFeatureExtract against OpenFOAM v1912: the KCS hull (tutorials/kcsMesh/constant/triSurface), and the DTCHull tutorial's
# DTC-scaled.stl.gz with its dictionary where the openfoam-examples package provides the surface.
add_test(NAME validation_surfaceFeatures_kcs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/surfaceFeatures/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/surfaceFeatures-kcs kcs)
set_tests_properties(validation_surfaceFeatures_kcs PROPERTIES LABELS "validation" TIMEOUT 120)
if(EXISTS /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz)
    add_test(NAME validation_surfaceFeatures_dtc
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/surfaceFeatures/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/surfaceFeatures-dtc dtc)
    set_tests_properties(validation_surfaceFeatures_dtc PROPERTIES LABELS "validation" TIMEOUT 120)
endif()
# ... and snappyHexMesh's castellation of the DTC hull into that mesh against OpenFOAM's castellated mesh.
if(EXISTS /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz)
    add_test(NAME validation_dtcHull_castellate
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dtcHullMesh/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/dtcHull-castellate castellate)
    set_tests_properties(validation_dtcHull_castellate PROPERTIES LABELS "validation" TIMEOUT 900)
endif()
# ... and with snapping: the wetted area, non-orthogonality and skewness targets (the skewness target is not met yet).
if(EXISTS /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz)
    add_test(NAME validation_dtcHull_snap
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dtcHullMesh/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/dtcHull-snap snap)
    set_tests_properties(validation_dtcHull_snap PROPERTIES LABELS "validation-full" TIMEOUT 1800)
    # ... and the tutorial's meshing unmodified, layers included: cells, layer coverage and quality (coverage not met yet).
    add_test(NAME validation_dtcHull_layers
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dtcHullMesh/run.sh $<TARGET_FILE:froude> ${CMAKE_CURRENT_BINARY_DIR}/dtcHull-layers layers)
    set_tests_properties(validation_dtcHull_layers PROPERTIES LABELS "validation-full" TIMEOUT 2400)
endif()
