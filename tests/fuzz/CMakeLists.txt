# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The fuzz targets: one per input format the project reads (targets/*.cpp, each calling the code the tools call).
#   Every build: fuzz_regress_<name>, the target with a main that replays files, run by ctest (label "fuzz") on the
#     seed corpus (what fuzz_make_seeds writes) and on every input a campaign found (regression/<name>).
#   ARCNAV_FUZZ=ON (clang, see scripts/fuzz.sh): fuzz_<name>, the libFuzzer binaries.
# A target is left out when a library it reads with is not part of the build (ARCNAV_COMPONENTS).
if(NOT TARGET arcnav::world)
    return()
endif()

set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)

# fuzz_make_seeds: the binary seeds (.bt, .ot, PNG, PFM, binary PLY/PCD, compressed clouds, binary STL), written
# with the project's own writers and OctoMap's.
add_executable(fuzz_make_seeds MakeSeeds.cpp)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
target_link_libraries(fuzz_make_seeds PRIVATE arcnav::world ZLIB::ZLIB BZip2::BZip2)
target_compile_options(fuzz_make_seeds PRIVATE -Wall -Wextra)
add_test(NAME Fuzz.MakeSeeds COMMAND fuzz_make_seeds ${_seeds} ${PROJECT_SOURCE_DIR})
set_tests_properties(Fuzz.MakeSeeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)

# arcnav_add_fuzz_target(NAME LIBRARIES... [SOURCES ...])
function(arcnav_add_fuzz_target name)
    cmake_parse_arguments(F "" "" "LIBRARIES;SOURCES" ${ARGN})
    foreach(_lib ${F_LIBRARIES})
        if(NOT TARGET ${_lib})
            return()
        endif()
    endforeach()
    set(_src ${_fuzz_dir}/targets/${name}.cpp ${F_SOURCES})
    add_executable(fuzz_regress_${name} ${_src} ${_fuzz_dir}/RegressionMain.cpp)
    target_include_directories(fuzz_regress_${name} PRIVATE ${_fuzz_dir})
    target_link_libraries(fuzz_regress_${name} PRIVATE ${F_LIBRARIES})
    target_compile_options(fuzz_regress_${name} PRIVATE -Wall -Wextra)
    set(_dirs ${_seeds}/${name})
    if(EXISTS ${_fuzz_dir}/regression/${name})
        list(APPEND _dirs ${_fuzz_dir}/regression/${name})
    endif()
    add_test(NAME Fuzz.${name} COMMAND fuzz_regress_${name} ${_dirs})
    set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_seeds TIMEOUT 120)
    if(ARCNAV_FUZZ)
        add_executable(fuzz_${name} ${_src})
        target_include_directories(fuzz_${name} PRIVATE ${_fuzz_dir})
        target_link_libraries(fuzz_${name} PRIVATE ${F_LIBRARIES})
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
        add_dependencies(fuzz_all fuzz_${name})
    endif()
    set_property(GLOBAL APPEND PROPERTY ARCNAV_FUZZ_TARGETS ${name})
endfunction()

if(ARCNAV_FUZZ)
    add_custom_target(fuzz_all)
    add_dependencies(fuzz_all fuzz_make_seeds)
endif()

arcnav_add_fuzz_target(octomap LIBRARIES arcnav::world)
arcnav_add_fuzz_target(point_cloud LIBRARIES arcnav::world)
arcnav_add_fuzz_target(depth_image LIBRARIES arcnav::world)
arcnav_add_fuzz_target(scan_graph LIBRARIES arcnav::world)
arcnav_add_fuzz_target(mesh LIBRARIES arcnav::common)
arcnav_add_fuzz_target(sim_world LIBRARIES arcnav_sim)
arcnav_add_fuzz_target(ekf_config LIBRARIES arcnav_ekf)
arcnav_add_fuzz_target(sensor_csv LIBRARIES arcnav_ekf)
arcnav_add_fuzz_target(controller_config LIBRARIES arcnav_control)
arcnav_add_fuzz_target(problem_set LIBRARIES arcnav_benchmark_core)
foreach(_t fuzz_regress_problem_set fuzz_problem_set)
    if(TARGET ${_t}) # relative paths resolve where the project's OMPL.app configurations live
        target_compile_definitions(${_t} PRIVATE ARCNAV_FUZZ_PROBLEM_DIR="${PROJECT_SOURCE_DIR}/benchmarks/problems/sets/cfg")
    endif()
endforeach()
if(TARGET arcnav_cli)
    find_package(CLI11 REQUIRED)
    arcnav_add_fuzz_target(cli_values
        LIBRARIES arcnav::world arcnav_nav arcnav_benchmark_core arcnav::planners CLI11::CLI11
        SOURCES ${PROJECT_SOURCE_DIR}/demos/cli/Numbers.cpp ${PROJECT_SOURCE_DIR}/demos/cli/PlannerFactory.cpp)
    if(TARGET fuzz_regress_cli_values)
        target_include_directories(fuzz_regress_cli_values PRIVATE ${PROJECT_SOURCE_DIR}/demos/cli)
    endif()
    if(TARGET fuzz_cli_values)
        target_include_directories(fuzz_cli_values PRIVATE ${PROJECT_SOURCE_DIR}/demos/cli)
    endif()
endif()

# The list scripts/fuzz.sh runs.
get_property(_all GLOBAL PROPERTY ARCNAV_FUZZ_TARGETS)
string(REPLACE ";" "\n" _all "${_all}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${_all}\n")
