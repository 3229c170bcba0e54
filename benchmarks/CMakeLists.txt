# Every sub-folder with a CMakeLists.txt is one component; each owns its own targets.
file(GLOB _children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _children)
foreach(_child ${_children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_child} AND _child MATCHES "${ARCNAV_COMPONENTS}" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
        add_subdirectory(${_child})
    endif()
endforeach()
