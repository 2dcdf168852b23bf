# LIGGGHTS tests: real runs of the LIGGGHTS that etc/build-liggghts builds
# with the project's contact models (model jkr); the scripts source
# etc/bashrc for $PBF_LIGGGHTS. About a minute in all on one core.
foreach(test jkr_pulloff jkr_wall_pulloff jkr_twist jkr_bad_input rake_bad_input)
    add_test(NAME liggghts.${test}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${test}.sh ${PROJECT_SOURCE_DIR})
    set_tests_properties(liggghts.${test} PROPERTIES LABELS liggghts TIMEOUT 300)
endforeach()

# A small raking run of liggghts-inputs/in.rake, the quick study's dem stage
# (1050 particles, ~20 s of CPU): a dense supply, the mass account closed,
# none left on the supply or lost, rest, no particle through the floor, bed
# scraped to the gap; the bed converted by the bridge and read by ParaView.
add_test(NAME liggghts.rake_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rake_smoke.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:surface-bridge>)
set_tests_properties(liggghts.rake_smoke PROPERTIES LABELS liggghts TIMEOUT 300)

# The same raking over a rough solidified surface sampled by
# `surface-bridge sample` (~25 s of CPU): LIGGGHTS takes it as the floor.
add_test(NAME liggghts.rake_on_sampled_floor
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rake_on_sampled_floor.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:surface-bridge>)
set_tests_properties(liggghts.rake_on_sampled_floor PROPERTIES LABELS "liggghts;openfoam" TIMEOUT 300)

# A tiny quarter-cone pour of liggghts-inputs/in.repose (~70 particles,
# ~20 s): rest by the kinetic-energy rule, the particle account, the
# symmetry walls hold; its bad-input errors.
add_test(NAME liggghts.repose_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repose_smoke.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(liggghts.repose_smoke PROPERTIES LABELS liggghts TIMEOUT 300)
