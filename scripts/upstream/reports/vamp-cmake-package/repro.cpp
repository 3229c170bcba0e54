// Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
// Includes what a program planning with OMPL's VAMP integration includes (see CMakeLists.txt here).
#include <ompl/vamp/VampMotionValidator.h>
#include <vamp/robots/panda.hh>

int main()
{
    return vamp::robots::Panda::dimension == 7 ? 0 : 1;
}
