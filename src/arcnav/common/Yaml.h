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

#ifndef ARCNAV_COMMON_YAML_
#define ARCNAV_COMMON_YAML_

#include <limits>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "arcnav/common/Strings.h"

namespace arcnav
{
    /** \brief What a YAML node holds, for error messages: "'text'" for a scalar, "a list of N", "a map" or
        "nothing". */
    std::string describe(const YAML::Node &node);

    /** \brief The numbers a field accepts: an interval whose ends may be open, infinite or both. NaN is never
        accepted. */
    struct Range
    {
        /** \brief The lower end. */
        double low{-std::numeric_limits<double>::infinity()};
        /** \brief The upper end. */
        double high{std::numeric_limits<double>::infinity()};
        /** \brief Whether \e low itself is excluded. */
        bool lowOpen{false};
        /** \brief Whether \e high itself is excluded. */
        bool highOpen{false};

        /** \brief Every number, infinities included. */
        static Range any();
        /** \brief Every finite number. */
        static Range finite();
        /** \brief [low, inf]. */
        static Range atLeast(double low);
        /** \brief (low, inf]. */
        static Range above(double low);
        /** \brief (0, inf): a size, a length, a speed. */
        static Range positive();
        /** \brief [low, high]. */
        static Range closed(double low, double high);
        /** \brief (low, high]. */
        static Range openClosed(double low, double high);

        /** \brief Whether \e value is accepted. */
        bool contains(double value) const;
        /** \brief "a number", "a number >= 0", "a number > 0", "a finite number", "a number in (0, 1]". */
        std::string text() const;
    };

    /** \brief Reads the fields of one YAML map and reports every problem as an Error that names the file and line,
        the field's path and what was expected: "room.yaml:12: objects[3].size: expected a list of 3 numbers > 0,
        got a list of 2". Remembers which keys were read, so that unknown ones (usually typos) can be refused. */
    class YamlFields
    {
    public:
        /** \brief The fields of \e node, read from \e file, at \e path inside it ("" at the top, "objects[3]", ...).
            Throws unless \e node is a map; \e whatMap says what the map should hold (for that message). */
        YamlFields(const YAML::Node &node, std::string file, std::string path = "",
                   const std::string &whatMap = "a map");

        /** \brief The file the fields come from. */
        const std::string &file() const;
        /** \brief The path of \e key: "objects[3].size". */
        std::string field(const std::string &key) const;
        /** \brief "file:line" of \e at (of the map when \e at has no mark). */
        std::string where(const YAML::Node &at) const;

        /** \brief Whether the map has \e key. */
        bool has(const std::string &key) const;
        /** \brief The node at \e key (undefined when absent); marks \e key as read. */
        YAML::Node get(const std::string &key);
        /** \brief The node at \e key; throws "missing; expected ..." when absent. */
        YAML::Node require(const std::string &key, const std::string &expected);
        /** \brief Marks \e key as read without reading it. */
        void mark(const std::string &key);
        /** \brief The keys read so far. */
        const std::set<std::string> &used() const;

        /** \brief Throws an Error at \e at about \e key (a key of this map, or "" for the map itself). */
        [[noreturn]] void fail(const YAML::Node &at, const std::string &key, const std::string &expected,
                               const std::string &got = "") const;

        /** \brief The number at \e key, or \e fallback when absent. */
        double number(const std::string &key, double fallback, const Range &range = Range::any());
        /** \brief The number at \e key, which must be present. */
        double requiredNumber(const std::string &key, const Range &range = Range::any());
        /** \brief The number in \e node (an element of a list at \e key, say), checked against \e range; \e name is
            the element's name in messages ("center[2]"). */
        double toNumber(const YAML::Node &node, const std::string &name, const Range &range) const;
        /** \brief A list of \e size numbers at \e key (any size when 0); empty when absent and not \e required. */
        std::vector<double> numbers(const std::string &key, std::size_t size, bool required,
                                    const Range &range = Range::any());
        /** \brief The integer in [low, high] at \e key, or \e fallback when absent. */
        long long integer(const std::string &key, long long fallback, long long low, long long high);
        /** \brief The integer in [low, high] at \e key, which must be present. */
        long long requiredInteger(const std::string &key, long long low, long long high);
        /** \brief true or false at \e key, or \e fallback when absent. */
        bool boolean(const std::string &key, bool fallback);
        /** \brief The non-empty scalar at \e key, or \e fallback when absent; \e expected names what it holds. */
        std::string string(const std::string &key, const std::string &fallback,
                           const std::string &expected = "a string");
        /** \brief The non-empty scalar at \e key, which must be present. */
        std::string requiredString(const std::string &key, const std::string &expected = "a string");
        /** \brief One of \e values at \e key, or \e fallback when absent. */
        std::string choice(const std::string &key, const std::vector<std::string> &values, const std::string &fallback);

        /** \brief Refuses every key that was not read: "path.key: unknown key (context); expected one of: the keys
         * read". */
        void rejectUnread(const std::string &context) const;
        /** \brief Refuses every key not in \e allowed. */
        void rejectOthers(const std::vector<std::string> &allowed, const std::string &context) const;

    private:
        /** \brief The node at \e key, marked read; throws when absent and \e required. */
        YAML::Node lookUp(const std::string &key, bool required, const std::string &expected);

        /** \brief The map. */
        YAML::Node node_;
        /** \brief Its file. */
        std::string file_;
        /** \brief Its path inside the file. */
        std::string path_;
        /** \brief The keys read. */
        std::set<std::string> used_;
    };

    /** \brief Parses YAML \e text; a syntax error throws "label:line: expected valid YAML, got ...". */
    YAML::Node parseYaml(const std::string &text, const std::string &label);
    /** \brief Reads and parses the YAML file at \e path; a missing file throws an Error naming it. */
    YAML::Node loadYamlFile(const std::string &path);
} // namespace arcnav

#endif
