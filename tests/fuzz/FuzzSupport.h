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

// What every fuzz target shares: the input as a file of this process's own, and the one way a reader may refuse
// input (arcnav::Error). Anything else that escapes a target (another exception, a crash, a sanitizer report, a
// broken property) is a finding.

#ifndef ARCNAV_TESTS_FUZZ_FUZZ_SUPPORT_
#define ARCNAV_TESTS_FUZZ_FUZZ_SUPPORT_

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "arcnav/common/Error.h"

namespace arcnav_fuzz
{
    /** \brief A folder of this process's own (in /dev/shm when there is one: the readers open files), removed at
        exit. */
    inline const std::filesystem::path &scratch()
    {
        static const std::filesystem::path dir = []
        {
            const char *tmp = std::getenv("TMPDIR");
            const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm")
                                               : tmp                               ? std::filesystem::path(tmp)
                                                                                   : std::filesystem::path("/tmp");
            std::filesystem::path d = base / ("arcnav_fuzz_" + std::to_string(::getpid()));
            std::filesystem::create_directories(d);
            std::atexit([] { std::filesystem::remove_all(scratch()); });
            return d;
        }();
        return dir;
    }

    /** \brief Writes \e text to \e name in scratch() and returns its path. */
    inline std::string writeFile(const std::string &name, const std::string &text)
    {
        const std::filesystem::path p = scratch() / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }

    /** \brief The fuzzer's bytes as a file named "input" + \e extension (the readers choose the format by it). */
    inline std::string writeInput(const std::uint8_t *data, std::size_t size, const std::string &extension)
    {
        return writeFile("input" + extension, std::string(reinterpret_cast<const char *>(data), size));
    }

    /** \brief Runs \e read: refusing the input with arcnav::Error is the expected outcome for bad input (printed when
        ARCNAV_FUZZ_VERBOSE is set, to see which seeds a reader accepts). */
    template <class Read>
    void refusedOrRead(Read &&read)
    {
        try
        {
            read();
        }
        catch (const arcnav::Error &e)
        {
            static const bool verbose = std::getenv("ARCNAV_FUZZ_VERBOSE") != nullptr;
            if (verbose)
                std::fprintf(stderr, "refused: %s\n", e.what());
        }
    }

    /** \brief A property every accepted input must have; a broken one aborts (the fuzzer keeps the input). */
    inline void check(bool property, const char *what)
    {
        if (!property)
        {
            std::fprintf(stderr, "fuzz property broken: %s\n", what);
            std::abort();
        }
    }

    /** \brief The first byte as a choice among \e n (0 for empty input); the rest stays in data/size. */
    inline unsigned choose(const std::uint8_t *&data, std::size_t &size, unsigned n)
    {
        if (size == 0)
            return 0;
        const unsigned c = data[0] % n;
        ++data;
        --size;
        return c;
    }
} // namespace arcnav_fuzz

#endif
