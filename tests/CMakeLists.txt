find_package(GTest REQUIRED)
include(GoogleTest)

# Every sub-folder with a CMakeLists.txt is one suite; each owns its own targets and ctest labels:
#   planner  - the 2BIT* suites (run under ASan+UBSan by scripts/test.sh --sanitize)
#   tsan     - the tests run under ThreadSanitizer
#   world    - the OctoMap 3D-world layer
#   stack    - the navigation stack demos
file(GLOB _children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _children)
foreach(_child ${_children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_child} AND _child MATCHES "${ARCNAV_COMPONENTS}" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
        add_subdirectory(${_child})
    endif()
endforeach()
