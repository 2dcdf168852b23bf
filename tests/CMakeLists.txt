# Tests of the LIGGGHTS build with the project's contact models.
add_subdirectory(liggghts)

find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(surface_bridge_unit_tests
    unit/test_bed_metrics.cpp
    unit/test_foam_dictionary.cpp
    unit/test_height_field_mesh.cpp
    unit/test_height_map.cpp
    unit/test_cell_lattice.cpp
    unit/test_liggghts_dump.cpp
    unit/test_openfoam_reader.cpp
    unit/test_repose_angle.cpp
    unit/test_sphere_box_volume.cpp
    unit/test_staged_directory.cpp
    unit/test_stl.cpp
    unit/test_voxelise.cpp
    unit/test_vtk_particles.cpp
)
target_link_libraries(surface_bridge_unit_tests PRIVATE surface_bridge GTest::gtest_main)
gtest_discover_tests(surface_bridge_unit_tests TEST_PREFIX "bridge." PROPERTIES LABELS unit)

# Tests that run the bridge and real OpenFOAM utilities on what it writes.
add_test(NAME bridge.voxelise_volume_integral
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/voxelise_volume_integral.sh $<TARGET_FILE:surface-bridge>)
add_test(NAME bridge.voxelise_graded_lattice
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/voxelise_graded_lattice.sh $<TARGET_FILE:surface-bridge>)
add_test(NAME bridge.voxelise_bad_input
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/voxelise_bad_input.sh $<TARGET_FILE:surface-bridge>)
add_test(NAME bridge.sample_known_surface
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/sample_known_surface.sh $<TARGET_FILE:surface-bridge>)
add_test(NAME bridge.sample_bad_input
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/sample_bad_input.sh $<TARGET_FILE:surface-bridge>)
# The reader of OpenFOAM files on binary fields that OpenFOAM wrote (foamFormatConvert).
add_test(NAME bridge.read_fields_openfoam_wrote
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/read_fields_openfoam_wrote.sh $<TARGET_FILE:surface-bridge>)
# ... and on every dictionary of the cases, against OpenFOAM's foamDictionary -expand.
add_test(NAME bridge.reader_agrees_with_openfoam
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/reader_agrees_with_openfoam.sh $<TARGET_FILE:surface-bridge>)
# The Python reader of fields (workflow/pbf_study/foam_fields.py) on fields
# OpenFOAM wrote: ascii and binary, uniform and nonuniform, scalar and vector,
# decomposed (a few seconds).
add_test(NAME workflow.foam_fields_openfoam_wrote
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/foam_fields_openfoam_wrote.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(workflow.foam_fields_openfoam_wrote PROPERTIES LABELS openfoam TIMEOUT 120)
# The one writer and reader of constant/scanPath (workflow/pbf_study/scan_path.py; pure Python).
add_test(NAME workflow.scan_path COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_scan_path.py)
set_tests_properties(workflow.scan_path PROPERTIES LABELS unit TIMEOUT 60)
add_test(NAME workflow.pure_parts COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_workflow_parts.py)
set_tests_properties(workflow.pure_parts PROPERTIES LABELS unit TIMEOUT 60)
# sample on a real melt: meltPoolFoam melts one track over voxelised particles (~40 s).
add_test(NAME bridge.sample_after_melt
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/sample_after_melt.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:surface-bridge>)
set_tests_properties(bridge.voxelise_volume_integral bridge.voxelise_graded_lattice bridge.sample_known_surface bridge.sample_bad_input
    bridge.sample_after_melt bridge.read_fields_openfoam_wrote bridge.reader_agrees_with_openfoam PROPERTIES LABELS openfoam TIMEOUT 300)
set_tests_properties(bridge.voxelise_bad_input PROPERTIES LABELS bridge TIMEOUT 120)
# All the surface physics on one rank and decomposed on two: same melt pools.
add_test(NAME solver.decomposed_melt
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/decomposed_melt.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:surface-bridge>)
# PROCESSORS 2: its 2 MPI ranks busy-wait for each other, and beside another
# 2-rank test on 2 cores both crawled (seen: 4.6 min of CPU per rank for
# what takes 20 s alone); ctest -j2 runs a test that needs 2 slots alone.
set_tests_properties(solver.decomposed_melt PROPERTIES LABELS "openfoam;verification" TIMEOUT 600 PROCESSORS 2)

# The pressure on the flow region against the whole-mesh solve, step by
# step, on 1 and 2 ranks (PROCESSORS 2: see solver.decomposed_melt).
add_test(NAME solver.flow_region
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/flow_region.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:surface-bridge>)
set_tests_properties(solver.flow_region PROPERTIES LABELS "openfoam;verification" TIMEOUT 600 PROCESSORS 2)

# The shipped example, end to end with LIGGGHTS, the bridge and OpenFOAM.
add_test(NAME case.powder_layer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/powder_layer.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(case.powder_layer PROPERTIES LABELS "case;liggghts;openfoam" TIMEOUT 600)

# The raking case in its quick setting: LIGGGHTS per seed, ParaView files of
# the beds, bed metrics with mean and spread.
add_test(NAME case.powder_bed_raking
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/powder_bed_raking.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(case.powder_bed_raking PROPERTIES LABELS "case;liggghts" TIMEOUT 600)

# Verification cases of the melt solver: known answers, asserted.
function(add_verification_case name)
    add_test(NAME verification.${name}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/run_case.sh
                ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${ARGN})
    set_tests_properties(verification.${name} PROPERTIES LABELS "verification;openfoam" TIMEOUT 900)
endfunction()
add_verification_case(stefan_melting stefan-melting ./checkFront 0.02)
add_verification_case(rosenthal rosenthal ./checkPool 0.05)
add_verification_case(laser_track_energy_balance laser-track ./checkBalance 0.02)
add_verification_case(recoil_pressure recoil-pressure ./checkRecoil 0.02)
add_verification_case(static_droplet static-droplet ./checkDroplet)
add_verification_case(marangoni_stress marangoni-stress ./checkMarangoni 0.02)
add_verification_case(thermocapillary_couette thermocapillary-couette ./checkCouette 0.05)
add_verification_case(laser_shadow laser-shadow ./checkShadow)
# It runs meltPoolFoam on 2 ranks too.
set_tests_properties(verification.laser_shadow PROPERTIES PROCESSORS 2)
add_verification_case(metal_dispersion metal-dispersion ./checkDispersion)
# On 2 ranks (a processor patch between the cells it checks): 2 slots, as
# solver.decomposed_melt.
set_tests_properties(verification.metal_dispersion PROPERTIES PROCESSORS 2)
# The melt pool told from the molten metal apart from it, on 2 ranks (the
# pool across the processor patch) and on 1.
add_verification_case(melt_pool_parts melt-pool-parts ./checkParts)
set_tests_properties(verification.melt_pool_parts PROPERTIES PROCESSORS 2)
# The residue clean-up's moves, on 2 ranks (the first across the processor
# patch) and on 1.
add_verification_case(residue_gathering residue-gathering ./checkGathering)
set_tests_properties(verification.residue_gathering PROPERTIES PROCESSORS 2)
# The template's step controls (thermal-only steps, the end when solid) on
# laser-track's energy balance.
add_test(NAME verification.thermal_only_steps
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/thermal_only_steps.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(verification.thermal_only_steps PROPERTIES LABELS "verification;openfoam" TIMEOUT 900)
add_test(NAME verification.solver_bad_input
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/solver_bad_input.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(verification.solver_bad_input PROPERTIES LABELS "verification;openfoam" TIMEOUT 300)

# Validation against a measured melt pool (AM Bench 2018-02), short and coarse.
add_test(NAME validation.ambench_coarse
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validation/ambench_coarse.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(validation.ambench_coarse PROPERTIES LABELS "validation;openfoam" TIMEOUT 600)
# Keyhole depth on bare Ti-6Al-4V at the APS settings, short and coarse:
# a keyhole forms, deeper at the higher power, and the energy balance closes.
add_test(NAME validation.keyhole_ti64_coarse
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validation/keyhole_ti64_coarse.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(validation.keyhole_ti64_coarse PROPERTIES LABELS "validation;openfoam" TIMEOUT 600)

# The layer loop: the quick study end to end, then killed and resumed.
add_test(NAME study.quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/quick_study.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME study.bad_input
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/study_bad_input.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# Resuming from what a kill or a full or read-only disk leaves, on copies of
# study.quick's finished run 1 (its fixture).
foreach(mode kills disk)
    if(mode STREQUAL "kills")
        set(name study.resume_faults)
    else()
        set(name study.disk_faults)
    endif()
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/resume_faults.sh ${mode}
        ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "study" TIMEOUT 600 FIXTURES_REQUIRED quick_study_run
        SKIP_RETURN_CODE 77)
endforeach()
# The Slurm example's syntax (cheap, and needs no Slurm) ...
add_test(NAME study.slurm_example COMMAND bash -n ${PROJECT_SOURCE_DIR}/etc/slurm/study.sbatch)
# ... and the example for real: submitted with sbatch --wait -n 2 to a
# one-node Slurm on this machine (etc/slurm/start-one-node-cluster, which
# installs and starts it as root; not root and none running: skipped), its
# ranks started by srun; layer 2 of study.quick's run 1 again, its results
# within 1 % of the mpirun run's (docs/cluster-slurm.md).
add_test(NAME study.slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/slurm_study.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(study.slurm PROPERTIES LABELS "study;slurm;liggghts;openfoam" TIMEOUT 1800 PROCESSORS 2
    FIXTURES_REQUIRED quick_study_run SKIP_RETURN_CODE 77)
set_tests_properties(study.quick PROPERTIES LABELS "study;liggghts;openfoam" TIMEOUT 1500 PROCESSORS 2
    FIXTURES_SETUP quick_study_run)
set_tests_properties(study.bad_input PROPERTIES LABELS "study" TIMEOUT 600)
set_tests_properties(study.slurm_example PROPERTIES LABELS "study" TIMEOUT 10)

# etc/install-dependencies' deb-src entry from sample apt directories.
add_test(NAME install.apt_sources COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/apt_sources.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(install.apt_sources PROPERTIES LABELS "install" TIMEOUT 60)
