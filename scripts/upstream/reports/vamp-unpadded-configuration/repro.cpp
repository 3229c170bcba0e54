/*********************************************************************
 * Software License Agreement (BSD License)
 *
 *  Copyright (c) 2026, ARC Nav authors
 *  All rights reserved.
 *
 *  Redistribution and use in source and binary forms, with or without
 *  modification, are permitted provided that the following conditions
 *  are met:
 *
 *   * Redistributions of source code must retain the above copyright
 *     notice, this list of conditions and the following disclaimer.
 *   * Redistributions in binary form must reproduce the above
 *     copyright notice, this list of conditions and the following
 *     disclaimer in the documentation and/or other materials provided
 *     with the distribution.
 *   * Neither the name of the copyright holder nor the names of its
 *     contributors may be used to endorse or promote products derived
 *     from this software without specific prior written permission.
 *
 *  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *  "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 *  LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 *  FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 *  COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 *  INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 *  BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES;
 *  LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
 *  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 *  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 *  ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 *  POSSIBILITY OF SUCH DAMAGE.
 *********************************************************************/

/* Authors: ARC Nav authors */

// OMPL 2.0.2's ompl::vamp::ompl_to_vamp() fills a buffer of Robot::dimension floats (7 for the Panda) and builds a
// VAMP configuration from it, which loads whole SIMD rows (8 floats): the 8th lane comes from the stack past the
// buffer. VAMP's motion validator takes a motion's length from all lanes, so that garbage sets how many states it
// checks. This program converts one OMPL state twice, with different values left on the stack below each time, and
// prints the length VAMP sees for the motion from the first conversion to the second: 0 when the buffer is padded
// with zeros. Exit code 1 when the fault shows, 0 when it does not.
// Build (with the prefix OMPL was installed into, VAMP on):
//   g++ -std=c++17 -O1 -march=native -I$PREFIX/include/ompl-2.0 -I$PREFIX/include -I/usr/include/eigen3 \
//       repro.cpp -L$PREFIX/lib -lompl -Wl,-rpath,$PREFIX/lib -o repro && ./repro
// Add -fsanitize=address to see the read past the buffer reported as a stack-buffer-overflow.
#include <cstdio>
#include <cstring>

#include <ompl/base/ScopedState.h>
#include <ompl/vamp/Utils.h>
#include <ompl/vamp/VampStateSpace.h>
#include <vamp/robots/panda.hh>

using Robot = vamp::robots::Panda;

__attribute__((noinline)) void dirtyStack(float value)
{
    volatile float garbage[256];
    for (auto &g : garbage)
        g = value;
}

__attribute__((noinline)) Robot::Configuration convert(const ompl::base::State *state)
{
    return ompl::vamp::ompl_to_vamp<Robot>(state);
}

int main()
{
    auto space = std::make_shared<ompl::vamp::VampStateSpace<Robot>>();
    ompl::base::ScopedState<> s(space);
    for (unsigned int i = 0; i < Robot::dimension; ++i)
        s[i] = 0.1 * i;
    dirtyStack(1000.0f);
    const Robot::Configuration a = convert(s.get());
    dirtyStack(-1000.0f);
    const Robot::Configuration b = convert(s.get());
    const float length = (b - a).l2_norm();
    std::printf("length of the motion between two conversions of one state, as VAMP computes it: %g\n", length);
    if (length != 0.0f)
    {
        std::printf("FAULT: the configurations carry values from past ompl_to_vamp()'s buffer\n");
        return 1;
    }
    std::printf("fixed: the lanes past the joints are zero\n");
    return 0;
}
