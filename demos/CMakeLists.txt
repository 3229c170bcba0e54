# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Every sub-folder with a CMakeLists.txt is one component; each owns its own targets.
arcnav_add_components()
