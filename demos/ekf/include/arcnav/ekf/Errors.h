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

#ifndef ARCNAV_EKF_ERRORS_H
#define ARCNAV_EKF_ERRORS_H

#include <stdexcept>
#include <string>

namespace arcnav
{
    namespace ekf
    {
        /** \brief A bad configuration: the message names the file, the field and what was expected. */
        class ConfigError : public std::runtime_error
        {
        public:
            /** \brief \a file is the config file (or "<string>"), \a field the YAML key, \a expected what would have
                been accepted, \a got what was found (may be empty). */
            ConfigError(std::string file, std::string field, std::string expected, std::string got = "");

            /** \brief The config file. */
            const std::string &file() const
            {
                return file_;
            }
            /** \brief The offending key (e.g. "odom0_config[3]"). */
            const std::string &field() const
            {
                return field_;
            }
            /** \brief What the key should have held. */
            const std::string &expected() const
            {
                return expected_;
            }

        private:
            std::string file_;
            std::string field_;
            std::string expected_;
        };

        /** \brief A bad sensor or trajectory CSV file: names the file, the line, the column and what was expected. */
        class CsvError : public std::runtime_error
        {
        public:
            /** \brief \a line is 1-based (0 when the file could not be opened). */
            CsvError(std::string file, int line, std::string column, std::string expected, std::string got = "");

            /** \brief The CSV file. */
            const std::string &file() const
            {
                return file_;
            }
            /** \brief 1-based line number. */
            int line() const
            {
                return line_;
            }
            /** \brief The column (field) name. */
            const std::string &column() const
            {
                return column_;
            }

        private:
            std::string file_;
            int line_;
            std::string column_;
        };
    } // namespace ekf
} // namespace arcnav

#endif
