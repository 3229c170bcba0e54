# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_add_components(): adds every sub-folder of the current source folder that has a CMakeLists.txt and
# whose name matches ARCNAV_COMPONENTS (a regular expression; default: all). Each sub-folder is one component
# that owns its own targets.
function(arcnav_add_components)
    file(GLOB _children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
    list(SORT _children)
    foreach(_child ${_children})
        if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_child} AND _child MATCHES "${ARCNAV_COMPONENTS}"
           AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
            add_subdirectory(${_child})
        endif()
    endforeach()
endfunction()
