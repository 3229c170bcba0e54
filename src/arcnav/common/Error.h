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

#ifndef ARCNAV_COMMON_ERROR_
#define ARCNAV_COMMON_ERROR_

#include <stdexcept>
#include <string>

namespace arcnav
{
    /** \brief The one error type of ARC Nav: thrown when user input (a file, a field of it, a command-line argument)
        is not what was expected. The message names the input, the field and what was expected, and what was found:
        "room.yaml:12: objects[3].size: expected a list of 3 numbers > 0, got '[1, 2]'". Apps print it and exit
        non-zero. */
    class Error : public std::runtime_error
    {
    public:
        /** \brief An error about \e input (a file name, "file:line" from atLine(), or an argument name), its \e field
            (a key, a column; may be empty), what was \e expected (a phrase that starts with "expected", or says what
            went wrong) and what was found instead (\e got, e.g. describe() of a YAML node or a quoted value; omitted
           when empty). */
        Error(std::string input, std::string field, std::string expected, std::string got = "")
            : std::runtime_error(message(input, field, expected, got)), input_(std::move(input)),
              field_(std::move(field)), expected_(std::move(expected)), got_(std::move(got))
        {
        }

        /** \brief The file (with its line when known) or argument that was wrong. */
        const std::string &input() const
        {
            return input_;
        }

        /** \brief The field inside the input that was wrong (may be empty). */
        const std::string &field() const
        {
            return field_;
        }

        /** \brief What was expected. */
        const std::string &expected() const
        {
            return expected_;
        }

        /** \brief What was found instead (may be empty). */
        const std::string &got() const
        {
            return got_;
        }

    private:
        static std::string message(const std::string &input, const std::string &field, const std::string &expected,
                                   const std::string &got)
        {
            std::string m = input + ": ";
            if (!field.empty())
                m += field + ": ";
            m += expected;
            if (!got.empty())
                m += ", got " + got;
            return m;
        }

        /** \brief The file or argument. */
        std::string input_;
        /** \brief The field. */
        std::string field_;
        /** \brief What was expected. */
        std::string expected_;
        /** \brief What was found. */
        std::string got_;
    };

    /** \brief "file:line" for an Error's input (\e file alone when \e line is not positive). */
    inline std::string atLine(const std::string &file, int line)
    {
        return line > 0 ? file + ":" + std::to_string(line) : file;
    }
} // namespace arcnav

#endif
