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

#ifndef ARCNAV_COMMON_TABLE_
#define ARCNAV_COMMON_TABLE_

#include <fstream>
#include <string>
#include <vector>

namespace arcnav
{
    /** \brief A text file of numbers in named columns (a CSV file, a TUM trajectory), read with checks whose
        arcnav::Error names the file, the line and the column: a header line (required, or optional and then
        accepted as a '#' comment too), '#' comments, blank lines, finite numbers, time stamps (the first column)
        that do not decrease. */
    class NumericTable
    {
    public:
        /** \brief Reads \e path, whose rows have \e columns separated by \e separator (' ': any white space). */
        NumericTable(const std::string &path, const std::vector<std::string> &columns, char separator,
                     bool headerRequired);

        /** \brief The rows, as numbers. */
        const std::vector<std::vector<double>> &rows() const
        {
            return rows_;
        }
        /** \brief The file's line of \e row (1-based). */
        int line(std::size_t row) const
        {
            return lines_[row];
        }
        /** \brief The file. */
        const std::string &path() const
        {
            return path_;
        }
        /** \brief "file:line" of \e row, for an Error. */
        std::string where(std::size_t row) const;

    private:
        /** \brief The file. */
        std::string path_;
        /** \brief The rows. */
        std::vector<std::vector<double>> rows_;
        /** \brief The line of each row. */
        std::vector<int> lines_;
    };

    /** \brief The fields of \e line split at \e separator (' ': at any run of white space), trimmed. */
    std::vector<std::string> splitFields(const std::string &line, char separator);

    /** \brief The header line of \e columns: their names joined by \e separator. */
    std::string headerLine(const std::vector<std::string> &columns, char separator);

    /** \brief A file opened for writing numbers (12 significant digits); throws an Error naming it otherwise. */
    std::ofstream openForWriting(const std::string &path);
} // namespace arcnav

#endif
