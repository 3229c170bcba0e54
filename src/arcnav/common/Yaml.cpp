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

#include "arcnav/common/Yaml.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "arcnav/common/Error.h"
#include "arcnav/common/File.h"

namespace arcnav
{
    std::string describe(const YAML::Node &node)
    {
        if (!node.IsDefined() || node.IsNull())
            return "nothing";
        if (node.IsScalar())
            return "'" + node.Scalar() + "'";
        if (node.IsSequence())
            return "a list of " + std::to_string(node.size());
        return "a map";
    }

    Range Range::any()
    {
        return {};
    }

    Range Range::finite()
    {
        Range r;
        r.lowOpen = r.highOpen = true;
        return r;
    }

    Range Range::atLeast(double low)
    {
        Range r;
        r.low = low;
        return r;
    }

    Range Range::above(double low)
    {
        Range r = atLeast(low);
        r.lowOpen = true;
        return r;
    }

    Range Range::positive()
    {
        Range r = above(0.0);
        r.highOpen = true;
        return r;
    }

    Range Range::closed(double low, double high)
    {
        Range r;
        r.low = low;
        r.high = high;
        return r;
    }

    Range Range::openClosed(double low, double high)
    {
        Range r = closed(low, high);
        r.lowOpen = true;
        return r;
    }

    bool Range::contains(double value) const
    {
        if (std::isnan(value))
            return false;
        const bool aboveLow = lowOpen ? value > low : value >= low;
        const bool belowHigh = highOpen ? value < high : value <= high;
        return aboveLow && belowHigh;
    }

    std::string Range::text() const
    {
        std::ostringstream s;
        const bool lowInf = std::isinf(low), highInf = std::isinf(high);
        if (lowInf && highInf)
            return lowOpen && highOpen ? "a finite number" : "a number";
        if (highInf)
            s << (highOpen ? "a finite number " : "a number ") << (lowOpen ? "> " : ">= ") << low;
        else if (lowInf)
            s << (lowOpen ? "a finite number " : "a number ") << (highOpen ? "< " : "<= ") << high;
        else
            s << "a number in " << (lowOpen ? "(" : "[") << low << ", " << high << (highOpen ? ")" : "]");
        return s.str();
    }

    YamlFields::YamlFields(const YAML::Node &node, std::string file, std::string path, const std::string &whatMap)
        : node_(node), file_(std::move(file)), path_(std::move(path))
    {
        if (!node_.IsMap())
            fail(node_, "", "expected " + whatMap, describe(node_));
    }

    const std::string &YamlFields::file() const
    {
        return file_;
    }

    std::string YamlFields::field(const std::string &key) const
    {
        if (path_.empty())
            return key;
        return key.empty() ? path_ : path_ + "." + key;
    }

    std::string YamlFields::where(const YAML::Node &at) const
    {
        const YAML::Mark mark = at.IsDefined() && at.Mark().line >= 0 ? at.Mark() : node_.Mark();
        return atLine(file_, mark.line + 1);
    }

    bool YamlFields::has(const std::string &key) const
    {
        return static_cast<bool>(node_[key]);
    }

    YAML::Node YamlFields::get(const std::string &key)
    {
        return lookUp(key, false, "");
    }

    YAML::Node YamlFields::require(const std::string &key, const std::string &expected)
    {
        return lookUp(key, true, expected);
    }

    void YamlFields::mark(const std::string &key)
    {
        used_.insert(key);
    }

    const std::set<std::string> &YamlFields::used() const
    {
        return used_;
    }

    void YamlFields::fail(const YAML::Node &at, const std::string &key, const std::string &expected,
                          const std::string &got) const
    {
        throw Error(where(at), field(key), expected, got);
    }

    double YamlFields::number(const std::string &key, double fallback, const Range &range)
    {
        const YAML::Node n = get(key);
        return n ? toNumber(n, field(key), range) : fallback;
    }

    double YamlFields::requiredNumber(const std::string &key, const Range &range)
    {
        return toNumber(require(key, range.text()), field(key), range);
    }

    double YamlFields::toNumber(const YAML::Node &node, const std::string &name, const Range &range) const
    {
        double value = 0.0;
        bool ok = node.IsScalar() && YAML::convert<double>::decode(node, value);
        if (!ok && node.IsScalar() && (node.Scalar() == "inf" || node.Scalar() == "-inf"))
        {
            value = node.Scalar()[0] == '-' ? -INFINITY : INFINITY;
            ok = true;
        }
        if (!ok || !range.contains(value))
            throw Error(where(node), name, "expected " + range.text(), describe(node));
        return value;
    }

    std::vector<double> YamlFields::numbers(const std::string &key, std::size_t size, bool required, const Range &range)
    {
        const std::string count = size == 0 ? "" : std::to_string(size) + " ";
        const std::string each = range.text() == "a number" ? "numbers" : "numbers (each " + range.text() + ")";
        const std::string expected = "a list of " + count + each;
        const YAML::Node n = lookUp(key, required, expected);
        std::vector<double> values;
        if (!n)
            return values;
        if (!n.IsSequence() || (size != 0 && n.size() != size))
            fail(n, key, "expected " + expected, describe(n));
        for (std::size_t i = 0; i < n.size(); ++i)
            values.push_back(toNumber(n[i], field(key) + "[" + std::to_string(i) + "]", range));
        return values;
    }

    long long YamlFields::integer(const std::string &key, long long fallback, long long low, long long high)
    {
        const std::string expected = "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
        const YAML::Node n = get(key);
        if (!n)
            return fallback;
        long long v = 0;
        if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < low || v > high)
            fail(n, key, "expected " + expected, describe(n));
        return v;
    }

    long long YamlFields::requiredInteger(const std::string &key, long long low, long long high)
    {
        require(key, "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
        return integer(key, 0, low, high);
    }

    bool YamlFields::boolean(const std::string &key, bool fallback)
    {
        const YAML::Node n = get(key);
        if (!n)
            return fallback;
        bool v = false;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
            fail(n, key, "expected true or false", describe(n));
        return v;
    }

    std::string YamlFields::string(const std::string &key, const std::string &fallback, const std::string &expected)
    {
        const YAML::Node n = get(key);
        if (!n)
            return fallback;
        if (!n.IsScalar() || n.Scalar().empty())
            fail(n, key, "expected " + expected, describe(n));
        return n.Scalar();
    }

    std::string YamlFields::requiredString(const std::string &key, const std::string &expected)
    {
        require(key, expected);
        return string(key, "", expected);
    }

    std::string YamlFields::choice(const std::string &key, const std::vector<std::string> &values,
                                   const std::string &fallback)
    {
        const std::string v = string(key, fallback, "one of: " + joined(values));
        if (std::find(values.begin(), values.end(), v) == values.end())
            fail(node_[key], key, "expected one of: " + joined(values), "'" + v + "'");
        return v;
    }

    void YamlFields::rejectUnread(const std::string &context) const
    {
        rejectOthers(std::vector<std::string>(used_.begin(), used_.end()), context);
    }

    void YamlFields::rejectOthers(const std::vector<std::string> &allowed, const std::string &context) const
    {
        for (const auto &entry : node_)
        {
            const std::string key = entry.first.Scalar();
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
                fail(entry.first, key, "unknown key " + context + "; expected one of: " + joined(allowed));
        }
    }

    YAML::Node YamlFields::lookUp(const std::string &key, bool required, const std::string &expected)
    {
        used_.insert(key);
        YAML::Node n = node_[key];
        if (!n && required)
            fail(node_, key, "missing field; expected " + expected);
        return n;
    }

    YAML::Node parseYaml(const std::string &text, const std::string &label)
    {
        try
        {
            return YAML::Load(text);
        }
        catch (const YAML::Exception &e)
        {
            throw Error(atLine(label, e.mark.line + 1), "", "expected valid YAML", e.msg);
        }
    }

    YAML::Node loadYamlFile(const std::string &path)
    {
        return parseYaml(readFile(path), path);
    }
} // namespace arcnav
