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

#include "arcnav/common/Table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "arcnav/common/Error.h"
#include "arcnav/common/Strings.h"

namespace arcnav
{
    std::vector<std::string> splitFields(const std::string &line, char separator)
    {
        std::vector<std::string> fields;
        if (separator == ' ')
        {
            std::istringstream in(line);
            std::string f;
            while (in >> f)
                fields.push_back(f);
            return fields;
        }
        std::string field;
        std::istringstream in(line);
        while (std::getline(in, field, separator))
            fields.push_back(trim(field));
        if (!line.empty() && line.back() == separator)
            fields.emplace_back();
        return fields;
    }

    NumericTable::NumericTable(const std::string &path, const std::vector<std::string> &columns, char separator,
                               bool headerRequired)
        : path_(path)
    {
        std::ifstream in(path);
        if (!in)
            throw Error(path, "", "cannot open the file; expected a readable text file of numbers");
        std::string line;
        int lineNumber = 0;
        bool headerSeen = !headerRequired;
        const std::string expectedHeader = headerLine(columns, separator);
        while (std::getline(in, line))
        {
            ++lineNumber;
            std::string text = trim(line);
            if (text.empty())
                continue;
            if (text[0] == '#')
            {
                if (!headerSeen)
                {
                    // A commented header ("# t x y ...") is accepted too.
                    text = trim(text.substr(1));
                    if (splitFields(text, separator) == columns)
                        headerSeen = true;
                }
                continue;
            }
            const std::vector<std::string> fields = splitFields(text, separator);
            if (!headerSeen)
            {
                if (fields != columns)
                    throw Error(atLine(path, lineNumber), "<header>", "expected the header '" + expectedHeader + "'",
                                "'" + text + "'");
                headerSeen = true;
                continue;
            }
            if (fields.size() != columns.size())
                throw Error(atLine(path, lineNumber),
                            fields.size() < columns.size() ? columns[fields.size()] : "<end of line>",
                            "expected " + std::to_string(columns.size()) + " fields (" + expectedHeader + ")",
                            std::to_string(fields.size()) + " fields");
            std::vector<double> row(columns.size());
            for (std::size_t c = 0; c < columns.size(); ++c)
            {
                const char *begin = fields[c].c_str();
                char *end = nullptr;
                errno = 0;
                row[c] = std::strtod(begin, &end);
                if (fields[c].empty() || end != begin + fields[c].size() || errno == ERANGE || !std::isfinite(row[c]))
                    throw Error(atLine(path, lineNumber), columns[c], "expected a finite number",
                                "'" + fields[c] + "'");
            }
            if (!rows_.empty() && row[0] < rows_.back()[0])
                throw Error(atLine(path, lineNumber), columns[0],
                            "expected time stamps that do not decrease (previous " + std::to_string(rows_.back()[0]) +
                                ")",
                            "'" + fields[0] + "'");
            rows_.push_back(row);
            lines_.push_back(lineNumber);
        }
        if (!headerSeen)
            throw Error(atLine(path, lineNumber), "<header>", "expected the header '" + expectedHeader + "'",
                        "an empty file");
    }

    std::string headerLine(const std::vector<std::string> &columns, char separator)
    {
        std::string s;
        for (std::size_t i = 0; i < columns.size(); ++i)
            s += (i ? std::string(1, separator) : std::string()) + columns[i];
        return s;
    }

    std::string NumericTable::where(std::size_t row) const
    {
        return atLine(path_, lines_[row]);
    }

    std::ofstream openForWriting(const std::string &path)
    {
        std::ofstream out(path);
        if (!out)
            throw Error(path, "", "cannot open the file for writing");
        out << std::setprecision(12);
        return out;
    }
} // namespace arcnav
