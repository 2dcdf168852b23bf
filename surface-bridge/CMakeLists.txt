add_library(surface_bridge
    src/bed_metrics.cpp
    src/height_field_mesh.cpp
    src/height_map.cpp
    src/liggghts_dump.cpp
    src/repose_angle.cpp
    src/foam_dictionary.cpp
    src/foam_tokens.cpp
    src/openfoam_case.cpp
    src/openfoam_reader.cpp
    src/run_program.cpp
    src/sphere_box_volume.cpp
    src/staged_directory.cpp
    src/stl.cpp
    src/top_surface.cpp
    src/cartesian_grid.cpp
    src/voxelise.cpp
    src/vtk_particles.cpp
)
target_include_directories(surface_bridge PUBLIC include)
target_link_libraries(surface_bridge PUBLIC Eigen3::Eigen)
target_compile_options(surface_bridge PRIVATE -Wall -Wextra -Wpedantic)

add_executable(surface-bridge app/main.cpp app/voxelise_command.cpp app/bed_metrics_command.cpp
    app/repose_angle_command.cpp app/sample_command.cpp app/particles_vtp_command.cpp
    app/foam_dictionary_command.cpp)
find_package(CLI11 REQUIRED)   # Debian: libcli11-dev
target_link_libraries(surface-bridge PRIVATE surface_bridge CLI11::CLI11)
# sample renders its height map with the plot script of this source tree.
target_compile_definitions(surface-bridge PRIVATE
    SURFACE_BRIDGE_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
target_compile_options(surface-bridge PRIVATE -Wall -Wextra -Wpedantic)
