# Every sub-folder with a CMakeLists.txt is one component; each owns its own targets.
arcnav_add_components()
