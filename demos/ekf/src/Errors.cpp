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

#include "arcnav/ekf/Errors.h"

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            std::string configMessage(const std::string &file, const std::string &field, const std::string &expected,
                                      const std::string &got)
            {
                std::string message = file + ": field '" + field + "': expected " + expected;
                if (!got.empty())
                    message += ", got " + got;
                return message;
            }

            std::string csvMessage(const std::string &file, int line, const std::string &column,
                                   const std::string &expected, const std::string &got)
            {
                std::string message = file;
                if (line > 0)
                    message += ":" + std::to_string(line);
                if (!column.empty())
                    message += ": column '" + column + "'";
                message += ": expected " + expected;
                if (!got.empty())
                    message += ", got '" + got + "'";
                return message;
            }
        } // namespace

        ConfigError::ConfigError(std::string file, std::string field, std::string expected, std::string got)
            : std::runtime_error(configMessage(file, field, expected, got)), file_(std::move(file)),
              field_(std::move(field)), expected_(std::move(expected))
        {
        }

        CsvError::CsvError(std::string file, int line, std::string column, std::string expected, std::string got)
            : std::runtime_error(csvMessage(file, line, column, expected, got)), file_(std::move(file)), line_(line),
              column_(std::move(column))
        {
        }
    } // namespace ekf
} // namespace arcnav
